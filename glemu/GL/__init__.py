"""The PyOpenGL-compatible GL namespace: ``from glemu.GL import *`` offers what
``from OpenGL.GL import *`` offers for every command glemu implements.

Entry points come from ``glemu.api``; this module adds PyOpenGL's return types and shapes,
its suffix-less aliases (``glVertex``, ``glColor``, ``glRotate``, ...), its typed helpers
(``glVertexPointerf``, ``glDrawElementsui``, ``glReadPixelsub``, ...) and the ctypes type
names (``GLfloat``, ``GLfloat_4``, ...). Every GL 1.0-1.5 command is implemented.
"""

# ruff: noqa: F403, F405, N802 - a GL namespace: star exports and GL's names

from __future__ import annotations

import ctypes
import math
import operator
from collections.abc import Callable
from typing import Any

import numpy as np

from ..api import accum as _accum
from ..api import arrays as _arrays
from ..api import attrib as _attrib
from ..api import buffer_objects as _buffer_objects
from ..api import buffers as _buffers
from ..api import clipping as _clipping
from ..api import compressed as _compressed
from ..api import evaluators as _evaluators
from ..api import fog as _fog
from ..api import fragment_ops as _fragment_ops
from ..api import image_data as _image_data
from ..api import lighting as _lighting
from ..api import lists as _lists
from ..api import modes as _modes
from ..api import occlusion as _occlusion
from ..api import pixel_rects as _pixel_rects
from ..api import pixel_transfer as _pixel_transfer
from ..api import queries as _queries
from ..api import raster_pos as _raster_pos
from ..api import rasterization as _rasterization
from ..api import selection as _selection
from ..api import stencil as _stencil
from ..api import teximage as _teximage
from ..api import textures as _textures
from ..api import transform as _transform
from ..api import vertex as _vertex
from ..api.command import gl_command as _gl_command
from ..api.convert import Signature as _Signature
from ..api.convert import array_shape as _array_shape
from ..api.convert import c_array as _c_array
from ..core import state as _state
from ..core.dirty import Dirty as _Dirty
from ..core.enums import *
from ..core.errors import Error, GLError, NullFunctionError  # noqa: F401 - exported, as PyOpenGL does
from ..pixels import formats as _formats
from ..pyopengl import constants as _constants
from ..pyopengl import selection as _records

# -- the entry points --------------------------------------------------------------------

_ENTRIES: dict[str, Callable[..., Any]] = {}
for _module in (
    _attrib,
    _transform,
    _vertex,
    _lists,
    _arrays,
    _modes,
    _buffers,
    _buffer_objects,
    _occlusion,
    _queries,
    _rasterization,
    _lighting,
    _clipping,
    _evaluators,
    _fragment_ops,
    _stencil,
    _fog,
    _accum,
    _textures,
    _teximage,
    _compressed,
    _pixel_rects,
    _pixel_transfer,
    _selection,
):
    for _value in vars(_module).values():
        _name = getattr(_value, "__name__", "")
        if hasattr(_value, "command") and _name.startswith("gl") and _name.isidentifier():
            _ENTRIES[_name] = _value
_ENTRIES.update(_vertex.VARIANTS)
_ENTRIES.update(_lighting.MATERIAL_VARIANTS)
_ENTRIES.update(_raster_pos.VARIANTS)
_ENTRIES["glArrayElement"] = _arrays.glArrayElement
globals().update(_ENTRIES)


# -- PyOpenGL's queries: output arrays, return types and shapes --------------------------

_NO_ARRAY = object()  # an argument not given (None is a value PyOpenGL takes)


def _into(values: np.ndarray, output: Any) -> Any:
    """A query's values written into the output array a program passed, which PyOpenGL then
    returns (its one value, for a query of one): a contiguous numpy array of the query's type
    is filled in place, anything else converted into a new array first (convert.c_array,
    whose one value PyOpenGL returns as a Python number). Where it is shorter than the values
    only its length is written (the GL would write past it)."""
    if isinstance(output, np.ndarray) and output.dtype == values.dtype:
        target = output if output.flags.c_contiguous else np.ascontiguousarray(output)
    else:
        target = _c_array(output, values.dtype)
    flat = target.reshape(-1)
    count = min(flat.size, values.size)
    flat[:count] = values.reshape(-1)[:count]
    if values.size == 1:
        return flat[0] if target is output else flat[0].item()
    return target


def _shaped(values: np.ndarray, pname: Any) -> Any:
    """PyOpenGL's shape: a numpy scalar for one value, 4 x 4 for a matrix, else 1-D."""
    if _queries.STATE[operator.index(pname)][1] == _queries.MATRIX:
        return values.reshape(4, 4)
    return values[0] if values.size == 1 else values


def _pyopengl_query(raw: Callable[..., Any], output: int, shape: Callable[..., Any]) -> Callable:
    """A query as PyOpenGL wraps it: the values shaped by ``shape(values, *args)``, or
    written into the output array given as argument ``output``."""

    def query(*args: Any) -> Any:
        values = raw(*args)
        if values is None:
            return None
        if len(args) > output and args[output] is not None:
            return _into(values, args[output])
        return shape(values, *args[:output])

    query.__name__ = query.__qualname__ = raw.__name__
    query.signature = raw.signature  # type: ignore[attr-defined]
    return query


glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev = (
    _pyopengl_query(raw, 1, _shaped)
    for raw in (
        _queries.glGetBooleanv,
        _queries.glGetIntegerv,
        _queries.glGetFloatv,
        _queries.glGetDoublev,
    )
)


def _scalar_when_single(values: np.ndarray, *_args: Any) -> Any:
    """glGetLightfv & co. as PyOpenGL returns them: a numpy scalar for a single value."""
    return values[0] if values.size == 1 else values


glGetLightfv, glGetLightiv, glGetMaterialfv, glGetMaterialiv = (
    _pyopengl_query(raw, 2, _scalar_when_single)
    for raw in (
        _lighting.get_lightfv,
        _lighting.get_lightiv,
        _lighting.get_materialfv,
        _lighting.get_materialiv,
    )
)
glGetClipPlane = _pyopengl_query(_clipping.get_clip_plane, 1, lambda values, *_: values)
glGetQueryiv, glGetQueryObjectiv, glGetQueryObjectuiv = (
    _pyopengl_query(raw, 2, _scalar_when_single)
    for raw in (
        _occlusion.get_queryiv,
        _occlusion.glGetQueryObjectiv,
        _occlusion.glGetQueryObjectuiv,
    )
)
_buffer_parameteriv = _pyopengl_query(
    _buffer_objects.get_buffer_parameteriv, 2, _scalar_when_single
)


def glGetBufferParameteriv(
    target: Any = _NO_ARRAY, pname: Any = _NO_ARRAY, params: Any = None, *_extra: Any
) -> Any:
    """PyOpenGL's: a numpy int32 scalar; a pname it has no size for is its KeyError."""
    if pname is _NO_ARRAY:
        raise ValueError("glGetBufferParameteriv requires 2 arguments (target, pname, params)")
    if pname not in _buffer_objects.PARAMETERS:
        raise KeyError(f"Unknown specifier {pname}")
    return _buffer_parameteriv(target, pname, params)


(
    glGetTexParameterfv,
    glGetTexParameteriv,
    glGetTexEnvfv,
    glGetTexEnviv,
    glGetTexGenfv,
    glGetTexGendv,
    glGetTexGeniv,
) = (
    _pyopengl_query(raw, 2, _scalar_when_single)
    for raw in (
        _textures.get_tex_parameterfv,
        _textures.get_tex_parameteriv,
        _textures.get_tex_envfv,
        _textures.get_tex_enviv,
        _textures.get_tex_genfv,
        _textures.get_tex_gendv,
        _textures.get_tex_geniv,
    )
)


_PIXEL_MAP_TYPES = {"fv": np.float32, "uiv": np.uint32, "usv": np.uint16}


def _pixel_map_query(raw: Callable[..., Any]) -> Callable[..., Any]:
    """glGetPixelMap{fv,uiv,usv}(map[, values]) as PyOpenGL's: the map's size entries (a
    numpy scalar for one), into ``values`` when given; a number given for ``values`` is
    made a 0-d array of the type, which is returned (as PyOpenGL returns it). Without
    ``values`` PyOpenGL sizes its array by the map's GL_PIXEL_MAP_*_SIZE, and for another
    enum raises KeyError before any GL call."""
    query = _pyopengl_query(raw, 1, _scalar_when_single)
    dtype = np.dtype(_PIXEL_MAP_TYPES[raw.__name__.removeprefix("glGetPixelMap")])

    def get(*args: Any) -> Any:
        if not args:  # (PyOpenGL's wrapper counts its arguments)
            raise ValueError(f"{raw.__name__} requires 1 argument, received 0")
        pixel_map, values = args[0], args[1] if len(args) > 1 else None
        if values is None and pixel_map not in _state.PIXEL_MAPS:
            raise KeyError(f"Unknown specifier {pixel_map}")
        if isinstance(values, int | float):
            values = _c_array(values, dtype)  # a 0-d array (a float refused for integers)
            query(pixel_map, values)
            return values
        return query(*args)

    get.__name__ = get.__qualname__ = raw.__name__
    get.signature = raw.signature  # type: ignore[attr-defined]
    return get


glGetPixelMapfv, glGetPixelMapuiv, glGetPixelMapusv = (
    _pixel_map_query(raw)
    for raw in (
        _pixel_transfer.get_pixel_mapfv,
        _pixel_transfer.get_pixel_mapuiv,
        _pixel_transfer.get_pixel_mapusv,
    )
)


glGetTexLevelParameteriv, glGetTexLevelParameterfv = (
    _pyopengl_query(raw, 3, _scalar_when_single)
    for raw in (_teximage.get_tex_level_parameteriv, _teximage.get_tex_level_parameterfv)
)


def _image_upload(
    raw: Callable[..., Any], count: int, rank: int, dimensions: range
) -> Callable[..., Any]:
    """An image upload of ``count`` arguments as PyOpenGL makes it: its sizes and offsets
    (the arguments at ``dimensions``) taken as ints where they are floats, rounded
    (``images.asIntConverter``, Python's round: halves to even), the pack state of the
    image's rank set (the values stay), then the call."""

    def upload(*args: Any) -> Any:
        args = tuple(
            int(round(value)) if i in dimensions and isinstance(value, float) else value
            for i, value in enumerate(args)
        )
        if len(args) >= count:  # (with an argument missing PyOpenGL raises before it converts)
            for pname, value in {**_image_data.TRANSFER_MODE, **_image_data.PACKING[rank]}.items():
                glPixelStorei(pname, value)
        return raw(*args)

    upload.__name__ = upload.__qualname__ = raw.__name__
    upload.signature = raw.signature  # type: ignore[attr-defined]
    return upload


glTexImage1D = _image_upload(_teximage.glTexImage1D, 8, 2, range(3, 4))  # width
glTexImage2D = _image_upload(_teximage.glTexImage2D, 9, 3, range(3, 5))  # width, height
glTexSubImage1D = _image_upload(_teximage.glTexSubImage1D, 7, 2, range(2, 4))  # x, width
glTexSubImage2D = _image_upload(_teximage.glTexSubImage2D, 9, 3, range(2, 6))  # x, y, w, h
glTexImage3D = _image_upload(_teximage.glTexImage3D, 10, 4, range(3, 6))  # w, h, d
glTexSubImage3D = _image_upload(_teximage.glTexSubImage3D, 11, 4, range(2, 8))  # x .. d
glDrawPixels = _image_upload(_pixel_rects.draw_pixels, 5, 3, range(0, 2))  # width, height


def _dimensions_as_ints(raw: Callable[..., Any], dimensions: range) -> Callable[..., Any]:
    """A compressed image command as PyOpenGL wraps it (``compressedImageFunction``): the
    sizes and offsets at ``dimensions`` taken as ints where they are floats (rounded, as
    ``images.asIntConverter``), no pack state set."""

    def call(*args: Any) -> Any:
        return raw(
            *(
                int(round(value)) if i in dimensions and isinstance(value, float) else value
                for i, value in enumerate(args)
            )
        )

    call.__name__ = call.__qualname__ = raw.__name__
    call.signature = raw.signature  # type: ignore[attr-defined]
    return call


glCompressedTexImage1D = _dimensions_as_ints(_compressed.compressed_tex_image_1d, range(3, 4))
glCompressedTexImage2D = _dimensions_as_ints(_compressed.glCompressedTexImage2D, range(3, 5))
glCompressedTexSubImage1D = _dimensions_as_ints(
    _compressed.compressed_tex_sub_image_1d, range(2, 4)
)
glCompressedTexSubImage2D = _dimensions_as_ints(_compressed.glCompressedTexSubImage2D, range(2, 6))
glCompressedTexImage3D = _dimensions_as_ints(_compressed.compressed_tex_image_3d, range(3, 6))
glCompressedTexSubImage3D = _dimensions_as_ints(
    _compressed.compressed_tex_sub_image_3d, range(2, 8)
)


def glGetCompressedTexImage(target: Any, level: Any, img: Any = None) -> None:
    """PyOpenGL 4.0's: the level's bytes into ``img``, else into an array it makes of
    GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes and drops; returns None."""
    if img is None:
        size = int(glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE))
        img = np.zeros(size, np.uint8)
    return _compressed.get_compressed_tex_image(target, level, img)


_IMAGE_SUFFIXES = {
    "b": GL_BYTE,
    "f": GL_FLOAT,
    "i": GL_INT,
    "s": GL_SHORT,
    "ub": GL_UNSIGNED_BYTE,
    "ui": GL_UNSIGNED_INT,
    "us": GL_UNSIGNED_SHORT,
}


def _typed_upload(
    upload: Callable[..., Any], kind: int, rank: int, sizes_at: int, count: int
) -> Callable:
    """PyOpenGL's typed form of an image upload (``glTexImage2Dub`` & co.) of ``count``
    arguments (fewer: its ValueError; more are dropped): the type the suffix's, the width
    (and height) the array's shape[0] (and shape[1]: a (rows, columns) numpy image is read
    transposed), put in at ``sizes_at`` (``image_data.typed_image_size``)."""

    def typed(*args: Any) -> Any:
        if len(args) < count:
            raise ValueError(f"{upload.__name__} requires {count} arguments, received {len(args)}")
        *head, fmt, pixels = args[:count]
        sizes = _image_data.typed_image_size(pixels, kind, rank)
        full = (*head[:sizes_at], *sizes, *head[sizes_at:], fmt, kind, pixels)
        return upload(*full)

    typed.__name__ = typed.__qualname__ = upload.__name__
    typed.signature = upload.signature  # type: ignore[attr-defined]
    return typed


for _suffix, _kind in _IMAGE_SUFFIXES.items():
    globals()[f"glTexImage1D{_suffix}"] = _typed_upload(glTexImage1D, _kind, 1, 3, 6)
    globals()[f"glTexImage2D{_suffix}"] = _typed_upload(glTexImage2D, _kind, 2, 3, 6)
    globals()[f"glTexSubImage1D{_suffix}"] = _typed_upload(glTexSubImage1D, _kind, 1, 3, 5)
    globals()[f"glTexSubImage2D{_suffix}"] = _typed_upload(glTexSubImage2D, _kind, 2, 4, 6)
    globals()[f"glTexImage3D{_suffix}"] = _typed_upload(glTexImage3D, _kind, 3, 3, 6)
    globals()[f"glTexSubImage3D{_suffix}"] = _typed_upload(glTexSubImage3D, _kind, 3, 5, 7)
    globals()[f"glDrawPixels{_suffix}"] = _typed_upload(glDrawPixels, _kind, 2, 0, 2)


def glGetTexImage(
    target: Any,
    level: Any,
    format: Any,
    type: Any,
    array: Any = None,
    outputType: Any = bytes,  # noqa: N803
) -> Any:
    """A texture level as PyOpenGL returns it: into ``array`` when given; else into an
    array it makes of the level's size (its glGetTexLevelParameteriv queries), shaped
    (width, height[, depth][, components]) after the pack state of its rank, as bytes for
    GL_UNSIGNED_BYTE."""
    if array is not None:
        _teximage.get_tex_image(target, level, format, type, array)
        return array
    dims = [int(glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH))]
    if target != GL_TEXTURE_1D:
        dims.append(int(glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT)))
        if target != GL_TEXTURE_2D:
            dims.append(int(glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH)))
    for pname, value in {**_image_data.TRANSFER_MODE, **_image_data.PACKING[len(dims) + 1]}.items():
        glPixelStorei(pname, value)
    components = _FORMAT_COMPONENTS.get(format)
    if components is None:
        raise ValueError(f"Unrecognised image format: {format!r}")
    shape = tuple(dims) if components == 1 else (*dims, components)
    out = np.zeros(shape, _c_array_dtype(type))
    _teximage.get_tex_image(target, level, format, type, out)
    if type == GL_UNSIGNED_BYTE and outputType is bytes:
        return out.tobytes()
    return out


def _typed_get_tex_image(kind: int) -> Callable[..., Any]:
    """PyOpenGL's glGetTexImageub & co.: glGetTexImage with the suffix's type as default."""

    def typed(
        target: Any,
        level: Any,
        format: Any,
        type: Any = kind,
        array: Any = None,
        outputType: Any = bytes,  # noqa: N803
    ) -> Any:
        return glGetTexImage(target, level, format, type, array, outputType)

    typed.__name__ = typed.__qualname__ = "glGetTexImage"
    return typed


for _suffix, _kind in {**_IMAGE_SUFFIXES, "d": GL_DOUBLE}.items():
    globals()[f"glGetTexImage{_suffix}"] = _typed_get_tex_image(_kind)


def _gen_names(raw: Callable[..., Any], argument: str) -> Callable[..., Any]:
    """glGenTextures and glGenBuffers as PyOpenGL's: one name as a numpy uint32 scalar, more
    as an array (an empty one for 0), or written into the array given; a negative count is
    its ValueError."""

    def gen(count: Any = _NO_ARRAY, names: Any = None) -> Any:
        if count is _NO_ARRAY:
            raise ValueError(f"{raw.__name__} requires 1 arguments (n, {argument}), received 0: ()")
        if not isinstance(count, int | np.integer):
            raise ctypes.ArgumentError(f"argument 1: TypeError: wrong type {type(count).__name__}")
        if count < 0:
            raise ValueError("negative dimensions are not allowed")
        output = None if names is None else _c_array(names, np.dtype(np.uint32))  # first
        made = raw(count)
        if made is None:  # refused (inside glBegin): the zeros of PyOpenGL's array
            made = np.zeros(count, np.uint32)
        if output is not None:
            return _into(made, output)
        return made[0] if made.size == 1 else made

    gen.__name__ = gen.__qualname__ = raw.__name__
    return gen


glGenTextures = _gen_names(_textures.gen_textures, "textures")
glGenBuffers = _gen_names(_buffer_objects.gen_buffers, "buffers")


def glGenQueries(count: Any, ids: Any = None) -> Any:
    """PyOpenGL 4.0's: the names as an array, even one (into ``ids`` when given)."""
    if isinstance(count, float):
        raise ctypes.ArgumentError("argument 1: TypeError: wrong type")
    output = np.zeros((count,), np.uint32) if ids is None else _c_array(ids, np.dtype(np.uint32))
    made = _occlusion.gen_queries(count)
    if made is not None:
        output.reshape(-1)[: made.size] = made[: output.size]
    return output


def glDeleteQueries(count: Any, ids: Any = None) -> Any:
    """glDeleteQueries(ids) or glDeleteQueries(n, ids), as PyOpenGL 4.0's."""
    if ids is None:
        ids = _c_array(count, np.dtype(np.uint32)).reshape(-1)
        count = ids.size
    return _occlusion.delete_queries(count, ids)


def glBufferData(target: Any, size: Any, data: Any = None, usage: Any = None) -> Any:
    """glBufferData(target, size, data, usage) or glBufferData(target, data, usage), as
    PyOpenGL's: the size the data's bytes when not given."""
    if usage is None:
        size, data, usage = None, size, data
    memory = _arrays.raw_memory(data)
    if size is None:
        size = 0 if memory is None else memory.size
    return _buffer_objects.buffer_data(target, size, data, usage)


def glBufferSubData(target: Any, offset: Any, size: Any = None, data: Any = None) -> Any:
    """glBufferSubData(target, offset, size, data) or (target, offset, data), as PyOpenGL's:
    a size that is not an int is the data."""
    if size is None and data is None:
        raise TypeError("Need data or size")
    if size is not None and not isinstance(size, int) and data is None:
        size, data = None, size
    memory = _arrays.raw_memory(data)
    if size is None:
        size = 0 if memory is None else memory.size
    return _buffer_objects.buffer_sub_data(target, offset, int(size), data)


def glGetBufferSubData(target: Any, offset: Any, size: Any = _NO_ARRAY, data: Any = None) -> Any:
    """The bytes as a uint8 array of ``size`` (PyOpenGL 4.0's), or written into ``data``,
    which must hold them."""
    if size is _NO_ARRAY:
        raise ValueError(
            "glGetBufferSubData requires 3 arguments (target, offset, size, data), received 2: "
            f"({target!r}, {offset!r})"
        )
    if data is None:
        data = np.zeros(max(int(size), 0), np.uint8)
    elif _c_array(data, np.dtype(np.uint8)).nbytes < size:
        raise TypeError(
            f"data: pass-in output array was coerced to a smaller buffer "
            f"({_c_array(data, np.dtype(np.uint8)).nbytes} < {size} bytes), so the GL result "
            "cannot be written back into your array."
        )
    return _buffer_objects.get_buffer_sub_data(target, offset, size, data)


def glGetBufferPointerv(target: Any, pname: Any, params: Any = None) -> Any:
    """PyOpenGL 4.0's: with ``params`` the pointer is written there; without, it asks the
    buffer's size and then fails passing its numpy array to ctypes.byref."""
    if params is None:
        glGetBufferParameteriv(target, GL_BUFFER_SIZE)
        raise TypeError("byref() argument must be a ctypes instance, not 'numpy.ndarray'")
    value = _buffer_objects.get_buffer_pointerv(target, pname, params)
    if value is not None:
        target_object = getattr(params, "_obj", params)  # ctypes.byref(pointer)'s pointer
        if isinstance(target_object, ctypes.c_void_p):
            target_object.value = value
        else:
            _c_array(target_object, np.dtype(np.uint64)).reshape(-1)[:1] = value
    return None


def glGetPointerv(pname: Any = _NO_ARRAY, params: Any = None, *_extra: Any) -> Any:
    """The pointer as PyOpenGL 4.0 returns it: a numpy uint64 scalar, whatever array is
    given for its output (a number is its TypeError, a sequence its KeyError)."""
    if pname is _NO_ARRAY:
        raise ValueError("glGetPointerv requires 1 argument (pname, params), received 0")
    if isinstance(params, int | float):
        raise TypeError(f"Don't know how to convert {params!r} to an array type")
    if isinstance(params, list | tuple):
        raise KeyError(f"glGetPointerv: no output array of a {type(params).__name__}")
    value = _arrays.get_pointerv(pname)
    return np.uint64(value or 0)  # (refused: the 0 PyOpenGL's output array holds)


def glDeleteTextures(count: Any, textures: Any = _NO_ARRAY) -> None:
    """glDeleteTextures(textures) or glDeleteTextures(n, textures), as PyOpenGL's: with two
    arguments the first is the count (a sequence there is its TypeError)."""
    if textures is _NO_ARRAY:
        names = _c_array(count, np.dtype(np.uint32)).reshape(-1)
        if isinstance(count, ctypes.Array):  # its length, and its memory read as GLuints
            if names.size < len(count):
                raise ValueError(
                    f"Expected at least {4 * len(count)} byte array, "
                    f"got {ctypes.sizeof(count)} byte array"
                )
            names = names[: len(count)]
        return _textures.delete_textures(names.size, names)
    if not isinstance(count, int | np.integer):
        raise TypeError(f"an integer is required, not {type(count).__name__}")
    return _textures.delete_textures(count, textures)


# -- evaluators: PyOpenGL's glMap forms and glGetMap -------------------------------------


def _short_map1(full: Callable[..., Any], dtype: type) -> Callable[..., Any]:
    """PyOpenGL's glMap1f/glMap1d(target, u1, u2, points): the order and the stride are
    the points' first two dimensions (a flat array has no second: IndexError)."""

    def glMap1(target: Any, u1: Any, u2: Any, points: Any) -> None:
        array = _c_array(points, np.dtype(dtype))
        dimensions = array.shape
        return full(target, u1, u2, dimensions[1], dimensions[0], array)

    glMap1.__name__ = glMap1.__qualname__ = full.__name__
    glMap1.baseFunction = full  # type: ignore[attr-defined]
    return glMap1


def _short_map2(full: Callable[..., Any], dtype: type) -> Callable[..., Any]:
    """PyOpenGL's glMap2f/glMap2d(target, u1, u2, v1, v2, points): uorder, vorder and the
    v stride are the points' three dimensions (others: ValueError), the u stride the v
    stride times vorder."""

    def glMap2(target: Any, u1: Any, u2: Any, v1: Any, v2: Any, points: Any) -> None:
        array = _c_array(points, np.dtype(dtype))
        uorder, vorder, vstride = array.shape
        return full(target, u1, u2, vstride * vorder, uorder, v1, v2, vstride, vorder, array)

    glMap2.__name__ = glMap2.__qualname__ = full.__name__
    glMap2.baseFunction = full  # type: ignore[attr-defined]
    return glMap2


glMap1f = _short_map1(_evaluators.glMap1f, np.float32)
glMap1d = _short_map1(_evaluators.glMap1d, np.float64)
glMap2f = _short_map2(_evaluators.glMap2f, np.float32)
glMap2d = _short_map2(_evaluators.glMap2d, np.float64)


def _map_query(raw: Callable[..., Any]) -> Callable[..., Any]:
    """glGetMap{d,f,i}v(target, query, v), which PyOpenGL calls straight through ctypes:
    the values go into ``v`` when its array type passes it on as it is (a contiguous numpy
    array of the type, or a ctypes array of it; anything else is converted into a copy
    that is lost), as many as it holds; it returns None."""

    def get(*args: Any) -> None:
        values = raw(*args)
        if values is None:
            return
        output = args[2]
        if isinstance(output, ctypes.Array):
            output = np.ctypeslib.as_array(output)
        if not isinstance(output, np.ndarray) or output.dtype != values.dtype:
            return
        if not (output.flags.c_contiguous and output.flags.writeable):
            return
        flat = output.reshape(-1)
        count = min(flat.size, values.size)
        flat[:count] = values[:count]

    get.__name__ = get.__qualname__ = raw.__name__
    get.signature = raw.signature  # type: ignore[attr-defined]
    return get


glGetMapdv, glGetMapfv, glGetMapiv = (
    _map_query(raw)
    for raw in (_evaluators.glGetMapdv, _evaluators.glGetMapfv, _evaluators.glGetMapiv)
)


# -- selection and feedback: PyOpenGL's buffers and glRenderMode's results ----------------

_BUFFER_TYPES = {
    np.dtype(np.uint32): ("I", "GL_UNSIGNED_INT"),
    np.dtype(np.float32): ("f", "GL_FLOAT"),
}


def _written_buffer(buffer: Any, dtype: np.dtype, position: int) -> np.ndarray:
    """The array GL writes for the program's ``buffer``: a contiguous numpy array of the
    type itself, another numpy array refused as PyOpenGL refuses it, anything else converted
    (a copy, as PyOpenGL's conversion: the program's object is not written); a number is
    refused as ctypes refuses it."""
    if isinstance(buffer, int | float | np.generic):
        raise ctypes.ArgumentError(f"argument {position}: TypeError: wrong type")
    if isinstance(buffer, np.ndarray):
        if buffer.dtype != dtype:
            code, name = (
                _BUFFER_TYPES.get(buffer.dtype, (buffer.dtype.char, None))[0],
                _BUFFER_TYPES[dtype][1],
            )
            raise ctypes.ArgumentError(
                f"argument {position}: CopyError: ('Array of type %r passed, required array "
                f"of type %r', {code!r}, {name})"
            )
        if buffer.flags.c_contiguous:
            return buffer.reshape(-1)
    return _c_array(buffer, dtype).reshape(-1)


def _as_dimension(size: Any) -> Any:
    """The size as PyOpenGL's array zeros take it: a float's whole part (the command then
    refuses the float itself), anything else as given."""
    return int(size) if isinstance(size, float) else size


def glSelectBuffer(size: Any, buffer: Any = None) -> Any:
    """PyOpenGL's: a new uint32 array of ``size`` values unless ``buffer`` is given, which
    GL then writes the hit records into and which is returned."""
    if buffer is None:
        buffer = np.zeros((_as_dimension(size),), np.uint32)
    _selection.select_buffer(size, _written_buffer(buffer, np.dtype(np.uint32), 2))
    _current().selection.given = buffer
    return buffer


def glFeedbackBuffer(size: Any, type: Any, buffer: Any = None) -> Any:  # noqa: A002
    """PyOpenGL's: a new float32 array unless ``buffer`` is given, returned; its type is
    what glRenderMode reads the buffer back as."""
    if buffer is None:
        buffer = np.zeros((_as_dimension(size),), np.float32)
    _selection.feedback_buffer(size, type, _written_buffer(buffer, np.dtype(np.float32), 3))
    feedback = _current().feedback
    feedback.given, feedback.given_type = buffer, type
    return buffer


def _current() -> Any:
    """The current context, which keeps what PyOpenGL's context data keeps of the buffers."""
    from ..core.context import current_context

    return current_context()


def glRenderMode(newMode: Any) -> Any:  # noqa: N803 - PyOpenGL's name
    """PyOpenGL's: from GL_RENDER, the count (0); leaving GL_SELECT, the hit records as
    ``GLSelectRecord`` objects read from the program's buffer; leaving GL_FEEDBACK, the
    parsed tokens; an overflow is PyOpenGL's GLError(GL_STACK_OVERFLOW)."""
    ctx = _current()
    # PyOpenGL asks glGetIntegerv for the mode, which inside glBegin/glEnd leaves its 0.
    mode = ctx.render_mode if ctx.primitive_mode is None else GL_RENDER
    result = _selection.render_mode(newMode)
    result = 0 if result is None else int(result)  # (None: refused inside glBegin/glEnd)
    if mode == GL_RENDER:
        return result
    if result < 0:
        buffer = "glSelectBuffer" if mode == GL_SELECT else "glFeedbackBuffer"
        raise GLError(GL_STACK_OVERFLOW, f"{buffer} too small to hold selection results")
    given = (ctx.selection if mode == GL_SELECT else ctx.feedback).given
    if given is None:  # PyOpenGL 4.0 then asks its glGetPointerv, which fails so
        raise AttributeError("module 'ctypes' has no attribute 'voidp'")
    if mode == GL_SELECT:
        return _records.GLSelectRecord.fromArray(given, result)
    return _records.parseFeedback(given, result, ctx.feedback.given_type)


def glAreTexturesResident(*args: Any) -> Any:
    """PyOpenGL's forms (textures), (n, textures), (textures, residences) and (n, textures,
    residences): the residences as a uint8 array, all 1 when every texture is resident
    (always, but for an error). PyOpenGL 4.0 takes the result of a call for one texture
    from its one output value instead, which the GL leaves as it is: its 0 then."""
    if not 1 <= len(args) <= 3:
        raise TypeError("Expected 1 to 3 arguments to glAreTexturesResident")
    output = None
    if len(args) == 1 or (len(args) == 2 and not isinstance(args[0], int | np.integer)):
        names = _c_array(args[0], np.dtype(np.uint32)).reshape(-1)
        count = names.size
        if isinstance(args[0], ctypes.Array):  # its length, whatever its element type
            count = len(args[0])
            names = names[:count]
        if len(args) == 2:
            output = args[1]
            if output is None:
                raise ValueError("glAreTexturesResident: no array for the residences")
            if isinstance(output, int | float):
                raise TypeError("glAreTexturesResident: a number is not an array")
    else:
        count, names = int(args[0]), _c_array(args[1], np.dtype(np.uint32)).reshape(-1)
        output = args[2] if len(args) == 3 else None
    dtype = np.dtype(np.uint8)
    residences = np.zeros(count, dtype) if output is None else _c_array(output, dtype)
    try:
        resident = _textures.are_textures_resident(count, names)
    except GLError as refused:  # its wrapper passes typed pointers, and the GL returned 0
        pointers = (
            count,
            names.ctypes.data_as(ctypes.POINTER(ctypes.c_uint)),
            residences.ctypes.data_as(ctypes.POINTER(ctypes.c_ubyte)),
        )
        refused.pyArgs = refused.cArgs = refused.cArguments = pointers
        refused.result = 0
        raise
    if count == 1:
        resident = bool(residences.reshape(-1)[0])
    if resident:
        residences[...] = 1
    return residences


def glTexParameter(target: Any, pname: Any, parameter: Any) -> Any:
    """PyOpenGL's dispatch: a float to glTexParameterf, an int to glTexParameteri, anything
    else to glTexParameterfv."""
    if isinstance(parameter, float):
        return glTexParameterf(target, pname, parameter)
    if isinstance(parameter, int):
        return glTexParameteri(target, pname, parameter)
    return glTexParameterfv(target, pname, parameter)


# What PyOpenGL's glReadPixels sets before reading into an array of its own
# (setupDefaultTransferMode and rankPacking(3) in OpenGL/images.py); the settings stay.
_PYOPENGL_READ_PACKING = {
    GL_PACK_SWAP_BYTES: 0,
    GL_PACK_LSB_FIRST: 0,
    GL_PACK_SKIP_IMAGES: 0,
    GL_PACK_IMAGE_HEIGHT: 0,
    GL_PACK_ALIGNMENT: 1,
}
# The components of a pixel of each format, for the array PyOpenGL makes (its
# images.COMPONENT_COUNTS, for GL 1.x's formats).
_FORMAT_COMPONENTS = {
    **dict.fromkeys((GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_BITMAP), 1),
    **dict.fromkeys((GL_COLOR_INDEX, GL_STENCIL_INDEX, GL_DEPTH_COMPONENT), 1),
    GL_LUMINANCE_ALPHA: 2,
    GL_RGB: 3,
    GL_BGR: 3,
    GL_RGBA: 4,
    GL_BGRA: 4,
}

# The types PyOpenGL reads one element a pixel of (its images.TIGHT_PACK_FORMATS), with the
# components each holds.
_TIGHT_PACK = {
    **{kind: len(packed.widths) for kind, packed in _formats.PACKED_TYPES.items()},
    GL_BITMAP: 8,
}


@_gl_command(
    "glReadPixels", "int int sizei sizei enum enum void*", compiled=False, dirties=_Dirty.NONE
)
def _read_pixels_owned(
    ctx: Any, x: int, y: int, width: int, height: int, fmt: int, kind: int, target: np.ndarray
) -> np.ndarray | None:
    """glReadPixels into the array PyOpenGL made: the skips and row length still place the
    pixels in it, and what would fall beyond its end is not written (Mesa would write past
    PyOpenGL's array)."""
    pixels = _buffers.read_pixel_values(ctx, x, y, width, height, fmt, kind)
    if pixels is None:
        return None
    _buffers.pack_into(ctx, x, y, pixels, target.reshape(-1).view(np.uint8))
    return target


def _as_int(value: Any) -> Any:
    """PyOpenGL's glReadPixels rounds a float position or size (images.asInt)."""
    return int(round(value, 0)) if isinstance(value, float) else value


def glReadPixels(
    x: int,
    y: int,
    width: int,
    height: int,
    format: int,
    type: int,
    array: Any = None,
    outputType: Any = bytes,  # noqa: N803 - PyOpenGL's keyword
) -> Any:
    """Pixels as PyOpenGL returns them: into ``array`` when given; else into an array it
    makes, shaped (width, height[, components]) over GL's bottom-up rows, as bytes for
    GL_UNSIGNED_BYTE."""
    x, y, width, height = (_as_int(v) for v in (x, y, width, height))
    if array is not None:
        _buffers.read_pixels(x, y, width, height, format, type, array)
        return array
    dtype = _c_array_dtype(type)
    # PyOpenGL's SetupPixelRead: the pack state above, then the array.
    for pname, value in _PYOPENGL_READ_PACKING.items():
        glPixelStorei(pname, value)
    components = _FORMAT_COMPONENTS.get(format)
    if components is None:
        raise ValueError(f"Unrecognised image format: {format!r}")
    tight = _TIGHT_PACK.get(type)
    if components > 1 and tight is not None and tight < components:
        raise ValueError(
            f"Image type: {type} supports {tight} components, but format {format} requires"
            f" {components} components"
        )
    tightly_packed = components == 1 or tight is not None
    shape = (width, height) if tightly_packed else (width, height, components)
    target = np.zeros(shape, dtype)
    pixels = _read_pixels_owned(x, y, width, height, format, type, target)
    if pixels is None:
        return None
    if type == GL_UNSIGNED_BYTE and outputType is bytes:
        return pixels.tobytes()
    return pixels


def _c_array_dtype(kind: int) -> np.dtype:
    """The type of the array PyOpenGL reads pixels of type ``kind`` into (a packed type's
    is its unit's)."""
    dtype = _arrays.GL_DTYPES.get(kind)
    if dtype is None:
        bits = _PACKED_BITS.get(kind)
        if bits is None:
            raise KeyError(kind)
        return np.dtype({8: np.uint8, 16: np.uint16, 32: np.uint32}[bits])
    return dtype


_PACKED_BITS = {
    **{kind: packed.word_bits for kind, packed in _formats.PACKED_TYPES.items()},
    GL_BITMAP: 8,
}


def _typed_read_pixels(kind: int) -> Callable[..., Any]:
    """glReadPixelsub & co.: glReadPixels of one type (glReadPixelsub gives bytes too)."""

    def read(
        x: int,
        y: int,
        width: int,
        height: int,
        format: int,
        array: Any = None,
        outputType: Any = bytes,  # noqa: N803 - PyOpenGL's keyword
    ) -> Any:
        return glReadPixels(x, y, width, height, format, kind, array, outputType)

    return read


for _suffix, _kind in (
    ("b", GL_BYTE),
    ("ub", GL_UNSIGNED_BYTE),
    ("s", GL_SHORT),
    ("us", GL_UNSIGNED_SHORT),
    ("i", GL_INT),
    ("ui", GL_UNSIGNED_INT),
    ("f", GL_FLOAT),
    ("d", GL_DOUBLE),
):
    globals()[f"glReadPixels{_suffix}"] = _typed_read_pixels(_kind)


# -- PyOpenGL's suffix-less aliases (OpenGL/GL/__init__.py and exceptional.py) ------------
#
# PyOpenGL 3.1 and 4.0 define the same ones, with the same dispatch: glVertex, glRasterPos
# and glColor on the number of arguments, glMaterial on one value or more; the others are
# plain names of one typed form. (There is no glLightModel, glFog, glIndex, glLoadMatrix,
# ... alias.)


def glVertex(*args: Any) -> Any:
    """glVertex{2,3,4}d for that many numbers, or the numbers of one sequence."""
    if len(args) == 1:
        args = args[0]
    return {2: glVertex2d, 3: glVertex3d, 4: glVertex4d}[len(args)](*args)


def glRasterPos(*args: Any) -> Any:
    """glRasterPos{2,3,4}d for that many numbers, or the numbers of one sequence."""
    if len(args) == 1:
        args = args[0]
    return {2: glRasterPos2d, 3: glRasterPos3d, 4: glRasterPos4d}[len(args)](*args)


def glColor(*args: Any) -> Any:
    """glColor3d or glColor4d for three or four numbers; for one array, glColor3fv or
    glColor4fv of its values, converted to GLfloat."""
    if len(args) == 1:
        values = _c_array(args[0], np.dtype(np.float32))
        return {3: glColor3fv, 4: glColor4fv}[values.size](values)
    if len(args) == 2:
        # PyOpenGL calls a glColor2d that GL does not have.
        raise AttributeError("module 'OpenGL.GL.VERSION.GL_1_1' has no attribute 'glColor2d'")
    if len(args) in (3, 4):
        return (glColor3d if len(args) == 3 else glColor4d)(*args)
    raise ValueError(f"Don't know how to handle arguments: {args}")


def glMaterial(faces: Any, constant: Any, *args: Any) -> Any:
    """glMaterialfv of one value or array (converted to GLfloat), else glMaterialf with
    the arguments given."""
    if len(args) == 1:
        return glMaterialfv(faces, constant, _c_array(args[0], np.dtype(np.float32)))
    return glMaterialf(faces, constant, *args)


glLight = glLightfv
glNormal = glNormal3d
glTexCoord = glTexCoord2d
glRotate = glRotated
glTranslate = glTranslated
glScale = glScaled
glGetBoolean, glGetInteger, glGetFloat, glGetDouble = (
    glGetBooleanv,
    glGetIntegerv,
    glGetFloatv,
    glGetDoublev,
)
glGetPolygonStippleub = glGetPolygonStipple


# -- PyOpenGL's typed pointer and element helpers ----------------------------------------

_POINTER_TYPES = {
    "b": GL_BYTE,
    "ub": GL_UNSIGNED_BYTE,
    "s": GL_SHORT,
    "us": GL_UNSIGNED_SHORT,
    "i": GL_INT,
    "ui": GL_UNSIGNED_INT,
    "f": GL_FLOAT,
    "d": GL_DOUBLE,
}


# PyOpenGL 4.0's glVertexPointerb, glTexCoordPointerb and glIndexPointerb pass the bytes
# widened to GL_INT, as those arrays take no GL_BYTE (3.1 passed GL_BYTE: GL_INVALID_ENUM);
# each typed form's default size, for an array without dimensions.
_WIDENED = {"glVertexPointer", "glTexCoordPointer", "glIndexPointer"}
_DEFAULT_SIZES = {"glVertexPointer": 3, "glColorPointer": 3, "glTexCoordPointer": 2}


def _typed_pointer(name: str, suffix: str) -> Callable[..., Any]:
    """glVertexPointerf(array): the type from the suffix, the size from the array's last
    dimension, stride 0; returns the array as the C array made of it."""
    kind = GL_INT if suffix == "b" and name in _WIDENED else _POINTER_TYPES[suffix]
    dtype = _arrays.GL_DTYPES[kind]
    base = globals()[name]
    signature = _Signature(f"{name}{suffix}", "pointer")

    def set_pointer(*args: Any) -> Any:
        (pointer,) = signature(args)
        data = pointer if isinstance(pointer, ctypes.Array) else _c_array(pointer, dtype)
        try:
            if name == "glEdgeFlagPointer":  # GLbyte values as the GLboolean memory
                base(0, data if isinstance(data, ctypes.Array) else data.view(np.uint8))
                return data
            if name in _DEFAULT_SIZES:
                shape = _array_shape(data)
                return base(shape[-1] if shape else _DEFAULT_SIZES[name], kind, 0, data)
            return base(kind, 0, data)
        except GLError as failure:
            failure.pyArgs = (data,)  # this Wrapper's own, as PyOpenGL's
            raise

    set_pointer.__name__ = set_pointer.__qualname__ = f"{name}{suffix}"
    return set_pointer


for _name, _suffixes in (
    ("glVertexPointer", ("b", "s", "i", "f", "d")),
    ("glColorPointer", ("b", "ub", "s", "us", "i", "ui", "f", "d")),
    ("glTexCoordPointer", ("b", "s", "i", "f", "d")),
    ("glNormalPointer", ("b", "s", "i", "f", "d")),
    ("glIndexPointer", ("b", "ub", "s", "i", "f", "d")),
):
    for _suffix in _suffixes:
        globals()[f"{_name}{_suffix}"] = _typed_pointer(_name, _suffix)
glEdgeFlagPointerb = _typed_pointer("glEdgeFlagPointer", "b")


def _typed_elements(kind: int, suffix: str) -> Callable[..., Any]:
    """glDrawElementsui(mode, indices): the count from the indices, the type from the
    suffix; returns the indices as the C array made of them."""
    dtype = _arrays.GL_DTYPES[kind]
    signature = _Signature(f"glDrawElements{suffix}", "enum pointer")

    def draw(*args: Any) -> Any:
        mode, indices = signature(args)
        data = indices if isinstance(indices, ctypes.Array) else _c_array(indices, dtype)
        try:
            return glDrawElements(mode, math.prod(_array_shape(data)), kind, data)
        except GLError as failure:
            failure.pyArgs = (mode, data)  # this Wrapper's own, as PyOpenGL's
            raise

    draw.__name__ = draw.__qualname__ = f"glDrawElements{suffix}"
    return draw


glDrawElementsub = _typed_elements(GL_UNSIGNED_BYTE, "ub")
glDrawElementsus = _typed_elements(GL_UNSIGNED_SHORT, "us")
glDrawElementsui = _typed_elements(GL_UNSIGNED_INT, "ui")


def glCallLists(lists: Any, *args: Any) -> Any:
    """PyOpenGL's forms: glCallLists(n, type, lists), and glCallLists(lists) of bytes (or a
    str), GL_UNSIGNED_BYTE names, or of anything else taken as GLuint names."""
    if args:
        return _lists.call_lists(lists, *args)
    if isinstance(lists, str):
        lists = lists.encode("latin-1")
    if isinstance(lists, bytes):
        return _lists.call_lists(len(lists), GL_UNSIGNED_BYTE, lists)
    names = _c_array(lists, np.dtype(np.uint32))
    return _lists.call_lists(names.size, GL_UNSIGNED_INT, names)


# -- ctypes type names and helpers, as PyOpenGL's OpenGL.raw.GL._types gives them -------
# (GLfloat, GLfloat_4, GLsizei, ..., sizeof, c_int; glemu's enums keep their plain ints)

globals().update({n: getattr(_constants, n) for n in _constants.TYPES if n not in globals()})


# -- everything else of GL 1.x: present by name, false, and an error when called --------


# -- what else PyOpenGL's namespace binds --------------------------------------------------
# PyOpenGL's OpenGL.GL has no __all__, so a star import of it also binds what it imported,
# and programs use some of that (ctypes, sizeof, ArrayDatatype, error.GLError): these are
# the names glemu has of it (tests/test_pyopengl_modules.py compares them with PyOpenGL's).
from ctypes import ArgumentError, c_char_p  # noqa: E402, F401

from ..pyopengl import arrays, constants, error, extensions, platform  # noqa: E402, F401
from ..pyopengl._bytes import integer_types  # noqa: E402, F401
from ..pyopengl.arrays import (  # noqa: E402, F401
    ArrayDatatype,
    GLenumArray,
    GLintArray,
    as_int,
    buffer_offset,
)
from ..pyopengl.error import GLerror  # noqa: E402, F401


def __getattr__(name: str) -> Any:
    """``from OpenGL.GL import shaders`` (or ``VERSION``, ``ARB``, ...): PyOpenGL's
    submodules of OpenGL.GL, served once glemu.install() has run. (The import system looks
    a submodule up under this module's own name, glemu.GL, which has none.)"""
    if name == "shaders" or name.isalnum() and name.isupper():
        import importlib
        import sys

        if getattr(sys.modules.get("OpenGL"), "__glemu__", False):
            try:
                return importlib.import_module(f"OpenGL.GL.{name}")
            except ModuleNotFoundError:
                pass
    raise AttributeError(f"module 'OpenGL.GL' has no attribute {name!r} in glemu")


LEAKED = [
    *(name for name in _constants.TYPES if not name.startswith("GL")),
    *("arrays", "constants", "error", "extensions", "platform"),
    *("ArgumentError", "ArrayDatatype", "Error", "c_char_p", "integer_types"),
    *("as_int", "buffer_offset"),
]
__all__ = [n for n in globals() if n.startswith(("gl", "GL"))] + LEAKED

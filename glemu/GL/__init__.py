"""The PyOpenGL-compatible GL namespace: ``from glemu.GL import *`` offers what
``from OpenGL.GL import *`` offers for every command glemu implements.

Entry points come from ``glemu.api``; this module adds PyOpenGL's return types and shapes,
its suffix-less aliases (``glVertex``, ``glColor``, ``glRotate``, ...), its typed helpers
(``glVertexPointerf``, ``glDrawElementsui``, ``glReadPixelsub``, ...), the ctypes type names
(``GLfloat``, ``GLfloat_4``, ...), and for every other GL 1.x command a stand-in that is
false and raises ``NullFunctionError`` naming it.
"""

# ruff: noqa: F403, F405, N802 - a GL namespace: star exports and GL's names

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .. import enums as _enums
from ..api import arrays as _arrays
from ..api import attrib as _attrib
from ..api import buffers as _buffers
from ..api import clipping as _clipping
from ..api import lighting as _lighting
from ..api import lists as _lists
from ..api import modes as _modes
from ..api import queries as _queries
from ..api import rasterization as _rasterization
from ..api import transform as _transform
from ..api import vertex as _vertex
from ..api.command import gl_command as _gl_command
from ..enums import *
from ..errors import Error, GLError, NullFunctionError  # noqa: F401 - exported, as PyOpenGL does
from ..pyopengl import constants as _constants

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
    _queries,
    _rasterization,
    _lighting,
    _clipping,
):
    for _value in vars(_module).values():
        _name = getattr(_value, "__name__", "")
        if hasattr(_value, "command") and _name.startswith("gl") and _name.isidentifier():
            _ENTRIES[_name] = _value
_ENTRIES.update(_vertex.VARIANTS)
_ENTRIES.update(_lighting.MATERIAL_VARIANTS)
_ENTRIES["glArrayElement"] = _arrays.glArrayElement
globals().update(_ENTRIES)


# -- PyOpenGL's return types for queries --------------------------------------------------


def _shaped(values: np.ndarray | None, pname: int) -> Any:
    """PyOpenGL's shape: a numpy scalar for one value, 4 x 4 for a matrix, else 1-D."""
    if values is None:
        return None
    if _queries.STATE[pname][1] == _queries.MATRIX:
        return values.reshape(4, 4)
    return values[0] if values.size == 1 else values


def _pyopengl_getter(raw: Callable[[int], Any]) -> Callable[[int], Any]:
    def get(pname: int) -> Any:
        return _shaped(raw(pname), int(pname))

    get.__name__ = get.__qualname__ = raw.__name__
    return get


glGetBooleanv = _pyopengl_getter(_queries.glGetBooleanv)
glGetIntegerv = _pyopengl_getter(_queries.glGetIntegerv)
glGetFloatv = _pyopengl_getter(_queries.glGetFloatv)
glGetDoublev = _pyopengl_getter(_queries.glGetDoublev)


def _scalar_when_single(raw: Callable[..., Any]) -> Callable[..., Any]:
    """glGetLightfv & co. as PyOpenGL returns them: a numpy scalar for a single value."""

    def get(*args: Any) -> Any:
        values = raw(*args)
        return values[0] if values is not None and values.size == 1 else values

    get.__name__ = get.__qualname__ = raw.__name__
    return get


glGetLightfv = _scalar_when_single(_lighting.get_lightfv)
glGetLightiv = _scalar_when_single(_lighting.get_lightiv)
glGetMaterialfv = _scalar_when_single(_lighting.get_materialfv)
glGetMaterialiv = _scalar_when_single(_lighting.get_materialiv)
glGetBoolean, glGetInteger, glGetFloat, glGetDouble = (
    glGetBooleanv,
    glGetIntegerv,
    glGetFloatv,
    glGetDoublev,
)


# What PyOpenGL's glReadPixels sets before reading into an array of its own
# (setupDefaultTransferMode and rankPacking(3) in OpenGL/images.py); the settings stay.
_PYOPENGL_READ_PACKING = {
    GL_PACK_SWAP_BYTES: 0,
    GL_PACK_LSB_FIRST: 0,
    GL_PACK_SKIP_IMAGES: 0,
    GL_PACK_IMAGE_HEIGHT: 0,
    GL_PACK_ALIGNMENT: 1,
}


@_gl_command("glReadPixels", compiled=False)
def _read_pixels_owned(ctx: Any, x: int, y: int, width: int, height: int, fmt: int, kind: int):
    """PyOpenGL's glReadPixels with no array given: it sets the pack state above, then reads
    into an array it sizes from the rectangle alone, (height, width, components) here; the
    skips and row length still place the pixels in it, and what would fall beyond its end
    is not written (Mesa would write past PyOpenGL's array)."""
    ctx.pixel_store.values.update(_PYOPENGL_READ_PACKING)
    pixels = _buffers.read_pixel_values(ctx, x, y, width, height, fmt, kind)
    if pixels is None:
        return None
    target = np.zeros(pixels.nbytes, np.uint8)  # PyOpenGL's array starts as zeros
    _buffers.pack_into(ctx, x, y, pixels, target)
    return target.view(pixels.dtype).reshape(pixels.shape)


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
    """Pixels as PyOpenGL returns them: bytes for GL_UNSIGNED_BYTE, otherwise a numpy array
    shaped (width, height[, components]) over GL's bottom-up rows, as PyOpenGL shapes it."""
    if array is not None:
        _buffers.read_pixels(x, y, width, height, format, type, array)
        return array
    pixels = _read_pixels_owned(int(x), int(y), int(width), int(height), int(format), int(type))
    if pixels is None:
        return None
    if type == GL_UNSIGNED_BYTE and outputType is bytes:
        return pixels.tobytes()
    height_, width_, channels = pixels.shape
    shape = (width_, height_) if channels == 1 else (width_, height_, channels)
    return pixels.reshape(shape)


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


# -- PyOpenGL's suffix-less aliases -------------------------------------------------------


def _by_count(name: str, table: dict[int, Callable[..., Any]]) -> Callable[..., Any]:
    """glVertex(x, y[, z[, w]]) or glVertex(sequence): the form for that many values."""

    def call(*args: Any) -> Any:
        if len(args) == 1:
            args = tuple(np.asarray(args[0]).reshape(-1).tolist())
        if len(args) not in table:
            raise TypeError(f"{name} takes {sorted(table)} values, got {len(args)}")
        return table[len(args)](*args)

    call.__name__ = call.__qualname__ = name
    return call


glVertex = _by_count("glVertex", {2: glVertex2d, 3: glVertex3d, 4: glVertex4d})
glColor = _by_count("glColor", {3: glColor3d, 4: glColor4d})
glTexCoord = _by_count(
    "glTexCoord", {1: glTexCoord1d, 2: glTexCoord2d, 3: glTexCoord3d, 4: glTexCoord4d}
)
glNormal = _by_count("glNormal", {3: glNormal3d})
glRotate = glRotated
glTranslate = glTranslated
glScale = glScaled
glRect = glRectd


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


def _typed_pointer(name: str, suffix: str, sized: bool) -> Callable[[Any], None]:
    """glVertexPointerf(array): the type from the suffix, the size from the array's last
    dimension, stride 0."""
    kind = _POINTER_TYPES[suffix]
    dtype = np.dtype(_arrays.GL_DTYPES[kind])
    base = globals()[name]

    def set_pointer(array: Any) -> None:
        data = np.ascontiguousarray(np.asarray(array, dtype=dtype))
        if sized:
            size = data.shape[-1] if data.ndim > 1 else 1
            base(size, kind, 0, data)
        elif name == "glEdgeFlagPointer":
            base(0, data)
        else:
            base(kind, 0, data)

    set_pointer.__name__ = set_pointer.__qualname__ = f"{name}{suffix}"
    return set_pointer


for _name, _sized, _suffixes in (
    ("glVertexPointer", True, ("b", "s", "i", "f", "d")),
    ("glColorPointer", True, ("b", "ub", "s", "us", "i", "ui", "f", "d")),
    ("glTexCoordPointer", True, ("b", "s", "i", "f", "d")),
    ("glNormalPointer", False, ("b", "s", "i", "f", "d")),
    ("glIndexPointer", False, ("b", "ub", "s", "i", "f", "d")),
):
    for _suffix in _suffixes:
        globals()[f"{_name}{_suffix}"] = _typed_pointer(_name, _suffix, _sized)
glEdgeFlagPointerb = _typed_pointer("glEdgeFlagPointer", "b", False)


def _typed_elements(kind: int) -> Callable[[int, Any], None]:
    def draw(mode: int, indices: Any) -> None:
        data = np.asarray(indices).reshape(-1)
        glDrawElements(mode, data.size, kind, data)

    return draw


glDrawElementsub = _typed_elements(GL_UNSIGNED_BYTE)
glDrawElementsus = _typed_elements(GL_UNSIGNED_SHORT)
glDrawElementsui = _typed_elements(GL_UNSIGNED_INT)


# -- ctypes type names and helpers, as PyOpenGL's OpenGL.raw.GL._types gives them -------
# (GLfloat, GLfloat_4, GLsizei, ..., sizeof, c_int; glemu's enums keep their plain ints)

globals().update({n: getattr(_constants, n) for n in _constants.TYPES if n not in globals()})


# -- everything else of GL 1.x: present by name, false, and an error when called --------


class _Unimplemented:
    """A GL command glemu does not implement: false (so probing programs take the other
    branch), and a NullFunctionError that names it when called."""

    def __init__(self, name: str) -> None:
        self.__name__ = name

    def __bool__(self) -> bool:
        return False

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        raise NullFunctionError(f"{self.__name__} is not implemented by glemu yet")

    def __repr__(self) -> str:
        return f"<unimplemented GL command {self.__name__}>"


for _name in _enums.COMMANDS:
    if _name not in globals():
        globals()[_name] = _Unimplemented(_name)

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

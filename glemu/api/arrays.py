"""Vertex arrays (GL 2.1 section 2.8): gl*Pointer, glDrawArrays, glDrawElements,
glArrayElement and glInterleavedArrays, over Python sequences, numpy and ctypes arrays.

As in GL, a pointer names client memory that is read when drawing: a numpy array of the
declared type is kept without a copy, so later changes to it are drawn. Arrays are read
with numpy in one gather per attribute; inside a display list they are read when the list
is compiled.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..core.state import ClientArray
from ..primitive.assembly import TRIANGLE_MODES
from ..vertex.batch import ATTRIBUTES, texcoord_attribute
from .command import compile_error, compile_into_primitives, gl_command
from .convert import GL_DTYPES, Signature, c_array, floats, offset_of, read_values
from .flush import flush_current
from .list_ops import DRAW_COMPILED, PRIMITIVE_MODES, CompiledDraw, draw_vertices, vertices_of
from .ops import validate_state
from .vertex import VARIANTS, edge_flag_value

_INTEGER_TYPES = (
    E.GL_BYTE,
    E.GL_UNSIGNED_BYTE,
    E.GL_SHORT,
    E.GL_UNSIGNED_SHORT,
    E.GL_INT,
    E.GL_UNSIGNED_INT,
)

# Which sizes and types each array accepts (GL 2.1 table 2.4).
_VERTEX_TYPES = (E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)
_COLOR_TYPES = _INTEGER_TYPES + (E.GL_FLOAT, E.GL_DOUBLE)
_NORMAL_TYPES = (E.GL_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)
_INDEX_TYPES = (E.GL_UNSIGNED_BYTE, E.GL_SHORT, E.GL_INT, E.GL_FLOAT, E.GL_DOUBLE)
_FOG_TYPES = (E.GL_FLOAT, E.GL_DOUBLE)


def client_memory(pointer: Any, kind: int) -> np.ndarray:
    """The bytes of the C array of type ``kind`` PyOpenGL makes of a pointer argument
    (convert.c_array): shared with a contiguous numpy array of that type and with a ctypes
    array, a copy of anything else (lists, tuples, arrays of another type)."""
    return c_array(pointer, GL_DTYPES[kind]).reshape(-1).view(np.uint8)


def _set_pointer(
    ctx: Context,
    array: int,
    size: int,
    kind: int,
    stride: int,
    memory: np.ndarray | None,
    address: int,
) -> None:
    """An array's pointer state: ``memory`` the client's (None for an address glemu cannot
    read, or a buffer's offset), ``address`` the pointer's value; with a buffer bound to
    GL_ARRAY_BUFFER the array reads that buffer from ``address`` on."""
    state = ctx.arrays[array]
    state.size, state.type, state.stride = size, kind, stride
    state.buffer = ctx.array_buffer
    state.data = None if state.buffer is not None else memory
    state.pointer = address


def raw_memory(pointer: Any) -> np.ndarray | None:
    """The bytes behind a pointer whose array PyOpenGL makes without a type (its array
    handlers' asArray with none): a numpy array's, a ctypes array's or bytes, whatever
    their type; a list or tuple cannot be made one."""
    if pointer is None:
        return None
    if isinstance(pointer, list | tuple):
        raise NotImplementedError("Haven't implemented type-inference for lists yet")
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer).reshape(-1).view(np.uint8)
    return np.frombuffer(pointer, np.uint8)


def _pointer_command(
    name: str,
    params: str,
    array: int,
    sizes: tuple,
    types: tuple,
    implied: tuple = (),
    raw: bool = False,
):
    """gl{Vertex,Color,TexCoord}Pointer(size, type, stride, pointer). The commands with fewer
    arguments have the leading ones ``implied``: glNormalPointer's size 3, glIndexPointer's
    size 1, glEdgeFlagPointer's size 1 and type GLboolean. As PyOpenGL's, each returns the
    array it was given, as the C array it made of it; ``raw``: one PyOpenGL does not wrap
    (glFogCoordPointer, glSecondaryColorPointer), whose pointer is the memory as it is, and
    which returns None."""

    def convert(*args: Any) -> tuple:
        size, kind, stride, pointer = (*implied, *args)
        valid = kind in types and size in sizes and stride >= 0
        if not valid:
            return size, kind, stride, pointer, None
        address = offset_of(pointer)
        if address is not None:  # an offset or address (PyOpenGL returns an int as c_void_p)
            given = ctypes.c_void_p(pointer) if isinstance(pointer, int) else pointer
            return size, kind, stride, given, address
        memory = raw_memory(pointer) if raw else client_memory(pointer, kind)
        return size, kind, stride, pointer, memory

    def set_pointer(
        ctx: Context, size: int, kind: int, stride: int, pointer: Any, memory: Any
    ) -> Any:
        if kind not in types:  # the type first, as Mesa's validate_array_format
            ctx.set_error(E.GL_INVALID_ENUM)
            return None
        if size not in sizes or stride < 0:  # (Mesa: MESA_DEVIATIONS.md, negative-stride-stored)
            ctx.set_error(E.GL_INVALID_VALUE)
            return None
        if isinstance(memory, int):
            _set_pointer(ctx, array, size, kind, stride, None, memory)
        else:
            _set_pointer(ctx, array, size, kind, stride, memory, memory.ctypes.data)
        return None if raw else pointer

    return gl_command(name, params, convert=convert, compiled=False, dirties=Dirty.NONE)(
        set_pointer
    )


glVertexPointer = _pointer_command(
    "glVertexPointer", "int enum sizei data@1", E.GL_VERTEX_ARRAY, (2, 3, 4), _VERTEX_TYPES
)
glColorPointer = _pointer_command(
    "glColorPointer", "int enum sizei data@1", E.GL_COLOR_ARRAY, (3, 4), _COLOR_TYPES
)
glTexCoordPointer = _pointer_command(
    "glTexCoordPointer",
    "int enum sizei data@1",
    E.GL_TEXTURE_COORD_ARRAY,
    (1, 2, 3, 4),
    _VERTEX_TYPES,
)
glNormalPointer = _pointer_command(
    "glNormalPointer", "enum sizei data@0", E.GL_NORMAL_ARRAY, (3,), _NORMAL_TYPES, implied=(3,)
)
glEdgeFlagPointer = _pointer_command(
    "glEdgeFlagPointer",
    "sizei data:boolean",
    E.GL_EDGE_FLAG_ARRAY,
    (1,),
    (E.GL_UNSIGNED_BYTE,),
    implied=(1, E.GL_UNSIGNED_BYTE),
)
glIndexPointer = _pointer_command(
    "glIndexPointer", "enum sizei data@0", E.GL_INDEX_ARRAY, (1,), _INDEX_TYPES, implied=(1,)
)
glFogCoordPointer = _pointer_command(
    "glFogCoordPointer",
    "enum sizei pointer",
    E.GL_FOG_COORD_ARRAY,
    (1,),
    _FOG_TYPES,
    implied=(1,),
    raw=True,
)
glSecondaryColorPointer = _pointer_command(
    "glSecondaryColorPointer",
    "int enum sizei pointer",
    E.GL_SECONDARY_COLOR_ARRAY,
    (3, 4),  # Mesa's: 4 too, its fourth component unused
    _COLOR_TYPES,
    raw=True,
)


def _gather(state: ClientArray, indices: np.ndarray) -> np.ndarray:
    """The array's elements at ``indices`` as (len, size) of its type; from a buffer, an
    element past the buffer's end reads zeros (llvmpipe reads on past the store there)."""
    dtype = GL_DTYPES[state.type]
    element = dtype.itemsize * state.size
    stride = state.stride or element
    if len(indices) == 0:
        return np.zeros((0, state.size), dtype)
    if state.buffer is None:
        memory = state.data
        if memory is None:  # an address: the client memory there, as C reads it
            if not state.pointer or int(indices.min()) < 0:
                raise ValueError("a vertex array is enabled with a NULL pointer")
            extent = int(indices.max()) * stride + element
            memory = np.frombuffer((ctypes.c_ubyte * extent).from_address(state.pointer), np.uint8)
        return _strided(memory, indices, stride, element).view(dtype)
    memory = state.buffer.data[min(state.pointer, state.buffer.size) :]
    inside = indices * stride + element <= memory.size
    out = np.zeros((len(indices), element), np.uint8)
    if inside.any():
        out[inside] = _strided(memory, indices[inside], stride, element)
    return out.view(dtype)


def _strided(memory: np.ndarray, indices: np.ndarray, stride: int, element: int) -> np.ndarray:
    """The bytes of the elements at ``indices`` of ``element`` bytes every ``stride``."""
    last = int(indices.max())
    if int(indices.min()) < 0 or last * stride + element > memory.size:
        raise IndexError(
            f"vertex array read out of bounds: element {last} of an array of "
            f"{(memory.size - element) // stride + 1 if memory.size >= element else 0}"
        )
    view = np.lib.stride_tricks.as_strided(
        memory[: last * stride + element], shape=(last + 1, element), strides=(stride, 1)
    )
    return view[indices]


def _to_float(values: np.ndarray, kind: int, normalized: bool) -> np.ndarray:
    """Array components to floats: integer colors and normals normalized as glColor*
    would (signed: (2c + 1) / (2^b - 1)), everything else converted as is."""
    out = values.astype(np.float64)
    if normalized and kind in _INTEGER_TYPES:
        bits = GL_DTYPES[kind].itemsize * 8
        if GL_DTYPES[kind].kind == "u":
            out /= float((1 << bits) - 1)
        else:
            out = (2.0 * out + 1.0) / float((1 << bits) - 1)
    return out


_ARRAY_OF_ATTRIBUTE = {
    "color": E.GL_COLOR_ARRAY,
    "normal": E.GL_NORMAL_ARRAY,
    "edge_flag": E.GL_EDGE_FLAG_ARRAY,
    "fog_coord": E.GL_FOG_COORD_ARRAY,
    "secondary_color": E.GL_SECONDARY_COLOR_ARRAY,
    "index": E.GL_INDEX_ARRAY,
}
_UNIT_OF_TEXCOORD = {texcoord_attribute(unit): unit for unit in range(S.MAX_TEXTURE_UNITS)}
_DEFAULTS = {
    "color": (0.0, 0.0, 0.0, 1.0),
    "secondary_color": (0.0, 0.0, 0.0, 1.0),
    **dict.fromkeys(_UNIT_OF_TEXCOORD, (0.0, 0.0, 0.0, 1.0)),
}


def _array_of(ctx: Context, name: str) -> ClientArray:
    """The client array of attribute ``name`` (a texture unit's its own, whichever unit is
    the client active one)."""
    unit = _UNIT_OF_TEXCOORD.get(name)
    if unit is not None:
        return ctx.texcoord_arrays[unit]
    return ctx.arrays[_ARRAY_OF_ATTRIBUTE[name]]


_NORMALIZED = ("color", "normal", "secondary_color")  # integer components map to [-1, 1] or [0, 1]


def _padded(name: str, size: int, values: np.ndarray) -> np.ndarray:
    """(n, k) components of an attribute of ``size`` to (n, size), as GL fills them."""
    full = np.tile(np.array(_DEFAULTS.get(name, (0.0,) * size)), (len(values), 1))
    full[:, : values.shape[1]] = values
    return full


def fetch_arrays(
    ctx: Context, indices: np.ndarray, texture_units: set[int] | None = None
) -> dict[str, np.ndarray | None]:
    """Positions and the enabled attributes at ``indices``, full size (n, 4), (n, 3) ...;
    a disabled attribute is None (it takes the current value when drawn), and so is the
    coordinate array of a unit not in ``texture_units`` when they are given."""
    fetched: dict[str, np.ndarray | None] = {}
    vertex = ctx.arrays[E.GL_VERTEX_ARRAY]
    positions = np.tile(np.array([0.0, 0.0, 0.0, 1.0]), (len(indices), 1))
    if vertex.enabled:  # glArrayElement without it still sets the other attributes
        positions[:, : vertex.size] = _to_float(_gather(vertex, indices), vertex.type, False)
    fetched["positions"] = positions
    for name, size in ATTRIBUTES:
        state = _array_of(ctx, name)
        unit = _UNIT_OF_TEXCOORD.get(name)
        unread = texture_units is not None and unit is not None and unit not in texture_units
        if not state.enabled or unread:
            fetched[name] = None
            continue
        raw = _gather(state, indices)
        if name == "edge_flag":  # as edge_flag_value: only the byte 1 is an edge
            fetched[name] = (raw == 1).astype(np.float64)
            continue
        fetched[name] = _padded(name, size, _to_float(raw, state.type, name in _NORMALIZED))
    return fetched


def _distinct(mode: int, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """The array elements a draw reads, and the index of each of ``indices`` among them
    (None: they are ``indices`` themselves). Triangles that share elements (glDrawElements'
    usual meshes) read and light each once; lines and points are drawn vertex by vertex."""
    if mode not in TRIANGLE_MODES or len(indices) < 2:
        return indices, None
    distinct, elements = np.unique(indices, return_inverse=True)
    if len(distinct) == len(indices):
        return indices, None
    return distinct, elements.reshape(-1)


def _draw_error(ctx: Context, mode: int, count: int, kind: int = E.GL_UNSIGNED_INT) -> int:
    """The error of a draw's arguments (GL_NO_ERROR: none), in Mesa's order: while
    compiling as vbo_save's ``_save_OBE_DrawArrays``/``DrawElements`` check them (the mode,
    the count, then the index type, whose error there is GL_INVALID_VALUE), otherwise as its
    draw validation (the count first; the mode and the type are both GL_INVALID_ENUM)."""
    mode_error = E.GL_NO_ERROR if mode in PRIMITIVE_MODES else E.GL_INVALID_ENUM
    count_error = E.GL_INVALID_VALUE if count < 0 else E.GL_NO_ERROR
    if kind not in _ELEMENT_TYPES:
        type_error = E.GL_INVALID_VALUE if ctx.compiling is not None else E.GL_INVALID_ENUM
    else:
        type_error = E.GL_NO_ERROR
    if ctx.compiling is not None:
        return mode_error or count_error or type_error
    return count_error or mode_error or type_error


def _validated(ctx: Context, error: int) -> bool:
    """Whether a draw with this argument error goes on, the state validated where Mesa
    validates it: before checking the arguments, but while compiling (vbo_save) only
    after they passed."""
    if ctx.compiling is not None and ctx.compiling.primitive_open:
        compile_error(ctx, E.GL_INVALID_OPERATION)  # inside the list's glBegin (vbo_save)
        return False
    if ctx.compiling is None:
        validate_state(ctx)
    if error:
        compile_error(ctx, error)
        return False
    if ctx.compiling is not None:
        validate_state(ctx)
    return True


# The fewest vertices each mode draws something of (gallium's u_trim_pipe_prim).
_FEWEST_VERTICES = {
    E.GL_POINTS: 1, E.GL_LINES: 2, E.GL_LINE_LOOP: 2, E.GL_LINE_STRIP: 2, E.GL_TRIANGLES: 3,
    E.GL_TRIANGLE_STRIP: 3, E.GL_TRIANGLE_FAN: 3, E.GL_QUADS: 4, E.GL_QUAD_STRIP: 4,
    E.GL_POLYGON: 3,
}  # fmt: skip


def _draw_indices(ctx: Context, mode: int, indices: np.ndarray, indexed: bool) -> None:
    """Draw the array elements at ``indices`` (``indexed``: glDrawElements', which may
    repeat). Drawn at once, a primitive of too few vertices to draw anything reads no
    array (llvmpipe trims it away first), and the coordinates of a unit that applies no
    texture are not read (Mesa's fixed-function vertex program has no such input): an
    array enabled with a NULL pointer is read by neither."""
    if ctx.primitive_mode is not None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if not ctx.arrays[E.GL_VERTEX_ARRAY].enabled and ctx.compiling is not None:
        return  # vbo_save stores glArrayElement calls: no vertex without positions
    if ctx.compiling is None and len(indices) < _FEWEST_VERTICES.get(mode, 1):
        return
    # Drawn at once without the vertex array, every vertex is at the origin (0, 0, 0, 1),
    # as Mesa draws it (the spec draws nothing; MESA_DEVIATIONS.md).
    distinct, elements = _distinct(mode, indices) if indexed else (indices, None)
    if ctx.compiling is None:
        units = {unit for unit, _ in ctx.applied_units()}
        fetched = fetch_arrays(ctx, distinct, units)
        draw_vertices(ctx, mode, vertices_of(fetched, ctx.current_values()), elements)
        return
    fetched = fetch_arrays(ctx, distinct)
    last_values, first_values = {}, {}
    if len(indices):
        last_values = _element_attributes(ctx, int(indices[-1]))
        first_values = _element_attributes(ctx, int(indices[0]))
    # Into the list's primitives: vbo_save stores the draw with them, so the values given
    # in a primitive without vertices before it reach its vertices (measured).
    draw = CompiledDraw(mode, fetched, elements, last_values, first_values)
    compile_into_primitives(ctx, DRAW_COMPILED, (draw,))


@gl_command("glDrawArrays", "enum int sizei", compiled=False, dirties=Dirty.NONE)
def draw_arrays(ctx: Context, mode: int, first: int, count: int) -> None:
    if ctx.compiling is None:
        flush_current(ctx)
    if not _validated(ctx, _draw_error(ctx, mode, count)):
        return
    _draw_indices(ctx, mode, np.arange(first, first + count, dtype=np.int64), indexed=False)


_ELEMENT_TYPES = {
    E.GL_UNSIGNED_BYTE: np.uint8,
    E.GL_UNSIGNED_SHORT: np.uint16,
    E.GL_UNSIGNED_INT: np.uint32,
}


def _convert_draw_elements(mode: int, count: int, kind: int, indices: Any) -> tuple:
    """The indices as client memory, or an offset (int) into the element array buffer."""
    if kind not in _ELEMENT_TYPES or count < 0:
        return mode, count, kind, None, indices
    offset = offset_of(indices)
    if offset is not None:
        return mode, count, kind, offset, indices
    array = client_memory(indices, kind).view(_ELEMENT_TYPES[kind])
    if array.size < count:
        # Mesa would read indices past the array, and vertices wherever they point.
        raise ValueError(f"glDrawElements: {count} indices requested, {array.size} given")
    return mode, count, kind, array[:count].astype(np.int64), indices


def _element_indices(ctx: Context, count: int, kind: int, indices: Any) -> np.ndarray | None:
    """A draw's indices: the client's (converted), or ``count`` read from the element array
    buffer at the offset ``indices``; None where Mesa draws nothing (an offset not aligned
    to the index size, Mesa's ``indices_aligned``, but in a list being compiled)."""
    if not isinstance(indices, int):
        return indices
    buffer = ctx.element_buffer
    dtype = np.dtype(_ELEMENT_TYPES[kind])
    if buffer is None:  # client memory at that address, as C reads it (NULL: refused)
        if count == 0:
            return np.zeros(0, np.int64)
        if indices == 0:
            raise ValueError("glDrawElements: NULL indices with no element array buffer bound")
        memory = ctypes.string_at(indices, count * dtype.itemsize)
        return np.frombuffer(memory, dtype).astype(np.int64)
    if indices % dtype.itemsize and ctx.compiling is None:
        return None  # (compiled, vbo_save reads them where they are, as below)
    end = indices + count * dtype.itemsize
    if indices < 0 or end > buffer.size:
        raise ValueError(
            f"glDrawElements: {count} indices at offset {indices} of an element array buffer "
            f"of {buffer.size} bytes"
        )
    return np.frombuffer(buffer.data[indices:end].tobytes(), dtype).astype(np.int64)


@gl_command(
    "glDrawElements",
    "enum sizei enum data@2",
    convert=_convert_draw_elements,
    compiled=False,
    dirties=Dirty.NONE,
)
def draw_elements(ctx: Context, mode: int, count: int, kind: int, indices: Any, given: Any) -> Any:
    """As PyOpenGL's, returns the indices given, as the C array it made of them."""
    if ctx.compiling is None:
        flush_current(ctx)
    if not _validated(ctx, _draw_error(ctx, mode, count, kind)):
        return None
    elements = _element_indices(ctx, count, kind, indices)
    if elements is not None:
        _draw_indices(ctx, mode, elements, indexed=True)
    return given


def _range_error(ctx: Context, mode: int, start: int, end: int, count: int, kind: int) -> int:
    """glDrawRangeElements' argument error: its range first, then glDrawElements' (Mesa's
    draw validation); while compiling vbo_save's order, the mode, the count, the type (here
    GL_INVALID_ENUM), then the range."""
    if ctx.compiling is None:
        return E.GL_INVALID_VALUE if end < start else _draw_error(ctx, mode, count, kind)
    mode_error = E.GL_NO_ERROR if mode in PRIMITIVE_MODES else E.GL_INVALID_ENUM
    count_error = E.GL_INVALID_VALUE if count < 0 else E.GL_NO_ERROR
    type_error = E.GL_NO_ERROR if kind in _ELEMENT_TYPES else E.GL_INVALID_ENUM
    range_error = E.GL_INVALID_VALUE if end < start else E.GL_NO_ERROR
    return mode_error or count_error or type_error or range_error


def _convert_range_elements(
    mode: int, start: int, end: int, count: int, kind: int, indices: Any
) -> tuple:
    return (mode, start, end, *_convert_draw_elements(mode, count, kind, indices)[1:])


@gl_command(
    "glDrawRangeElements",
    "enum uint uint sizei enum data@4",
    convert=_convert_range_elements,
    compiled=False,
    dirties=Dirty.NONE,
)
def draw_range_elements(
    ctx: Context, mode: int, start: int, end: int, count: int, kind: int, indices: Any, given: Any
) -> Any:
    """glDrawElements of indices within [start, end] (Mesa draws them all whatever the
    range; outside it the GL's result is undefined). Returns the indices given."""
    if ctx.compiling is None:
        flush_current(ctx)
    if not _validated(ctx, _range_error(ctx, mode, start, end, count, kind)):
        return None
    elements = _element_indices(ctx, count, kind, indices)
    if elements is not None:
        _draw_indices(ctx, mode, elements, indexed=True)
    return given


def _multi_draw_error(ctx: Context, mode: int, counts: tuple, primcount: int) -> int:
    """glMultiDrawArrays' argument error: Mesa's validation (the primitive count, the mode,
    the counts), while compiling vbo_save's (the mode first)."""
    mode_error = E.GL_NO_ERROR if mode in PRIMITIVE_MODES else E.GL_INVALID_ENUM
    count_error = E.GL_INVALID_VALUE if primcount < 0 else E.GL_NO_ERROR
    counts_error = E.GL_INVALID_VALUE if any(c < 0 for c in counts) else E.GL_NO_ERROR
    if ctx.compiling is not None:
        return mode_error or count_error or counts_error
    return count_error or mode_error or counts_error


@gl_command("glMultiDrawArrays", "enum int[] sizei[] sizei", compiled=False, dirties=Dirty.NONE)
def multi_draw_arrays(ctx: Context, mode: int, firsts: Any, counts: Any, primcount: int) -> None:
    """One glDrawArrays primitive for each (first, count); compiled, those of a count above 0."""
    starts = tuple(int(v) for v in read_values(firsts, max(primcount, 0)))
    sizes = tuple(int(v) for v in read_values(counts, max(primcount, 0)))
    if ctx.compiling is None:
        flush_current(ctx)
    if not _validated(ctx, _multi_draw_error(ctx, mode, sizes, primcount)):
        return
    for first, count in zip(starts, sizes, strict=True):
        if count > 0 or ctx.compiling is None:
            _draw_indices(ctx, mode, np.arange(first, first + count, dtype=np.int64), False)


def _convert_multi_elements(mode: int, counts: Any, kind: int, indices: Any, primcount: int):
    """Each primitive's indices pointer: offsets into the element array buffer, or addresses,
    given as PyOpenGL 4.0 takes them, an array of pointers (numpy's or ctypes'; a list is
    its converter's KeyError)."""
    if isinstance(indices, list | tuple):
        raise KeyError("glMultiDrawElements: PyOpenGL 4.0 converts no list of index pointers")
    sizes = tuple(int(v) for v in read_values(counts, max(primcount, 0)))
    if isinstance(indices, ctypes.Array):
        pointers = [int(p or 0) for p in indices]
    else:
        pointers = [int(p) for p in np.asarray(indices, np.uint64).reshape(-1)]
    pointers += [0] * (len(sizes) - len(pointers))  # (the GL would read past the array)
    return mode, sizes, kind, pointers[: len(sizes)], primcount


@gl_command(
    "glMultiDrawElements",
    "enum sizei[] enum pointer sizei",
    convert=_convert_multi_elements,
    compiled=False,
    dirties=Dirty.NONE,
)
def multi_draw_elements(
    ctx: Context, mode: int, sizes: tuple, kind: int, indices: list, primcount: int
) -> None:
    """One glDrawElements primitive for each count and indices. Mesa validates all first
    (the primitive count, the mode, the type, the counts) and draws nothing when an index
    pointer is NULL with no element array buffer; compiled, vbo_save compiles a
    glDrawElements for each count above 0, with that command's errors."""
    if ctx.compiling is not None:
        for count, entry in zip(sizes, indices, strict=True):
            if count > 0 and _validated(ctx, _draw_error(ctx, mode, count, kind)):
                elements = _element_indices(ctx, count, kind, entry)
                if elements is not None:
                    _draw_indices(ctx, mode, elements, indexed=True)
        return
    flush_current(ctx)
    error = _draw_error(ctx, mode, 0, kind) if primcount >= 0 else E.GL_INVALID_VALUE
    if not error and any(count < 0 for count in sizes):
        error = E.GL_INVALID_VALUE
    if not _validated(ctx, error):
        return
    if ctx.element_buffer is None and 0 in indices:
        return
    for count, entry in zip(sizes, indices, strict=True):
        elements = _element_indices(ctx, count, kind, entry)
        if elements is not None:
            _draw_indices(ctx, mode, elements, indexed=True)


# glGetPointerv's pnames: each array's pointer, and the selection and feedback buffers'.
_POINTER_ARRAYS = {
    E.GL_VERTEX_ARRAY_POINTER: E.GL_VERTEX_ARRAY,
    E.GL_NORMAL_ARRAY_POINTER: E.GL_NORMAL_ARRAY,
    E.GL_COLOR_ARRAY_POINTER: E.GL_COLOR_ARRAY,
    E.GL_INDEX_ARRAY_POINTER: E.GL_INDEX_ARRAY,
    E.GL_TEXTURE_COORD_ARRAY_POINTER: E.GL_TEXTURE_COORD_ARRAY,
    E.GL_EDGE_FLAG_ARRAY_POINTER: E.GL_EDGE_FLAG_ARRAY,
    E.GL_FOG_COORD_ARRAY_POINTER: E.GL_FOG_COORD_ARRAY,
    E.GL_SECONDARY_COLOR_ARRAY_POINTER: E.GL_SECONDARY_COLOR_ARRAY,
}
_RESULT_BUFFERS = {
    E.GL_SELECTION_BUFFER_POINTER: lambda ctx: ctx.selection.buffer,
    E.GL_FEEDBACK_BUFFER_POINTER: lambda ctx: ctx.feedback.buffer,
}


@gl_command(
    "glGetPointerv", "enum out", compiled=False, dirties=Dirty.NONE,
    convert=lambda pname, out=None: (pname,),
)  # fmt: skip
def get_pointerv(ctx: Context, pname: int) -> int | None:
    """The pointer's value: an array's offset into its buffer, or its client memory's
    address (glemu's copy of a list's values: PyOpenGL's is its own), a selection or
    feedback buffer's address, or 0."""
    array = _POINTER_ARRAYS.get(pname)
    if array is not None:
        return ctx.arrays[array].pointer
    if pname in _RESULT_BUFFERS:
        buffer = _RESULT_BUFFERS[pname](ctx)
        return 0 if buffer is None else buffer.ctypes.data
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


# The type suffix of the immediate-mode command taking each array type.
_SUFFIXES = {
    E.GL_BYTE: "b",
    E.GL_UNSIGNED_BYTE: "ub",
    E.GL_SHORT: "s",
    E.GL_UNSIGNED_SHORT: "us",
    E.GL_INT: "i",
    E.GL_UNSIGNED_INT: "ui",
    E.GL_FLOAT: "f",
    E.GL_DOUBLE: "d",
}


def _element_attributes(ctx: Context, i: int) -> dict[str, tuple]:
    """The current values the enabled attribute arrays' element ``i`` gives, each
    converted as the equivalent glColor/glNormal/... call converts it (Mesa's
    _mesa_array_element calls them)."""
    index = np.array([i], dtype=np.int64)
    values: dict[str, tuple] = {}
    for name, size in ATTRIBUTES:
        state = _array_of(ctx, name)
        if not state.enabled:
            continue
        raw = _gather(state, index)[0].tolist()
        if name == "edge_flag":
            values[name] = (edge_flag_value(raw[0]),)
            continue
        converted = floats(_SUFFIXES[state.type], tuple(raw), name in _NORMALIZED)
        values[name] = tuple(_padded(name, size, np.array([converted]))[0].tolist())
    return values


_ARRAY_ELEMENT = Signature("glArrayElement", "int")


def glArrayElement(*args: Any) -> None:  # noqa: N802 - GL's name
    """glArrayElement(i): one vertex from the enabled arrays, as the equivalent
    glColor/glNormal/.../glVertex calls (so it works in immediate mode and is read at once
    inside a display list). With the vertex array disabled the attributes are still set, as
    Mesa sets them."""
    (i,) = _ARRAY_ELEMENT(args)
    ctx = current_context()
    for name, values in _element_attributes(ctx, i).items():
        ctx.set_current(name, values)
    if ctx.arrays[E.GL_VERTEX_ARRAY].enabled:
        index = np.array([i], dtype=np.int64)
        VARIANTS["glVertex4dv"](fetch_arrays(ctx, index)["positions"][0])  # type: ignore[index]


# glInterleavedArrays formats (GL 2.1 table 2.5): (texcoord size, color size, color type,
# has normal, vertex size).
_INTERLEAVED = {
    E.GL_V2F: (0, 0, 0, False, 2),
    E.GL_V3F: (0, 0, 0, False, 3),
    E.GL_C4UB_V2F: (0, 4, E.GL_UNSIGNED_BYTE, False, 2),
    E.GL_C4UB_V3F: (0, 4, E.GL_UNSIGNED_BYTE, False, 3),
    E.GL_C3F_V3F: (0, 3, E.GL_FLOAT, False, 3),
    E.GL_N3F_V3F: (0, 0, 0, True, 3),
    E.GL_C4F_N3F_V3F: (0, 4, E.GL_FLOAT, True, 3),
    E.GL_T2F_V3F: (2, 0, 0, False, 3),
    E.GL_T4F_V4F: (4, 0, 0, False, 4),
    E.GL_T2F_C4UB_V3F: (2, 4, E.GL_UNSIGNED_BYTE, False, 3),
    E.GL_T2F_C3F_V3F: (2, 3, E.GL_FLOAT, False, 3),
    E.GL_T2F_N3F_V3F: (2, 0, 0, True, 3),
    E.GL_T2F_C4F_N3F_V3F: (2, 4, E.GL_FLOAT, True, 3),
    E.GL_T4F_C4F_N3F_V4F: (4, 4, E.GL_FLOAT, True, 4),
}


def _convert_interleaved(fmt: int, stride: int, pointer: Any) -> tuple:
    if fmt not in _INTERLEAVED or stride < 0:
        return fmt, stride, None, pointer
    address = offset_of(pointer)
    if address is not None:  # an offset into the array buffer (or an address)
        return fmt, stride, address, pointer
    # A numpy array is client memory as it is, whatever its dtype (structured records of
    # C4UB colors and float coordinates included), as PyOpenGL passes its buffer; a
    # sequence of numbers is taken as floats.
    if isinstance(pointer, np.ndarray):
        return fmt, stride, np.ascontiguousarray(pointer).reshape(-1).view(np.uint8), pointer
    return fmt, stride, client_memory(pointer, E.GL_FLOAT), pointer


@gl_command(
    "glInterleavedArrays",
    "enum sizei void*",
    convert=_convert_interleaved,
    compiled=False,
    dirties=Dirty.NONE,
    bare=True,  # PyOpenGL's Wrapper for it converts nothing: ctypes checks the arguments
)
def interleaved_arrays(ctx: Context, fmt: int, stride: int, memory: Any, given: Any) -> Any:
    """As PyOpenGL's, returns the array it was given."""
    if stride < 0:  # checked before the format, as Mesa does
        ctx.set_error(E.GL_INVALID_VALUE)
        return None
    if fmt not in _INTERLEAVED:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    tex_size, color_size, color_type, has_normal, vertex_size = _INTERLEAVED[fmt]
    float_size = 4
    color_bytes = 4 if color_type == E.GL_UNSIGNED_BYTE else color_size * float_size
    offsets = {}
    offset = 0
    for name, nbytes in (
        ("texcoord", tex_size * float_size),
        ("color", color_bytes if color_size else 0),
        ("normal", 3 * float_size if has_normal else 0),
        ("vertex", vertex_size * float_size),
    ):
        offsets[name] = offset
        offset += nbytes
    stride = stride or offset
    arrays = ctx.arrays
    for array, enabled, size, kind, name in (
        (E.GL_TEXTURE_COORD_ARRAY, tex_size > 0, tex_size or 4, E.GL_FLOAT, "texcoord"),
        (E.GL_COLOR_ARRAY, color_size > 0, color_size or 4, color_type or E.GL_FLOAT, "color"),
        (E.GL_NORMAL_ARRAY, has_normal, 3, E.GL_FLOAT, "normal"),
        (E.GL_VERTEX_ARRAY, True, vertex_size, E.GL_FLOAT, "vertex"),
    ):
        arrays[array].enabled = enabled
        if enabled and isinstance(memory, int):
            _set_pointer(ctx, array, size, kind, stride, None, memory + offsets[name])
        elif enabled:
            part = memory[offsets[name] :]
            _set_pointer(ctx, array, size, kind, stride, part, part.ctypes.data)
    arrays[E.GL_EDGE_FLAG_ARRAY].enabled = False
    arrays[E.GL_INDEX_ARRAY].enabled = False
    return given

"""Buffer objects (GL 1.5; GL 2.1 section 2.9): names, binding, data, mapping and queries, with
the errors of Mesa's ``bufferobj.c`` in its order. None of them is compiled into a display list
(Mesa's dlist.c has none): they run at once.

A buffer's store is a numpy array of bytes: glMapBuffer gives its address, so what a program
writes there (ctypes, ``OpenGL.arrays.vbo.mapVBO``) is the buffer's data. Vertex arrays and
glDrawElements read the buffers bound when their pointer was given (``api/arrays.py``).
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ..core import enums as E
from ..core.buffer_objects import BufferObject
from ..core.context import Context
from ..core.dirty import Dirty
from .arrays import raw_memory
from .command import gl_command
from .convert import offset_of, read_values
from .queries import refused_in_begin

# The binding targets of GL 1.5 (Mesa's compatibility context has its later ones too:
# conformance/MESA_DEVIATIONS.md, later-version-enums).
TARGETS = (E.GL_ARRAY_BUFFER, E.GL_ELEMENT_ARRAY_BUFFER)
USAGES = (
    E.GL_STREAM_DRAW, E.GL_STREAM_READ, E.GL_STREAM_COPY,
    E.GL_STATIC_DRAW, E.GL_STATIC_READ, E.GL_STATIC_COPY,
    E.GL_DYNAMIC_DRAW, E.GL_DYNAMIC_READ, E.GL_DYNAMIC_COPY,
)  # fmt: skip
ACCESSES = (E.GL_READ_ONLY, E.GL_WRITE_ONLY, E.GL_READ_WRITE)
PARAMETERS = (E.GL_BUFFER_SIZE, E.GL_BUFFER_USAGE, E.GL_BUFFER_ACCESS, E.GL_BUFFER_MAPPED)


_BINDINGS = {E.GL_ARRAY_BUFFER: "array_buffer", E.GL_ELEMENT_ARRAY_BUFFER: "element_buffer"}


def bound_buffer(ctx: Context, target: int) -> BufferObject | None:
    """The buffer bound to ``target``, or None with Mesa's error (``get_buffer``): a bad
    target GL_INVALID_ENUM, no buffer bound GL_INVALID_OPERATION."""
    binding = _BINDINGS.get(target)
    if binding is None:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    buffer = getattr(ctx, binding)
    if buffer is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
    return buffer


def bind(ctx: Context, target: int, name: int) -> None:
    """Bind ``name`` to ``target`` (a good one), making its object if it has none: a name
    glGenBuffers reserved, or in a compatibility context any name (Mesa's
    ``handle_bind_buffer_gen``)."""
    buffer = None
    if name:
        buffer = ctx.buffers.get(name) or ctx.buffers.insert(name, BufferObject(name))
    setattr(ctx, _BINDINGS[target], buffer)


def object_names(gen: str, is_name: str, table: str) -> tuple:
    """glGen* and glIs* of objects in the context's ``NameTable`` ``table`` (buffers,
    queries): names above the highest ever used, reserved without objects (made when bound
    or begun), and whether a name has its object."""

    @gl_command(
        gen, "sizei", convert=lambda count, _output=None: (count,), compiled=False,
        dirties=Dirty.NONE,
    )  # fmt: skip
    def generate(ctx: Context, count: int) -> np.ndarray | None:
        if count < 0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return None
        return getattr(ctx, table).reserve(count)

    @gl_command(is_name, "uint", compiled=False, allowed_in_begin=True, dirties=Dirty.NONE)
    def named(ctx: Context, name: int) -> int:
        if refused_in_begin(ctx):
            return 0
        return int(bool(name) and getattr(ctx, table).get(name) is not None)

    return generate, named


gen_buffers, is_buffer = object_names("glGenBuffers", "glIsBuffer", "buffers")


@gl_command("glBindBuffer", "enum uint", compiled=False, dirties=Dirty.NONE)
def bind_buffer(ctx: Context, target: int, name: int) -> None:
    if target not in _BINDINGS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    bind(ctx, target, name)


@gl_command("glDeleteBuffers", "sizei uint[]", compiled=False, dirties=Dirty.NONE)
def delete_buffers(ctx: Context, count: int, names: Any) -> None:
    """Each deleted buffer is unmapped and unbound from the targets and the vertex arrays
    that name it (their pointers stay); names of no object and 0 are ignored."""
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    for name in (int(n) for n in read_values(names, count)) if count else ():
        buffer = ctx.buffers.get(name) if name else None
        if buffer is None:
            ctx.buffers.remove(name)  # a reserved name is freed
            continue
        buffer.mapped = 0
        for array in ctx.arrays.values():
            if array.buffer is buffer:
                array.buffer = None
        if ctx.array_buffer is buffer:
            ctx.array_buffer = None
        if ctx.element_buffer is buffer:
            ctx.element_buffer = None
        ctx.buffers.remove(name)


def _memory(data: Any, size: int) -> np.ndarray | None:
    """The bytes of the data argument of glBufferData and glBufferSubData (None: no data): an
    array's, or ``size`` bytes at an address (an int or ``c_void_p``, as C reads them)."""
    address = offset_of(data)
    if address is None:
        return raw_memory(data)
    if address == 0 or size <= 0:
        return None
    return np.frombuffer(ctypes.string_at(address, size), np.uint8)


def _bytes_of(memory: np.ndarray | None, size: int) -> np.ndarray:
    """``size`` bytes read from ``memory`` (zeros past its end, or for no data, where Mesa
    reads what lies beyond it)."""
    out = np.zeros(size, np.uint8)
    if memory is not None:
        given = memory[:size]
        out[: given.size] = given
    return out


@gl_command(
    "glBufferData", "enum sizeiptr pointer enum", compiled=False, dirties=Dirty.NONE,
    convert=lambda target, size, data, usage: (target, size, _memory(data, size), usage),
)  # fmt: skip
def buffer_data(ctx: Context, target: int, size: int, memory: Any, usage: int) -> None:
    """A new store of ``size`` bytes (unmapping the old one), the data's or zeros."""
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return
    if size < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if usage not in USAGES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    buffer.mapped = 0
    buffer.data = _bytes_of(memory, size)
    buffer.usage = usage


def _range_error(buffer: BufferObject, offset: int, size: int, mapped: bool) -> int:
    """Mesa's ``buffer_object_subdata_range_good``: the range's error, and while the buffer
    is mapped GL_INVALID_OPERATION (``mapped``: for any range; else for one overlapping the
    mapping, the whole store)."""
    if size < 0 or offset < 0 or offset + size > buffer.size:
        return E.GL_INVALID_VALUE
    if buffer.mapped and (mapped or (offset + size > 0 and offset < buffer.size)):
        return E.GL_INVALID_OPERATION
    return E.GL_NO_ERROR


@gl_command(
    "glBufferSubData", "enum intptr sizeiptr pointer", compiled=False, dirties=Dirty.NONE,
    convert=lambda target, offset, size, data: (target, offset, size, _memory(data, size)),
)  # fmt: skip
def buffer_sub_data(ctx: Context, target: int, offset: int, size: int, memory: Any) -> None:
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return
    error = _range_error(buffer, offset, size, mapped=False)
    if error:
        ctx.set_error(error)
        return
    if memory is not None:  # no data: Mesa leaves the range as it was
        buffer.data[offset : offset + size] = _bytes_of(memory, size)


@gl_command("glGetBufferSubData", "enum intptr sizeiptr out", compiled=False, dirties=Dirty.NONE)
def get_buffer_sub_data(ctx: Context, target: int, offset: int, size: int, out: Any) -> Any:
    """The range's bytes written into ``out`` (as many as it holds), which is returned."""
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return out
    error = _range_error(buffer, offset, size, mapped=True)
    if error:
        ctx.set_error(error)
        return out
    target_bytes = out.reshape(-1).view(np.uint8)
    count = min(size, target_bytes.size)
    target_bytes[:count] = buffer.data[offset : offset + count]
    return out


@gl_command("glMapBuffer", "enum enum", compiled=False, dirties=Dirty.NONE)
def map_buffer(ctx: Context, target: int, access: int) -> int | None:
    """The address of the whole store, mapped (None, the C NULL, when refused)."""
    if access not in ACCESSES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return None
    if buffer.size == 0 or buffer.mapped:  # Mesa: length 0, or already mapped
        ctx.set_error(E.GL_INVALID_OPERATION)
        return None
    buffer.mapped = access
    return int(buffer.data.ctypes.data)


@gl_command("glUnmapBuffer", "enum", compiled=False, allowed_in_begin=True, dirties=Dirty.NONE)
def unmap_buffer(ctx: Context, target: int) -> int:
    """GL_TRUE once unmapped (the store is never lost), GL_FALSE when refused."""
    if refused_in_begin(ctx):
        return 0
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return 0
    if not buffer.mapped:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return 0
    buffer.mapped = 0
    return 1


def buffer_parameter(ctx: Context, target: int, pname: int) -> int | None:
    """glGetBufferParameteriv's value, or None with its error."""
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return None
    if pname == E.GL_BUFFER_SIZE:
        return buffer.size
    if pname == E.GL_BUFFER_USAGE:
        return buffer.usage
    if pname == E.GL_BUFFER_ACCESS:  # unmapped: GL_READ_WRITE, Mesa's simplified access
        return buffer.mapped or E.GL_READ_WRITE
    if pname == E.GL_BUFFER_MAPPED:
        return int(bool(buffer.mapped))
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


@gl_command(
    "glGetBufferParameteriv", "enum enum out", compiled=False, dirties=Dirty.NONE,
    convert=lambda target, pname, out=None: (target, pname, out),
)  # fmt: skip
def get_buffer_parameteriv(ctx: Context, target: int, pname: int, out: Any) -> Any:
    value = buffer_parameter(ctx, target, pname)
    return None if value is None else np.array([value], np.int32)


@gl_command(
    "glGetBufferPointerv", "enum enum out", compiled=False, dirties=Dirty.NONE,
    convert=lambda target, pname, out=None: (target, pname, out),
)  # fmt: skip
def get_buffer_pointerv(ctx: Context, target: int, pname: int, out: Any) -> int | None:
    """The mapped store's address (0 when unmapped), or None with the error (the pname
    first, as Mesa checks it)."""
    if pname != E.GL_BUFFER_MAP_POINTER:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    buffer = bound_buffer(ctx, target)
    if buffer is None:
        return None
    return int(buffer.data.ctypes.data) if buffer.mapped else 0

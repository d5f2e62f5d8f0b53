"""``OpenGL.arrays.vbo`` as glemu has it: PyOpenGL's VBO helper over glemu's buffer objects.

A ``VBO`` holds an array and the buffer object it is copied into: ``bind()`` makes the buffer
(the first time), binds it to its target and copies the array in (all of it after
``set_array``, the changed slices after ``vbo[a:b] = ...``); ``unbind()`` binds 0. Passed as a
pointer (``glVertexPointer(3, GL_FLOAT, 0, vbo)``, ``vbo + 12``) it is the offset 0 or the one
added, which glemu's pointer commands read as ``offset_in_buffer``. ``delete()`` deletes the
buffer, and so does the collection of a VBO, while the context that made it is current
(PyOpenGL 4.0's deleter). ``mapVBO`` maps the buffer, unmapped when the array it returns is
collected (an array of the pointer's bytes, as PyOpenGL 4.0's). The interface is PyOpenGL
4.0's (``tests/probes_buffers.py: vbo_helper`` compares the two); the code is glemu's.
"""

# ruff: noqa: N802 - PyOpenGL's names

from __future__ import annotations

import ctypes
import weakref
from typing import Any, ClassVar

import numpy as np

from ..api import buffer_objects as _api
from . import registry

# The C-level commands a VBO calls (it passes them all their arguments).
_COMMANDS = {
    "glGenBuffers": _api.gen_buffers,
    "glBindBuffer": _api.bind_buffer,
    "glBufferData": _api.buffer_data,
    "glBufferSubData": _api.buffer_sub_data,
    "glDeleteBuffers": _api.delete_buffers,
    "glMapBuffer": _api.map_buffer,
    "glUnmapBuffer": _api.unmap_buffer,
}


def _byte_count(data: Any) -> int:
    """The bytes of an array (numpy's, ctypes', bytes), as ArrayDatatype.arrayByteCount."""
    if isinstance(data, ctypes.Array):
        return ctypes.sizeof(data)
    return int(np.asarray(data).nbytes)


__all__ = ("VBO", "VBOHandler", "mapVBO")


class Implementation:
    """The GL functions a VBO calls, as PyOpenGL's ``vbo.Implementation``: glemu's GL 1.5
    entry points (their C forms) and constants (``EXPORTED_NAMES``), available in every
    context."""

    EXPORTED_NAMES = (
        "glGenBuffers glBindBuffer glBufferData glBufferSubData glDeleteBuffers glMapBuffer "
        "glUnmapBuffer GL_STATIC_DRAW GL_STATIC_READ GL_STATIC_COPY GL_DYNAMIC_DRAW "
        "GL_DYNAMIC_READ GL_DYNAMIC_COPY GL_STREAM_DRAW GL_STREAM_READ GL_STREAM_COPY "
        "GL_ARRAY_BUFFER GL_ELEMENT_ARRAY_BUFFER GL_UNIFORM_BUFFER GL_TEXTURE_BUFFER "
        "GL_TRANSFORM_FEEDBACK_BUFFER"
    ).split()
    available = True
    CHOSEN: ClassVar[Implementation | None] = None
    _DELETERS_: ClassVar[dict] = {}

    def __init__(self) -> None:
        for name in self.EXPORTED_NAMES:
            setattr(self, name, _COMMANDS.get(name) or registry.ENUMS[name])

    def __bool__(self) -> bool:
        return self.available

    @staticmethod
    def basename(name: str) -> str:
        """A name without its ARB suffix (``GL_STATIC_DRAW_ARB`` -> ``GL_STATIC_DRAW``)."""
        for suffix in ("_ARB", "ARB"):
            if name.endswith(suffix):
                return name[: -len(suffix)]
        return name

    def deleter(self, buffers: list, key: int, owner: Any) -> Any:
        """The callback that deletes ``buffers`` when their VBO is collected: only while the
        context that made them (``owner``) is current (names are a context's own)."""

        def delete(*_: Any) -> None:
            from ..core.context import current_context

            try:
                deletable = owner is not None and current_context() is owner
            except RuntimeError:  # no context current (or any other thread's)
                deletable = False
            while buffers:
                name = buffers.pop()
                if deletable:
                    self.glDeleteBuffers(1, np.array([name], np.uint32))
            self._DELETERS_.pop(key, None)

        return delete


def get_implementation(*args: Any) -> Implementation:
    """The one implementation (made on first use: glemu's GL is imported then)."""
    if Implementation.CHOSEN is None:
        Implementation.CHOSEN = Implementation()
    return Implementation.CHOSEN


def _owner() -> Any:
    from ..core.context import current_context

    try:
        return current_context()
    except RuntimeError:
        return None


class VBO:
    """An array and its buffer object. ``usage`` and ``target`` are GL constants or their
    names (``"GL_STATIC_DRAW"``), resolved when the buffer is made; ``size`` the bytes to
    copy (the array's by default)."""

    copied = False
    _no_cache_ = True
    offset_in_buffer = 0  # as a pointer argument: the buffer's start

    def __init__(
        self,
        data: Any,
        usage: Any = "GL_DYNAMIC_DRAW",
        target: Any = "GL_ARRAY_BUFFER",
        size: int | None = None,
    ) -> None:
        self.usage = usage
        self.set_array(data, size)
        self.target = target
        self.buffers: list[int] = []
        self._copy_segments: list[tuple[int, int, Any]] = []

    implementation = property(get_implementation)

    def resolve(self, value: Any) -> Any:
        """A constant's name to its value; anything else as it is."""
        if isinstance(value, bytes):
            value = value.decode()
        if isinstance(value, str):
            implementation = self.implementation
            return getattr(implementation, implementation.basename(value))
        return value

    def set_array(self, data: Any, size: int | None = None) -> None:
        """New data, copied whole at the next bind."""
        self.data = data
        self.copied = False
        if size is not None:
            self.size = size
        elif data is not None:
            self.size = _byte_count(data)

    def __setitem__(self, index: slice, array: Any) -> None:
        """Change a slice of the array (step 1), and of the buffer at the next bind."""
        if index.step and index.step != 1:
            raise NotImplementedError("""Don't know how to map stepped arrays yet""")
        data = np.asarray(array)
        length = len(self.data)
        start = index.start or 0
        stop = index.stop or length
        if start < 0:
            start = max(start + length, 0)
        if stop < 0:
            stop = max(stop + length, 0)
        self.data[index] = data
        if self.copied and self.buffers and len(data):
            row = _byte_count(self.data[0])
            self._copy_segments.append((start * row, (stop - start) * row, data))

    def __len__(self) -> int:
        return len(self.data)

    def __getattr__(self, key: str) -> Any:
        """Anything else is the array's (its shape, dtype, ...)."""
        if key in ("data", "usage", "target", "buffers", "copied", "_copy_segments"):
            raise AttributeError(key)
        return getattr(self.data, key)

    def create_buffers(self) -> list[int]:
        """Make the buffer object (once) and resolve the target and usage."""
        assert not self.buffers, "Already created the buffer"
        implementation = self.implementation
        names = np.atleast_1d(implementation.glGenBuffers(1))
        self.buffers = [int(names[0])]
        self.target = self.resolve(self.target)
        self.usage = self.resolve(self.usage)
        implementation._DELETERS_[id(self)] = weakref.ref(
            self, implementation.deleter(self.buffers, id(self), _owner())
        )
        return self.buffers

    def copy_data(self) -> None:
        """Bring the buffer up to the array: all of it once, then the changed slices."""
        assert self.buffers, "Should do create_buffers before copy_data"
        implementation = self.implementation
        if self.copied:
            while self._copy_segments:
                start, size, data = self._copy_segments.pop(0)
                implementation.glBufferSubData(self.target, start, size, data)
            return
        if self.data is not None and self.size is None:
            self.size = _byte_count(self.data)
        implementation.glBufferData(self.target, self.size, self.data, self.usage)
        self.copied = True

    def delete(self) -> None:
        """Delete the buffer now."""
        while self.buffers:
            self.implementation.glDeleteBuffers(1, np.array([self.buffers.pop(0)], np.uint32))

    def __int__(self) -> int:
        """The buffer's name (made if it is not yet)."""
        if not self.buffers:
            self.create_buffers()
        return self.buffers[0]

    def bind(self) -> None:
        """Bind the buffer to its target (made first if needed) and copy the data in."""
        if not self.buffers:
            self.create_buffers()
        self.implementation.glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    def unbind(self) -> None:
        """Bind 0 to the target: the plain (client) arrays apply again."""
        self.implementation.glBindBuffer(self.target, 0)

    def __add__(self, other: Any) -> VBOOffset:
        """An offset into the buffer (``vbo + 12``)."""
        if hasattr(other, "offset"):
            other = other.offset
        assert isinstance(other, int), "Only know how to add integer/long offsets"
        return VBOOffset(self, other)

    __enter__ = bind

    def __exit__(self, *exc: object) -> bool:
        self.unbind()
        return False


class VBOOffset:
    """``vbo + offset``: the VBO's buffer from ``offset`` bytes on, as a pointer argument."""

    def __init__(self, vbo: VBO, offset: int) -> None:
        self.vbo = vbo
        self.offset = offset

    @property
    def offset_in_buffer(self) -> int:
        return self.offset

    def __getattr__(self, key: str) -> Any:
        if key != "vbo":
            return getattr(self.vbo, key)
        raise AttributeError(f"No {key!r} key in VBOOffset")

    def __add__(self, other: Any) -> VBOOffset:
        if hasattr(other, "offset"):
            other = other.offset
        return VBOOffset(self.vbo, self.offset + other)


class VBOHandler:
    """PyOpenGL's format handler for VBOs: as a pointer, a VBO is NULL (the bound buffer's
    start); glemu's commands read ``offset_in_buffer`` instead of asking it."""

    vp0 = ctypes.c_void_p(0)

    def dataPointer(self, instance: Any) -> int:
        return int(instance.offset_in_buffer)

    def from_param(self, instance: Any, typeCode: Any = None) -> ctypes.c_void_p:  # noqa: N803
        return ctypes.c_void_p(int(instance.offset_in_buffer))


class VBOOffsetHandler(VBOHandler):
    """The same for ``VBOOffset``: its offset."""


_cleaners: dict = {}


def mapVBO(vbo: VBO, access: int = 0x88BA) -> np.ndarray:
    """The VBO's buffer mapped (``access``, GL_READ_WRITE by default), unmapped when the
    array returned is collected; the buffer must be bound. As PyOpenGL 4.0's, the array is
    made from a ctypes *pointer* to the mapping, so it holds the pointer's own 8 bytes, not
    the buffer's (measured: writing into it changes nothing in the buffer)."""
    address = vbo.implementation.glMapBuffer(vbo.target, access)
    pointer = ctypes.cast(address, ctypes.POINTER(ctypes.c_byte * vbo.size))
    array = np.frombuffer(pointer, "B")

    def unmap(_: Any) -> None:
        if _cleaners.pop(vbo, None) is not None:
            vbo.implementation.glUnmapBuffer(vbo.target)

    _cleaners[vbo] = weakref.ref(array, unmap)
    return array

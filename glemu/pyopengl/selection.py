"""What PyOpenGL 4.0's glRenderMode
makes of the selection and feedback buffers it leaves (its ``GL/selection.py`` and
``GL/feedback.py``): hit records as ``GLSelectRecord`` objects, feedback as tuples of tokens
and ``Vertex`` objects whose values are slices of the program's buffer (views: a later
feedback into the same buffer changes them, as in PyOpenGL). The tokens are plain ints, as
glemu's constants are (PyOpenGL's are its int constants)."""

from __future__ import annotations

from typing import Any

from ..core import enums as E
from ..core.state import FEEDBACK_TYPES


def uintToLong(value: Any) -> Any:  # noqa: N802 - PyOpenGL's name
    """A name or depth read back as an unsigned value."""
    if value < 0:
        value = (value & 0x7FFFFFFF) + 0x80000000
    return value


class GLSelectRecord:
    """One hit record: ``near`` and ``far`` as floats (the depths over 2^32 - 1), ``names``
    as read from the buffer; indexable as (near, far, names)."""

    DISTANCE_DIVISOR = float((2**32) - 1)
    __slots__ = ("near", "far", "names")

    @classmethod
    def fromArray(cls, array: Any, total: int) -> list[GLSelectRecord]:  # noqa: N802
        """The first ``total`` records of ``array`` (fewer where it ends)."""
        result, index, length = [], 0, len(array)
        for _ in range(total):
            if index + 2 >= length:
                break
            count = array[index]
            names = [uintToLong(v) for v in array[index + 3 : index + 3 + count]]
            result.append(cls(array[index + 1], array[index + 2], names))
            index += 3 + count
        return result

    def __init__(self, near: Any, far: Any, names: list) -> None:
        self.near = self.convertDistance(near)
        self.far = self.convertDistance(far)
        self.names = names

    def convertDistance(self, value: Any) -> Any:  # noqa: N802
        return uintToLong(value) / self.DISTANCE_DIVISOR

    def __getitem__(self, key: Any) -> Any:
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            try:
                return getattr(self, key)
            except AttributeError as err:
                raise KeyError(
                    f"Don't have an index/key {key!r} for {self.__class__} instant"
                ) from err
        return None


class Vertex:
    """A feedback vertex: its position, color and texture coordinates (None where the
    buffer's type has none)."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex: Any, color: Any = None, texture: Any = None) -> None:
        self.vertex = vertex
        self.color = color
        self.texture = texture


_SINGLE = (E.GL_BITMAP_TOKEN, E.GL_COPY_PIXEL_TOKEN, E.GL_DRAW_PIXEL_TOKEN, E.GL_POINT_TOKEN)
_DOUBLE = (E.GL_LINE_TOKEN, E.GL_LINE_RESET_TOKEN)


def parseFeedback(buffer: Any, entryCount: int, kind: int | None) -> list:  # noqa: N802, N803
    """The first ``entryCount`` values of ``buffer`` as records, read as vertices of the
    type ``kind`` (what the program last gave PyOpenGL's glFeedbackBuffer)."""
    has_z, has_w, has_color, has_texture = FEEDBACK_TYPES.get(kind, FEEDBACK_TYPES[E.GL_2D])
    size = 2 + has_z + has_w

    def vertex(at: int) -> tuple[Vertex, int]:
        end = at + size
        color = texture = None
        if has_color:
            color, end = buffer[end : end + 4], end + 4
        if has_texture:
            texture, end = buffer[end : end + 4], end + 4
        return Vertex(buffer[at : at + size], color, texture), end

    index, result = 0, []
    while index < entryCount:
        token = int(buffer[index])
        index += 1
        if token in _SINGLE:
            first, index = vertex(index)
            result.append((token, first))
        elif token in _DOUBLE:
            first, index = vertex(index)
            second, index = vertex(index)
            result.append((token, first, second))
        elif token == E.GL_PASS_THROUGH_TOKEN:
            result.append((E.GL_PASS_THROUGH_TOKEN, buffer[index]))
            index += 1
        elif token == E.GL_POLYGON_TOKEN:
            record: list = [E.GL_POLYGON_TOKEN]
            count = int(buffer[index])
            index += 1
            for _ in range(count):
                corner, index = vertex(index)
                record.append(corner)
            result.append(tuple(record))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return result

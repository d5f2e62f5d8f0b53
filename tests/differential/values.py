"""The plain values a call sequence is made of: GL enums by name, and client memory.

A sequence is a list of ``(command name, args)``; args are ints, floats, tuples of them, and
the three classes here. They pickle (a batch goes to the Mesa worker in one message) and
print as Python source (a shrunk mismatch is printed as a program).
"""

from __future__ import annotations

import ctypes
import inspect
from dataclasses import dataclass

import numpy as np

from glemu.core import enums as E


class Enum(int):
    """A GL enum given by name: an int that prints as its name."""

    name: str

    def __new__(cls, name: str) -> Enum:
        value = int.__new__(cls, getattr(E, name))
        value.name = name
        return value

    def __reduce__(self) -> tuple:
        return Enum, (self.name,)

    def __repr__(self) -> str:
        return self.name


@dataclass(frozen=True)
class Data:
    """Client memory given element by element (indices, list names): a numpy array."""

    dtype: str
    values: tuple

    def array(self) -> np.ndarray:
        return np.array(self.values, dtype=self.dtype)

    def source(self) -> str:
        return f"np.array({list(self.values)!r}, dtype=np.{self.dtype})"


@dataclass(frozen=True)
class Pattern:
    """A larger block of client memory (vertex arrays, stipples): ``count`` elements of
    ``dtype`` following a fixed pattern, small values so that draws stay ordinary."""

    dtype: str
    count: int
    seed: int

    def array(self) -> np.ndarray:
        return pattern(self.dtype, self.count, self.seed)

    def source(self) -> str:
        return f"pattern({self.dtype!r}, {self.count}, {self.seed})"


def pattern(dtype: str, count: int, seed: int) -> np.ndarray:
    """Values -3 .. 7 (halved for floats, 0 .. 10 when unsigned) in a fixed order."""
    values = (np.arange(count) * 7 + seed) % 11 - 3
    kind = np.dtype(dtype).kind
    if kind == "f":
        return (values / 2.0).astype(dtype)
    if kind == "u":
        return (values + 3).astype(dtype)
    return values.astype(dtype)


PATTERN_SOURCE = inspect.getsource(pattern)  # the function as printed programs define it


@dataclass(frozen=True)
class Ramp(Pattern):
    """Image data (texels): ``count`` elements of ``dtype`` spread over its whole range in a
    fixed order (floats from -0.1 to 1.175, so that some clamp), where a :class:`Pattern`'s
    small values would make every texel nearly black."""

    def array(self) -> np.ndarray:
        return ramp(self.dtype, self.count, self.seed)

    def source(self) -> str:
        return f"ramp({self.dtype!r}, {self.count}, {self.seed})"


def ramp(dtype: str, count: int, seed: int) -> np.ndarray:
    """Bytes 0 .. 255 in a fixed order, scaled to ``dtype``'s range."""
    steps = (np.arange(count, dtype=np.int64) * 37 + seed * 11) % 256
    kind = np.dtype(dtype)
    if kind.kind == "f":
        return (steps / 200.0 - 0.1).astype(dtype)
    top = np.iinfo(kind).max
    if kind.kind == "u":
        return (steps * (top // 255)).astype(dtype)
    return ((steps - 128) * ((top + 1) // 128)).astype(dtype)


RAMP_SOURCE = inspect.getsource(ramp)  # the function as printed programs define it


@dataclass(frozen=True)
class Out:
    """An output buffer of ``size`` bytes the command writes into (glReadPixels,
    glGetPolygonStipple; of ``dtype`` elements for glSelectBuffer and glFeedbackBuffer,
    which PyOpenGL takes only of their type), filled with 0xA5 first; what it holds
    afterwards is compared."""

    size: int
    dtype: str = "uint8"

    def array(self) -> np.ndarray:
        return np.full(self.size, SENTINEL_BYTE, np.uint8).view(self.dtype)

    def source(self) -> str:
        view = "" if self.dtype == "uint8" else f".view(np.{self.dtype})"
        return f"np.full({self.size}, {SENTINEL_BYTE:#x}, np.uint8){view}"


SENTINEL_BYTE = 0xA5


@dataclass(frozen=True)
class Offset:
    """A byte offset into the buffer bound to the target a pointer argument reads (a vertex
    array's, glDrawElements' indices), passed as C passes it: ``ctypes.c_void_p(value)``."""

    value: int

    def array(self) -> ctypes.c_void_p:
        return ctypes.c_void_p(self.value)

    def source(self) -> str:
        return f"ctypes.c_void_p({self.value})"


# Every kind of client memory a call can be given.
MEMORY = (Data, Pattern, Out, Offset)  # Ramp is a Pattern

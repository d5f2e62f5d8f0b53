"""Argument conversions shared by the entry points: PyOpenGL's argument forms to plain values."""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from .. import enums as E

# GL type enum -> numpy dtype, for arrays and pixel data.
GL_DTYPES: dict[int, np.dtype] = {
    E.GL_BYTE: np.dtype(np.int8),
    E.GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    E.GL_SHORT: np.dtype(np.int16),
    E.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    E.GL_INT: np.dtype(np.int32),
    E.GL_UNSIGNED_INT: np.dtype(np.uint32),
    E.GL_FLOAT: np.dtype(np.float32),
    E.GL_DOUBLE: np.dtype(np.float64),
}

# The C types of the integer suffixes (b, s, i, ub, us, ui): Python ints are wrapped to
# them as a C compiler and ctypes would.
_C_INTEGER_TYPES = {
    "b": ctypes.c_int8,
    "s": ctypes.c_int16,
    "i": ctypes.c_int32,
    "ub": ctypes.c_uint8,
    "us": ctypes.c_uint16,
    "ui": ctypes.c_uint32,
}

# Integer components as normalized colors and normals (GL 2.1 table 2.9), computed as
# Mesa's macros compute them (so they round as Mesa's do): BYTE_TO_FLOAT and SHORT_TO_FLOAT
# (2c + 1) * (1 / (2^b - 1)) in float32, INT_TO_FLOAT and UINT_TO_FLOAT in double then
# float32, UBYTE_TO_FLOAT c / 255 and USHORT_TO_FLOAT c * (1 / 65535) in float32.
_f32 = np.float32
_NORMALIZE = {
    "b": lambda c: float((_f32(2.0) * _f32(c) + _f32(1.0)) * _f32(1.0 / 255.0)),
    "s": lambda c: float((_f32(2.0) * _f32(c) + _f32(1.0)) * _f32(1.0 / 65535.0)),
    "i": lambda c: float(_f32((2.0 * c + 1.0) * (1.0 / 4294967295.0))),
    "ub": lambda c: float(_f32(c) / _f32(255.0)),
    "us": lambda c: float(_f32(c) * _f32(1.0 / 65535.0)),
    "ui": lambda c: float(_f32(c * (1.0 / 4294967295.0))),
}

TYPE_SUFFIXES = ("b", "s", "i", "f", "d", "ub", "us", "ui")


def components(values: Any, count: int, name: str) -> tuple:
    """The first ``count`` items of a sequence, numpy array or ctypes array."""
    try:
        items = tuple(np.asarray(values).reshape(-1).tolist())
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}: expected a sequence of {count} numbers, got {values!r}") from exc
    if len(items) < count:
        raise ValueError(f"{name}: expected {count} values, got {len(items)}")
    return items[:count]


def to_float(suffix: str, value: Any, normalized: bool) -> float:
    """One component given with a type suffix, as a float (normalized for colors/normals)."""
    if suffix in ("f", "d"):
        return float(value)
    wrapped = _C_INTEGER_TYPES[suffix](int(value)).value
    return _NORMALIZE[suffix](wrapped) if normalized else float(wrapped)


def floats(suffix: str, values: tuple, normalized: bool = False) -> tuple:
    return tuple(to_float(suffix, v, normalized) for v in values)


def as_float_array(values: Any, count: int, name: str) -> np.ndarray:
    """``count`` floats (a matrix, a plane, ...) from any PyOpenGL argument form, copied."""
    array = np.array(values, dtype=np.float64).reshape(-1)
    if array.size < count:
        raise ValueError(f"{name}: expected {count} values, got {array.size}")
    return array[:count].copy()


def matrix_from_gl(values: Any, name: str) -> np.ndarray:
    """A 4x4 matrix from GL's column-major 16 values (or PyOpenGL's 4x4 of them)."""
    return as_float_array(values, 16, name).reshape(4, 4).T.copy()

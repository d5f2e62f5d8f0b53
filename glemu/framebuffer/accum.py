"""The accumulation buffer's operations (GL 2.1 section 4.2.4), as Mesa's software path
computes them on its signed 16-bit RGBA buffer (``src/mesa/main/accum.c``; measured, see
``../shared/MESA_NOTES_TIER2.md`` section 13).

Everything is float32 as in Mesa's C: a color channel c8 reads as ``c8 * (1/255)``, each
product is truncated toward zero and stored to a GLshort (C's conversion: through a 32-bit
integer, whose low 16 bits are kept, so sums and products out of range wrap), and RETURN
packs ``acc * (value/32767)`` to 8 bits, clamped, ties to even. The operations work on a
window rectangle (the scissor box, when the scissor test is on) and no fragment operation
applies.
"""

from __future__ import annotations

import numpy as np

_ONE_OVER_255 = np.float32(1.0) / np.float32(255.0)
_SHORT_SCALE = np.float32(32767.0)


def float_to_short(values: np.ndarray) -> np.ndarray:
    """C's ``(GLshort) f`` for float32 ``values`` on x86: truncated toward zero to a 32-bit
    integer (out of its range, or NaN: INT_MIN, as cvttss2si gives), its low 16 bits."""
    truncated = np.trunc(values.astype(np.float64))
    in_range = (truncated >= -(2.0**31)) & (truncated < 2.0**31)
    words = np.where(in_range, truncated, -(2.0**31)).astype(np.int64)
    return (words & 0xFFFF).astype(np.uint16).view(np.int16)


def clear_value(channel: float) -> int:
    """Mesa's FLOAT_TO_SHORT for the clear value: ``((int)(c * 65535) - 1) / 2``, C's
    division truncating toward zero."""
    scaled = int(np.float32(channel) * np.float32(65535.0))
    return int((scaled - 1) / 2)


def _colors(color: np.ndarray) -> np.ndarray:
    return color.astype(np.float32) * _ONE_OVER_255


def load(accum: np.ndarray, color: np.ndarray, value: float) -> None:
    """GL_LOAD: acc = color * value."""
    accum[...] = float_to_short(_colors(color) * (np.float32(value) * _SHORT_SCALE))


def accumulate(accum: np.ndarray, color: np.ndarray, value: float) -> None:
    """GL_ACCUM: acc += color * value (each term stored to a GLshort, then added)."""
    terms = float_to_short(_colors(color) * (np.float32(value) * _SHORT_SCALE))
    accum[...] = (accum.astype(np.int32) + terms).astype(np.int16)


def add(accum: np.ndarray, value: float) -> None:
    """GL_ADD: acc += value."""
    increment = float_to_short(np.array([np.float32(value) * _SHORT_SCALE]))[0]
    accum[...] = (accum.astype(np.int32) + int(increment)).astype(np.int16)


def multiply(accum: np.ndarray, value: float) -> None:
    """GL_MULT: acc *= value."""
    accum[...] = float_to_short(accum.astype(np.float32) * np.float32(value))


def returned(accum: np.ndarray, value: float) -> np.ndarray:
    """GL_RETURN's colors: acc * (value/32767) to 8 bits (uint8, same shape)."""
    scale = np.float32(value) / _SHORT_SCALE
    channels = accum.astype(np.float32) * scale
    scaled = np.clip(np.nan_to_num(channels, nan=0.0), 0.0, 1.0) * np.float32(255.0)
    return np.rint(scaled).astype(np.uint8)

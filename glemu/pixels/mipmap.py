"""GL_GENERATE_MIPMAP (GL 1.4): the levels Mesa 22.3's state tracker makes from a base level
(``st_generate_mipmap``), as llvmpipe draws them: each level is a blit of the one before,
sampled bilinearly at its pixel centers.

A destination pixel i of n samples the source (of m texels) at ((i + 0.5) / n) * m - 0.5,
in 1/256 of a texel: the texel there and the next, clamped to the edge, with the 8-bit
weight of the fraction. llvmpipe's 8-bit sampler lerps each channel, x + ((y - x) w + 128)
>> 8, first along rows, then between them, and the result goes into the storage's bits
rounded, but truncated into 5-5-5-1 storages. Storages of more than 8 bits are blended
in float32, x + w (y - x), and rounded. Measured against glGetTexImage of every level
(squares, NPOT and one-texel-high sizes; every 8-bit base format, 4-4-4-4, 4-4, 5-5-5-1,
16 bits: exact); 3-3-2 and 10-10-10-2 storages differ from Mesa's by one code in about a
tenth of their values, for a reason not found.
"""

from __future__ import annotations

import numpy as np

from . import convert
from .teximage import StoredLevel

# The storages whose blended 8-bit values are truncated to their bits (the others round).
_TRUNCATED = frozenset({"B5G5R5A1_UNORM", "B5G5R5X1_UNORM"})


def _taps(size: int, source: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The first and second texel and the 8-bit weight of the second that each of ``size``
    pixels samples along a side of ``source`` texels."""
    centers = (np.arange(size, dtype=np.float32) + np.float32(0.5)) / np.float32(size)
    fixed = np.rint(centers * np.float32(source) * np.float32(256)).astype(np.int64) - 128
    first = fixed >> 8
    return np.clip(first, 0, source - 1), np.clip(first + 1, 0, source - 1), fixed & 255


def _lerp8(x: np.ndarray, y: np.ndarray, weight: np.ndarray) -> np.ndarray:
    return x + (((y - x) * weight + 128) >> 8)


def _lerp_float(x: np.ndarray, y: np.ndarray, weight: np.ndarray) -> np.ndarray:
    w = (weight.astype(np.float32) / np.float32(256)).astype(np.float32)
    return (x + w * (y - x)).astype(np.float32)


def next_level(source: StoredLevel) -> StoredLevel:
    """The level after ``source``: half its size (each side at least 1), in its format."""
    height, width = max(source.height // 2, 1), max(source.width // 2, 1)
    x0, x1, wx = _taps(width, source.width)
    y0, y1, wy = _taps(height, source.height)
    wx, wy = wx[None, :, None], wy[:, None, None]
    kinds = source.storage.kinds
    eight_bit = source.storage.bits <= 8
    if eight_bit:
        channels = [
            convert.unorm_to_unorm(source.codes[..., j], convert.kind_bits(k), 8)
            for j, k in enumerate(kinds)
        ]
        lerp = _lerp8
    else:
        channels = [convert.to_float(source.codes[..., j], k) for j, k in enumerate(kinds)]
        lerp = _lerp_float
    texels = np.stack(channels, axis=-1)
    rows0, rows1 = texels[y0], texels[y1]
    top = lerp(rows0[:, x0], rows0[:, x1], wx)
    bottom = lerp(rows1[:, x0], rows1[:, x1], wx)
    blended = lerp(top, bottom, wy)
    if eight_bit:
        truncated = source.storage.name in _TRUNCATED
        codes = [
            blended[..., j] >> (8 - convert.kind_bits(k))
            if truncated
            else convert.unorm_to_unorm(blended[..., j], 8, convert.kind_bits(k))
            for j, k in enumerate(kinds)
        ]
    else:
        codes = [convert.direct(blended[..., j], "f32", k) for j, k in enumerate(kinds)]
    return source._replace(codes=np.stack(codes, axis=-1).astype(np.int64))

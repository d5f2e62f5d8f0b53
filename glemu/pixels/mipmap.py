"""GL_GENERATE_MIPMAP (GL 1.4): the levels Mesa 22.3's state tracker makes from a base level
(``st_generate_mipmap``), as llvmpipe draws them: each level is a blit of the one before,
sampled bilinearly at its pixel centers.

A destination pixel i of n samples the source (of m texels) at ((i + 0.5) / n) * m - 0.5,
in 1/256 of a texel: the texel there and the next, clamped to the edge, with the 8-bit
weight of the fraction. llvmpipe's 8-bit sampler lerps each channel, x + ((y - x) w + 128)
>> 8, first along rows, then between them; storages of more than 8 bits are blended by
its float sampler, x + w (y - x) in float32 with the fraction itself as w (the 8-bit
weight differed in NPOT levels). The blit writes the blend as a render target of the
storage (``convert.render_target_codes``): a packed storage's fields are rounded into 4
bits, truncated into 5, 6 and 10, and shifted and multiplied into 3 and 2. Measured
against glGetTexImage of every level (squares, NPOT and one-texel-high sizes, 1D and 2D;
every 8-bit base format and every packed storage, 4-4-4-4, 4-4, 5-5-5-1, 5-6-5, 3-3-2,
10-10-10-2, and 16 bits: exact, but for a tie in NPOT 16-bit levels,
generated-mipmap-16-bit-npot-tie). A depth texture's levels are blended by the float sampler
and written as a depth buffer of the storage (``depth.written_codes``).
"""

from __future__ import annotations

import numpy as np

from . import convert, depth
from .teximage import StoredLevel


def _taps(size: int, source: int, eight_bit: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The first and second texel and the weight of the second that each of ``size``
    pixels samples along a side of ``source`` texels (``_taps_at`` their centers)."""
    centers = (np.arange(size, dtype=np.float32) + np.float32(0.5)) / np.float32(size)
    return _taps_at(centers, source, eight_bit)


def _taps_at(coords: np.ndarray, source: int, eight_bit: bool) -> tuple:
    """The first and second texel and the weight of the second that the sampler reads at
    each float32 coordinate in [0, 1] along a side of ``source`` texels: 8-bit (in 1/256)
    for the 8-bit sampler, else the float32 fraction of the float sampler."""
    if eight_bit:
        fixed = np.rint(coords * np.float32(source) * np.float32(256)).astype(np.int64) - 128
        first, weight = fixed >> 8, fixed & 255
    else:
        u = (coords * np.float32(source) - np.float32(0.5)).astype(np.float32)
        first = np.floor(u).astype(np.int64)
        weight = (u - np.floor(u)).astype(np.float32)
    return np.clip(first, 0, source - 1), np.clip(first + 1, 0, source - 1), weight


def _lerp8(x: np.ndarray, y: np.ndarray, weight: np.ndarray) -> np.ndarray:
    return x + (((y - x) * weight + 128) >> 8)


def _lerp_float(x: np.ndarray, y: np.ndarray, weight: np.ndarray) -> np.ndarray:
    return (x + weight * (y - x)).astype(np.float32)


def _depth_taps(size: int, source: int, eight_bit: bool) -> tuple:
    """``_taps`` along a 3D image's depth: util_blitter draws each of the ``size`` slices
    sampling the source at r = (z * (source / size) + 0.5 / size * source) / source (the
    step and the sum in float32, the offset in double)."""
    step = np.float32(source) / np.float32(size)
    offset = np.float32(0.5 / size * source)
    layers = (np.arange(size, dtype=np.float32) * step + offset).astype(np.float32)
    return _taps_at(layers / np.float32(source), source, eight_bit)


def next_level(source: StoredLevel) -> StoredLevel:
    """The level after ``source``: half its size (each side at least 1), in its format; a
    3D level's slices each the blend of the two source slices its r falls between (the
    3D sampler's last lerp)."""
    height, width = max(source.height // 2, 1), max(source.width // 2, 1)
    kinds = source.storage.kinds
    eight_bit = source.storage.bits <= 8
    x0, x1, wx = _taps(width, source.width, eight_bit)
    y0, y1, wy = _taps(height, source.height, eight_bit)
    wx, wy = wx[None, :, None], wy[:, None, None]
    if source.depth_bits:  # the depths as the float sampler reads them
        channels = [depth.sampled_floats(source.codes[..., 0], source.depth_bits)]
        lerp = _lerp_float
    elif eight_bit:
        channels = [
            convert.unorm_to_unorm(source.codes[..., j], convert.kind_bits(k), 8)
            for j, k in enumerate(kinds)
        ]
        lerp = _lerp8
    else:
        channels = [convert.to_float(source.codes[..., j], k) for j, k in enumerate(kinds)]
        lerp = _lerp_float
    texels = np.stack(channels, axis=-1)

    def bilinear(image: np.ndarray) -> np.ndarray:
        rows0, rows1 = image[y0], image[y1]
        top = lerp(rows0[:, x0], rows0[:, x1], wx)
        bottom = lerp(rows1[:, x0], rows1[:, x1], wx)
        return lerp(top, bottom, wy)

    if source.three_d:
        z0, z1, wz = _depth_taps(max(source.depth // 2, 1), source.depth, eight_bit)
        blended = np.stack(
            [
                lerp(bilinear(texels[a]), bilinear(texels[b]), w)
                for a, b, w in zip(z0, z1, wz, strict=True)
            ]
        )
    else:
        blended = bilinear(texels)
    if source.depth_bits:  # written as a depth buffer of the storage (X8 zero)
        codes = np.zeros((*blended.shape[:-1], len(kinds)), np.int64)
        codes[..., 0] = depth.written_codes(blended[..., 0], source.depth_bits)
    else:
        codes = convert.render_target_codes(blended, kinds)
    return source._replace(codes=codes)

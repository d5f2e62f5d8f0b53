"""Depth textures' texels (GL 1.4, ARB_depth_texture) as llvmpipe keeps them: the unorm
codes of Z16_UNORM, Z24X8_UNORM or Z32_UNORM, made from client data as Mesa's texstore makes
them (``_mesa_unpack_depth_span``), from the depth buffer as its blit copies them, read back
as glGetTexImage reads them (``util_format_*_unpack_z_float``, ``_mesa_pack_depth_span``)
and by the sampler as gallivm converts them (``lp_build_unsigned_norm_to_float``).

Every conversion was compared with Mesa 22.3 through glGetTexImage (tests/probes_depth.py).
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from . import convert

F32 = np.float32
_U32_MAX = 4294967295.0


def _c_uint(x: np.ndarray) -> np.ndarray:
    """(GLuint) of non-negative doubles or floats (truncation; NaN read as 0)."""
    return np.trunc(np.nan_to_num(np.asarray(x, np.float64), nan=0.0)).astype(np.int64)


def client_floats(values: np.ndarray, kind: int) -> tuple[np.ndarray, bool]:
    """Client depth values as ``_mesa_unpack_depth_span`` makes them float (its
    DEPTH_VALUES conversions), and whether it then clamps them to [0, 1] (the signed and
    float types)."""
    if kind == E.GL_FLOAT:
        return np.asarray(values, F32), True
    v = np.asarray(values, np.int64)
    if kind == E.GL_UNSIGNED_BYTE:  # _mesa_ubyte_to_float_color_tab: i / 255.0F
        return v.astype(F32) / F32(255), False
    if kind == E.GL_UNSIGNED_SHORT:
        return v.astype(F32) * (F32(1) / F32(65535)), False
    if kind == E.GL_UNSIGNED_INT:  # (GLfloat)(u * (1.0F / 4294967295.0)): in double
        return (v.astype(np.float64) * (1.0 / _U32_MAX)).astype(F32), False
    if kind == E.GL_INT:  # (2.0F * i + 1.0F) in float, then in double
        odd = F32(2) * v.astype(F32) + F32(1)
        return (odd.astype(np.float64) * (1.0 / 4294967294.0)).astype(F32), True
    top = F32(255) if kind == E.GL_BYTE else F32(65535)  # BYTE_TO_FLOATZ, SHORT_TO_FLOATZ
    odd = (F32(2) * v.astype(F32) + F32(1)) * (F32(1) / top)
    return np.where(v == 0, F32(0), odd).astype(F32), True


def stored_codes(
    values: np.ndarray,
    raw: np.ndarray,
    kind: int,
    bits: int,
    scale: float,
    bias: float,
    swapped: bool = False,
) -> np.ndarray:
    """The codes of a ``bits``-bit depth storage (16, 24 or 32) that client depth values of
    type ``kind`` store as, under GL_DEPTH_SCALE and GL_DEPTH_BIAS: copied where the type
    is the storage's (Mesa's memcpy: GL_UNSIGNED_SHORT into 16 bits, GL_UNSIGNED_INT into
    32), no scale or bias applies and the bytes are not ``swapped``; else
    ``_mesa_unpack_depth_span``: its integer shortcuts (GL_UNSIGNED_INT into 16 bits by a
    shift, GL_UNSIGNED_SHORT into 32 by replication; they read ``raw``, the values before
    GL_UNPACK_SWAP_BYTES, as Mesa's do), or through float: converted, scaled and biased,
    clamped, then times the storage's maximum (in float up to 24 bits, in double for 32),
    truncated."""
    identity = scale == 1.0 and bias == 0.0
    if identity:
        same = (kind, bits) in ((E.GL_UNSIGNED_SHORT, 16), (E.GL_UNSIGNED_INT, 32))
        if same and not swapped:
            return np.asarray(values, np.int64)
        if (kind, bits) == (E.GL_UNSIGNED_INT, 16):
            return np.asarray(raw, np.int64) >> 16
        if (kind, bits) == (E.GL_UNSIGNED_SHORT, 32):
            r = np.asarray(raw, np.int64)
            return r | (r << 16)
    depth, clamp = client_floats(values, kind)
    if not identity:
        with np.errstate(over="ignore", invalid="ignore"):
            depth = (depth * F32(scale) + F32(bias)).astype(F32)
        clamp = True
    if clamp:
        depth = np.where(depth < 0, F32(0), np.where(depth > 1, F32(1), depth)).astype(F32)
    if bits == 32:
        z = depth.astype(np.float64) * _U32_MAX
        return np.where(z >= _U32_MAX, 0xFFFFFFFF, _c_uint(z))
    with np.errstate(over="ignore", invalid="ignore"):
        return _c_uint(depth * F32((1 << bits) - 1))


def copied_codes(z24: np.ndarray, bits: int) -> np.ndarray:
    """Depth buffer values (24-bit codes) as glCopyTexImage stores them in a ``bits``-bit
    depth storage: llvmpipe's blit samples the buffer (code x float32(1 / (2^24 - 1)))
    and writes the float (``written_codes``). Measured over 161 codes into each (1 in 3 of
    them moves by one)."""
    return written_codes(np.asarray(z24, np.int64).astype(F32) * convert.unorm_scale(24), bits)


def written_codes(depth: np.ndarray, bits: int) -> np.ndarray:
    """Float depths in [0, 1] as llvmpipe writes them into a depth buffer of ``bits``
    (``lp_build_clamped_float_to_unsigned_norm``): 16 bits by the float magic of
    ``convert.clamped_float_to_unorm``, 24 by x (2^24 - 1) rounded to even, 32 by
    trunc(x 2^31) doubled, less its top bit (so that 1.0 gives 2^32 - 1)."""
    z = np.asarray(depth, F32)
    if bits == 16:
        return convert.clamped_float_to_unorm(z, 16)
    if bits == 24:
        return np.rint(z * F32(16777215)).astype(np.int64)
    r = np.trunc(z * F32(2.0**31)).astype(np.int64)
    return ((r << 1) - (r >> 31)) & 0xFFFFFFFF


def scaled_copied_codes(z24: np.ndarray, bits: int, scale: float, bias: float) -> np.ndarray:
    """Depth buffer values as glCopyTexImage stores them under GL_DEPTH_SCALE and
    GL_DEPTH_BIAS (Mesa's fallback_copy_texsubimage): widened to 32 bits by replication,
    z * scale + bias * (2^32 - 1) in double, clamped and truncated
    (``_mesa_scale_and_bias_depth_uint``), then the storage's top ``bits``."""
    z = np.asarray(z24, np.int64)
    wide = (z << 8) | (z >> 16)
    d = wide.astype(np.float64) * float(F32(scale)) + float(F32(bias)) * _U32_MAX
    return _c_uint(np.clip(d, 0.0, _U32_MAX)) >> (32 - bits)


def texel_floats(codes: np.ndarray, bits: int) -> np.ndarray:
    """Depth codes as floats in [0, 1] as ``util_format_z*_unpack_z_float`` gives them to
    glGetTexImage: 16 bits x float32(1 / 65535) in float, 24 and 32 bits in double."""
    codes = np.asarray(codes, np.int64)
    if bits == 16:
        return codes.astype(F32) * F32(1.0 / 65535)
    return (codes.astype(np.float64) * (1.0 / ((1 << bits) - 1))).astype(F32)


def sampled_codes(codes: np.ndarray, bits: int) -> np.ndarray:
    """What the sampler multiplies by ``sampled_scale`` to read a texel, as
    ``lp_build_unsigned_norm_to_float``: up to 24 bits the code itself; 32 bits its top
    23 bits (their float is exact)."""
    codes = np.asarray(codes, np.int64)
    return codes >> 9 if bits == 32 else codes


def sampled_floats(codes: np.ndarray, bits: int) -> np.ndarray:
    """Depth codes as the sampler reads them: ``sampled_codes`` x ``sampled_scale``."""
    return sampled_codes(codes, bits).astype(F32) * sampled_scale(bits)


def sampled_scale(bits: int) -> np.float32:
    """The sampler's factor for ``sampled_codes``: up to 24 bits float32(1 / (2^bits - 1));
    32 bits 2^-23 times float32(2^23 / (2^23 - 1)) (what lp_build_unsigned_norm_to_float
    multiplies the mantissa's value by)."""
    if bits <= 24:
        return convert.unorm_scale(bits)
    return F32(F32(2.0**23 / (2.0**23 - 1)) * F32(2.0**-23))


# What each client type's numpy type is, for the values ``client_values`` gives.
_CLIENT_DTYPES = {
    E.GL_UNSIGNED_BYTE: np.uint8,
    E.GL_BYTE: np.int8,
    E.GL_UNSIGNED_SHORT: np.uint16,
    E.GL_SHORT: np.int16,
    E.GL_UNSIGNED_INT: np.uint32,
    E.GL_INT: np.int32,
    E.GL_FLOAT: np.float32,
}


def client_values(depth: np.ndarray, kind: int) -> np.ndarray:
    """Float depths (scaled and biased already) as ``_mesa_pack_depth_span`` converts them
    to a client type: truncated (GL_UNSIGNED_INT and GL_INT in double, the others in
    float), GL_UNSIGNED_SHORT rounded to even, the signed ones by Mesa's old
    (2c + 1) / (2^b - 1) inverse."""
    depth = np.asarray(depth, F32)
    if kind == E.GL_FLOAT:
        return depth
    z = depth.astype(np.float64)
    converted = {
        E.GL_UNSIGNED_INT: lambda: _c_uint(z * _U32_MAX) & 0xFFFFFFFF,
        E.GL_UNSIGNED_BYTE: lambda: _c_uint(depth * F32(255.0)),
        E.GL_INT: lambda: _c_uint(z * 2147483647.0),
        E.GL_UNSIGNED_SHORT: lambda: np.rint(depth * F32(65535.0)).astype(np.int64),
        E.GL_SHORT: lambda: (_c_uint(depth * F32(65535.0)) - 1) // 2,
        E.GL_BYTE: lambda: (_c_uint(depth * F32(255.0)) - 1) // 2,
    }[kind]()
    return np.maximum(converted, 0).astype(_CLIENT_DTYPES[kind])  # C's (0 - 1) / 2 = 0

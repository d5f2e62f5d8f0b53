"""Mesa 22.3's pixel transfer operations (GL 2.1 section 3.6.5) on pixels in numpy arrays,
given the GL_PIXEL_MODE_BIT state (``PixelModeState``) and the pixel maps (``PixelMaps``).

Mesa applies them in two ways. On the CPU (``pixeltransfer.c``; glReadPixels, glTexImage):
scale and bias in float32 (a multiply, then an add), each component only when its own
scale or bias is not the identity, then MAP_COLOR with the full-precision map values at
``lroundeven(clamp(c) * (N - 1))``. In the fragment shader of glDrawPixels and glCopyPixels
(``nir_lower_drawpixels.c``, ``st_atom_pixeltransfer.c``): one fused multiply-add per
component, no clamp, and MAP_COLOR through a 256 x 256 RGBA8 texture, so the map values are
quantized to 8 bits and looked up at ``floor(min(floor(clamp(c) * 256), 255) * N / 256)``.
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.state import PixelMaps, PixelModeState
from . import convert

F32 = np.float32
RGBA_MAPS = (
    E.GL_PIXEL_MAP_R_TO_R,
    E.GL_PIXEL_MAP_G_TO_G,
    E.GL_PIXEL_MAP_B_TO_B,
    E.GL_PIXEL_MAP_A_TO_A,
)
INDEX_MAPS = (
    E.GL_PIXEL_MAP_I_TO_R,
    E.GL_PIXEL_MAP_I_TO_G,
    E.GL_PIXEL_MAP_I_TO_B,
    E.GL_PIXEL_MAP_I_TO_A,
)


def _lroundeven_index(x: np.ndarray) -> np.ndarray:
    """(int)_mesa_lroundevenf(x): to the nearest integer, halves to even; NaN (lrintf's
    LONG_MIN, whose low 32 bits are 0) gives 0."""
    return np.nan_to_num(np.rint(x), nan=0.0).astype(np.int64)


def rgba_transfer_cpu(
    mode: PixelModeState, maps: PixelMaps, rgba: np.ndarray, clamp: bool = False
) -> np.ndarray:
    """``_mesa_apply_rgba_transfer_ops`` on float32 (..., 4) colors: scale and bias, then
    MAP_COLOR, then with ``clamp`` (Mesa's IMAGE_CLAMP_BIT) each component to [0, 1]. A new
    float32 array; NaN passes Mesa's clamps."""
    out = np.array(rgba, F32)
    with np.errstate(over="ignore", invalid="ignore"):
        for c in range(4):
            scale, bias = F32(mode.scale[c]), F32(mode.bias[c])
            if scale != 1 or bias != 0:
                out[..., c] = out[..., c] * scale + bias
        if mode.map_color:
            for c, name in enumerate(RGBA_MAPS):
                table = maps.maps[name]
                index = _lroundeven_index(_clamp01(out[..., c]) * F32(len(table) - 1))
                out[..., c] = table[index]
    return _clamp01(out) if clamp else out


def _clamp01(x: np.ndarray) -> np.ndarray:
    """Mesa's CLAMP(x, 0, 1): NaN stays NaN."""
    return np.where(x < 0, F32(0), np.where(x > 1, F32(1), x)).astype(F32)


def fma32(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    """x * y + z rounded once to float32 (LLVM's fma, as llvmpipe runs NIR's ffma), from
    float32 operands: the product is exact in float64, the sum's float64 rounding error is
    known exactly (TwoSum), and it decides only where the float64 sum lies halfway between
    two float32 numbers, the one case where rounding twice differs from rounding once."""
    p = np.asarray(x, F32).astype(np.float64) * np.asarray(y, F32)
    b = np.asarray(z, F32).astype(np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        total = p + b
        virtual = total - p
        error = (p - (total - virtual)) + (b - virtual)  # p + b == total + error exactly
        rounded = total.astype(F32)
        other = np.nextafter(rounded, np.where(total > rounded, F32(np.inf), F32(-np.inf)))
        halfway = (rounded.astype(np.float64) + other) * 0.5 == total
        upward = np.maximum(rounded, other)
        downward = np.minimum(rounded, other)
        decided = np.where(error > 0, upward, downward)
    return np.where(halfway & (error != 0) & np.isfinite(error), decided, rounded).astype(F32)


def color_map_codes(maps: PixelMaps) -> np.ndarray:
    """The pixel-map texture's four 256-texel maps as (4, 256) uint8: map c's texel k holds
    ``map[k * N // 256]`` packed to 8 bits (``load_color_map_texture``: R and B along s, G
    and A along t of one 256 x 256 RGBA8 texture, so each lookup reads one of these)."""
    k = np.arange(256)
    codes = [convert.float_to_ubyte(maps.maps[n][k * len(maps.maps[n]) // 256]) for n in RGBA_MAPS]
    return np.stack(codes).astype(np.uint8)


def rgba_transfer_shader(mode: PixelModeState, maps: PixelMaps, rgba: np.ndarray) -> np.ndarray:
    """The transfer operations of glDrawPixels' and glCopyPixels' fragment shader on the
    float32 (rows, columns, 4) texels of the image: when any RGBA scale or bias is not the
    identity, fma(texel, scale, bias) for every component (no clamp); with MAP_COLOR, red
    and green looked up in the pixel-map texture (NEAREST, CLAMP_TO_EDGE: texel
    ``floor(c * 256)`` clamped to [0, 255]) as its 8-bit value k / 255 in float32. Blue and
    alpha are Mesa 22.3's: ``nir_lower_drawpixels``' second lookup, meant for the B and A
    maps at (b, a), names no texture, so it samples unit 0, the image itself (NEAREST,
    CLAMP_TO_EDGE), and takes that texel's red and green (measured; an enabled texture,
    which would take unit 0, is not modeled)."""
    image = np.asarray(rgba, F32)
    out = image.copy()
    if mode.rgba_scale_bias:
        out = fma32(out, np.array(mode.scale, F32), np.array(mode.bias, F32))
    if mode.map_color:
        codes = color_map_codes(maps)
        rows, columns = image.shape[:2]
        with np.errstate(invalid="ignore"):
            texel = np.clip(np.nan_to_num(np.floor(out * F32(256)), nan=0.0), 0, 255)
            column = np.clip(np.nan_to_num(np.floor(out[..., 2] * F32(columns))), 0, columns - 1)
            row = np.clip(np.nan_to_num(np.floor(out[..., 3] * F32(rows))), 0, rows - 1)
        texel = texel.astype(np.int64)
        unit_zero = image[row.astype(np.int64), column.astype(np.int64)]
        for c in range(2):
            out[..., c] = codes[c][texel[..., c]].astype(F32) / F32(255)
        out[..., 2], out[..., 3] = unit_zero[..., 0], unit_zero[..., 1]
    return out


def index_to_rgba(maps: PixelMaps, indices: np.ndarray) -> np.ndarray:
    """Color indices (unsigned ints, any shape) as glDrawPixels(GL_COLOR_INDEX) makes RGBA
    of them (``_mesa_unpack_color_index_to_rgba_ubyte`` with no shift or offset; measured:
    with any transfer operation on, Mesa 22.3.6 then applies ``rgba_transfer_cpu`` to these
    values / 255 and stores the result by ``convert.float_to_ubyte``): each
    I_TO_R/G/B/A map at ``index & (N - 1)``, clamped (the maps are already), converted by
    the release build's CLAMPED_FLOAT_TO_UBYTE (the low byte of the bits of
    f * (255 / 256) + 32768 in float32). (..., 4) uint8."""
    indices = np.asarray(indices).astype(np.int64) & 0xFFFFFFFF
    channels = []
    for name in INDEX_MAPS:
        table = maps.maps[name]
        value = _clamp01(table[indices & (len(table) - 1)])
        channels.append((value * F32(255.0 / 256.0) + F32(32768.0)).view(np.uint32) & 0xFF)
    return np.stack(channels, axis=-1).astype(np.uint8)


def _shift_and_offset(mode: PixelModeState, indices: np.ndarray) -> np.ndarray:
    """INDEX_SHIFT and INDEX_OFFSET on unsigned indices (``_mesa_shift_and_offset_ci``):
    (i << shift) + offset, or (i >> -shift) + offset, int64 kept to 32 bits. A shift by 32
    or more, undefined in C, is taken as x86's scalar shift, which masks the count (measured
    for color indices into textures: a shift of 33 is one of 1, -40 one of -8)."""
    wide = np.asarray(indices).astype(np.int64)
    shift = mode.index_shift
    wide = wide << (shift & 31) if shift > 0 else wide >> (-shift & 31)
    return (wide + mode.index_offset) & 0xFFFFFFFF


def texture_index_rgba(mode: PixelModeState, maps: PixelMaps, indices: np.ndarray) -> np.ndarray:
    """Color indices (``unpack.read_index_run``) as the RGBA8 texstore makes of them
    (``_mesa_unpack_color_index_to_rgba_ubyte``): INDEX_SHIFT and INDEX_OFFSET when either
    is not 0, then ``index_to_rgba``; the RGBA scale, bias and MAP_COLOR are skipped for
    index data. (..., 4) uint8."""
    if mode.index_shift or mode.index_offset:
        indices = _shift_and_offset(mode, indices)
    return index_to_rgba(maps, indices)


def _float_to_ubyte_cast(x: np.ndarray) -> np.ndarray:
    """C's (GLubyte) of a float on x86-64: truncated to int32 (cvttss2si: out of range or
    NaN gives INT_MIN), its low byte."""
    x = np.asarray(x, np.float64)
    inside = (x > -2147483649.0) & (x < 2147483648.0)
    whole = np.where(inside, np.trunc(np.where(inside, x, 0)), -2147483648.0)
    return (whole.astype(np.int64) & 0xFF).astype(np.uint8)


def stencil_transfer(mode: PixelModeState, maps: PixelMaps, stencil: np.ndarray) -> np.ndarray:
    """``_mesa_apply_stencil_transfer_ops`` on uint8 stencil values (glReadPixels of
    GL_STENCIL_INDEX): INDEX_SHIFT and INDEX_OFFSET on the byte, wrapping, then with
    MAP_STENCIL the S_TO_S map at ``s & (N - 1)``, cast to a byte."""
    out = np.asarray(stencil, np.uint8)
    if mode.index_shift or mode.index_offset:
        out = (_shift_and_offset(mode, out) & 0xFF).astype(np.uint8)
    if mode.map_stencil:
        out = map_stencil(maps, out)
    return out


def map_stencil(maps: PixelMaps, stencil: np.ndarray) -> np.ndarray:
    """Stencil values through the S_TO_S map: ``(GLubyte) map[s & (N - 1)]``."""
    table = maps.maps[E.GL_PIXEL_MAP_S_TO_S]
    return _float_to_ubyte_cast(table[np.asarray(stencil).astype(np.int64) & (len(table) - 1)])


def depth_scale_bias(mode: PixelModeState, depth: np.ndarray) -> np.ndarray:
    """``_mesa_scale_and_bias_depth`` when DEPTH_SCALE or DEPTH_BIAS is not the identity:
    z * scale + bias in float32, clamped to [0, 1]; else the depths as they are."""
    depth = np.asarray(depth, F32)
    scale, bias = F32(mode.depth_scale), F32(mode.depth_bias)
    if scale == 1 and bias == 0:
        return depth
    with np.errstate(over="ignore", invalid="ignore"):
        return _clamp01(depth * scale + bias)

"""The texture sampler, as Mesa 22.3's llvmpipe samples (gallivm's ``lp_bld_sample*.c``).

Inputs, packed in Python by ``pack_levels`` and ``pack_sampler``:

* ``texels``: np.uint64, every level one after another, row-major, row 0 the image's first
  row (t = 0), a 3D level's slices one after another (slice 0 at r = 0), each word a
  texel's channels expanded by base format, channel c (R, G, B, A) in bits 16c ..
  16c + 15: for the AoS path 8-bit values (the fields its lerps compute in,
  ``_lerp8``), for the SoA path the storage's codes, which it reads times the sampler's
  channel scales (``S_SCALES``).
* ``levels``: np.int64 (MAX_LEVELS, 4): each level's offset into ``texels``, width,
  height (1 for 1D) and depth (1 but for 3D); width 0 where a level is absent.
* ``sampler``: np.float32 (SAMPLER_WIDTH,), the slots S_* below.

The model (MESA_NOTES_TIER2 sections 1-4, and what the tests measured):

* Coordinates: perspective-correct s, t (, r), q at the pixel center, projected as
  s * (1 / q).
* One LOD per 2x2 quad of the buffer as stored (columns 2i, 2i+1, rows 2k, 2k+1 counted
  down), from its pixel (2i, 2k) and the differences to its right and lower neighbours,
  in texels of the base level: rho^2 = max(dsx^2 + dtx^2, dsy^2 + dty^2) (1D: rho =
  max(|dsx|, |dsy|) w; 3D: (dsx^2 + dtx^2) + drx^2 and the same along y). Without bias
  or LOD clamps, nearest levels come from the float exponent of rho^2 (round half up of
  log2 rho), and a quad is minified where rho^2 > 1;
  otherwise lod = 0.5 fast_log2(rho^2) + bias, clamped to the LOD range, minified where
  lod > 0, its level rounded to even (nearest) or floored with the fraction (linear).
* Filtering: REPEAT and CLAMP_TO_EDGE (on every axis used) take llvmpipe's AoS path, 8-bit
  fixed point with weights in 1/256; GL_CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT its SoA
  path, in float32 with the border color where a texel falls outside the image.
* A magnified quad samples the base level with the magnification filter.
* 3D textures: each level's two slices about r filtered as a 2D image, then blended by
  r's weight (the third lerp), on either path; their rows are rows of their own
  (``_make_row``'s ``three_d``), so the 1D and 2D rows have no code for r.
"""

from __future__ import annotations

import math
from collections import namedtuple
from typing import Any

import numba as nb
import numpy as np

from ..core import enums as E
from ..fragment import stages
from ..fragment.stages import PLANE_INVERSE_W
from ..jit import intrinsics
from ..jit.inlining import inlined_by_llvm
from ..jit.intrinsics import bits32_of, float32_of, fma32
from ..jit.kernel_cache import compile_variant, sources_stamp

# The code the sampler's compiled functions take from other modules than this one.
_STAMP = sources_stamp(stages, intrinsics)


def _cached(function: Any, name: str, allocates: bool = False, inlined: bool = True) -> Any:
    """``function`` compiled once into Numba's cache with the helpers it calls, named after
    the sources they take code from besides this file, which Numba does not check
    (jit.kernel_cache.sources_stamp): a change there compiles it again. Unless it
    ``allocates``, without Numba's reference counting, which counts each array argument of
    each call (a row's) with atomic adds. Unless not ``inlined``, its callers inline it
    (``jit.inlining``): a call passes each array as its fields."""
    function.__qualname__ = f"{name}__{_STAMP}"
    compiled = compile_variant(function, error_model="numpy", _nrt=allocates)
    return inlined_by_llvm(compiled) if inlined else compiled


def _linked(function: Any) -> Any:
    """A helper of the rows ``_cached`` on its own, which LLVM inlines into its callers:
    Numba's ``inline="always"`` types a callee's code again at each call site, and the
    helpers it inlines in turn, so the rows' nested calls took minutes to compile."""
    return _cached(function, function.__name__)


# llvmpipe's GL_MAX_TEXTURE_SIZE is 16384: levels 0 .. 14.
MAX_LEVELS = 15

# Wrap modes.
WRAP_REPEAT, WRAP_CLAMP, WRAP_CLAMP_TO_EDGE = 0, 1, 2
WRAP_CLAMP_TO_BORDER, WRAP_MIRRORED_REPEAT = 3, 4
# Image filters, and the mipmap filter of a minification filter.
FILTER_NEAREST, FILTER_LINEAR = 0, 1
MIP_NONE, MIP_NEAREST, MIP_LINEAR = 0, 1, 2
# How a quad's LOD is found (lp_build_lod_selector's paths).
LOD_NONE = 0  # one filter and no mipmaps: no LOD at all
LOD_FAST = 1  # no bias and no LOD clamp: nearest levels straight from rho's exponent
LOD_GENERAL = 2  # 0.5 fast_log2(rho^2) + bias, clamped
LOD_FIXED = 3  # MIN_LOD == MAX_LOD: that LOD everywhere

# The sampler's slots.
S_DIMS, S_WRAP_S, S_WRAP_T, S_MAG_FILTER, S_MIN_FILTER, S_MIP_FILTER = 0, 1, 2, 3, 4, 5
S_BORDER = 6  # 4 slots, RGBA in [0, 1]
S_MIN_LOD, S_MAX_LOD, S_LOD_BIAS = 10, 11, 12
S_BASE_LEVEL, S_LAST_LEVEL = 13, 14  # the base level and the effective max level
S_LOD_MODE, S_APPLY_MIN_LOD, S_APPLY_MAX_LOD, S_FLOAT_PATH = 15, 16, 17, 18
S_SCALES = 19  # 4 slots: what the SoA path multiplies each channel's code by
S_WRAP_R = 23
S_CUBE = 24  # a cube map: its faces are the levels' six slices
S_DEPTH_MODE = 25  # a depth texture's GL_DEPTH_TEXTURE_MODE (DEPTH_*), else DEPTH_NONE
S_COMPARE = 26  # its GL_TEXTURE_COMPARE_FUNC less GL_NEVER when it compares, else COMPARE_NONE
SAMPLER_WIDTH = 27
# The rows' kinds of texture: 1D and 2D, 3D, cube maps, 1D and 2D depth textures.
ROWS_2D, ROWS_3D, ROWS_CUBE, ROWS_DEPTH = 0, 1, 2, 3
# What a depth texture's value v is as RGBA: (v, v, v, 1), (v, v, v, v), (0, 0, 0, v).
DEPTH_NONE, DEPTH_LUMINANCE, DEPTH_INTENSITY, DEPTH_ALPHA = -1, 0, 1, 2
_DEPTH_MODES = {E.GL_LUMINANCE: DEPTH_LUMINANCE, E.GL_INTENSITY: DEPTH_INTENSITY}
_DEPTH_MODES[E.GL_ALPHA] = DEPTH_ALPHA
COMPARE_NONE = -1
_INV_255 = np.float32(1.0 / 255.0)
# A channel of 8 bits as the SoA path reads it: code x (1 / 255) in float32.
UNORM8_SCALES = (_INV_255,) * 4

_WRAP_CODES = {
    E.GL_REPEAT: WRAP_REPEAT,
    E.GL_CLAMP: WRAP_CLAMP,
    E.GL_CLAMP_TO_EDGE: WRAP_CLAMP_TO_EDGE,
    E.GL_CLAMP_TO_BORDER: WRAP_CLAMP_TO_BORDER,
    E.GL_MIRRORED_REPEAT: WRAP_MIRRORED_REPEAT,
}
# A minification filter: its image filter and its mipmap filter.
_MIN_FILTERS = {
    E.GL_NEAREST: (FILTER_NEAREST, MIP_NONE),
    E.GL_LINEAR: (FILTER_LINEAR, MIP_NONE),
    E.GL_NEAREST_MIPMAP_NEAREST: (FILTER_NEAREST, MIP_NEAREST),
    E.GL_LINEAR_MIPMAP_NEAREST: (FILTER_LINEAR, MIP_NEAREST),
    E.GL_NEAREST_MIPMAP_LINEAR: (FILTER_NEAREST, MIP_LINEAR),
    E.GL_LINEAR_MIPMAP_LINEAR: (FILTER_LINEAR, MIP_LINEAR),
}
_MAG_FILTERS = {E.GL_NEAREST: FILTER_NEAREST, E.GL_LINEAR: FILTER_LINEAR}
# gallium's PIPE_MAX_TEXTURE_LEVELS: a MAX_LOD below 15 - 1 clamps the LOD.
_PIPE_MAX_TEXTURE_LEVELS = 16


def quantized_bias(texture_bias: float, env_bias: float) -> float:
    """The LOD bias Mesa's state tracker gives llvmpipe (st_convert_sampler): the texture's
    and the environment's summed, clamped to [-16, 16], rounded to 1/256 (half away from 0)."""
    bias = min(max(float(np.float32(texture_bias) + np.float32(env_bias)), -16.0), 16.0)
    scaled = float(np.float32(bias * 256.0))
    return math.copysign(math.floor(abs(scaled) + 0.5), scaled) / 256.0


def pack_sampler(
    dims: int,
    wrap_s: int,
    wrap_t: int,
    min_filter: int,
    mag_filter: int,
    border_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
    min_lod: float = -1000.0,
    max_lod: float = 1000.0,
    texture_lod_bias: float = 0.0,
    env_lod_bias: float = 0.0,
    base_level: int = 0,
    last_level: int = 0,
    base_format: int = E.GL_RGBA,
    fits_8_bits: bool = True,
    scales: tuple = UNORM8_SCALES,
    wrap_r: int = E.GL_REPEAT,
    cube: bool = False,
    depth_mode: int | None = None,
    compare_func: int | None = None,
) -> np.ndarray:
    """The sampler array from GL's values: ``dims`` 1, 2 or 3, the wrap and filter enums, the
    border color as glTexParameter gave it, GL_TEXTURE_MIN_LOD / MAX_LOD, the texture's
    and the environment's GL_TEXTURE_LOD_BIAS, GL_TEXTURE_BASE_LEVEL, the effective max
    level (``effective_max_level``) and the texture's base format, by which the border
    color is expanded as the texels are (``expand_base_format``; measured); whether every
    channel of the storage has 8 bits or fewer, the SoA path's channel scales, (3D) the
    wrap along r, and whether it samples a cube map (``dims`` 2: its faces' images); a
    depth texture's GL_DEPTH_TEXTURE_MODE and, when it compares (GL_TEXTURE_COMPARE_MODE
    GL_COMPARE_R_TO_TEXTURE), its GL_TEXTURE_COMPARE_FUNC (its border color's red is the
    border's depth)."""
    image, mip = _MIN_FILTERS[min_filter]
    mag = _MAG_FILTERS[mag_filter]
    wraps = tuple(
        _WRAP_CODES[wrap] if axis < dims else WRAP_REPEAT
        for axis, wrap in enumerate((wrap_s, wrap_t, wrap_r))
    )
    if cube:  # llvmpipe clamps a cube map's faces to their edges, whatever the wraps
        wraps = (WRAP_CLAMP_TO_EDGE, WRAP_CLAMP_TO_EDGE, WRAP_REPEAT)
    if last_level <= 0:
        mip = MIP_NONE  # llvmpipe's level_zero_only: a view of level 0 alone has no mipmaps
    bias = quantized_bias(texture_lod_bias, env_lod_bias)
    # st_convert_sampler: MIN_LOD at least 0. A MAX_LOD below it is not swapped: the clamp
    # to MAX_LOD comes first, so MIN_LOD wins (measured).
    low, high = max(float(np.float32(min_lod)), 0.0), float(np.float32(max_lod))
    # lp_sampler_static_sampler_state and lp_build_lod_selector choose the LOD's path.
    apply_min = apply_max = False
    if mip == MIP_NONE and image == mag:
        mode = LOD_NONE
    elif low == high:
        mode = LOD_FIXED
    else:
        apply_min = low > 0.0
        apply_max = high < _PIPE_MAX_TEXTURE_LEVELS - 1
        general = bias != 0.0 or apply_min or apply_max or mip == MIP_LINEAR
        mode = LOD_GENERAL if general else LOD_FAST
    out = np.zeros(SAMPLER_WIDTH, np.float32)
    out[S_DIMS] = dims
    out[S_WRAP_S], out[S_WRAP_T], out[S_WRAP_R] = wraps
    out[S_MAG_FILTER], out[S_MIN_FILTER], out[S_MIP_FILTER] = mag, image, mip
    border = np.clip(np.asarray(border_color, np.float32), 0.0, 1.0)
    if depth_mode is not None:
        base_format = E.GL_LUMINANCE  # (the border's first slot holds its depth: red)
    out[S_BORDER : S_BORDER + 4] = expand_base_format(border, base_format)
    out[S_MIN_LOD], out[S_MAX_LOD], out[S_LOD_BIAS] = low, high, bias
    base_level = min(max(base_level, 0), MAX_LEVELS - 1)
    out[S_BASE_LEVEL], out[S_LAST_LEVEL] = (
        base_level,
        min(max(last_level, base_level), MAX_LEVELS - 1),
    )
    out[S_LOD_MODE], out[S_APPLY_MIN_LOD], out[S_APPLY_MAX_LOD] = mode, apply_min, apply_max
    # The AoS path takes REPEAT and CLAMP_TO_EDGE only (lp_is_simple_wrap_mode), of a
    # storage whose channels fit 8-bit unorm ones (util_format_fits_8unorm).
    simple = (WRAP_REPEAT, WRAP_CLAMP_TO_EDGE)
    out[S_FLOAT_PATH] = not (all(wrap in simple for wrap in wraps) and fits_8_bits)
    if cube and mip != MIP_NONE and image != mag:  # (a LOD per pixel: AoS takes one filter)
        out[S_FLOAT_PATH] = True
    out[S_SCALES : S_SCALES + 4] = scales
    out[S_CUBE] = cube
    out[S_DEPTH_MODE] = DEPTH_NONE if depth_mode is None else _DEPTH_MODES[depth_mode]
    out[S_COMPARE] = COMPARE_NONE if compare_func is None else compare_func - E.GL_NEVER
    return out


def expand_base_format(rgba: np.ndarray, base_format: int) -> np.ndarray:
    """RGBA values (last axis 4: uint8, or float in [0, 1]) as a texture of ``base_format``
    keeps them, the texels' layout: GL_LUMINANCE (R, R, R, 1), GL_ALPHA (0, 0, 0, A),
    GL_INTENSITY (R, R, R, R), GL_LUMINANCE_ALPHA (R, R, R, A), GL_RGB (R, G, B, 1),
    GL_RGBA unchanged (L and I take R, as Mesa stores them from RGBA data)."""
    rgba = np.asarray(rgba)
    one = 255 if rgba.dtype == np.uint8 else 1.0
    r, g, b, a = (rgba[..., c] for c in range(4))
    full, none = np.full_like(r, one), np.zeros_like(r)
    channels = {
        E.GL_LUMINANCE: (r, r, r, full),
        E.GL_ALPHA: (none, none, none, a),
        E.GL_INTENSITY: (r, r, r, r),
        E.GL_LUMINANCE_ALPHA: (r, r, r, a),
        E.GL_RGB: (r, g, b, full),
        E.GL_RGBA: (r, g, b, a),
    }[base_format]
    return np.stack(channels, axis=-1)


def effective_max_level(
    base_level: int, max_level: int, width: int, height: int, depth: int = 1
) -> int:
    """The last level a complete texture samples: GL_TEXTURE_MAX_LEVEL, or the base level
    plus log2 of the base image's largest side, whichever is lower."""
    return min(max_level, base_level + int(max(width, height, depth, 1)).bit_length() - 1)


def pack_levels(images: list[np.ndarray | None]) -> tuple[np.ndarray, np.ndarray]:
    """``texels`` and ``levels`` from each level's image (None where absent): (d, h, w, 4),
    (h, w, 4) or (w, 4) RGBA integers below 2^16 (bytes for the AoS path), row 0 first."""
    levels = np.zeros((MAX_LEVELS, 4), np.int64)
    parts, offset = [], 0
    for level, image in enumerate(images):
        if image is None:
            continue
        rgba = np.asarray(image)
        rgba = rgba.reshape((1,) * (4 - rgba.ndim) + rgba.shape)
        depth, height, width = rgba.shape[:3]
        words = np.zeros((depth, height, width), np.uint64)
        for c in range(4):
            words |= rgba[..., c].astype(np.uint64) << np.uint64(16 * c)
        parts.append(words.ravel())
        levels[level] = (offset, width, height, depth)
        offset += width * height * depth
    texels = np.concatenate(parts) if parts else np.zeros(0, np.uint64)
    return texels, levels


# -- the state read once per row --------------------------------------------------------

# The sampler's slots and the base level's size as a row reads them once, in locals: a
# store to the output (float32, as the sampler array) could otherwise alias every slot,
# and the compiled code would read them again after each.
State = namedtuple(
    "State",
    "two_d wrap_s wrap_t mag_filter min_filter mip_filter border min_lod max_lod lod_bias "
    "base last lod_mode apply_min_lod apply_max_lod float_path pot_s pot_t width height "
    "border_read scales three_d wrap_r pot_r depth cube depth_mode compare",
)


@nb.njit(cache=True, inline="always")
def _power_of_two(n: np.int64) -> bool:
    return n > 0 and (n & (n - 1)) == 0


@nb.njit(cache=True, inline="always")
def _uses_border(wrap: np.int64, linear_anywhere: bool) -> bool:
    """lp_sampler_wrap_mode_uses_border_color."""
    return wrap == WRAP_CLAMP_TO_BORDER or (wrap == WRAP_CLAMP and linear_anywhere)


@nb.njit(error_model="numpy")
def read_state(sampler: np.ndarray, levels: np.ndarray) -> State:
    """The sampler's slots, typed, and what follows from them and the base level
    (``two_d``: a t axis, of 2D and 3D textures)."""
    two_d, three_d = sampler[S_DIMS] >= 2, sampler[S_DIMS] == 3
    wrap_s, wrap_t = np.int64(sampler[S_WRAP_S]), np.int64(sampler[S_WRAP_T])
    wrap_r = np.int64(sampler[S_WRAP_R])
    mag, image = np.int64(sampler[S_MAG_FILTER]), np.int64(sampler[S_MIN_FILTER])
    base = np.int64(sampler[S_BASE_LEVEL])
    linear_anywhere = mag == FILTER_LINEAR or image == FILTER_LINEAR
    border = (
        sampler[S_BORDER],
        sampler[S_BORDER + 1],
        sampler[S_BORDER + 2],
        sampler[S_BORDER + 3],
    )
    return State(
        two_d,
        wrap_s,
        wrap_t,
        mag,
        image,
        np.int64(sampler[S_MIP_FILTER]),
        border,
        sampler[S_MIN_LOD],
        sampler[S_MAX_LOD],
        sampler[S_LOD_BIAS],
        base,
        np.int64(sampler[S_LAST_LEVEL]),
        np.int64(sampler[S_LOD_MODE]),
        sampler[S_APPLY_MIN_LOD] != 0,
        sampler[S_APPLY_MAX_LOD] != 0,
        sampler[S_FLOAT_PATH] != 0,
        # The repeat wrap's power-of-two form follows the base image's size (gallium's
        # width0), whatever the level sampled.
        _power_of_two(levels[base, 1]),
        _power_of_two(levels[base, 2]),
        np.float32(levels[base, 1]),
        np.float32(levels[base, 2]),
        _uses_border(wrap_s, linear_anywhere)
        or (two_d and _uses_border(wrap_t, linear_anywhere))
        or (three_d and _uses_border(wrap_r, linear_anywhere)),
        (
            sampler[S_SCALES],
            sampler[S_SCALES + 1],
            sampler[S_SCALES + 2],
            sampler[S_SCALES + 3],
        ),
        three_d,
        wrap_r,
        _power_of_two(levels[base, 3]),
        np.float32(levels[base, 3]),
        sampler[S_CUBE] != 0,
        np.int64(sampler[S_DEPTH_MODE]),
        np.int64(sampler[S_COMPARE]),
    )


@nb.njit(cache=True, inline="always")
def read_planes(planes: np.ndarray, t: int, first: int) -> tuple:
    """The terms (a0, dadx, dady) of primitive t's 1/w, s, t, q and r planes."""
    at = (PLANE_INVERSE_W, first, first + 1, first + 3, first + 2)
    return (
        (planes[t, at[0], 0], planes[t, at[0], 1], planes[t, at[0], 2]),
        (planes[t, at[1], 0], planes[t, at[1], 1], planes[t, at[1], 2]),
        (planes[t, at[2], 0], planes[t, at[2], 1], planes[t, at[2], 2]),
        (planes[t, at[3], 0], planes[t, at[3], 1], planes[t, at[3], 2]),
        (planes[t, at[4], 0], planes[t, at[4], 1], planes[t, at[4], 2]),
    )


# -- coordinates and LOD ------------------------------------------------------------------


@nb.njit(cache=True, inline="always")
def _plane_at(terms: tuple, fx: np.float32, fy: np.float32) -> np.float32:
    """A plane at a pixel center as stages.evaluate computes it: fma(dady, y, fma(dadx,
    x, a0))."""
    return fma32(terms[2], fy, fma32(terms[1], fx, terms[0]))


@nb.njit(cache=True, inline="always")
def coordinates(terms: tuple, fx: np.float32, fy: np.float32) -> tuple:
    """(s / q, t / q) at a pixel center (``terms``: ``read_planes``): each perspective-
    correct (the plane times 1 / (1/w)), then projected as the fixed-function shader does,
    by the reciprocal of q."""
    w = np.float32(1.0) / _plane_at(terms[0], fx, fy)
    s = _plane_at(terms[1], fx, fy) * w
    tc = _plane_at(terms[2], fx, fy) * w
    q = _plane_at(terms[3], fx, fy) * w
    rq = np.float32(1.0) / q
    return s * rq, tc * rq


@nb.njit(cache=True, inline="always")
def r_coordinate(terms: tuple, fx: np.float32, fy: np.float32) -> np.float32:
    """r / q at a pixel center, as ``coordinates`` projects s and t."""
    w = np.float32(1.0) / _plane_at(terms[0], fx, fy)
    q = _plane_at(terms[3], fx, fy) * w
    return (_plane_at(terms[4], fx, fy) * w) * (np.float32(1.0) / q)


@nb.njit(cache=True, inline="always")
def q_reference(terms: tuple, fx: np.float32, fy: np.float32) -> np.float32:
    """q / q at a pixel center, projected as ``coordinates`` projects s and t: a depth cube
    map's reference (about 1)."""
    w = np.float32(1.0) / _plane_at(terms[0], fx, fy)
    q = _plane_at(terms[3], fx, fy) * w
    return q * (np.float32(1.0) / q)


@nb.njit(cache=True, inline="always")
def _exponent(x: np.float32, bias: int) -> np.int32:
    """lp_build_extract_exponent: the float's biased exponent field less 127, plus ``bias``."""
    return np.int32(((bits32_of(x) >> 23) & 0xFF) - 127 + bias)


@nb.njit(cache=True, inline="always")
def fast_log2(x: np.float32) -> np.float32:
    """lp_build_fast_log2: exponent + mantissa - 1, linear between powers of two."""
    mantissa = float32_of(np.int32((bits32_of(x) & 0x007FFFFF) | 0x3F800000))
    return np.float32(mantissa - np.float32(1.0)) + np.float32(_exponent(x, 0))


@_linked
def quad_lod(
    s0: np.float32,
    t0: np.float32,
    s1: np.float32,
    t1: np.float32,
    s2: np.float32,
    t2: np.float32,
    st: State,
) -> tuple:
    """The quad's (level0, level1, fraction, minified) from its reference pixel's
    coordinates (s0, t0), its right neighbour's and its lower neighbour's."""
    if st.two_d:  # rho squared, without the max-abs approximation
        dsx, dsy = (s1 - s0) * st.width, (s2 - s0) * st.width
        dtx, dty = (t1 - t0) * st.height, (t2 - t0) * st.height
        rho = max(dsx * dsx + dtx * dtx, dsy * dsy + dty * dty)
    else:
        rho = max(abs(s1 - s0), abs(s2 - s0)) * st.width
    return _lod_of_rho(rho, st)


@_linked
def quad_lod_3d(pixels: tuple, st: State) -> tuple:
    """``quad_lod`` of a 3D texture, from ``pixels`` (s0, t0, r0, s1, .. r2: the reference
    pixel's, its right and its lower neighbour's coordinates): rho squared sums r's term
    after s's and t's."""
    s0, t0, r0, s1, t1, r1, s2, t2, r2 = pixels
    dsx, dsy = (s1 - s0) * st.width, (s2 - s0) * st.width
    dtx, dty = (t1 - t0) * st.height, (t2 - t0) * st.height
    drx, dry = (r1 - r0) * st.depth, (r2 - r0) * st.depth
    rho = max((dsx * dsx + dtx * dtx) + drx * drx, (dsy * dsy + dty * dty) + dry * dry)
    return _lod_of_rho(rho, st)


@nb.njit(cache=True, inline="always")
def _negative(x: np.float32) -> bool:
    """The sign bit (llvmpipe's cube lookup mirrors by it: -0.0 is negative)."""
    return bits32_of(x) < 0


@nb.njit(cache=True, inline="always")
def _major(s, t, r, on_s: bool, on_r: bool):
    """lp_build_select3: r's value where r is the major axis, else s's or t's."""
    return r if on_r else (s if on_s else t)


@nb.njit(cache=True, inline="always")
def _face_axes(s: np.float32, t: np.float32, r: np.float32) -> tuple:
    """lp_build_cube_lookup's face selection: whether s is larger than t, whether r is at
    least the larger (z over y over x on ties), the major coordinate and its sign."""
    on_s = abs(s) > abs(t)
    on_r = abs(r) >= max(abs(s), abs(t))
    ma = _major(s, t, r, on_s, on_r)
    return on_s, on_r, ma, _negative(ma)


@nb.njit(cache=True, inline="always")
def _minor(s, t, r, on_s: bool, on_r: bool, negative: bool) -> tuple:
    """The face's (sc, tc) of a vector (or of its derivatives): x faces (-+r, -t), y faces
    (s, +-r), z faces (+-s, -t), the signs mirrored by the major axis' sign."""
    flip = np.float32(-1.0) if negative else np.float32(1.0)
    sc = _major(-r * flip, s, s * flip, on_s, on_r)
    tc = _major(-t, r * flip, -t, on_s, on_r)
    return sc, tc


@_linked
def cube_face(s: np.float32, t: np.float32, r: np.float32, derivs: bool) -> tuple:
    """(s, t) on the face and the face (0 +X, 1 -X, .. 5 -Z) a direction samples:
    sc * (0.5 / |ma|) + 0.5; llvmpipe's path with derivatives takes |0.5 * (1 / ma)|,
    infinite where ma is 0, the other 0."""
    on_s, on_r, ma, negative = _face_axes(s, t, r)
    sc, tc = _minor(s, t, r, on_s, on_r, negative)
    if derivs:
        half = abs(np.float32(0.5) * (np.float32(1.0) / ma))
    else:
        half = np.float32(0.5) / abs(ma) if abs(ma) > np.float32(0.0) else np.float32(0.0)
    axis = 2 if on_r else (0 if on_s else 1)
    face = 2 * axis + (1 if negative else 0)
    return sc * half + np.float32(0.5), tc * half + np.float32(0.5), np.float32(face)


@_linked
def quad_lod_cube(pixels: tuple, st: State) -> tuple:
    """``quad_lod`` of a cube map, from ``pixels`` as ``quad_lod_3d`` takes them:
    ``cube_lod`` of the reference pixel, its differences to its right and lower
    neighbours."""
    s0, t0, r0, s1, t1, r1, s2, t2, r2 = pixels
    return cube_lod(s0, t0, r0, (s1 - s0, t1 - t0, r1 - r0), (s2 - s0, t2 - t0, r2 - r0), st)


@_linked
def cube_lod(s0, t0, r0, along_x: tuple, along_y: tuple, st: State) -> tuple:
    """A cube map pixel's LOD (lp_build_cube_lookup's derivatives): the direction's
    derivatives along x and y taken onto its face, ds = 0.5 (dsc - sc dma / ma) / ma, rho
    squared of them in texels of the base level (infinite or NaN: 0)."""
    on_s, on_r, ma, negative = _face_axes(s0, t0, r0)
    sc, tc = _minor(s0, t0, r0, on_s, on_r, negative)
    inverse = np.float32(1.0) / ma
    half = np.float32(0.5) * inverse
    rho = np.float32(0.0)
    for k in range(2):  # along x, then y
        ds, dt, dr = along_x if k == 0 else along_y
        dsc, dtc = _minor(ds, dt, dr, on_s, on_r, negative)
        over = _major(ds, dt, dr, on_s, on_r) * inverse
        face_ds = (dsc - over * sc) * half * st.width
        face_dt = (dtc - over * tc) * half * st.height
        squared = face_ds * face_ds + face_dt * face_dt
        rho = squared if k == 0 else (rho if rho > squared else squared)  # (maxps)
    if rho != rho or abs(rho) == np.float32(np.inf):
        rho = np.float32(0.0)
    return _lod_of_rho(rho, st)


@nb.njit(cache=True, inline="always")
def _lod_of_rho(rho: np.float32, st: State) -> tuple:
    """The quad's (level0, level1, fraction, minified) from its rho (squared but in 1D)."""
    base, last, mode, mip = st.base, st.last, st.lod_mode, st.mip_filter
    if mode == LOD_NONE:
        return base, base, np.float32(0.0), True
    if mode == LOD_FAST:
        if st.two_d:  # round(log2 sqrt(x)) = (exponent(x) + 1) >> 1
            ipart = np.int64(_exponent(rho, 1) >> 1)
        else:  # round(log2 x) = exponent(x sqrt 2)
            ipart = np.int64(_exponent(rho * np.float32(math.sqrt(2.0)), 0))
        minified = rho > np.float32(1.0)
        level = base if mip == MIP_NONE else min(max(ipart + base, base), last)
        return level, level, np.float32(0.0), minified
    if mode == LOD_FIXED:
        lod = st.min_lod
    else:
        if not st.two_d:
            rho = rho * rho
        lod = fast_log2(rho) * np.float32(0.5)
        lod = lod + st.lod_bias
        if st.apply_max_lod:
            lod = min(lod, st.max_lod)
        if st.apply_min_lod:
            lod = max(lod, st.min_lod)
    if lod != lod:  # NaN: llvmpipe's integer level is INT_MIN, clamped to the base
        return base, base, np.float32(0.0), False
    minified = lod > np.float32(0.0)
    if mip == MIP_LINEAR:
        floor = np.floor(lod)
        fraction = lod - floor
        level0 = np.int64(floor) + base
        if level0 < base:
            return base, base, np.float32(0.0), minified
        if level0 >= last:
            return last, last, np.float32(0.0), minified
        return level0, level0 + 1, fraction, minified
    level = base
    if mip != MIP_NONE:
        level = min(max(np.int64(np.rint(lod)) + base, base), last)
    return level, level, np.float32(0.0), minified


# -- the AoS path: 8-bit fixed point ------------------------------------------------------


@nb.njit(cache=True, inline="always")
def _fract(x: np.float32) -> np.float32:
    return x - np.floor(x)


@nb.njit(cache=True, inline="always")
def _to_int(x: np.float32) -> np.int64:
    """A float already rounded, as an integer kept in range: x86 gives INT_MIN for NaN
    and for what does not fit, and coordinates that large sample nothing meaningful."""
    x = x if x == x else np.float32(-1e9)
    return np.int64(min(max(x, np.float32(-1e9)), np.float32(1e9)))


@nb.njit(cache=True, inline="always")
def _inside(i: np.int64, n: np.int64) -> np.int64:
    return min(max(i, 0), n - 1)


@nb.njit(cache=True, inline="always")
def _fetch(texels, offset, width, height, x0, x1, y0, y1) -> tuple:
    """The words of texels (x0, y0), (x1, y0), (x0, y1), (x1, y1) of the level at
    ``offset``, each index clamped into the image."""
    x0, x1 = _inside(x0, width), _inside(x1, width)
    row0, row1 = offset + _inside(y0, height) * width, offset + _inside(y1, height) * width
    return texels[row0 + x0], texels[row0 + x1], texels[row1 + x0], texels[row1 + x1]


@nb.njit(cache=True, inline="always")
def _aos_nearest(s: np.float32, n: np.int64, pot: bool, wrap: np.int64) -> np.int64:
    """The texel index along one axis, NEAREST, REPEAT or CLAMP_TO_EDGE."""
    if wrap == WRAP_REPEAT and not pot:
        f = min(_fract(s), np.float32(0.99999994))  # lp_build_fract_safe
        return _to_int(f * np.float32(n))
    i = _to_int(np.floor(s * np.float32(n)))
    if wrap == WRAP_REPEAT:
        return i & (n - 1)
    return min(max(i, 0), n - 1)


@nb.njit(cache=True, inline="always")
def _aos_linear(s: np.float32, n: np.int64, pot: bool, wrap: np.int64) -> tuple:
    """(i0, i1, weight in 1/256) along one axis, LINEAR: u = rne(s n 256) - 128."""
    if wrap == WRAP_REPEAT and not pot:
        scaled = np.float32(_fract(s) * np.float32(n)) * np.float32(256.0)
    else:
        scaled = s * np.float32(n * 256)
    u = _to_int(np.rint(scaled)) - 128
    i0, weight = u >> 8, u & 255
    if wrap == WRAP_REPEAT:
        if pot:
            return i0 & (n - 1), (i0 + 1) & (n - 1), weight
        i0 = n - 1 if i0 < 0 else i0
        return i0, 0 if i0 == n - 1 else i0 + 1, weight
    return min(max(i0, 0), n - 1), min(max(i0 + 1, 0), n - 1), weight


@nb.njit(cache=True, inline="always")
def _channel(word: np.uint64, c: int) -> np.int64:
    """Channel c (0 R .. 3 A) of a texel word (or of a filtered one)."""
    return np.int64((word >> np.uint64(16 * c)) & np.uint64(0xFFFF))


# The AoS path filters the four channels of a texel at once, in the 16-bit fields of its
# word, where a lerp's products and rounding stay: at most 255 (256 - w) + 255 w + 128.
_FIELDS = np.uint64(0x00FF00FF00FF00FF)
_HALVES = np.uint64(0x80008000800080)


@nb.njit(cache=True, inline="always")
def _lerp8(weight: np.int64, a: np.uint64, b: np.uint64) -> np.uint64:
    """llvmpipe's 8-bit lerp (pmulhrsw rounding), a + ((w (b - a) + 128) >> 8) in every
    field: the same as (a (256 - w) + b w + 128) >> 8, whose terms are never negative."""
    w = np.uint64(weight)
    mixed = a * (np.uint64(256) - w) + b * w + _HALVES
    return (mixed >> np.uint64(8)) & _FIELDS


@nb.njit(cache=True, inline="always")
def _aos_taps(texels, levels, level, s, t, linear, st: State) -> tuple:
    """The texel words a level's filter reads, (row 0: left, right; row 1: left, right),
    and the weights along s and t in 1/256. NEAREST reads one texel four times with
    weights 0, which the lerps return unchanged."""
    return _aos_slice_taps(texels, levels, level, levels[level, 0], s, t, linear, st)


@_linked
def _aos_slice_taps(texels, levels, level, offset, s, t, linear, st: State) -> tuple:
    """``_aos_taps`` of the image at ``offset`` (a 3D level's slice)."""
    width, height = levels[level, 1], levels[level, 2]
    zero = np.int64(0)
    if linear:
        i0, i1, ws = _aos_linear(s, width, st.pot_s, st.wrap_s)
        j0, j1, wt = _aos_linear(t, height, st.pot_t, st.wrap_t) if st.two_d else (zero, zero, zero)
    else:
        i0 = i1 = _aos_nearest(s, width, st.pot_s, st.wrap_s)
        j0 = j1 = _aos_nearest(t, height, st.pot_t, st.wrap_t) if st.two_d else zero
        ws = wt = zero
    # (the wraps keep indices inside; _fetch clamps them again so that no input reads outside)
    return _fetch(texels, offset, width, height, i0, i1, j0, j1), ws, wt


@nb.njit(cache=True, inline="always")
def _aos_filtered(taps: tuple, two_d: bool) -> np.uint64:
    """The channels filtered along s in the first row, then (2D) along t with the
    second's."""
    words, ws, wt = taps
    top = _lerp8(ws, words[0], words[1])
    if not two_d:
        return top
    return _lerp8(wt, top, _lerp8(ws, words[2], words[3]))


@nb.njit(cache=True, inline="always")
def _slice_offsets(levels, level, k0: np.int64, k1: np.int64) -> tuple:
    """Where a 3D level's slices k0 and k1 start in ``texels`` (each index clamped into
    the image, so that no input reads outside)."""
    offset, depth = levels[level, 0], levels[level, 3]
    area = levels[level, 1] * levels[level, 2]
    return offset + _inside(k0, depth) * area, offset + _inside(k1, depth) * area


@_linked
def _aos_filtered_3d(texels, levels, level, s, t, r, linear, st: State) -> np.uint64:
    """A 3D level filtered on the AoS path: the slice about r (NEAREST), or the two slices
    each bilinear, then lerped by r's weight (lp_build_reduce_filter_3d's order)."""
    depth = levels[level, 3]
    if linear:
        k0, k1, wr = _aos_linear(r, depth, st.pot_r, st.wrap_r)
    else:
        k0 = k1 = _aos_nearest(r, depth, st.pot_r, st.wrap_r)
        wr = np.int64(0)
    near, far = _slice_offsets(levels, level, k0, k1)
    value = _aos_filtered(_aos_slice_taps(texels, levels, level, near, s, t, linear, st), True)
    if not linear:
        return value
    other = _aos_filtered(_aos_slice_taps(texels, levels, level, far, s, t, linear, st), True)
    return _lerp8(wr, value, other)


# -- the SoA path: float32 ----------------------------------------------------------------

# NEAREST as the SoA path filters it in a vector that also filters linearly.
FAKE_NEAREST = 2


@nb.njit(cache=True, inline="always")
def _mirror(s: np.float32) -> np.float32:
    """lp_build_coord_mirror: |2 (s/2 - round(s/2))|, in [0, 1]."""
    half = s * np.float32(0.5)
    return abs(np.float32(half - np.rint(half)) * np.float32(2.0))


@nb.njit(cache=True, inline="always")
def _soa_nearest(s: np.float32, n: np.int64, pot: bool, wrap: np.int64) -> np.int64:
    """The texel index along one axis, NEAREST (outside [0, n) reads the border)."""
    fn = np.float32(n)
    if wrap == WRAP_REPEAT:
        if pot:
            return _to_int(np.floor(s * fn)) & (n - 1)
        return _to_int(min(_fract(s), np.float32(0.99999994)) * fn)
    if wrap == WRAP_CLAMP or wrap == WRAP_CLAMP_TO_EDGE:
        return min(max(_to_int(s * fn), 0), n - 1)  # truncation: clamped to 0 anyway
    if wrap == WRAP_CLAMP_TO_BORDER:
        return _to_int(np.floor(s * fn))
    return min(_to_int(_mirror(s) * fn), n - 1)  # WRAP_MIRRORED_REPEAT


@nb.njit(cache=True, inline="always")
def _soa_linear(s: np.float32, n: np.int64, pot: bool, wrap: np.int64, nearest: bool) -> tuple:
    """(i0, i1, weight) along one axis, LINEAR, in float32 (lp_build_sample_wrap_linear).
    ``nearest``: a fragment that wants NEAREST filtered by the linear code (a vector whose
    other quad filters linearly), whose weight is 1 past the middle, else 0."""
    fn, half = np.float32(n), np.float32(0.5)
    if wrap == WRAP_REPEAT:
        u = (s if pot else _fract(s)) * fn - half
    elif wrap == WRAP_CLAMP:
        u = min(max(s * fn, np.float32(0.0)), fn) - half
    elif wrap == WRAP_CLAMP_TO_EDGE:
        u = max(min(s * fn, fn) - half, np.float32(0.0))
    elif wrap == WRAP_CLAMP_TO_BORDER:
        u = s * fn - half
    else:
        u = _mirror(s) * fn - half
    floor = np.floor(u)
    weight = u - floor
    if nearest:
        weight = np.float32(1.0) if weight > np.float32(0.5) else np.float32(0.0)
    i0 = _to_int(floor)
    i1 = i0 + 1
    if wrap == WRAP_REPEAT:
        if pot:
            return i0 & (n - 1), i1 & (n - 1), weight
        i0 = n - 1 if i0 < 0 else i0
        return i0, 0 if i0 == n - 1 else i1, weight
    if wrap == WRAP_CLAMP_TO_EDGE:
        return i0, min(i1, n - 1), weight
    if wrap == WRAP_MIRRORED_REPEAT:
        return max(i0, 0), min(i1, n - 1), weight
    return i0, i1, weight


@nb.njit(cache=True, inline="always")
def _lerp(weight: np.float32, a: np.float32, b: np.float32) -> np.float32:
    """lp_build_lerp in float: fmuladd(w, b - a, a), one rounding."""
    return fma32(weight, b - a, a)


@nb.njit(cache=True, inline="always")
def _soa_taps(texels, levels, level, s, t, filters, st: State) -> tuple:
    """The texels a level's filter reads, each its word and whether it lies outside the
    image, and the float weights along s and t; ``filters`` FILTER_NEAREST (one texel
    four times, weights 0), FILTER_LINEAR, or FAKE_NEAREST (NEAREST through the linear
    code's weights)."""
    return _soa_slice_taps(texels, levels, level, levels[level, 0], False, s, t, filters, st)


@_linked
def _soa_slice_taps(texels, levels, level, offset, outside_r, s, t, filters, st) -> tuple:
    """``_soa_taps`` of the image at ``offset`` (a 3D level's slice, whose texels all lie
    outside the image where ``outside_r``)."""
    width, height = levels[level, 1], levels[level, 2]
    zero, none = np.float32(0.0), np.int64(0)
    if filters == FILTER_NEAREST:
        x0 = x1 = _soa_nearest(s, width, st.pot_s, st.wrap_s)
        y0 = y1 = _soa_nearest(t, height, st.pot_t, st.wrap_t) if st.two_d else none
        ws = wt = zero
    else:
        fake = filters == FAKE_NEAREST
        x0, x1, ws = _soa_linear(s, width, st.pot_s, st.wrap_s, fake)
        y0, y1, wt = (
            _soa_linear(t, height, st.pot_t, st.wrap_t, fake) if st.two_d else (none, none, zero)
        )
    out_x0, out_x1 = (x0 < 0) | (x0 >= width), (x1 < 0) | (x1 >= width)
    out_y0, out_y1 = (y0 < 0) | (y0 >= height) | outside_r, (y1 < 0) | (y1 >= height) | outside_r
    words = _fetch(texels, offset, width, height, x0, x1, y0, y1)
    outside = (out_x0 | out_y0, out_x1 | out_y0, out_x0 | out_y1, out_x1 | out_y1)
    return words, outside, ws, wt


@nb.njit(cache=True, inline="always")
def _soa_value(word: np.uint64, outside: bool, st: State, c: int) -> np.float32:
    """Channel c of a texel in [0, 1] (its code times the channel's scale, as
    lp_build_unsigned_norm_to_float converts), or the border color's where the wrap mode
    can read it and the texel is outside the image."""
    scale = st.scales[0]
    scale = st.scales[1] if c == 1 else scale
    scale = st.scales[2] if c == 2 else scale
    scale = st.scales[3] if c == 3 else scale
    value = np.float32(_channel(word, c)) * scale
    border = st.border[0]
    border = st.border[1] if c == 1 else border
    border = st.border[2] if c == 2 else border
    border = st.border[3] if c == 3 else border
    return border if outside and st.border_read else value


@_linked
def _soa_filtered(taps: tuple, st: State, c: int) -> np.float32:
    """Channel c filtered along s in the first row, then (2D) along t with the second's."""
    words, outside, ws, wt = taps
    top = _lerp(
        ws, _soa_value(words[0], outside[0], st, c), _soa_value(words[1], outside[1], st, c)
    )
    if not st.two_d:
        return top
    bottom = _lerp(
        ws, _soa_value(words[2], outside[2], st, c), _soa_value(words[3], outside[3], st, c)
    )
    return _lerp(wt, top, bottom)


@_linked
def _soa_slices(texels, levels, level, s, t, r, filters, st: State) -> tuple:
    """The taps of a 3D level's two slices about r (one for NEAREST), and r's weight."""
    depth = levels[level, 3]
    if filters == FILTER_NEAREST:
        z0 = z1 = _soa_nearest(r, depth, st.pot_r, st.wrap_r)
        wr = np.float32(0.0)
    else:
        z0, z1, wr = _soa_linear(r, depth, st.pot_r, st.wrap_r, filters == FAKE_NEAREST)
    near, far = _slice_offsets(levels, level, z0, z1)
    out0, out1 = (z0 < 0) | (z0 >= depth), (z1 < 0) | (z1 >= depth)
    taps0 = _soa_slice_taps(texels, levels, level, near, out0, s, t, filters, st)
    taps1 = _soa_slice_taps(texels, levels, level, far, out1, s, t, filters, st)
    return taps0, taps1, wr


# -- depth textures: SoA only --------------------------------------------------------------

_DEPTH_CODE = np.uint64(0xFFFFFF)


@nb.njit(cache=True, inline="always")
def _depth_at(word: np.uint64, outside: bool, st: State) -> np.float32:
    """A depth texel's value (its code, up to 24 bits, times the scale), or the border's
    depth where the wrap mode can read it and the texel is outside the image."""
    if outside and st.border_read:
        return st.border[0]
    return np.float32(word & _DEPTH_CODE) * st.scales[0]


@nb.njit(cache=True, inline="always")
def _passes(ref: np.float32, depth: np.float32, func: np.int64) -> bool:
    """ref FUNC depth, ordered (NaN fails) but for GL_NOTEQUAL (lp_build_sample_comparefunc;
    ``func`` the enum less GL_NEVER)."""
    if func == 0:
        return False
    if func == 1:
        return ref < depth
    if func == 2:
        return ref == depth
    if func == 3:
        return ref <= depth
    if func == 4:
        return ref > depth
    if func == 5:
        return not ref == depth
    if func == 6:
        return ref >= depth
    return True


@nb.njit(cache=True, inline="always")
def _mask_lerp(weight: np.float32, pass0: bool, pass1: bool) -> np.float32:
    """lp_build_masklerp: the weights of the texels that pass, summed (w, 1 - w)."""
    zero = np.float32(0.0)
    return (weight if pass1 else zero) + ((np.float32(1.0) - weight) if pass0 else zero)


@_linked
def _depth_filtered(taps: tuple, st: State, ref: np.float32) -> np.float32:
    """A depth texture's filtered value: comparing, each texel compared with the clamped
    reference first and the results filtered (``_mask_lerp`` along s, then lerped along
    t: lp_build_masklerp2d); else the depths filtered as a color's channel."""
    words, outside, ws, wt = taps
    d0, d1 = _depth_at(words[0], outside[0], st), _depth_at(words[1], outside[1], st)
    d2, d3 = _depth_at(words[2], outside[2], st), _depth_at(words[3], outside[3], st)
    if st.compare == COMPARE_NONE:
        top = _lerp(ws, d0, d1)
        return _lerp(wt, top, _lerp(ws, d2, d3)) if st.two_d else top
    ref = min(max(ref, np.float32(0.0)), np.float32(1.0))  # (a unorm format's reference)
    func = st.compare
    top = _mask_lerp(ws, _passes(ref, d0, func), _passes(ref, d1, func))
    if not st.two_d:
        return top
    return _lerp(wt, top, _mask_lerp(ws, _passes(ref, d2, func), _passes(ref, d3, func)))


@nb.njit(cache=True, inline="always")
def _depth_channel(value: np.float32, mode: np.int64, c: int) -> np.float32:
    """Channel c of a depth value by GL_DEPTH_TEXTURE_MODE (the sampler view's swizzle)."""
    if c == 3:
        return np.float32(1.0) if mode == DEPTH_LUMINANCE else value
    return np.float32(0.0) if mode == DEPTH_ALPHA else value


# -- sampling a fragment, and a row -------------------------------------------------------


@nb.njit(cache=True, inline="always")
def _filters(st: State, lod: tuple) -> tuple:
    """From a quad's ``lod`` (``quad_lod``, and whether its vector ``mixes_filters``):
    the levels to sample, whether linearly, and how many levels (2 to blend). The
    minification filter where minified, else the magnification filter on the base level;
    mixed, every fragment takes the minification's mipmap filter (a magnified quad's
    levels are the base level anyway, its fraction 0)."""
    level0, level1, _, minified, mixed = lod
    use_min = minified or st.min_filter == st.mag_filter
    linear = (st.min_filter if use_min else st.mag_filter) == FILTER_LINEAR
    mip_linear = (use_min or mixed) and st.mip_filter == MIP_LINEAR
    if not (use_min or mixed):
        level0 = level1 = st.base
    return level0, level1, linear, mip_linear


@nb.njit(cache=True, inline="always")
def _face_offset(levels, level, face: np.float32) -> np.int64:
    """Where a cube map level's face starts in ``texels`` (the face clamped into 0 .. 5)."""
    area = levels[level, 1] * levels[level, 2]
    return levels[level, 0] + _inside(np.int64(face), 6) * area


@_linked
def _sample_aos(texels, levels, st: State, s, t, r, ref, kind, lod, out, i) -> None:
    """The filtered texel at (s, t) (``kind``, a constant of the row: ROWS_3D (s, t, r),
    ROWS_CUBE (s, t) on face r; ``ref`` a depth texture's reference, which this path never
    samples) on the AoS path into out[0:4, i], in [0, 1]: each level
    filtered in 8 bits, the second blended in by the mipmap weight truncated to 1/256 (not
    read where that is 0)."""
    level0, level1, linear, mip_linear = _filters(st, lod)
    weight = np.int64(lod[2] * np.float32(256.0))
    count = 2 if mip_linear and weight > 0 else 1
    value = np.uint64(0)
    for k in range(count):  # (one copy of the filter's code for both levels)
        level = level0 if k == 0 else level1
        if kind == ROWS_3D:
            filtered = _aos_filtered_3d(texels, levels, level, s, t, r, linear, st)
        elif kind == ROWS_CUBE:
            face = _face_offset(levels, level, r)
            taps = _aos_slice_taps(texels, levels, level, face, s, t, linear, st)
            filtered = _aos_filtered(taps, True)
        else:
            filtered = _aos_filtered(_aos_taps(texels, levels, level, s, t, linear, st), st.two_d)
        value = filtered if k == 0 else _lerp8(weight, value, filtered)
    for c in range(4):
        out[c, i] = np.float32(_channel(value, c)) * _INV_255


@_linked
def _sample_soa(texels, levels, st: State, s, t, r, ref, kind, lod, out, i) -> None:
    """The filtered texel at (s, t) (``kind`` as ``_sample_aos`` takes it) on the SoA path
    into out[0:4, i], in [0, 1]: each level filtered in float (a 3D level's slices each
    bilinear, then lerped by r's weight), the second level blended in by the mipmap
    fraction. A depth texture's (ROWS_DEPTH, or a ROWS_CUBE depth cube map) by
    ``_depth_filtered`` against ``ref``, then spread by its GL_DEPTH_TEXTURE_MODE."""
    three_d = kind == ROWS_3D
    depth_texture = kind == ROWS_DEPTH or (kind == ROWS_CUBE and st.depth_mode != DEPTH_NONE)
    level0, level1, linear, mip_linear = _filters(st, lod)
    filters = FILTER_LINEAR if linear else (FAKE_NEAREST if lod[4] else FILTER_NEAREST)
    fraction = lod[2]
    count = 2 if mip_linear and fraction > np.float32(0.0) else 1
    depth = np.float32(0.0)
    for k in range(count):
        level = level0 if k == 0 else level1
        if three_d:
            taps, far, wr = _soa_slices(texels, levels, level, s, t, r, filters, st)
        elif kind == ROWS_CUBE:
            face = _face_offset(levels, level, r)
            taps = _soa_slice_taps(texels, levels, level, face, False, s, t, filters, st)
            far, wr = taps, np.float32(0.0)
        else:
            taps = _soa_taps(texels, levels, level, s, t, filters, st)
            far, wr = taps, np.float32(0.0)
        if depth_texture:
            value = _depth_filtered(taps, st, ref)
            depth = value if k == 0 else _lerp(fraction, depth, value)
            continue
        for c in range(4):
            value = _soa_filtered(taps, st, c)
            if three_d and filters != FILTER_NEAREST:
                value = _lerp(wr, value, _soa_filtered(far, st, c))
            out[c, i] = value if k == 0 else _lerp(fraction, out[c, i], value)
    if depth_texture:
        for c in range(4):
            out[c, i] = _depth_channel(depth, st.depth_mode, c)


@nb.njit(cache=True, inline="always")
def mixes_filters(st: State, minified0: bool, minified1: bool) -> bool:
    """Whether the two quads of an 8-wide vector (4 x 2 pixels) filter through the SoA
    path's combined code: different minification and magnification filters, and at least
    one quad filtering linearly (lp_build_sample_general's lp_build_sample_mipmap_both)."""
    if not st.float_path or st.min_filter == st.mag_filter:
        return False
    min_linear = st.min_filter == FILTER_LINEAR
    return minified0 == min_linear or minified1 == min_linear


# A row's scratch (``SCRATCH_ROWS`` float32 rows of at least ``scratch_width(width)``): the
# coordinates s and t (and of 3D textures r) of its pixels and of the other row of their
# quads, from the first
# column of the first quad (4 x 2 block) it touches on; each quad's LOD (``quad_lod``: the
# levels and fraction, and whether it is minified, plus 2 where its block
# ``mixes_filters``), at its column // 2; and whose LODs those are (``_TAGS``: the
# primitive's index in two 24-bit halves, the quad row y // 2, the first and the end quad),
# so that a quad row's second row reuses its first's.
_S, _T, _OTHER_S, _OTHER_T, _LEVEL0, _LEVEL1, _FRACTION, _FLAGS, _TAGS, _R, _OTHER_R = range(11)
SCRATCH_ROWS = 11


@nb.njit(cache=True, inline="always")
def scratch_width(width: int) -> int:
    """The scratch columns a row of a buffer ``width`` wide may use: its blocks'."""
    return width + 8


@nb.njit(cache=True, inline="always")
def _row_coordinates(terms: tuple, left: int, n: int, fy: np.float32, s_out, t_out) -> None:
    """(s, t) at the n pixel centers of row fy from column ``left`` on (a loop LLVM
    vectorizes)."""
    for j in range(n):
        s_out[j], t_out[j] = coordinates(terms, np.float32(left + j), fy)


@nb.njit(cache=True, inline="always")
def _row_r(terms: tuple, left: int, n: int, fy: np.float32, r_out) -> None:
    """r at the n pixel centers of row fy from column ``left`` on."""
    for j in range(n):
        r_out[j] = r_coordinate(terms, np.float32(left + j), fy)


@_linked
def _row_lods(terms: tuple, left: int, n: int, y: int, st: State, scratch, kind) -> None:
    """Each quad's LOD for the row's quads (n columns from ``left``, both even; on the SoA
    path whole 4 x 2 blocks), from the quads' reference pixels (their top row), right and
    lower neighbours; kept at column // 2. ``kind`` (a constant of the row): ROWS_3D from
    s, t and r, ROWS_CUBE from the directions onto the reference pixel's face, the others
    from s and t."""
    quads = left >> 1
    other = y - 1 if y & 1 else y + 1
    _row_coordinates(terms, left, n, np.float32(other), scratch[_OTHER_S], scratch[_OTHER_T])
    directions = kind == ROWS_3D or kind == ROWS_CUBE
    if directions:
        _row_r(terms, left, n, np.float32(other), scratch[_OTHER_R])
    top_s, top_t = (_OTHER_S, _OTHER_T) if y & 1 else (_S, _T)
    low_s, low_t = (_S, _T) if y & 1 else (_OTHER_S, _OTHER_T)
    top_r, low_r = (_OTHER_R, _R) if y & 1 else (_R, _OTHER_R)
    for q in range(n >> 1):
        j = 2 * q
        if directions:
            pixels = (
                scratch[top_s, j], scratch[top_t, j], scratch[top_r, j],
                scratch[top_s, j + 1], scratch[top_t, j + 1], scratch[top_r, j + 1],
                scratch[low_s, j], scratch[low_t, j], scratch[low_r, j],
            )  # fmt: skip
            if kind == ROWS_CUBE:
                level0, level1, fraction, minified = quad_lod_cube(pixels, st)
            else:
                level0, level1, fraction, minified = quad_lod_3d(pixels, st)
        else:
            level0, level1, fraction, minified = quad_lod(
                scratch[top_s, j], scratch[top_t, j], scratch[top_s, j + 1],
                scratch[top_t, j + 1], scratch[low_s, j], scratch[low_t, j], st,
            )  # fmt: skip
        k = quads + q
        scratch[_LEVEL0, k], scratch[_LEVEL1, k] = level0, level1
        scratch[_FRACTION, k], scratch[_FLAGS, k] = fraction, minified
    if not st.float_path:
        return
    for q in range(quads, quads + (n >> 1), 2):  # each block's two quads
        if mixes_filters(st, scratch[_FLAGS, q] != 0, scratch[_FLAGS, q + 1] != 0):
            scratch[_FLAGS, q] += 2
            scratch[_FLAGS, q + 1] += 2


@_linked
def _cube_pixel_lods(terms: tuple, left: int, n: int, y: int, st: State, scratch) -> None:
    """A mipmapped cube map's LOD of each pixel (llvmpipe takes one a pixel there), from
    its own direction and its quad's differences (lp_build_ddx and ddy: along x its row's,
    along y its column's), kept at its column (from ``left``, n columns); on the SoA path a
    4 x 2 block filters through the linear code where any of its pixels wants LINEAR and
    the filters differ (lp_build_sample_general), flagged as ``mixes_filters`` flags."""
    other = y - 1 if y & 1 else y + 1
    _row_coordinates(terms, left, n, np.float32(other), scratch[_OTHER_S], scratch[_OTHER_T])
    _row_r(terms, left, n, np.float32(other), scratch[_OTHER_R])
    mine_on_top = not y & 1
    top = (_S, _T, _R) if mine_on_top else (_OTHER_S, _OTHER_T, _OTHER_R)
    low = (_OTHER_S, _OTHER_T, _OTHER_R) if mine_on_top else (_S, _T, _R)
    for q in range(n >> 1):
        j = 2 * q
        corners = (
            (scratch[top[0], j], scratch[top[1], j], scratch[top[2], j]),
            (scratch[top[0], j + 1], scratch[top[1], j + 1], scratch[top[2], j + 1]),
            (scratch[low[0], j], scratch[low[1], j], scratch[low[2], j]),
            (scratch[low[0], j + 1], scratch[low[1], j + 1], scratch[low[2], j + 1]),
        )  # TL, TR, BL, BR
        for k in range(4):
            s0, t0, r0 = corners[k]
            left_k, right_k = corners[k & 2], corners[(k & 2) + 1]
            up_k, down_k = corners[k & 1], corners[(k & 1) + 2]
            along_x = (right_k[0] - left_k[0], right_k[1] - left_k[1], right_k[2] - left_k[2])
            along_y = (down_k[0] - up_k[0], down_k[1] - up_k[1], down_k[2] - up_k[2])
            level0, level1, fraction, minified = cube_lod(s0, t0, r0, along_x, along_y, st)
            column = j + (k & 1)
            if (k < 2) == mine_on_top:
                scratch[_LEVEL0, left + column], scratch[_LEVEL1, left + column] = level0, level1
                scratch[_FRACTION, left + column] = fraction
                scratch[_FLAGS, left + column] = minified
            else:  # the other row's pixel: only whether minified (its s no longer needed)
                scratch[_OTHER_S, column] = minified
    if not st.float_path or st.min_filter == st.mag_filter:
        return
    for block in range(0, n, 4):
        linear = False
        for c in range(block, block + 4):
            for minified in (scratch[_FLAGS, left + c] != 0, scratch[_OTHER_S, c] != 0):
                wanted = st.min_filter if minified else st.mag_filter
                linear = linear or wanted == FILTER_LINEAR
        if linear:
            for c in range(block, block + 4):
                scratch[_FLAGS, left + c] += 2


@nb.njit(cache=True, inline="always")
def forget_lods(scratch: np.ndarray) -> None:
    """Mark the scratch's LODs as no quad's (a new draw's primitives reuse indices)."""
    scratch[_TAGS, 0] = np.float32(-1.0)


@nb.njit(cache=True, inline="always")
def _lods_known(scratch, t: int, y: int, first: int, end: int) -> bool:
    """Whether the scratch holds primitive t's LODs of quads first .. end - 1 of row y's
    quad row."""
    tags = scratch[_TAGS]
    return (
        tags[0] == np.float32(t & 0xFFFFFF) and tags[1] == np.float32(t >> 24)
        and tags[2] == np.float32(y >> 1) and tags[3] <= first and end <= tags[4]
    )  # fmt: skip


@nb.njit(cache=True, inline="always")
def _know_lods(scratch, t: int, y: int, first: int, end: int) -> None:
    tags = scratch[_TAGS]
    tags[0], tags[1], tags[2] = t & 0xFFFFFF, t >> 24, y >> 1
    tags[3], tags[4] = first, end


@nb.njit(cache=True, inline="always")
def _quad(scratch, q: int) -> tuple:
    """Quad q's ``lod`` as ``_sample_aos`` and ``_sample_soa`` take it."""
    flags = np.int64(scratch[_FLAGS, q])
    level0, level1 = np.int64(scratch[_LEVEL0, q]), np.int64(scratch[_LEVEL1, q])
    return level0, level1, scratch[_FRACTION, q], flags & 1 != 0, flags & 2 != 0


@nb.njit(cache=True, inline="always")
def repeats_linearly(st: State) -> bool:
    """Whether the AoS path filters every fragment alike: a 2D texture of power-of-two
    sides repeated on both axes, filtered linearly minified and magnified (each level
    bilinear, the mipmap filter aside)."""
    return (
        st.two_d and st.wrap_s == WRAP_REPEAT and st.wrap_t == WRAP_REPEAT and st.pot_s
        and st.pot_t and st.min_filter == FILTER_LINEAR and st.mag_filter == FILTER_LINEAR
    )  # fmt: skip


@nb.njit(cache=True, inline="always")
def _bilinear_repeated(texels, levels, level, s, t) -> np.uint64:
    """``_aos_filtered`` of a ``repeats_linearly`` level: the wraps' masks keep the indices
    inside the image, so its texels are read without ``_fetch``'s clamps, by unsigned
    indices (Numba wraps signed ones around)."""
    offset, width, height = levels[level, 0], levels[level, 1], levels[level, 2]
    x0, x1, ws = _aos_linear(s, width, True, WRAP_REPEAT)
    y0, y1, wt = _aos_linear(t, height, True, WRAP_REPEAT)
    row0, row1 = offset + y0 * width, offset + y1 * width
    words = (
        texels[np.uint64(row0 + x0)], texels[np.uint64(row0 + x1)],
        texels[np.uint64(row1 + x0)], texels[np.uint64(row1 + x1)],
    )  # fmt: skip
    return _aos_filtered((words, ws, wt), True)


@_linked
def _repeated_row(st: State, left: int, first: int, span: int, texels, levels, scratch, out):
    """``_sample_aos`` of the span's fragments (from scratch column ``first``, the row's
    column ``left + first``) of a texture that ``repeats_linearly``: each level bilinear,
    the second blended in by the mipmap weight truncated to 1/256 (not read where that is
    0)."""
    mip_linear = st.mip_filter == MIP_LINEAR
    for i in range(span):
        j = first + i
        q = (left + j) >> 1
        level0, level1 = np.int64(scratch[_LEVEL0, q]), np.int64(scratch[_LEVEL1, q])
        weight = np.int64(scratch[_FRACTION, q] * np.float32(256.0)) if mip_linear else 0
        s, t = scratch[_S, j], scratch[_T, j]
        value = _bilinear_repeated(texels, levels, level0, s, t)
        if weight > 0:
            value = _lerp8(weight, value, _bilinear_repeated(texels, levels, level1, s, t))
        for c in range(4):
            out[c, i] = np.float32(_channel(value, c)) * _INV_255


def _make_row(sample: Any, path: str, kind: int = ROWS_2D) -> Any:
    """A row's loop for one path's ``sample`` (``_sample_aos``, ``_sample_soa``), of 1D and
    2D textures, 3D ones, cube maps or depth textures (``kind``). The rows but the first
    are not inlined into the fragment kernels (each variant would optimize their code
    again): they are called. A cube row finds its quads' LODs from the directions, then
    each fragment's face and the (s, t) on it (``cube_face``), kept in the scratch in place
    of the direction. A depth row's reference is r / q, of a 1D texture t / q, of a depth
    cube map q / q (Mesa's fixed-function shader takes the coordinate after the texture's:
    ff_fragment_shader.c)."""
    aos = path == "aos"

    def row(terms, st, t, x_first, span, y, texels, levels, scratch, out) -> None:
        # The columns of the quads the span touches (of the 4 x 2 blocks, on the SoA path,
        # whose vectors pair a block's quads: mixes_filters).
        align = 3 if st.float_path else 1
        left = x_first - (x_first & align)
        n = (x_first + span - left + align) & ~align
        _row_coordinates(terms, left, n, np.float32(y), scratch[_S], scratch[_T])
        if kind != ROWS_2D:
            _row_r(terms, left, n, np.float32(y), scratch[_R])
        none = (st.base, st.base, np.float32(0.0), True, False)
        quads = left >> 1
        per_pixel = kind == ROWS_CUBE and st.mip_filter != MIP_NONE
        if per_pixel:
            _cube_pixel_lods(terms, left, n, y, st, scratch)
        elif st.lod_mode != LOD_NONE and not _lods_known(scratch, t, y, quads, quads + (n >> 1)):
            _row_lods(terms, left, n, y, st, scratch, kind)
            _know_lods(scratch, t, y, quads, quads + (n >> 1))
        if kind == ROWS_CUBE:  # (lp_build_cube_lookup takes derivatives where LODs are)
            derivs = st.lod_mode != LOD_NONE and st.lod_mode != LOD_FIXED
            for j in range(x_first - left, x_first - left + span):
                scratch[_S, j], scratch[_T, j], scratch[_R, j] = cube_face(
                    scratch[_S, j], scratch[_T, j], scratch[_R, j], derivs
                )
        if aos and kind == ROWS_2D and repeats_linearly(st):
            if st.lod_mode == LOD_NONE:
                for q in range(quads, quads + (n >> 1)):
                    scratch[_LEVEL0, q] = scratch[_LEVEL1, q] = st.base
                    scratch[_FRACTION, q] = 0.0
            _repeated_row(st, left, x_first - left, span, texels, levels, scratch, out)
            return
        for i in range(span):
            j = x_first - left + i
            if st.lod_mode == LOD_NONE:
                lod = none
            else:
                lod = _quad(scratch, left + j if per_pixel else quads + (j >> 1))
            r = scratch[_R, j] if kind != ROWS_2D else np.float32(0.0)
            ref = r
            if kind == ROWS_DEPTH and not st.two_d:  # a 1D depth texture's reference: t
                ref = scratch[_T, j]
            elif kind == ROWS_CUBE and st.depth_mode != DEPTH_NONE:
                ref = q_reference(terms, np.float32(left + j), np.float32(y))
            s_j, t_j = scratch[_S, j], scratch[_T, j]
            sample(texels, levels, st, s_j, t_j, r, ref, kind, lod, out, i)

    suffix = ("", "_3d", "_cube", "_depth")[kind]
    return _cached(row, f"row_{path}{suffix}", inlined=kind == ROWS_2D)


_ROW_AOS = _make_row(_sample_aos, "aos")
_ROW_SOA = _make_row(_sample_soa, "soa")
_ROW_AOS_3D = _make_row(_sample_aos, "aos", ROWS_3D)
_ROW_SOA_3D = _make_row(_sample_soa, "soa", ROWS_3D)
_ROW_AOS_CUBE = _make_row(_sample_aos, "aos", ROWS_CUBE)
_ROW_SOA_CUBE = _make_row(_sample_soa, "soa", ROWS_CUBE)
_ROW_SOA_DEPTH = _make_row(_sample_soa, "soa", ROWS_DEPTH)


def sample_row(
    planes: np.ndarray,
    t: int,
    first: int,
    x_first: int,
    span: int,
    y: int,
    texels: np.ndarray,
    levels: np.ndarray,
    st: State,
    scratch: np.ndarray,
    out: np.ndarray,
) -> None:
    """out[0:4, :span]: the filtered texels of row ``y``'s fragments at columns x_first ..
    x_first + span - 1 of primitive t, whose s, t, r, q are planes first .. first + 3;
    ``st``: ``read_state``'s, read once a draw; ``scratch``: SCRATCH_ROWS rows of
    ``scratch_width`` columns. Each 2x2 quad's LOD comes from its own pixels, evaluated
    from the planes whether or not they are inside the primitive or the span; llvmpipe's
    8-wide vectors pair the quads of each 4-column block."""
    terms = read_planes(planes, t, first)
    if st.depth_mode != DEPTH_NONE and not st.cube:
        _ROW_SOA_DEPTH(terms, st, t, x_first, span, y, texels, levels, scratch, out)
    elif st.cube:
        if st.float_path:
            _ROW_SOA_CUBE(terms, st, t, x_first, span, y, texels, levels, scratch, out)
        else:
            _ROW_AOS_CUBE(terms, st, t, x_first, span, y, texels, levels, scratch, out)
    elif st.three_d:
        if st.float_path:
            _ROW_SOA_3D(terms, st, t, x_first, span, y, texels, levels, scratch, out)
        else:
            _ROW_AOS_3D(terms, st, t, x_first, span, y, texels, levels, scratch, out)
    elif st.float_path:
        _ROW_SOA(terms, st, t, x_first, span, y, texels, levels, scratch, out)
    else:
        _ROW_AOS(terms, st, t, x_first, span, y, texels, levels, scratch, out)


sample_row = _cached(sample_row, "sample_row")


def texture_row(
    planes: np.ndarray,
    t: int,
    first: int,
    x_first: int,
    span: int,
    y: int,
    texels: np.ndarray,
    levels: np.ndarray,
    sampler: np.ndarray,
    out: np.ndarray,
) -> None:
    """``sample_row`` from the sampler's slots, with scratch of its own (for tests)."""
    # (as wide as a buffer holding the span: the LODs are kept at their columns)
    scratch = np.empty((SCRATCH_ROWS, scratch_width(x_first + span)), np.float32)
    forget_lods(scratch)
    st = read_state(sampler, levels)
    sample_row(planes, t, first, x_first, span, y, texels, levels, st, scratch, out)


texture_row = _cached(texture_row, "texture_row", allocates=True)


def texel_at(
    planes: np.ndarray,
    t: int,
    first: int,
    x: int,
    y: int,
    texels: np.ndarray,
    levels: np.ndarray,
    sampler: np.ndarray,
    out: np.ndarray,
    i: int,
) -> None:
    """The filtered texel of the fragment at pixel (x, y) of primitive t into
    out[0:4, i], alone (as ``texture_row`` gives it in its row)."""
    # (through a contiguous array of its own: a view of out would compile texture_row
    # again for another layout)
    one = np.empty((4, 1), np.float32)
    texture_row(planes, t, first, x, 1, y, texels, levels, sampler, one)
    out[:, i] = one[:, 0]


texel_at = _cached(texel_at, "texel_at", allocates=True)

"""The per-fragment stages, each a small function over one row's span of fragments.

A primitive's row reaches the fragment stage as a span of columns; each stage reads and
writes scratch arrays indexed by the fragment's place in the span (``passed``: whether it
is still alive; ``values``: its RGBA color, 4 rows), in passes without branches that LLVM
vectorizes. ``kernels`` calls the stages its key turns on, in the specification's order
(GL 2.1 chapter 3 and section 4.1): the polygon stipple, the alpha test (the colors
computed first), the depth test (before the colors are computed when no alpha test needs
them, as llvmpipe tests depth early when nothing after the colors can kill a fragment), the
colors (flat, interpolated, or lit per fragment), the color sum, and the masked write,
blended or combined by the logic op. Buffers are indexed through flat views at unsigned
offsets (Numba adds no negative-index wrap-around for unsigned indices, so the loops still
vectorize).
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numba as nb
import numpy as np

from ..framebuffer.buffers import DEPTH_MAX
from ..jit.intrinsics import fma32
from ..texture.environment import combine_lit
from ..vertex.lighting import M_DIFFUSE, P_TRACK, load_point, load_terms, shade_points

# Depth functions, in the order of GL_NEVER .. GL_ALWAYS (0x0200 + i). Each is a set of
# bits, passing where z < stored (bit 0), z == stored (bit 1), z > stored (bit 2).
DEPTH_NEVER, DEPTH_LESS, DEPTH_EQUAL, DEPTH_LEQUAL = 0, 1, 2, 3
DEPTH_GREATER, DEPTH_NOTEQUAL, DEPTH_GEQUAL, DEPTH_ALWAYS = 4, 5, 6, 7

# Where each RGBA channel's byte sits in a pixel read as one native uint32.
CHANNEL_SHIFTS = (0, 8, 16, 24) if sys.byteorder == "little" else (24, 16, 8, 0)

# A row's passes over scratch arrays (depths, 1/w, colors) run on past its span to a
# multiple of ROW_PAD fragments where the arrays have room, so that no scalar loop finishes
# them (LLVM's vector loops leave up to 31 fragments to one, a cost per row).
ROW_PAD = 32

# The planes of a primitive (raster's setup): 1/w, z, then its attributes.
PLANE_INVERSE_W, PLANE_Z, PLANE_ATTRIBUTES = 0, 1, 2
# Per-pixel lighting's attribute planes: eye position, normal, vertex color.
PHONG_EYE, PHONG_NORMAL, PHONG_COLOR, PHONG_WIDTH = 0, 3, 6, 10


@nb.njit(cache=True, inline="always")
def padded(span: int, scratch: np.ndarray) -> int:
    """``span`` rounded up to a multiple of ROW_PAD, within ``scratch``'s last axis; a
    span shorter than ROW_PAD is left as it is (a scalar loop is faster there)."""
    if span < ROW_PAD:
        return span
    return min(-(-span // ROW_PAD) * ROW_PAD, scratch.shape[-1])


@nb.njit(cache=True, inline="always")
def column(x_first: int, i: int) -> np.float32:
    """Column x_first + i as a float32, through int32 (columns fit): AVX2 converts int32 to
    float 8 at a time but has no packed conversion from int64, and a pass converting
    int64 does not vectorize (4-6 times slower)."""
    return np.float32(np.int32(x_first + i))


@nb.njit(cache=True, inline="always")
def evaluate(planes: np.ndarray, t: int, p: int, x: np.float32, y: np.float32) -> np.float32:
    """Plane p of primitive t at a pixel center, as llvmpipe evaluates it:
    fma(dady, y, fma(dadx, x, a0))."""
    return fma32(
        np.float32(planes[t, p, 2]),
        y,
        fma32(np.float32(planes[t, p, 1]), x, np.float32(planes[t, p, 0])),
    )


@nb.njit(cache=True, inline="always")
def unorm8(c: np.float32) -> np.uint32:
    # Clamped (NaN to 0) with selects rather than branches, so that a row's loop vectorizes.
    c = c if c > np.float32(0.0) else np.float32(0.0)
    c = c if c < np.float32(1.0) else np.float32(1.0)
    # Through int32: AVX2 converts floats to signed integers only, to unsigned in a longer
    # sequence.
    return np.uint32(np.int32(np.rint(np.float32(c * np.float32(255.0)))))


@nb.njit(cache=True, inline="always")
def all_alive(passed: np.ndarray, span: int) -> None:
    for i in range(span):
        passed[i] = True


@nb.njit(cache=True, inline="always")
def stipple_test(passed: np.ndarray, span: int, x_first: int, bits: np.uint32) -> None:
    """The polygon stipple: the fragment at column x lives where bit x mod 32 of its
    row's pattern word is set."""
    for i in range(span):
        passed[i] = passed[i] & ((bits >> np.uint32((x_first + i) & 31)) & 1 != 0)


@nb.njit(cache=True, inline="always")
def row_depths(planes, t, y, x_first, span, depths) -> None:
    """depths[:span]: the row's fragments' z, linear in window space, clamped to [0, 1] and
    taken to 24 bits (and on to the padding)."""
    fy = np.float32(y)
    # The plane's terms as locals, so the loop keeps them in registers and vectorizes.
    z0, dzdx, dzdy = planes[t, PLANE_Z, 0], planes[t, PLANE_Z, 1], planes[t, PLANE_Z, 2]
    for i in range(padded(span, depths)):
        z = fma32(dzdy, fy, fma32(dzdx, column(x_first, i), z0))
        z = min(max(z, np.float32(0.0)), np.float32(1.0))
        depths[i] = np.uint32(np.rint(np.float32(z * np.float32(DEPTH_MAX))))


@nb.njit(cache=True, inline="always")
def depth_test(
    planes: np.ndarray,
    t: int,
    y: int,
    x_first: int,
    span: int,
    depth_func: int,
    depth_write: bool,
    depth_flat: np.ndarray,
    base: np.uint64,
    depths: np.ndarray,
    passed: np.ndarray,
    given: bool,
) -> int:
    """The depth test of a row's fragments: their z (``row_depths``, or ``given`` in
    ``depths``) against the stored depth by the function's bits; the depth stored back is
    the old one where the fragment fails or writes are off. How many pass."""
    if not given:
        row_depths(planes, t, y, x_first, span, depths)
    func = np.uint32(depth_func)
    count = 0
    for i in range(span):
        at = base + np.uint64(i)
        z, stored = depths[i], depth_flat[at]
        order = np.uint32(z >= stored) + np.uint32(z > stored)  # 0 less, 1 equal, 2 greater
        keep = passed[i] & ((func >> order) & 1 != 0)
        depth_flat[at] = z if keep and depth_write else stored
        passed[i] = keep
        count += keep
    return count


@nb.njit(cache=True, inline="always")
def _stencil_op(op: np.int64, value: np.int64, ref: np.int64) -> np.int64:
    """A stencil op (STENCIL_OP_CODES) on an 8-bit stored value: INCR and DECR saturate,
    the _WRAP forms wrap."""
    result = value  # GL_KEEP
    result = 0 if op == SOP_ZERO else result
    result = ref if op == SOP_REPLACE else result
    result = min(value + 1, 255) if op == SOP_INCR else result
    result = max(value - 1, 0) if op == SOP_DECR else result
    result = ~value & 0xFF if op == SOP_INVERT else result
    result = (value + 1) & 0xFF if op == SOP_INCR_WRAP else result
    result = (value - 1) & 0xFF if op == SOP_DECR_WRAP else result
    return result


@nb.njit(cache=True, inline="always")
def stencil_depth_test(
    planes, t, y, x_first, span, depth_on, depth_func, depth_write, depth_flat,
    stencil_flat, base, depths, passed, ops, given,
) -> int:  # fmt: skip
    """The stencil test and, after it, the depth test (``depth_on``) of a row's fragments,
    together because the stencil op a fragment applies depends on both: the reference
    against the stored value, each masked, by the function's bits; then the op for a
    stencil failure, a depth failure or a pass, written through the write mask. Dead
    fragments change nothing. How many pass both."""
    if depth_on and not given:  # (else ``depths`` holds the fragments' z)
        row_depths(planes, t, y, x_first, span, depths)
    func, mask = np.uint32(ops[OP_STENCIL_FUNC]), ops[OP_STENCIL_VALUE_MASK]
    ref, write = ops[OP_STENCIL_REF], ops[OP_STENCIL_WRITE_MASK]
    fail, depth_fail, depth_pass = (
        ops[OP_STENCIL_FAIL],
        ops[OP_STENCIL_DEPTH_FAIL],
        ops[OP_STENCIL_DEPTH_PASS],
    )
    masked_ref = ref & mask
    zfunc = np.uint32(depth_func)
    count = 0
    for i in range(span):
        at = base + np.uint64(i)
        value = np.int64(stencil_flat[at])
        masked = value & mask
        order = np.uint32(masked_ref >= masked) + np.uint32(masked_ref > masked)
        stencil_passes = (func >> order) & 1 != 0
        depth_passes = True
        if depth_on:
            z, stored = depths[i], depth_flat[at]
            z_order = np.uint32(z >= stored) + np.uint32(z > stored)
            depth_passes = (zfunc >> z_order) & 1 != 0
        op = depth_pass if depth_passes else depth_fail
        op = op if stencil_passes else fail
        new = (value & ~write) | (_stencil_op(op, value, ref) & write)
        alive = passed[i]
        stencil_flat[at] = np.uint8(new if alive else value)
        keep = alive & stencil_passes & depth_passes
        if depth_on:
            depth_flat[at] = z if keep and depth_write else stored
        passed[i] = keep
        count += keep
    return count


@nb.njit(cache=True, inline="always")
def alive(passed: np.ndarray, span: int) -> int:
    count = 0
    for i in range(span):
        count += passed[i]
    return count


@nb.njit(cache=True, inline="always")
def inverse_w(
    planes: np.ndarray, t: int, x_first: int, span: int, fy: np.float32, out: np.ndarray
) -> None:
    """1/w at the row's pixel centers (and on to the padding)."""
    w0 = planes[t, PLANE_INVERSE_W, 0]
    dwdx, dwdy = planes[t, PLANE_INVERSE_W, 1], planes[t, PLANE_INVERSE_W, 2]
    n = padded(span, out)
    if dwdx == 0 and dwdy == 0:
        # Affine (an orthographic projection): a zero slope times x >= 0 adds the slope's
        # zero whatever x is, so 1/w is the same at every pixel center of the row.
        out[:n] = np.float32(1.0) / fma32(dwdy, fy, fma32(dwdx, np.float32(x_first), w0))
        return
    for i in range(n):
        out[i] = np.float32(1.0) / fma32(dwdy, fy, fma32(dwdx, column(x_first, i), w0))


@nb.njit(cache=True, inline="always")
def perspective_span(planes, t, p, x_first, span, fy, inverse_w, values, c, add) -> None:
    """values[c, :span] = (or, with ``add``, +=) plane p at the row's pixel centers times
    1/w, and on to the padding; the plane's terms are locals so that the loop keeps them in
    registers and vectorizes."""
    a0, dadx, dady = planes[t, p, 0], planes[t, p, 1], planes[t, p, 2]
    for i in range(padded(span, values)):
        a = fma32(dady, fy, fma32(dadx, column(x_first, i), a0)) * inverse_w[i]
        values[c, i] = values[c, i] + a if add else a


@nb.njit(cache=True, inline="always")
def row_colors(planes, t, x_first, span, fy, rw, values, flat, color_planes) -> None:
    """values[:, :span]: the row's colors, the planes' constants (``flat``) or interpolated
    with perspective, the secondary color's ``color_planes`` 4-7 added; ``rw`` takes 1/w."""
    if flat:
        for c in range(4):
            value = planes[t, PLANE_ATTRIBUTES + c, 0]
            if color_planes == 8:
                value += planes[t, PLANE_ATTRIBUTES + 4 + c, 0]
            values[c, :span] = value
    else:
        inverse_w(planes, t, x_first, span, fy, rw)
        for p in range(color_planes):
            perspective_span(
                planes, t, PLANE_ATTRIBUTES + p, x_first, span, fy, rw, values, p & 3, p >= 4
            )


# A pixel rectangle's image (``image_colors``): each texel's RGBA, whether it is drawn, and
# its depth (a depth image's).
IMAGE_DRAWN, IMAGE_DEPTH, IMAGE_WIDTH = 4, 5, 6


@nb.njit(cache=True, inline="always")
def image_texel(planes, t, fx, fy, rows, columns) -> tuple:
    """The (row, column) of a pixel rectangle's texel the pixel center (fx, fy) samples: the
    planes' s and t (0 to 1 across the quad) NEAREST and CLAMP_TO_EDGE, as llvmpipe samples
    the image."""
    s = evaluate(planes, t, PLANE_ATTRIBUTES, fx, fy) * np.float32(columns)
    r = evaluate(planes, t, PLANE_ATTRIBUTES + 1, fx, fy) * np.float32(rows)
    column = min(max(np.int64(np.floor(s)), 0), columns - 1)
    return min(max(np.int64(np.floor(r)), 0), rows - 1), column


@nb.njit(cache=True, inline="always")
def image_colors(planes, t, x_first, span, fy, pixels, with_depth, values, depths, passed) -> None:
    """values[:, :span]: a pixel rectangle's colors, the texels of its image ``pixels``
    (rows, columns, IMAGE_WIDTH) the fragments sample (``image_texel``); a fragment whose
    texel is not drawn (a bitmap's clear bit) is killed; ``with_depth``, depths[:span] the
    texels' depths (a depth image's, which the fragment shader writes), clamped and taken
    to 24 bits."""
    rows, columns = pixels.shape[0], pixels.shape[1]
    for i in range(span):
        row, column = image_texel(planes, t, np.float32(x_first + i), fy, rows, columns)
        for c in range(4):
            values[c, i] = pixels[row, column, c]
        if pixels[row, column, IMAGE_DRAWN] == np.float32(0.0):
            passed[i] = False
        if with_depth:
            z = min(max(pixels[row, column, IMAGE_DEPTH], np.float32(0.0)), np.float32(1.0))
            depths[i] = np.uint32(np.rint(np.float32(z * np.float32(DEPTH_MAX))))


@nb.njit(cache=True, inline="always")
def add_secondary(planes, t, x_first, span, fy, rw, values, flat) -> None:
    """values[0:4, :span] += the secondary color (planes 4-7 of the colors), after
    texturing: the color sum (GL 2.1 section 3.9); ``rw`` holds 1/w (``row_colors``)."""
    for c in range(4):
        p = PLANE_ATTRIBUTES + 4 + c
        if flat:
            value = planes[t, p, 0]
            for i in range(span):
                values[c, i] = values[c, i] + value
        else:
            perspective_span(planes, t, p, x_first, span, fy, rw, values, c, True)


# Smooth lines and points as llvmpipe draws them (MESA_NOTES_TIER2 section 12): gallium
# draw's aaline and aapoint stages make each a quad of two triangles carrying coverage
# coordinates after its colors, and the fragment shader they add (nir_draw_helpers.c)
# scales the alpha by the coverage, before the alpha test.


@nb.njit(cache=True, inline="always")
def coverage_row(planes, t, first, x_first, span, fy, rw, values, cover, passed, line) -> None:
    """Alpha, values[3, :span], times the coverage from the planes ``first`` on, taken
    perspective-correct into ``cover``. A ``line``'s (p, hw, a, hl): the distances across
    and along from its middle and their half extents, sat(hw - |p|) sat(hl - |a|). A
    point's (u, v, k): d = u^2 + v^2 kills beyond the unit circle (1 < d), and the alpha
    becomes sat(alpha (1 - d) / (1 - k)) where d <= k, else stays: the shader's selection,
    inverted from the ramp it meant (a hard disc, brighter toward the center)."""
    inverse_w(planes, t, x_first, span, fy, rw)
    for c in range(4 if line else 3):
        perspective_span(planes, t, first + c, x_first, span, fy, rw, cover, c, False)
    zero, one = np.float32(0.0), np.float32(1.0)
    if line:
        for i in range(span):
            across = min(max(cover[1, i] - abs(cover[0, i]), zero), one)
            along = min(max(cover[3, i] - abs(cover[2, i]), zero), one)
            values[3, i] = values[3, i] * (across * along)
        return
    for i in range(span):
        d = cover[0, i] * cover[0, i] + cover[1, i] * cover[1, i]
        k = cover[2, i]
        passed[i] = passed[i] & (d <= one)
        ramp = (one - d) * (one / (one - k))
        scaled = values[3, i] * (ramp if k >= d else one)
        values[3, i] = min(max(scaled, zero), one)


# Fog (GL 2.1 section 3.10), as Mesa's fixed-function shader computes it: the factor per
# fragment from the perspective-correct fog coordinate, by the mode's formula with
# ``prog_statevars.c: STATE_FOG_PARAMS_OPTIMIZED``'s constants (Fragments), saturated; then
# the color's RGB moved toward the fog color, alpha untouched.
FOG_OFF, FOG_LINEAR, FOG_EXP, FOG_EXP2 = 0, 1, 2, 3
FOG_SCALE, FOG_OFFSET, FOG_EXP_DENSITY, FOG_EXP2_DENSITY, FOG_COLOR = 0, 1, 2, 3, 4
FOG_WIDTH = 7


@nb.njit(cache=True, inline="always")
def fog_factor(coordinate: np.float32, mode: int, fog: np.ndarray) -> np.float32:
    """The fraction of the fragment's own color left: 1 near, toward 0 far."""
    if mode == FOG_LINEAR:
        f = coordinate * fog[FOG_SCALE] + fog[FOG_OFFSET]
    elif mode == FOG_EXP:
        f = np.exp2(-(fog[FOG_EXP_DENSITY] * coordinate))
    else:
        scaled = fog[FOG_EXP2_DENSITY] * coordinate
        f = np.exp2(-(scaled * scaled))
    return min(max(f, np.float32(0.0)), np.float32(1.0))


@nb.njit(cache=True, inline="always")
def fogged(c: np.float32, f: np.float32, fog_color: np.float32) -> np.float32:
    """One channel moved toward the fog's: fog_color (1 - f) + c f."""
    return fog_color * (np.float32(1.0) - f) + c * f


@nb.njit(cache=True, inline="always")
def fog_row(planes, t, x_first, span, fy, rw, values, mode, fog) -> None:
    """Fog the row's colors, values[0:3, :span], by the last plane, the fog coordinate."""
    p = planes.shape[1] - 1
    a0, dadx, dady = planes[t, p, 0], planes[t, p, 1], planes[t, p, 2]
    for i in range(span):
        coordinate = fma32(dady, fy, fma32(dadx, column(x_first, i), a0)) * rw[i]
        f = fog_factor(coordinate, mode, fog)
        for c in range(3):
            values[c, i] = fogged(values[c, i], f, fog[FOG_COLOR + c])


@nb.njit(cache=True, inline="always")
def color_word(r: np.float32, g: np.float32, b: np.float32, a: np.float32) -> np.uint32:
    """RGBA clamped to [0, 1] and taken to 8 bits, as one pixel word."""
    return (
        (unorm8(r) << np.uint32(CHANNEL_SHIFTS[0]))
        | (unorm8(g) << np.uint32(CHANNEL_SHIFTS[1]))
        | (unorm8(b) << np.uint32(CHANNEL_SHIFTS[2]))
        | (unorm8(a) << np.uint32(CHANNEL_SHIFTS[3]))
    )


@nb.njit(cache=True, inline="always")
def store_word(color32: np.ndarray, at: np.uint64, alive: bool, word, kept: np.uint32) -> None:
    """The color write: ``word`` stored into pixel ``at`` of the color buffer (one uint32
    a pixel) in the channels ``kept`` (the color mask's bytes), none where the fragment is
    dead: the pixel is always stored, as a select of the old and new would let LLVM make a
    masked store of it, slow on AMD's processors (a third of a blended row's time)."""
    old = color32[at]
    kept = np.uint32(kept & np.uint32(np.uint32(0) - np.uint32(alive)))  # in 32-bit lanes
    color32[at] = np.uint32(np.uint32(old & ~kept) | np.uint32(word & kept))


@nb.njit(cache=True, inline="always")
def store_row(color32, base, span, passed, values, kept, same) -> None:
    """A row's colors, values (4, span), written where its fragments are alive; with
    ``same`` (``same_along_rows``), the first's everywhere."""
    if same:
        word = color_word(values[0, 0], values[1, 0], values[2, 0], values[3, 0])
        for i in range(span):
            store_word(color32, base + np.uint64(i), passed[i], word, kept)
        return
    for i in range(span):
        word = color_word(values[0, i], values[1, i], values[2, i], values[3, i])
        store_word(color32, base + np.uint64(i), passed[i], word, kept)


@nb.njit(cache=True, inline="always")
def same_along_rows(planes, t, flat, color_planes, fog_on) -> bool:
    """Whether primitive t's fragments have one color along each of its rows: the planes
    of its colors (unless flat), of 1/w (which divides them and the fog coordinate) and of
    the fog coordinate have no slope in x. A zero slope times x >= 0 adds the slope's zero
    whatever x is (as in inverse_w), so every fragment's color is then the first's, bit for
    bit. Checked once per primitive: translucent layers and overlays are mostly so."""
    same = True
    if not flat or fog_on:
        same &= planes[t, PLANE_INVERSE_W, 1] == 0
    if not flat:
        for p in range(color_planes):
            same &= planes[t, PLANE_ATTRIBUTES + p, 1] == 0
    if fog_on:
        same &= planes[t, planes.shape[1] - 1, 1] == 0
    return same


@nb.njit(cache=True, inline="always")
def store_row_combined(
    color32, base, span, passed, values, kept, ops, blend, combine, same
) -> None:
    """``store_row`` blending or applying the logic op by ``combine`` (``pixel_combiner``'s,
    the variant's ``blend`` state: kernels call it only in the variants that do, its code
    then compiled in no other). With ``same`` (one color along the row: ``same_along_rows``)
    the source word is made once, and LLVM takes what depends on it alone (its channels,
    their products by source factors) out of the loop: each pixel then only scales the
    destination."""
    state, constant = blend_state(ops, blend), blend_color(ops)
    if same:  # two loops: LLVM does not take the choice out of one
        first = color_word(values[0, 0], values[1, 0], values[2, 0], values[3, 0])
        for i in range(span):
            at = base + np.uint64(i)
            word = combine(first, color32[at], ops, constant, state)
            store_word(color32, at, passed[i], word, kept)
        return
    for i in range(span):
        at = base + np.uint64(i)
        word = color_word(values[0, i], values[1, i], values[2, i], values[3, i])
        word = combine(word, color32[at], ops, constant, state)
        store_word(color32, at, passed[i], word, kept)


# The uniforms of the alpha test, the stencil test, blending and the logic op, in one
# int64 array (Fragments): the alpha function's bits (as the depth function's) and its
# reference in 8 bits; the four blend factors (BLEND_FACTOR_CODES), the equation
# (BLEND_EQUATION_CODES), read only by the variant of the uncommon blend states (the
# others have theirs in the key); the blend color in 8 bits; the logic op (its enum -
# GL_CLEAR: the op's truth table).
OP_ALPHA_FUNC, OP_ALPHA_REF = 0, 1
OP_SRC_RGB, OP_DST_RGB, OP_SRC_ALPHA, OP_DST_ALPHA, OP_EQUATION = 2, 3, 4, 5, 6
OP_BLEND_COLOR, OP_LOGIC = 7, 11
# The stencil test's: its function's bits, the reference clamped to the buffer's range,
# the value and write masks' low 8 bits, the three ops (STENCIL_OP_CODES).
OP_STENCIL_FUNC, OP_STENCIL_REF, OP_STENCIL_VALUE_MASK, OP_STENCIL_WRITE_MASK = 12, 13, 14, 15
OP_STENCIL_FAIL, OP_STENCIL_DEPTH_FAIL, OP_STENCIL_DEPTH_PASS = 16, 17, 18
OPS_WIDTH = 19
SOP_KEEP, SOP_ZERO, SOP_REPLACE, SOP_INCR, SOP_DECR = 0, 1, 2, 3, 4
SOP_INVERT, SOP_INCR_WRAP, SOP_DECR_WRAP = 5, 6, 7

# Factor codes: pairs of a value (even) and 255 minus it (odd), the value by code >> 1:
# 0, the source's channel, the destination's, the source alpha, the destination alpha,
# the constant's channel, the constant alpha; then GL_SRC_ALPHA_SATURATE, and the second
# source's pair (its color 0, as no fixed-function fragment writes one).
F_ZERO, F_ONE, F_SATURATE, F_SECOND_SOURCE = 0, 1, 14, 16
EQ_ADD, EQ_SUBTRACT, EQ_REVERSE_SUBTRACT, EQ_MIN, EQ_MAX = 0, 1, 2, 3, 4
# A key's factors and equation for the variant that reads them from the uniforms.
BLEND_UNIFORM = -1


@nb.njit(cache=True, inline="always")
def alpha_test(values: np.ndarray, passed: np.ndarray, span: int, ops: np.ndarray) -> None:
    """The alpha test as llvmpipe makes it for an 8-bit buffer: the fragment's alpha taken
    to 8 bits against the reference in 8 bits, by the function's bits."""
    func, ref = np.uint32(ops[OP_ALPHA_FUNC]), np.uint32(ops[OP_ALPHA_REF])
    for i in range(span):
        alpha = unorm8(values[3, i])
        order = np.uint32(alpha >= ref) + np.uint32(alpha > ref)  # 0 less, 1 equal, 2 greater
        passed[i] = passed[i] & ((func >> order) & 1 != 0)


@nb.njit(cache=True, inline="always")
def _times(x: np.int32, factor: np.int32) -> np.int32:
    """x * factor / 255 rounded, in llvmpipe's integer form (lp_build_mul_norm). Each step
    is taken back to 32 bits: Numba widens integer arithmetic to 64 bits, which LLVM would
    vectorize in 64-bit lanes, half as many a vector."""
    t = np.int32(x * factor)
    return np.int32(np.int32(t + np.int32(t >> 8) + 128) >> 8)


# Blending two channels of a pixel word at once, for the states whose factor is one value
# for every channel (``paired_factors``): the word masked by PAIR_FIELDS holds channels 0
# and 2, shifted right by 8 channels 1 and 3, each in a 16-bit field, where a product by
# an 8-bit factor and the rounding's sums stay (at most 255 * 255 + 254 + 128).
PAIR_FIELDS = np.uint32(0x00FF00FF)


@nb.njit(cache=True, inline="always")
def _times_pair(pair: np.uint32, factor: np.uint32) -> np.uint32:
    """``_times`` on both fields of a pair."""
    t = np.uint32(pair * factor)
    t = np.uint32(t + np.uint32(np.uint32(t >> np.uint32(8)) & PAIR_FIELDS) + np.uint32(0x00800080))
    return np.uint32(np.uint32(t >> np.uint32(8)) & PAIR_FIELDS)


@nb.njit(cache=True, inline="always")
def _saturated_pair(pair: np.uint32) -> np.uint32:
    """Both fields of a pair of sums (each at most 510) saturated at 255: a field's bit 8
    set makes its low byte all ones."""
    over = np.uint32(np.uint32(pair >> np.uint32(8)) & np.uint32(0x00010001))
    return np.uint32(np.uint32(pair | np.uint32(over * np.uint32(255))) & PAIR_FIELDS)


def _one_factor_for_all(code: int) -> bool:
    """Whether a factor code has one value for all four channels: zero, one, an alpha
    (the source's, the destination's, the constant's) or its complement."""
    return code >= 0 and code >> 1 in (0, 3, 4, 6)


def paired_factors(blend: tuple) -> bool:
    """Whether a key's blend state (its four factor codes and equation) adds the source
    and the destination each scaled by one factor for all channels, which the variant's
    ``pixel_combiner`` then computes two channels at a time (the common states are all so)."""
    src_rgb, dst_rgb, src_alpha, dst_alpha, equation = blend
    return (
        equation == EQ_ADD
        and (src_rgb, dst_rgb) == (src_alpha, dst_alpha)
        and _one_factor_for_all(src_rgb)
        and _one_factor_for_all(dst_rgb)
    )


# -- blending, its code made for each variant's state ------------------------------------
# A keyed variant's blend state is known when it is built: ``pixel_combiner`` picks its
# factors' and equation's functions in Python, so that Numba copies only their code into
# the kernel (inlining one function choosing among them all cost 12 s of compile a variant).


@nb.njit(cache=True, inline="always")
def _pick_zero(s, d, sa, da, cc, ca) -> np.int32:
    return np.int32(0)


@nb.njit(cache=True, inline="always")
def _pick_source(s, d, sa, da, cc, ca) -> np.int32:
    return s


@nb.njit(cache=True, inline="always")
def _pick_destination(s, d, sa, da, cc, ca) -> np.int32:
    return d


@nb.njit(cache=True, inline="always")
def _pick_source_alpha(s, d, sa, da, cc, ca) -> np.int32:
    return sa


@nb.njit(cache=True, inline="always")
def _pick_destination_alpha(s, d, sa, da, cc, ca) -> np.int32:
    return da


@nb.njit(cache=True, inline="always")
def _pick_constant(s, d, sa, da, cc, ca) -> np.int32:
    return cc


@nb.njit(cache=True, inline="always")
def _pick_constant_alpha(s, d, sa, da, cc, ca) -> np.int32:
    return ca


@nb.njit(cache=True, inline="always")
def _saturate(s, d, sa, da, cc, ca) -> np.int32:
    """GL_SRC_ALPHA_SATURATE on a color channel: min(As, 1 - Ad)."""
    return min(sa, np.int32(np.int32(255) - da))


@nb.njit(cache=True, inline="always")
def _pick_full(s, d, sa, da, cc, ca) -> np.int32:
    """GL_SRC_ALPHA_SATURATE on alpha: 1."""
    return np.int32(255)


# A factor code's value (code >> 1) as a function of one channel's source and destination,
# the alphas, the constant's channel and alpha (the second source's: 0).
_FACTOR_PICKS = (
    _pick_zero, _pick_source, _pick_destination, _pick_source_alpha,
    _pick_destination_alpha, _pick_constant, _pick_constant_alpha,
)  # fmt: skip


def factor_function(code: int, is_alpha: bool) -> Any:
    """The 8-bit blend factor of ``code`` for a color channel or alpha, as a function
    f(s, d, sa, da, cc, ca) of the channel's source and destination, the source and
    destination alphas and the blend color's channel and alpha (``_factor``'s value)."""
    if code == F_SATURATE:
        return _pick_full if is_alpha else _saturate
    group = code >> 1
    pick = _FACTOR_PICKS[group] if group < len(_FACTOR_PICKS) else _pick_zero
    if not code & 1:
        return pick

    @nb.njit(inline="always")
    def complement(s, d, sa, da, cc, ca) -> np.int32:
        return np.int32(np.int32(255) - pick(s, d, sa, da, cc, ca))

    return complement


@nb.njit(cache=True, inline="always")
def _add(s, d, fs, fd) -> np.int32:
    return min(np.int32(_times(s, fs) + _times(d, fd)), np.int32(255))


@nb.njit(cache=True, inline="always")
def _subtract(s, d, fs, fd) -> np.int32:
    return max(np.int32(_times(s, fs) - _times(d, fd)), np.int32(0))


@nb.njit(cache=True, inline="always")
def _reverse_subtract(s, d, fs, fd) -> np.int32:
    return max(np.int32(_times(d, fd) - _times(s, fs)), np.int32(0))


@nb.njit(cache=True, inline="always")
def _minimum(s, d, fs, fd) -> np.int32:
    return min(s, d)


@nb.njit(cache=True, inline="always")
def _maximum(s, d, fs, fd) -> np.int32:
    return max(s, d)


# The equations by their codes (EQ_*): one channel's source and destination by their
# factors, each product rounded, sums saturated.
_EQUATIONS = (_add, _subtract, _reverse_subtract, _minimum, _maximum)


def _channel_blender(blend: tuple) -> Any:
    """A keyed state's ``blend_word``, channel by channel."""
    src_rgb, dst_rgb, src_alpha, dst_alpha, equation, _ = blend
    fs_rgb, fd_rgb = factor_function(src_rgb, False), factor_function(dst_rgb, False)
    fs_alpha, fd_alpha = factor_function(src_alpha, True), factor_function(dst_alpha, True)
    blended = _EQUATIONS[equation]

    @nb.njit(inline="always")
    def blend_channels(source, destination, constant, state) -> np.uint32:
        shift_a = np.uint32(CHANNEL_SHIFTS[3])
        sa = np.int32((source >> shift_a) & 0xFF)
        da = np.int32((destination >> shift_a) & 0xFF)
        out = np.uint32(0)
        for c in range(3):  # (one call of each function: LLVM unrolls the loop)
            shift = np.uint32(CHANNEL_SHIFTS[c])
            s = np.int32((source >> shift) & 0xFF)
            d = np.int32((destination >> shift) & 0xFF)
            fs = fs_rgb(s, d, sa, da, constant[c], constant[3])
            fd = fd_rgb(s, d, sa, da, constant[c], constant[3])
            out |= np.uint32(blended(s, d, fs, fd)) << shift
        fs = fs_alpha(sa, da, sa, da, constant[3], constant[3])
        fd = fd_alpha(sa, da, sa, da, constant[3], constant[3])
        out |= np.uint32(blended(sa, da, fs, fd)) << shift_a
        return np.uint32(out)

    return blend_channels


def _paired_blender(blend: tuple) -> Any:
    """A keyed ``paired_factors`` state's ``blend_word``: two channels a multiply."""
    fs_all, fd_all = factor_function(blend[0], False), factor_function(blend[1], False)

    @nb.njit(inline="always")
    def blend_pairs(source, destination, constant, state) -> np.uint32:
        shift_a = np.uint32(CHANNEL_SHIFTS[3])
        sa = np.int32((source >> shift_a) & 0xFF)
        da = np.int32((destination >> shift_a) & 0xFF)
        zero = np.int32(0)  # (no such factor reads a channel of its own)
        fs = np.uint32(fs_all(zero, zero, sa, da, zero, constant[3]))
        fd = np.uint32(fd_all(zero, zero, sa, da, zero, constant[3]))
        eight = np.uint32(8)
        even = _times_pair(source & PAIR_FIELDS, fs) + _times_pair(destination & PAIR_FIELDS, fd)
        odd = _times_pair(np.uint32(source >> eight) & PAIR_FIELDS, fs) + _times_pair(
            np.uint32(destination >> eight) & PAIR_FIELDS, fd
        )
        return _saturated_pair(np.uint32(even)) | (_saturated_pair(np.uint32(odd)) << eight)

    return blend_pairs


@nb.njit(cache=True, inline="always")
def _factor(code, source, destination, source_alpha, destination_alpha, constant,
            constant_alpha, is_alpha):  # fmt: skip
    """``factor_function(code, is_alpha)``'s value with ``code`` known only when drawing
    (the variant of the uncommon states), chosen by selects."""
    group = code >> 1
    value = np.int32(0)
    value = source if group == 1 else value
    value = destination if group == 2 else value
    value = source_alpha if group == 3 else value
    value = destination_alpha if group == 4 else value
    value = constant if group == 5 else value
    value = constant_alpha if group == 6 else value
    value = np.int32(255) - value if code & 1 else value
    saturate = np.int32(255) if is_alpha else min(source_alpha, np.int32(255) - destination_alpha)
    return saturate if code == F_SATURATE else value


@nb.njit(cache=True, inline="always")
def _blended(s: np.int32, d: np.int32, fs: np.int32, fd: np.int32, equation) -> np.int32:
    """``_EQUATIONS[equation]``'s value with ``equation`` known only when drawing."""
    value = _add(s, d, fs, fd)
    value = _subtract(s, d, fs, fd) if equation == EQ_SUBTRACT else value
    value = _reverse_subtract(s, d, fs, fd) if equation == EQ_REVERSE_SUBTRACT else value
    value = _minimum(s, d, fs, fd) if equation == EQ_MIN else value
    return _maximum(s, d, fs, fd) if equation == EQ_MAX else value


@nb.njit(cache=True, inline="always")
def _blend_uniform(source: np.uint32, destination: np.uint32, constant, state) -> np.uint32:
    """The uncommon states' ``blend_word``, channel by channel, the factors and equation
    (``state``: ``blend_state``'s) read from the uniforms."""
    src_rgb, dst_rgb, src_alpha, dst_alpha, equation = state
    shift_a = np.uint32(CHANNEL_SHIFTS[3])
    source_alpha = np.int32((source >> shift_a) & 0xFF)
    destination_alpha = np.int32((destination >> shift_a) & 0xFF)
    out = np.uint32(0)
    # One call of each stage in a loop LLVM unrolls (then is_alpha is a constant too):
    # Numba inlines a stage anew at every call, its compile time growing with each.
    for c in range(4):
        shift = np.uint32(CHANNEL_SHIFTS[c])
        s = np.int32((source >> shift) & 0xFF)
        d = np.int32((destination >> shift) & 0xFF)
        is_alpha = c == 3
        fs = _factor(
            src_alpha if is_alpha else src_rgb, s, d, source_alpha, destination_alpha,
            constant[c], constant[3], is_alpha,
        )  # fmt: skip
        fd = _factor(
            dst_alpha if is_alpha else dst_rgb, s, d, source_alpha, destination_alpha,
            constant[c], constant[3], is_alpha,
        )  # fmt: skip
        out |= np.uint32(_blended(s, d, fs, fd, equation)) << shift
    return out


def pixel_combiner(blend_on: bool, blend: tuple, logic_on: bool) -> Any:
    """A variant's ``combine(word, old, ops, constant, state)``: the fragment's ``word``
    blended with the pixel ``old`` as llvmpipe blends an RGBA8 buffer (``blend_on``, by the
    key's ``blend``: its four factor codes, equation and ``paired_factors``; the blend
    color ``constant``: ``blend_color``; ``state``: ``blend_state``'s) or combined with it
    by the logic op (``logic_on``, its op from ``ops``). Blending takes source,
    destination, factors and the blend color in 8 bits, each product rounded (``_times``),
    sums saturated; with ``paired_factors``, two channels a multiply."""
    if blend[4] == BLEND_UNIFORM:
        blend_word = _blend_uniform
    elif blend[5]:
        blend_word = _paired_blender(blend)
    else:
        blend_word = _channel_blender(blend)

    @nb.njit(inline="always")
    def combine(word, old, ops, constant, state) -> np.uint32:
        if blend_on:
            word = blend_word(word, old, constant, state)
        if logic_on:
            word = logic_word(word, old, ops[OP_LOGIC])
        return word

    return combine


@nb.njit(cache=True, inline="always")
def blend_state(ops: np.ndarray, blend) -> tuple:
    """The factors and the equation to blend by: the variant's ``blend`` (the key's,
    constants, which its combiner has folded in), or for the variant of the uncommon states
    (BLEND_UNIFORM) the uniforms', read once per row (the stores to the color buffer could
    alias ``ops``: read in the loop, they would be read per pixel)."""
    if blend[4] == BLEND_UNIFORM:
        return (
            ops[OP_SRC_RGB], ops[OP_DST_RGB], ops[OP_SRC_ALPHA], ops[OP_DST_ALPHA],
            ops[OP_EQUATION],
        )  # fmt: skip
    return (
        np.int64(blend[0]), np.int64(blend[1]), np.int64(blend[2]), np.int64(blend[3]),
        np.int64(blend[4]),
    )  # fmt: skip


@nb.njit(cache=True, inline="always")
def blend_color(ops: np.ndarray) -> tuple:
    """The blend color's 8-bit channels, read from the uniforms once per row."""
    return (
        np.int32(ops[OP_BLEND_COLOR]),
        np.int32(ops[OP_BLEND_COLOR + 1]),
        np.int32(ops[OP_BLEND_COLOR + 2]),
        np.int32(ops[OP_BLEND_COLOR + 3]),
    )


@nb.njit(cache=True, inline="always")
def logic_word(source: np.uint32, destination: np.uint32, op: np.int64) -> np.uint32:
    """The logic op on whole pixel words: op (GL_CLEAR .. GL_SET, less GL_CLEAR) is the
    truth table, bit 0 the result for source 1 and destination 1, bit 1 for 1 and 0, bit 2
    for 0 and 1, bit 3 for 0 and 0."""
    full = np.uint32(0xFFFFFFFF)
    out = source & destination if op & 1 else np.uint32(0)
    out |= source & ~destination if op & 2 else np.uint32(0)
    out |= ~source & destination if op & 4 else np.uint32(0)
    out |= ~source & ~destination & full if op & 8 else np.uint32(0)
    return out


def color_mask_bits(color_mask: tuple) -> int:
    """The bytes of a pixel word the color mask lets a write change."""
    kept = 0
    for c, enabled in enumerate(color_mask):
        if enabled:
            kept |= 0xFF << CHANNEL_SHIFTS[c]
    return kept


# Per-pixel lighting: the fragments that pass the tests are gathered, PHONG_BATCH at a
# time (their scratch stays in the cache), lit together by lighting.shade_points, and
# written in the order they passed.
PHONG_BATCH = 128


@nb.njit(cache=True, inline="always")
def load_fragment(points, k, planes, t, fx, fy, rw) -> None:
    """Per-pixel lighting's point k: the perspective-correct eye position and normal
    (renormalized), and the vertex color for color material (``rw``: 1/w there)."""
    at = PLANE_ATTRIBUTES
    px = evaluate(planes, t, at + PHONG_EYE, fx, fy) * rw
    py = evaluate(planes, t, at + PHONG_EYE + 1, fx, fy) * rw
    pz = evaluate(planes, t, at + PHONG_EYE + 2, fx, fy) * rw
    nx = evaluate(planes, t, at + PHONG_NORMAL, fx, fy) * rw
    ny = evaluate(planes, t, at + PHONG_NORMAL + 1, fx, fy) * rw
    nz = evaluate(planes, t, at + PHONG_NORMAL + 2, fx, fy) * rw
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    inv = 1.0 / length if length > 0.0 else 0.0
    vertex_color = (
        np.float64(evaluate(planes, t, at + PHONG_COLOR, fx, fy) * rw),
        np.float64(evaluate(planes, t, at + PHONG_COLOR + 1, fx, fy) * rw),
        np.float64(evaluate(planes, t, at + PHONG_COLOR + 2, fx, fy) * rw),
        np.float64(evaluate(planes, t, at + PHONG_COLOR + 3, fx, fy) * rw),
    )
    load_point(points, k, (px, py, pz), (nx * inv, ny * inv, nz * inv), vertex_color)


@nb.njit(cache=True, inline="always")
def lit_alpha(planes, t, x_first, span, fy, rw, face, material, model, values) -> None:
    """values[3, :span]: the alpha per-pixel lighting gives the row's fragments (lighting
    leaves it the diffuse alpha: the material's, or the vertex color's where color
    material tracks the diffuse term), clamped, for the alpha test before lighting."""
    tracked = model[P_TRACK + 4 * face + 1] != 0.0
    for i in range(span):
        fx = np.float32(x_first + i)
        vertex = np.float64(evaluate(planes, t, PLANE_ATTRIBUTES + PHONG_COLOR + 3, fx, fy) * rw[i])
        alpha = vertex if tracked else material[M_DIFFUSE + 3]
        values[3, i] = np.float32(min(max(alpha, 0.0), 1.0))


@nb.njit(cache=True, inline="always")
def light_fragments(
    points, lit, at, rows, sides, count, lights, model, materials, color32, kept, ops,
    blend_on, blend, logic_on, combine_pixel, factors, fog_on, fog, textured, combines, texels,
    env_colors,
) -> None:  # fmt: skip
    """Light the ``count`` gathered fragments, each with its primitive's material row and
    face, and write them (``store_word``, blended or combined by the logic op through
    ``combine_pixel``, ``pixel_combiner``'s): primary (``textured``: combined by the units'
    ``combines`` with the fragment's texels, texels[:, :, k]) plus secondary, each clamped,
    in float32, fogged by their ``factors`` (``fog_on``)."""
    load_terms(points, count, materials, rows, sides, model)
    shade_points(points, count, lights, model, lit)
    if textured:
        combine_lit(combines, lit, texels, count, env_colors)
    state, constant = blend_state(ops, blend), blend_color(ops)
    zero, one = 0.0, 1.0
    for k in range(count):
        rgba = (
            np.float32(min(max(lit[0, k], zero), one)) + np.float32(min(max(lit[4, k], zero), one)),
            np.float32(min(max(lit[1, k], zero), one)) + np.float32(min(max(lit[5, k], zero), one)),
            np.float32(min(max(lit[2, k], zero), one)) + np.float32(min(max(lit[6, k], zero), one)),
            np.float32(min(max(lit[3, k], zero), one)) + np.float32(min(max(lit[7, k], zero), one)),
        )
        if fog_on:
            f = factors[k]
            rgba = (
                fogged(rgba[0], f, fog[FOG_COLOR]),
                fogged(rgba[1], f, fog[FOG_COLOR + 1]),
                fogged(rgba[2], f, fog[FOG_COLOR + 2]),
                rgba[3],
            )
        pixel = np.uint64(at[k])
        word = color_word(rgba[0], rgba[1], rgba[2], rgba[3])
        if blend_on or logic_on:
            word = combine_pixel(word, color32[pixel], ops, constant, state)
        store_word(color32, pixel, True, word, kept)

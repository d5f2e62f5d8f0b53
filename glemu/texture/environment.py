"""The texture environment (GL 2.1 section 3.9.13, GL 1.5 section 3.8.13), as Mesa 22.3's
fixed-function fragment shader evaluates it.

Mesa turns every environment mode into a combiner (``texstate.c: calculate_derived_texenv``:
the legacy modes, per base format, become combiner functions with fixed sources), and
``ff_fragment_shader.cpp`` writes each unit's combiner as float32 arithmetic: each
argument is its source's color or alpha, or one minus it; the function; then, where the
function can leave [0, 1] (ADD, ADD_SIGNED, SUBTRACT, DOT3, the ATI and NV ones), a clamp,
or where a scale is set, the product by the scale clamped (MESA_NOTES_TIER2 section 6).

``derived_combine`` gives a unit's combiner as a ``Combine`` of small ints, hashable: a
fragment kernel's key holds one per enabled unit, so that its code has only that
combiner's arithmetic. ``combine_row`` and ``combine_fragment`` evaluate it (Numba,
float32), ``combine_lit`` on fragments lit per pixel; with the ``Combine`` a constant of
the kernel's closure, LLVM folds every choice.
Only those two are inlined by Numba: its inlining of the small helpers at every call made
one variant's compile take minutes; LLVM inlines them. ``env_mode`` and
``combine_parameter`` are glTexEnv's validation (``texenv.c``), ``combine_value`` its query.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba as nb
import numpy as np

from ..core import enums as E

# The extensions' enums Mesa 22.3 llvmpipe exposes for the combiner (EXT_texture_env_dot3,
# ATI_texture_env_combine3, NV_texture_env_combine4), which glemu.core.enums (core GL) lacks.
GL_REPLACE_EXT = 0x8062
GL_COMBINE4_NV = 0x8503
GL_SOURCE3_RGB_NV, GL_SOURCE3_ALPHA_NV = 0x8583, 0x858B
GL_OPERAND3_RGB_NV, GL_OPERAND3_ALPHA_NV = 0x8593, 0x859B
GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x8740, 0x8741
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_RG = 0x8227

# Texture units a combiner source may name (GL_TEXTURE0 + n, ARB_texture_env_crossbar):
# Mesa's GL_MAX_TEXTURE_UNITS.
MAX_UNITS = 8

# Combiner functions. DOT3_RGB_EXT and DOT3_RGBA_EXT are the ARB ones without the scales
# (``derived_combine`` clears them); NV_texture_env_combine4 makes ADD and ADD_SIGNED sums
# of two products.
FN_REPLACE, FN_MODULATE, FN_ADD, FN_ADD_SIGNED, FN_INTERPOLATE, FN_SUBTRACT = 0, 1, 2, 3, 4, 5
FN_DOT3_RGB, FN_DOT3_RGBA = 6, 7
FN_MODULATE_ADD, FN_MODULATE_SIGNED_ADD, FN_MODULATE_SUBTRACT = 8, 9, 10
FN_ADD_PRODUCTS, FN_ADD_PRODUCTS_SIGNED = 11, 12
# How many arguments each function reads, and whether its result is clamped to [0, 1]
# (ff_fragment_shader.cpp: need_saturate; the others cannot leave it).
ARGUMENTS = (1, 2, 2, 2, 3, 2, 2, 2, 3, 3, 3, 4, 4)
SATURATED = (False, False, True, True, False, True, True, True, True, True, True, True, True)

# Argument sources: the unit's own texel, the environment color, the fragment's primary
# color, the previous unit's result, 0, 1, and unit n's texel (SRC_UNIT0 + n).
SRC_TEXTURE, SRC_CONSTANT, SRC_PRIMARY, SRC_PREVIOUS, SRC_ZERO, SRC_ONE = 0, 1, 2, 3, 4, 5
SRC_UNIT0 = 8
# Operands: bit 1 takes the source's alpha rather than its color, bit 0 one minus it.
OPERAND_COLOR, OPERAND_ONE_MINUS_COLOR, OPERAND_ALPHA, OPERAND_ONE_MINUS_ALPHA = 0, 1, 2, 3


class Combine(NamedTuple):
    """A unit's combiner as Mesa derives it, in the codes above. Arguments a function does
    not read are (SRC_ZERO, OPERAND_COLOR / OPERAND_ALPHA), so that states which compute
    the same share one key; with FN_DOT3_RGBA the alpha combiner is unused (REPLACE of
    zero). The shifts are log2 of the scales, 0 where the function ignores its scale."""

    rgb_function: int
    alpha_function: int
    rgb_source0: int
    rgb_source1: int
    rgb_source2: int
    rgb_source3: int
    rgb_operand0: int
    rgb_operand1: int
    rgb_operand2: int
    rgb_operand3: int
    alpha_source0: int
    alpha_source1: int
    alpha_source2: int
    alpha_source3: int
    alpha_operand0: int
    alpha_operand1: int
    alpha_operand2: int
    alpha_operand3: int
    rgb_shift: int
    alpha_shift: int


# Where the fields of each kind start in a Combine.
RGB_SOURCES, RGB_OPERANDS, ALPHA_SOURCES, ALPHA_OPERANDS = 2, 6, 10, 14


class CombineState(NamedTuple):
    """A unit's GL_COMBINE state as glTexEnv sets it, in GL enums (four arguments: the
    fourth is NV_texture_env_combine4's), with Mesa's defaults (``texstate.c:
    default_combine_state``; the fourth source is GL_CONSTANT there)."""

    combine_rgb: int = E.GL_MODULATE
    combine_alpha: int = E.GL_MODULATE
    source_rgb: tuple = (E.GL_TEXTURE, E.GL_PREVIOUS, E.GL_CONSTANT, E.GL_CONSTANT)
    source_alpha: tuple = (E.GL_TEXTURE, E.GL_PREVIOUS, E.GL_CONSTANT, E.GL_CONSTANT)
    operand_rgb: tuple = (E.GL_SRC_COLOR, E.GL_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_SRC_ALPHA)
    operand_alpha: tuple = (E.GL_SRC_ALPHA, E.GL_SRC_ALPHA, E.GL_SRC_ALPHA, E.GL_SRC_ALPHA)
    rgb_scale: int = 1
    alpha_scale: int = 1


COMBINE_DEFAULTS = CombineState()

_FUNCTIONS = {
    E.GL_REPLACE: FN_REPLACE,
    E.GL_MODULATE: FN_MODULATE,
    E.GL_ADD: FN_ADD,
    E.GL_ADD_SIGNED: FN_ADD_SIGNED,
    E.GL_INTERPOLATE: FN_INTERPOLATE,
    E.GL_SUBTRACT: FN_SUBTRACT,
    E.GL_DOT3_RGB: FN_DOT3_RGB,
    E.GL_DOT3_RGBA: FN_DOT3_RGBA,
    GL_DOT3_RGB_EXT: FN_DOT3_RGB,
    GL_DOT3_RGBA_EXT: FN_DOT3_RGBA,
    GL_MODULATE_ADD_ATI: FN_MODULATE_ADD,
    GL_MODULATE_SIGNED_ADD_ATI: FN_MODULATE_SIGNED_ADD,
    GL_MODULATE_SUBTRACT_ATI: FN_MODULATE_SUBTRACT,
}
_SOURCES = {
    E.GL_TEXTURE: SRC_TEXTURE,
    E.GL_CONSTANT: SRC_CONSTANT,
    E.GL_PRIMARY_COLOR: SRC_PRIMARY,
    E.GL_PREVIOUS: SRC_PREVIOUS,
    E.GL_ZERO: SRC_ZERO,
    E.GL_ONE: SRC_ONE,
    **{E.GL_TEXTURE0 + n: SRC_UNIT0 + n for n in range(MAX_UNITS)},
}
_OPERANDS = {
    E.GL_SRC_COLOR: OPERAND_COLOR,
    E.GL_ONE_MINUS_SRC_COLOR: OPERAND_ONE_MINUS_COLOR,
    E.GL_SRC_ALPHA: OPERAND_ALPHA,
    E.GL_ONE_MINUS_SRC_ALPHA: OPERAND_ONE_MINUS_ALPHA,
}
_SHIFTS = {1: 0, 2: 1, 4: 2}

# The base formats of GL 1.x textures (and GL_RED, GL_RG, which Mesa groups with RGB).
BASE_FORMATS = (
    E.GL_ALPHA,
    E.GL_LUMINANCE,
    E.GL_LUMINANCE_ALPHA,
    E.GL_INTENSITY,
    E.GL_RGB,
    E.GL_RGBA,
    E.GL_RED,
    GL_RG,
)
_WITHOUT_ALPHA = (E.GL_LUMINANCE, E.GL_RED, GL_RG, E.GL_RGB)


def _legacy_state(env_mode: int, base_format: int) -> CombineState:
    """The combine state a legacy mode stands for with a texture of ``base_format``
    (calculate_derived_texenv). Where GL 1.5 leaves the result undefined (DECAL with A, L,
    LA, I), Mesa keeps the fragment's color, as NV_texture_shader defines it."""
    s = COMBINE_DEFAULTS
    source_rgb, source_alpha = list(s.source_rgb), list(s.source_alpha)
    operand_rgb, operand_alpha = list(s.operand_rgb), list(s.operand_alpha)
    if base_format == E.GL_ALPHA:
        source_rgb[0] = E.GL_PREVIOUS
    elif base_format in _WITHOUT_ALPHA:
        source_alpha[0] = E.GL_PREVIOUS
    mode = E.GL_REPLACE if env_mode == GL_REPLACE_EXT else env_mode
    if mode in (E.GL_REPLACE, E.GL_MODULATE):
        mode_rgb = E.GL_REPLACE if base_format == E.GL_ALPHA else mode
        mode_alpha = mode
    elif mode == E.GL_DECAL:
        mode_rgb, mode_alpha = E.GL_INTERPOLATE, E.GL_REPLACE
        source_alpha[0] = E.GL_PREVIOUS
        if base_format in (E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY):
            source_rgb[0] = E.GL_PREVIOUS
        elif base_format in _WITHOUT_ALPHA:
            mode_rgb = E.GL_REPLACE  # Ct
        else:  # RGBA: Cf (1 - At) + Ct At
            source_rgb[2] = E.GL_TEXTURE
    elif mode == E.GL_BLEND:
        mode_rgb, mode_alpha = E.GL_INTERPOLATE, E.GL_MODULATE
        if base_format == E.GL_ALPHA:
            mode_rgb = E.GL_REPLACE
        else:  # Cc Ct + Cf (1 - Ct)
            if base_format == E.GL_INTENSITY:  # and Ac It + Af (1 - It)
                mode_alpha = E.GL_INTERPOLATE
                source_alpha[0] = E.GL_CONSTANT
                operand_alpha[2] = E.GL_SRC_ALPHA
            source_rgb[2] = source_alpha[2] = E.GL_TEXTURE
            source_rgb[0] = E.GL_CONSTANT
            operand_rgb[2] = E.GL_SRC_COLOR
    elif mode == E.GL_ADD:
        mode_rgb = E.GL_REPLACE if base_format == E.GL_ALPHA else E.GL_ADD
        mode_alpha = E.GL_ADD if base_format == E.GL_INTENSITY else E.GL_MODULATE
    else:
        raise ValueError(f"not a texture environment mode: {env_mode:#x}")
    # A combiner whose first argument is the previous color is its replacement.
    return CombineState(
        mode_rgb if source_rgb[0] != E.GL_PREVIOUS else E.GL_REPLACE,
        mode_alpha if source_alpha[0] != E.GL_PREVIOUS else E.GL_REPLACE,
        tuple(source_rgb),
        tuple(source_alpha),
        tuple(operand_rgb),
        tuple(operand_alpha),
    )


def derived_combine(
    env_mode: int, base_format: int, state: CombineState = COMBINE_DEFAULTS
) -> Combine:
    """The combiner of a unit whose GL_TEXTURE_ENV_MODE is ``env_mode`` and whose texture's
    base format (of its base level; a depth texture's GL_DEPTH_TEXTURE_MODE) is
    ``base_format``: its GL_COMBINE ``state`` under GL_COMBINE or GL_COMBINE4_NV, else the
    legacy mode's combiner for that format (with scales of 1)."""
    if base_format not in BASE_FORMATS:
        raise ValueError(f"not a base format: {base_format:#x}")
    if env_mode not in (E.GL_COMBINE, GL_COMBINE4_NV):
        state = _legacy_state(env_mode, base_format)
    rgb, alpha = _FUNCTIONS[state.combine_rgb], _FUNCTIONS[state.combine_alpha]
    if env_mode == GL_COMBINE4_NV:
        rgb = {FN_ADD: FN_ADD_PRODUCTS, FN_ADD_SIGNED: FN_ADD_PRODUCTS_SIGNED}.get(rgb, rgb)
        alpha = {FN_ADD: FN_ADD_PRODUCTS, FN_ADD_SIGNED: FN_ADD_PRODUCTS_SIGNED}.get(alpha, alpha)
    rgb_shift, alpha_shift = _SHIFTS[state.rgb_scale], _SHIFTS[state.alpha_scale]
    if state.combine_rgb in (GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT):
        rgb_shift = 0  # the EXT forms ignore GL_RGB_SCALE (emit_texenv)
    if state.combine_rgb == GL_DOT3_RGBA_EXT:
        alpha_shift = 0  # and DOT3_RGBA_EXT GL_ALPHA_SCALE too
    rgb_args = [
        (_SOURCES[state.source_rgb[i]], _OPERANDS[state.operand_rgb[i]])
        if i < ARGUMENTS[rgb]
        else (SRC_ZERO, OPERAND_COLOR)
        for i in range(4)
    ]
    alpha_used = 0 if rgb == FN_DOT3_RGBA else ARGUMENTS[alpha]
    if rgb == FN_DOT3_RGBA:
        alpha = FN_REPLACE
    alpha_args = [
        (_SOURCES[state.source_alpha[i]], _OPERANDS[state.operand_alpha[i]])
        if i < alpha_used
        else (SRC_ZERO, OPERAND_ALPHA)
        for i in range(4)
    ]
    return Combine(
        rgb,
        alpha,
        *(s for s, _ in rgb_args),
        *(o for _, o in rgb_args),
        *(s for s, _ in alpha_args),
        *(o for _, o in alpha_args),
        rgb_shift,
        alpha_shift,
    )


def placed(combine: Combine, place: int, places: dict[int, int]) -> Combine:
    """The combiner of the unit at ``place`` among a draw's units that apply a texture
    (``places``: each such unit's place by its number), as the kernels take it: its
    crossbar sources name units by their places, its own as GL_TEXTURE, and a unit that
    applies none reads as zeros (``ff_fragment_shader.c: load_texture``)."""

    def source(s: int) -> int:
        if not SRC_UNIT0 <= s < SRC_UNIT0 + MAX_UNITS:
            return s
        other = places.get(s - SRC_UNIT0)
        if other is None:
            return SRC_ZERO
        return SRC_TEXTURE if other == place else SRC_UNIT0 + other

    fields = list(combine)
    for at in (*range(RGB_SOURCES, RGB_SOURCES + 4), *range(ALPHA_SOURCES, ALPHA_SOURCES + 4)):
        fields[at] = source(fields[at])
    return Combine(*fields)


# -- the combiner in float32 ---------------------------------------------------------------


@nb.njit(cache=True)
def _source(source, unit, previous, primary, texels, k, env):
    """A source's RGBA for fragment k (``env``: the unit's environment color)."""
    zero, one = np.float32(0.0), np.float32(1.0)
    if source == SRC_PREVIOUS:
        return previous
    if source == SRC_PRIMARY:
        return primary
    if source == SRC_CONSTANT:
        return env
    if source == SRC_ZERO:
        return (zero, zero, zero, zero)
    if source == SRC_ONE:
        return (one, one, one, one)
    n = unit if source == SRC_TEXTURE else source - SRC_UNIT0
    return (texels[n, 0, k], texels[n, 1, k], texels[n, 2, k], texels[n, 3, k])


# Mesa's shader reaches llvmpipe through NIR's algebraic passes, which fold the combiner's
# constants (GL_ZERO and GL_ONE sources, the 1 of 1 - x, the -0.5 of the signed functions)
# as nir_opt_algebraic.py does: c1 + (b + c2) becomes (c1 + c2) + b, c1 + -(b + c2)
# becomes (c1 - c2) + -b, x + 0 and x * 1 become x, x * 0 becomes 0, and (a + b) + c with
# a and b not constants becomes (a + c) + b, or (b + c) + a where a alone is a product (a
# product is kept last, for a fused multiply-add). So ADD_SIGNED(1, x) is 0.5 + x,
# ADD_SIGNED(x, y) (x - 0.5) + y, MODULATE_SIGNED_ADD(a, 1 - x, c) (0.5 - x) + a c and
# INTERPOLATE's 1 - (1 - x) is x. The arithmetic below follows them on terms (kind, k, v):
# a constant k (TERM_CONSTANT), a sum k + v of a constant and a value (TERM_AFFINE, kept
# apart so that a later constant folds into k), a value v (TERM_VALUE) or a product v
# (TERM_PRODUCT).
TERM_CONSTANT, TERM_AFFINE, TERM_VALUE, TERM_PRODUCT = 0, 1, 2, 3


@nb.njit(cache=True)
def _term(kind, k, v):
    return (np.int64(kind), np.float32(k), np.float32(v))


@nb.njit(cache=True)
def _value(t):
    """A term's float32 value: k + v rounded once for a sum."""
    if t[0] == TERM_CONSTANT:
        return t[1]
    return np.float32(t[1] + t[2]) if t[0] == TERM_AFFINE else t[2]


@nb.njit(cache=True)
def _folded(k, t):
    """k + t for a constant k and a term t that is not one."""
    if t[0] == TERM_AFFINE:
        c = np.float32(k + t[1])
        return _term(TERM_VALUE, 0.0, t[2]) if c == 0 else _term(TERM_AFFINE, c, t[2])
    return _term(TERM_AFFINE, k, t[2])


@nb.njit(cache=True)
def _add(x, y):
    if x[0] == TERM_CONSTANT and y[0] == TERM_CONSTANT:
        return _term(TERM_CONSTANT, np.float32(x[1] + y[1]), 0.0)
    if x[0] == TERM_CONSTANT:
        return y if x[1] == 0 else _folded(x[1], y)
    if y[0] == TERM_CONSTANT:
        return x if y[1] == 0 else _folded(y[1], x)
    return _term(TERM_VALUE, 0.0, np.float32(_value(x) + _value(y)))


@nb.njit(cache=True)
def _negated(t):
    """-t: -(k + v) is -k + -v, rounded alike."""
    return _term(t[0], -t[1], -t[2])


@nb.njit(cache=True)
def _times(x, y):
    if x[0] == TERM_CONSTANT and y[0] == TERM_CONSTANT:
        return _term(TERM_CONSTANT, np.float32(x[1] * y[1]), 0.0)
    if x[0] == TERM_CONSTANT and (x[1] == 0 or x[1] == 1):
        return _term(TERM_CONSTANT, 0.0, 0.0) if x[1] == 0 else y
    if y[0] == TERM_CONSTANT and (y[1] == 0 or y[1] == 1):
        return _term(TERM_CONSTANT, 0.0, 0.0) if y[1] == 0 else x
    return _term(TERM_PRODUCT, 0.0, np.float32(_value(x) * _value(y)))


@nb.njit(cache=True)
def _signed_sum(x, y):
    """(x + y) - 0.5, the signed functions' sum: where neither is a constant, the -0.5
    joins x first, or y if x alone is a product."""
    half = _term(TERM_CONSTANT, -0.5, 0.0)
    if x[0] == TERM_CONSTANT or y[0] == TERM_CONSTANT:
        return _add(_add(x, y), half)
    if x[0] == TERM_PRODUCT and y[0] != TERM_PRODUCT:
        return _add(_add(y, half), x)
    return _add(_add(x, half), y)


@nb.njit(cache=True)
def _argument(combine, at, c, unit, previous, primary, texels, k, env):
    """Channel c of the argument whose source is field ``at`` of ``combine`` (its operand
    four fields on), as a term: the source's channel c or its alpha, or 1 - it."""
    source, operand = combine[at], combine[at + 4]
    one_minus = operand & 1 != 0
    if source == SRC_ZERO or source == SRC_ONE:
        constant = np.float32(1.0) if (source == SRC_ONE) != one_minus else np.float32(0.0)
        return _term(TERM_CONSTANT, constant, 0.0)
    rgba = _source(source, unit, previous, primary, texels, k, env)
    x = rgba[3] if operand >= OPERAND_ALPHA else rgba[c]
    return _term(TERM_AFFINE, 1.0, -x) if one_minus else _term(TERM_VALUE, 0.0, x)


@nb.njit(cache=True)
def _function(fn, a, b, c, d):
    """A function other than DOT3 on one channel's argument terms, as the shader writes
    it (ff_fragment_shader.cpp: emit_combine); its float32 value."""
    if fn == FN_REPLACE:
        t = a
    elif fn == FN_MODULATE:
        t = _times(a, b)
    elif fn == FN_ADD:
        t = _add(a, b)
    elif fn == FN_ADD_SIGNED:
        t = _signed_sum(a, b)
    elif fn == FN_INTERPOLATE:  # a c + b (1 - c)
        t = _add(_times(a, c), _times(b, _add(_term(TERM_CONSTANT, 1.0, 0.0), _negated(c))))
    elif fn == FN_SUBTRACT:
        t = _add(a, _negated(b))
    elif fn == FN_MODULATE_ADD:
        t = _add(_times(a, c), b)
    elif fn == FN_MODULATE_SIGNED_ADD:
        t = _signed_sum(_times(a, c), b)
    elif fn == FN_MODULATE_SUBTRACT:
        t = _add(_times(a, c), _negated(b))
    elif fn == FN_ADD_PRODUCTS:
        t = _add(_times(a, b), _times(c, d))
    else:
        t = _signed_sum(_times(a, b), _times(c, d))
    return _value(t)


@nb.njit(cache=True)
def _signed(x):
    """A DOT3 argument's channel taken from [0, 1] to [-1, 1]: x 2 - 1."""
    return np.float32(np.float32(x * np.float32(2.0)) - np.float32(1.0))


@nb.njit(cache=True)
def _saturate(x):
    return min(max(x, np.float32(0.0)), np.float32(1.0))


@nb.njit(cache=True)
def _finish(x, shift, saturated, shifted):
    """A result scaled by 2^shift and clamped when the unit has a scale (``shifted``: the
    shader then clamps all four channels), else clamped where its function needs it."""
    if shifted:
        return _saturate(np.float32(x * np.float32(1 << shift)))
    return _saturate(x) if saturated else x


@nb.njit(cache=True)
def _channel(combine, fn, c, unit, previous, primary, texels, k, env):
    """RGB channel c of a function other than DOT3."""
    at = RGB_SOURCES
    return _function(
        fn,
        _argument(combine, at, c, unit, previous, primary, texels, k, env),
        _argument(combine, at + 1, c, unit, previous, primary, texels, k, env),
        _argument(combine, at + 2, c, unit, previous, primary, texels, k, env),
        _argument(combine, at + 3, c, unit, previous, primary, texels, k, env),
    )


@nb.njit(cache=True, inline="always")
def combine_fragment(combine, unit, previous, primary, texels, k, env):
    """Unit ``unit``'s combiner on fragment k: ``previous`` and ``primary`` are its
    previous unit's result and its primary color (RGBA float32 tuples), ``texels`` the
    units' filtered texels (units, 4, n) float32, ``env`` the unit's environment color (a
    tuple). The RGBA result, as a tuple."""
    fn, alpha_fn = combine.rgb_function, combine.alpha_function
    channels = (np.float32(0.0), np.float32(0.0), np.float32(0.0))
    if fn == FN_DOT3_RGB or fn == FN_DOT3_RGBA:
        dot = np.float32(0.0)
        for c in range(3):
            first = _argument(combine, RGB_SOURCES, c, unit, previous, primary, texels, k, env)
            second = _argument(combine, RGB_SOURCES + 1, c, unit, previous, primary, texels, k, env)
            product = np.float32(_signed(_value(first)) * _signed(_value(second)))
            dot = product if c == 0 else np.float32(dot + product)
        channels = (dot, dot, dot)
    else:
        r = _channel(combine, fn, 0, unit, previous, primary, texels, k, env)
        g = _channel(combine, fn, 1, unit, previous, primary, texels, k, env)
        b = _channel(combine, fn, 2, unit, previous, primary, texels, k, env)
        channels = (r, g, b)
    if fn == FN_DOT3_RGBA:
        alpha = channels[0]
        alpha_saturated = True
    else:
        at = ALPHA_SOURCES
        alpha = _function(
            alpha_fn,
            _argument(combine, at, 3, unit, previous, primary, texels, k, env),
            _argument(combine, at + 1, 3, unit, previous, primary, texels, k, env),
            _argument(combine, at + 2, 3, unit, previous, primary, texels, k, env),
            _argument(combine, at + 3, 3, unit, previous, primary, texels, k, env),
        )
        alpha_saturated = SATURATED[alpha_fn]
    rgb_shift, alpha_shift = combine.rgb_shift, combine.alpha_shift
    shifted = rgb_shift != 0 or alpha_shift != 0
    saturated = SATURATED[fn]
    return (
        _finish(channels[0], rgb_shift, saturated, shifted),
        _finish(channels[1], rgb_shift, saturated, shifted),
        _finish(channels[2], rgb_shift, saturated, shifted),
        _finish(alpha, alpha_shift, alpha_saturated, shifted),
    )


@nb.njit(cache=True, inline="always")
def combine_row(combine, unit, values, primary, texels, env_colors, span) -> None:
    """Unit ``unit``'s combiner over a row: ``values`` (4, >= span) float32 holds the
    previous unit's results (the fragments' colors for the first unit) and takes this
    unit's; ``primary`` (4, >= span) the fragments' primary colors (``values`` itself
    may be passed when no later unit reads them: each fragment's sources are read before
    its result is written); ``texels`` (units, 4, >= span) each unit's filtered texels;
    ``env_colors`` (units, 4) float32 the units' GL_TEXTURE_ENV_COLOR, clamped."""
    env = (
        env_colors[unit, 0],
        env_colors[unit, 1],
        env_colors[unit, 2],
        env_colors[unit, 3],
    )
    for k in range(span):
        previous = (values[0, k], values[1, k], values[2, k], values[3, k])
        incoming = (primary[0, k], primary[1, k], primary[2, k], primary[3, k])
        out = combine_fragment(combine, unit, previous, incoming, texels, k, env)
        values[0, k] = out[0]
        values[1, k] = out[1]
        values[2, k] = out[2]
        values[3, k] = out[3]


@nb.njit(cache=True)
def combine_lit(combines, lit, texels, count, env_colors) -> None:
    """The units' combiners (``combines``, in turn) on ``count`` fragments lit per pixel:
    lit[0:4, :count] (float64, the lit primary colors) clamped to float32 and replaced by
    the results; ``texels`` (units, 4, >= count) the fragments' filtered texels. A function
    of its own, as kernels' texture_colors is: compiled once, not into every per-pixel
    lighting variant."""
    for k in range(count):
        primary = (
            np.float32(min(max(lit[0, k], 0.0), 1.0)),
            np.float32(min(max(lit[1, k], 0.0), 1.0)),
            np.float32(min(max(lit[2, k], 0.0), 1.0)),
            np.float32(min(max(lit[3, k], 0.0), 1.0)),
        )
        out = primary
        for u in range(len(combines)):
            env = (env_colors[u, 0], env_colors[u, 1], env_colors[u, 2], env_colors[u, 3])
            out = combine_fragment(combines[u], u, out, primary, texels, k, env)
        for c in range(4):
            lit[c, k] = out[c]


# -- glTexEnv's combiner parameters (texenv.c) ------------------------------------------------

COMBINE_FUNCTIONS = tuple(_FUNCTIONS)
# DOT3 makes RGB only (set_combiner_mode).
ALPHA_FUNCTIONS = tuple(
    f
    for f in _FUNCTIONS
    if f not in (E.GL_DOT3_RGB, E.GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT)
)
ENV_MODES = (
    E.GL_MODULATE,
    E.GL_DECAL,
    E.GL_BLEND,
    E.GL_REPLACE,
    E.GL_ADD,
    E.GL_COMBINE,
    GL_COMBINE4_NV,
)
_SOURCE_PNAMES = (E.GL_SOURCE0_RGB, E.GL_SOURCE1_RGB, E.GL_SOURCE2_RGB, GL_SOURCE3_RGB_NV)
_SOURCE_ALPHA_PNAMES = (
    E.GL_SOURCE0_ALPHA,
    E.GL_SOURCE1_ALPHA,
    E.GL_SOURCE2_ALPHA,
    GL_SOURCE3_ALPHA_NV,
)
_OPERAND_PNAMES = (E.GL_OPERAND0_RGB, E.GL_OPERAND1_RGB, E.GL_OPERAND2_RGB, GL_OPERAND3_RGB_NV)
_OPERAND_ALPHA_PNAMES = (
    E.GL_OPERAND0_ALPHA,
    E.GL_OPERAND1_ALPHA,
    E.GL_OPERAND2_ALPHA,
    GL_OPERAND3_ALPHA_NV,
)
COMBINE_PNAMES = (
    E.GL_COMBINE_RGB,
    E.GL_COMBINE_ALPHA,
    *_SOURCE_PNAMES,
    *_SOURCE_ALPHA_PNAMES,
    *_OPERAND_PNAMES,
    *_OPERAND_ALPHA_PNAMES,
    E.GL_RGB_SCALE,
    E.GL_ALPHA_SCALE,
)


def enum_parameter(value: float) -> int:
    """glTexEnv's float parameter as the enum Mesa reads, (GLint) param: truncated toward
    zero; NaN and values past int32 become x86's INT_MIN, no enum."""
    if not math.isfinite(value) or not -(2.0**31) <= value < 2.0**31:
        return -(2**31)
    return int(value)


def env_mode(value: float) -> int | None:
    """The GL_TEXTURE_ENV_MODE stored for a parameter, or None for GL_INVALID_ENUM
    (GL_REPLACE_EXT is stored as GL_REPLACE)."""
    mode = enum_parameter(value)
    mode = E.GL_REPLACE if mode == GL_REPLACE_EXT else mode
    return mode if mode in ENV_MODES else None


def combine_parameter(
    state: CombineState, pname: int, value: float, units: int = MAX_UNITS
) -> tuple[CombineState, int]:
    """glTexEnv(GL_TEXTURE_ENV, pname, value) for one of COMBINE_PNAMES, as Mesa 22.3
    takes it: the new state and GL_NO_ERROR, or the state unchanged and the error
    (GL_INVALID_ENUM for a value the pname does not take, GL_INVALID_VALUE for a scale
    other than 1, 2 or 4, compared as a float: glTexEnvf(GL_RGB_SCALE, 2.5) is an error).
    ``units``: how many units a GL_TEXTUREn source may name. Mesa takes these whatever
    the mode; they apply under GL_COMBINE."""
    no_error = E.GL_NO_ERROR
    if pname in (E.GL_RGB_SCALE, E.GL_ALPHA_SCALE):
        if value not in (1.0, 2.0, 4.0):
            return state, E.GL_INVALID_VALUE
        field = "rgb_scale" if pname == E.GL_RGB_SCALE else "alpha_scale"
        return state._replace(**{field: int(value)}), no_error
    param = enum_parameter(value)
    if pname == E.GL_COMBINE_RGB:
        if param not in COMBINE_FUNCTIONS:
            return state, E.GL_INVALID_ENUM
        return state._replace(combine_rgb=param), no_error
    if pname == E.GL_COMBINE_ALPHA:
        if param not in ALPHA_FUNCTIONS:
            return state, E.GL_INVALID_ENUM
        return state._replace(combine_alpha=param), no_error
    for pnames, field in (
        (_SOURCE_PNAMES, "source_rgb"),
        (_SOURCE_ALPHA_PNAMES, "source_alpha"),
        (_OPERAND_PNAMES, "operand_rgb"),
        (_OPERAND_ALPHA_PNAMES, "operand_alpha"),
    ):
        if pname in pnames:
            if field.startswith("source"):
                legal = param in _SOURCES and not (
                    E.GL_TEXTURE0 + units <= param < E.GL_TEXTURE0 + MAX_UNITS
                )
            else:  # an alpha operand takes the source's alpha only
                legal = param in _OPERANDS and (
                    field == "operand_rgb" or param in (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
                )
            if not legal:
                return state, E.GL_INVALID_ENUM
            values = list(getattr(state, field))
            values[pnames.index(pname)] = param
            return state._replace(**{field: tuple(values)}), no_error
    return state, E.GL_INVALID_ENUM


def combine_value(state: CombineState, pname: int) -> int | None:
    """glGetTexEnv of one of COMBINE_PNAMES (the scales as 1, 2 or 4), None for others."""
    if pname == E.GL_COMBINE_RGB:
        return state.combine_rgb
    if pname == E.GL_COMBINE_ALPHA:
        return state.combine_alpha
    if pname == E.GL_RGB_SCALE:
        return state.rgb_scale
    if pname == E.GL_ALPHA_SCALE:
        return state.alpha_scale
    for pnames, field in (
        (_SOURCE_PNAMES, "source_rgb"),
        (_SOURCE_ALPHA_PNAMES, "source_alpha"),
        (_OPERAND_PNAMES, "operand_rgb"),
        (_OPERAND_ALPHA_PNAMES, "operand_alpha"),
    ):
        if pname in pnames:
            return getattr(state, field)[pnames.index(pname)]
    return None

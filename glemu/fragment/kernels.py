"""Fragment kernels: one compiled variant per ``FragmentKey``, run over bands of rows.

``band_kernel(key)`` builds the kernel as a closure over the key's choices: Numba takes a
closure's variables as constants and prunes the branches they decide before it types the
function, so a variant contains only its key's stages, and each program compiles only the
variants its state draws with. Numba's cache keeps each variant on disk under its name,
which spells its key (``jit.kernel_cache.compile_variant``), so a variant is compiled once
per machine; in memory at most KERNEL_VARIANTS are kept.

A kernel draws the primitives set up by ``raster`` (edges, bounds, planes, live) in the rows
[row_start, row_stop) of the buffers; ``Fragments.run`` cuts the buffer into bands and runs
them on the kernel threads (``threads.run_parts``). Every band visits the primitives in
order, so each pixel sees them in submission order and the image does not depend on the
number of bands.
"""

from __future__ import annotations

import functools
import threading
from collections import OrderedDict
from collections.abc import Callable
from typing import NamedTuple

import numba as nb
import numpy as np

from ..core import enums as E
from ..jit import intrinsics
from ..jit.inlining import inlined_by_llvm
from ..jit.kernel_cache import compile_variant, name_variant, sources_stamp
from ..jit.threads import run_parts, thread_count
from ..texture import environment as environment_module
from ..texture import sampling as sampling_module
from ..texture.environment import MAX_UNITS, Combine, combine_row, derived_combine
from ..texture.sampling import (
    MAX_LEVELS,
    SAMPLER_WIDTH,
    SCRATCH_ROWS,
    forget_lods,
    read_state,
    sample_row,
    scratch_width,
)
from ..vertex import lighting as L
from . import stages
from .key import AA_LINE, AA_OFF, SHADE_FLAT, SHADE_IMAGE, SHADE_PHONG, FragmentKey
from .stages import (
    BLEND_UNIFORM,
    EQ_ADD,
    EQ_MAX,
    EQ_MIN,
    EQ_REVERSE_SUBTRACT,
    EQ_SUBTRACT,
    F_ONE,
    F_SATURATE,
    F_SECOND_SOURCE,
    FOG_COLOR,
    FOG_EXP,
    FOG_EXP2,
    FOG_EXP2_DENSITY,
    FOG_EXP_DENSITY,
    FOG_LINEAR,
    FOG_OFF,
    FOG_OFFSET,
    FOG_SCALE,
    FOG_WIDTH,
    IMAGE_WIDTH,
    OP_ALPHA_FUNC,
    OP_ALPHA_REF,
    OP_BLEND_COLOR,
    OP_DST_ALPHA,
    OP_DST_RGB,
    OP_EQUATION,
    OP_LOGIC,
    OP_SRC_ALPHA,
    OP_SRC_RGB,
    OP_STENCIL_DEPTH_FAIL,
    OP_STENCIL_DEPTH_PASS,
    OP_STENCIL_FAIL,
    OP_STENCIL_FUNC,
    OP_STENCIL_REF,
    OP_STENCIL_VALUE_MASK,
    OP_STENCIL_WRITE_MASK,
    OPS_WIDTH,
    PHONG_BATCH,
    PLANE_ATTRIBUTES,
    ROW_PAD,
    SOP_DECR,
    SOP_DECR_WRAP,
    SOP_INCR,
    SOP_INCR_WRAP,
    SOP_INVERT,
    SOP_KEEP,
    SOP_REPLACE,
    SOP_ZERO,
    add_secondary,
    alive,
    all_alive,
    alpha_test,
    color_mask_bits,
    coverage_row,
    depth_test,
    evaluate,
    fog_factor,
    fog_row,
    image_colors,
    inverse_w,
    light_fragments,
    lit_alpha,
    load_fragment,
    row_colors,
    same_along_rows,
    stencil_depth_test,
    stipple_test,
    store_row,
    store_row_combined,
)

# Variants kept compiled in memory, the least recently used dropped first (each also
# stays in Numba's disk cache).
KERNEL_VARIANTS = 32
_variants: OrderedDict[FragmentKey, Callable[..., None]] = OrderedDict()
_variants_lock = threading.Lock()


@nb.njit(cache=True, inline="always")
def row_span(edges: np.ndarray, bounds: np.ndarray, t: int, y: int) -> tuple[int, int]:
    """Scan conversion of row ``y`` of primitive ``t``: its first column and how many
    columns are inside all its edges (A x + B y + C > 0) and its bounds."""
    x_first = bounds[t, 0]
    x_last = bounds[t, 2]
    for e in range(edges.shape[1]):  # 3 for triangles; lines and points vary
        a = edges[t, e, 0]
        rhs = -(edges[t, e, 1] * y + edges[t, e, 2])  # inside where a x > rhs
        if a > 0:
            x_first = max(x_first, rhs // a + 1)
        elif a < 0:
            x_last = min(x_last, -(rhs // -a) - 1)
        elif rhs >= 0:
            x_last = x_first - 1
    return x_first, x_last - x_first + 1


# The combiners of the commonest environments (GL_MODULATE, GL_REPLACE and GL_DECAL of RGB
# and RGBA textures), for which texture_colors has code of its own: their choices folded
# where every other combiner's are made per fragment.
_FOLDED = tuple(
    dict.fromkeys(
        derived_combine(mode, base)
        for mode in (E.GL_MODULATE, E.GL_REPLACE, E.GL_DECAL)
        for base in (E.GL_RGBA, E.GL_RGB)
    )
)
_FOLDED_0, _FOLDED_1, _FOLDED_2, _FOLDED_3, _FOLDED_4 = _FOLDED


@nb.njit(cache=True, inline="always")
def sample_units(planes, t, first, x_first, span, y, texels, levels, samplers, st, scratch, texel):
    """Each unit's filtered texels of the row into texel[u] (the units' coordinates are 4
    planes each from ``first``; ``st`` is unit 0's state, read once a draw, the others'
    read at each row)."""
    sample_row(planes, t, first, x_first, span, y, texels[0], levels[0], st, scratch[0], texel[0])
    for u in range(1, len(texels)):
        unit_state = read_state(samplers[u], levels[u])
        sample_row(
            planes, t, first + 4 * u, x_first, span, y, texels[u], levels[u], unit_state,
            scratch[u], texel[u],
        )  # fmt: skip


def texture_colors(
    planes, t, first, x_first, span, y, texels, levels, samplers, st, scratch, texel,
    env_colors, combines, primary, values,
):  # fmt: skip
    """values[:, :span] textured: combined by each unit's combiner of ``combines`` in turn
    with the units' filtered texels (``sample_units``), ``primary`` holding the fragments'
    colors for the units after the first. A function of its own, compiled once (for each
    number of units) and called by every textured variant, whatever its combiners."""
    sample_units(planes, t, first, x_first, span, y, texels, levels, samplers, st, scratch, texel)
    if len(combines) > 1:
        for c in range(4):
            for i in range(span):
                primary[c, i] = values[c, i]
        for u in range(len(combines)):
            combine_row(combines[u], u, values, primary, texel, env_colors, span)
        return
    combine = combines[0]
    if combine == _FOLDED_0:
        combine_row(_FOLDED_0, 0, values, values, texel, env_colors, span)
    elif combine == _FOLDED_1:
        combine_row(_FOLDED_1, 0, values, values, texel, env_colors, span)
    elif combine == _FOLDED_2:
        combine_row(_FOLDED_2, 0, values, values, texel, env_colors, span)
    elif combine == _FOLDED_3:
        combine_row(_FOLDED_3, 0, values, values, texel, env_colors, span)
    elif combine == _FOLDED_4:
        combine_row(_FOLDED_4, 0, values, values, texel, env_colors, span)
    else:
        combine_row(combine, 0, values, values, texel, env_colors, span)


# Named after the sources it takes code from, which Numba does not check: the environment,
# which it inlines, and the sampler, linked into it.
texture_colors.__qualname__ = (
    f"texture_colors__{sources_stamp(environment_module, sampling_module)}"
)
# (without reference counting, as the variants; inlined into each, as its call passed ~135
# values a row)
texture_colors = inlined_by_llvm(compile_variant(texture_colors, nogil=True, _nrt=False))


def band_kernel(key: FragmentKey) -> Callable[..., None]:
    """The fragment kernel for ``key`` (compiled on its first call)."""
    with _variants_lock:
        kernel = _variants.get(key)
        if kernel is None:
            kernel = _variants[key] = _make_band_kernel(key)
        _variants.move_to_end(key)
        while len(_variants) > KERNEL_VARIANTS:
            _variants.popitem(last=False)
        return kernel


def kept_variants() -> list[FragmentKey]:
    """The keys of the variants in memory, the least recently used first."""
    with _variants_lock:
        return list(_variants)


def _make_band_kernel(key: FragmentKey) -> Callable[..., None]:
    flat = key.shading == SHADE_FLAT
    phong = key.shading == SHADE_PHONG
    color_planes = 8 if key.color_sum else 4  # the secondary color's planes are added
    stippled_any = key.polygon_stipple
    alpha_on = key.alpha_test
    stencil_on = key.stencil_test
    depth_on = key.depth_test
    blend_on = key.blend
    blend = (  # the factors and the equation: constants, as the choices are
        key.blend_src_rgb,
        key.blend_dst_rgb,
        key.blend_src_alpha,
        key.blend_dst_alpha,
        key.blend_equation,
    )
    blend += (stages.paired_factors(blend),)
    logic_on = key.logic_op
    combine_pixel = stages.pixel_combiner(blend_on, blend, logic_on)
    fog_mode = key.fog
    fog_on = fog_mode != FOG_OFF
    antialiased = key.antialias != AA_OFF
    aa_line = key.antialias == AA_LINE
    coverage_plane = PLANE_ATTRIBUTES + color_planes  # smooth primitives': after the colors
    image = key.shading == SHADE_IMAGE
    image_depth = key.image_depth  # the image's depths are the fragments'
    # What kills or tests after the colors comes first.
    colors_first = alpha_on or antialiased or image
    units = key.texture_units
    textured = units > 0
    # Textured, the primary color is combined with the texel before the secondary is added.
    primary_planes = 4 if textured else color_planes

    def draw_rows(
        edges, bounds, planes, live, faces, stippled, material_rows,
        stipple, depth_func, depth_write, kept, ops, fog, lights, model, materials,
        texels, levels, samplers, env_colors, combines, pixels, color, depth, stencil,
        samples, work, row_start, row_stop,
    ):  # fmt: skip
        width = color.shape[1]
        # the units' filtered texels, their scratch, the fragments' colors kept for them
        texel, scratch, primary = work.texel, work.texture, work.primary
        if textured:
            st = read_state(samplers[0], levels[0])  # unit 0's state, read once a draw
            for u in range(units):
                forget_lods(scratch[u])  # (the last draw's, of primitives of the same indices)
        # each unit's s, t, r, q: before the fog coordinate
        texture_first = planes.shape[1] - 4 * units - fog_on
        depth_flat = depth.reshape(-1)
        stencil_flat = stencil.reshape(-1)
        color32 = color.view(np.uint32).reshape(-1)
        depths, passed, rw = work.depths, work.passed, work.rw
        values, cover = work.values, work.cover
        kept32 = np.uint32(kept)
        if phong:
            points, lit = work.points, work.lit
            at = work.at  # each gathered fragment's pixel
            rows, sides = work.rows, work.sides  # and its primitive's material row, face
            factors = work.factors  # and its fog factor
            gathered = np.int64(0)  # not Literal[int](0): light_fragments is typed for int64
            gathered_texels = work.gathered_texels  # their texels
        for t in range(edges.shape[0]):
            if not live[t]:
                continue
            # One color along each row: computed and converted once a row (a smooth
            # primitive's coverage varies its alpha; the alpha test reads every fragment's).
            same = not (phong or colors_first or textured) and same_along_rows(
                planes, t, flat, color_planes, fog_on
            )
            for y in range(max(bounds[t, 1], row_start), min(bounds[t, 3] + 1, row_stop)):
                x_first, span = row_span(edges, bounds, t, y)
                if span <= 0:
                    continue
                base = np.uint64(y * width + x_first)  # unsigned: no index wraps around
                fy = np.float32(y)
                all_alive(passed, span)
                if stippled_any:
                    if stippled[t]:
                        stipple_test(passed, span, x_first, stipple[(depth.shape[0] - 1 - y) & 31])
                if colors_first:  # the depth test writes only what passes these
                    if phong:
                        inverse_w(planes, t, x_first, span, fy, rw)
                        material = materials[material_rows[t], faces[t]]
                        lit_alpha(
                            planes, t, x_first, span, fy, rw, faces[t], material, model, values
                        )
                        if textured:  # the alpha only: the combiner's reads only alphas
                            texture_colors(
                                planes, t, texture_first, x_first, span, y, texels, levels,
                                samplers, st, scratch, texel, env_colors, combines, primary,
                                values,
                            )  # fmt: skip
                    else:
                        if image:  # (1/w, which the fog reads, is 1)
                            inverse_w(planes, t, x_first, span, fy, rw)
                            image_colors(
                                planes, t, x_first, span, fy, pixels, image_depth, values,
                                depths, passed,
                            )  # fmt: skip
                        else:
                            row_colors(
                                planes, t, x_first, span, fy, rw, values, flat, primary_planes
                            )
                        if textured:
                            texture_colors(
                                planes, t, texture_first, x_first, span, y, texels, levels,
                                samplers, st, scratch, texel, env_colors, combines, primary,
                                values,
                            )  # fmt: skip
                            if color_planes == 8:
                                add_secondary(planes, t, x_first, span, fy, rw, values, flat)
                    if antialiased:
                        coverage_row(
                            planes, t, coverage_plane, x_first, span, fy, rw, values, cover,
                            passed, aa_line,
                        )  # fmt: skip
                    if alpha_on:
                        alpha_test(values, passed, span, ops)
                if stencil_on:
                    count = stencil_depth_test(
                        planes, t, y, x_first, span, depth_on, depth_func, depth_write,
                        depth_flat, stencil_flat, base, depths, passed, ops, image_depth,
                    )  # fmt: skip
                elif depth_on:
                    count = depth_test(
                        planes, t, y, x_first, span, depth_func, depth_write,
                        depth_flat, base, depths, passed, image_depth,
                    )  # fmt: skip
                else:
                    count = alive(passed, span)
                if count == 0:
                    continue
                samples[y] += count  # the occlusion counter (the row's own: bands share none)
                if phong:
                    inverse_w(planes, t, x_first, span, fy, rw)
                    if textured and not colors_first:  # (else texture_colors filtered them)
                        sample_units(
                            planes, t, texture_first, x_first, span, y, texels, levels,
                            samplers, st, scratch, texel,
                        )  # fmt: skip
                    for i in range(span):
                        if not passed[i]:
                            continue
                        if gathered == PHONG_BATCH:
                            light_fragments(
                                points, lit, at, rows, sides, gathered,
                                lights, model, materials, color32, kept32, ops,
                                blend_on, blend, logic_on, combine_pixel, factors, fog_on, fog,
                                textured, combines, gathered_texels, env_colors,
                            )  # fmt: skip
                            gathered = np.int64(0)
                        load_fragment(
                            points, gathered, planes, t, np.float32(x_first + i), fy, rw[i]
                        )
                        for u in range(units):
                            for c in range(4):
                                gathered_texels[u, c, gathered] = texel[u, c, i]
                        at[gathered] = base + np.uint64(i)
                        rows[gathered], sides[gathered] = material_rows[t], faces[t]
                        if fog_on:
                            p = planes.shape[1] - 1
                            fx = np.float32(x_first + i)
                            coordinate = evaluate(planes, t, p, fx, fy) * rw[i]
                            factors[gathered] = fog_factor(coordinate, fog_mode, fog)
                        gathered += 1
                    continue
                colored = 1 if same else span  # the fragments whose colors are computed
                if not colors_first:
                    row_colors(planes, t, x_first, colored, fy, rw, values, flat, primary_planes)
                    if textured:
                        texture_colors(
                            planes, t, texture_first, x_first, span, y, texels, levels,
                            samplers, st, scratch, texel, env_colors, combines, primary,
                            values,
                        )  # fmt: skip
                        if color_planes == 8:
                            add_secondary(planes, t, x_first, span, fy, rw, values, flat)
                if fog_on:  # after the tests: it changes no alpha, which they read
                    if flat:
                        inverse_w(planes, t, x_first, colored, fy, rw)
                    fog_row(planes, t, x_first, colored, fy, rw, values, fog_mode, fog)
                if blend_on or logic_on:  # pruned here: its code is in these variants only
                    store_row_combined(
                        color32, base, span, passed, values, kept32, ops, blend,
                        combine_pixel, same,
                    )  # fmt: skip
                else:
                    store_row(color32, base, span, passed, values, kept32, same)
        if phong:
            light_fragments(
                points, lit, at, rows, sides, gathered,
                lights, model, materials, color32, kept32, ops, blend_on, blend, logic_on,
                combine_pixel, factors, fog_on, fog, textured, combines, gathered_texels,
                env_colors,
            )  # fmt: skip

    named = name_variant(draw_rows, key, _STAGES_STAMP)
    # Without Numba's reference counting: a variant allocates nothing (its scratch is
    # ``work``), and counting the arrays handed to each stage of each row, with atomic
    # adds, took more than half of a lit mesh's frame.
    return compile_variant(named, nogil=True, error_model="numpy", _nrt=False)


class RowWork(NamedTuple):
    """A kernel's scratch, one per thread (``row_work``): a row's values (``ROW_PAD`` past
    the widest span), the texture's, and per-pixel lighting's batch."""

    texel: np.ndarray  # (MAX_UNITS, 4, width + ROW_PAD) the units' filtered texels
    texture: np.ndarray  # (MAX_UNITS, SCRATCH_ROWS, scratch_width) the sampler's, a unit's each
    primary: np.ndarray  # (4, width + ROW_PAD) the fragments' colors, for units after the first
    depths: np.ndarray
    passed: np.ndarray
    rw: np.ndarray
    values: np.ndarray
    cover: np.ndarray  # (4, width + ROW_PAD) smooth primitives' coverage
    points: np.ndarray  # per-pixel lighting's gathered fragments (PHONG_BATCH)
    lit: np.ndarray
    at: np.ndarray
    rows: np.ndarray
    sides: np.ndarray
    factors: np.ndarray
    gathered_texels: np.ndarray


_work = threading.local()


def row_work(width: int) -> RowWork:
    """This thread's kernel scratch for a buffer ``width`` wide (kept for the next draw: a
    thread runs one kernel at a time, and a kernel writes what it reads first)."""
    work = getattr(_work, "arrays", None)
    if work is None or work.values.shape[1] != width + ROW_PAD:
        row = width + ROW_PAD
        work = _work.arrays = RowWork(
            np.empty((MAX_UNITS, 4, row), np.float32),
            np.empty((MAX_UNITS, SCRATCH_ROWS, scratch_width(width)), np.float32),
            np.empty((4, row), np.float32),
            np.empty(row, np.uint32),
            np.empty(row, np.bool_),
            np.empty(row, np.float32),
            np.empty((4, row), np.float32),
            np.empty((4, row), np.float32),
            np.empty((L.SCRATCH_ROWS, PHONG_BATCH)),
            np.empty((8, PHONG_BATCH)),
            np.empty(PHONG_BATCH, np.uint64),
            np.empty(PHONG_BATCH, np.int64),
            np.empty(PHONG_BATCH, np.int64),
            np.empty(PHONG_BATCH, np.float32),
            np.empty((MAX_UNITS, 4, PHONG_BATCH), np.float32),
        )
    return work


# The code a variant takes from other modules (its own, kernels.py, Numba checks itself).
# texture_colors' code is linked into the variants that call it, the sampler's with it.
_STAGES_STAMP = sources_stamp(stages, L, intrinsics, environment_module, sampling_module)


_NO_STIPPLE = np.ones((32, 32), np.bool_)


@functools.lru_cache(maxsize=16)
def _stipple_words(pattern: bytes) -> np.ndarray:
    """Each row of a (32, 32) bool stipple pattern as one word, bit x for column x, which
    the kernels test (kept: a draw would compute them again from the same pattern)."""
    rows = np.frombuffer(pattern, np.bool_).reshape(32, 32).astype(np.uint64)
    return (rows @ (1 << np.arange(32, dtype=np.uint64))).astype(np.uint32)


# What a variant without per-pixel lighting is given for its lighting arguments (one
# signature for all, so that the arguments' types never make another compile).
_NO_LIGHTS = np.zeros((0, L.LIGHT_WIDTH))
_NO_MODEL = np.zeros(L.MODEL_WIDTH)
_NO_MATERIALS = np.zeros((1, 2, L.MATERIAL_WIDTH))
_NO_ROWS = np.zeros(0, np.int64)
# What a draw of primitives gets for an image.
_NO_PIXELS = np.zeros((1, 1, IMAGE_WIDTH), np.float32)


class TextureDraw(NamedTuple):
    """A draw's texture unit: the texture's levels and sampler (``texture.sampling``), its
    combiner (``texture.environment``: its crossbar sources name the units by their place
    among the draw's) and environment color."""

    texels: np.ndarray  # uint64 words of every level (``sampling.pack_levels``)
    levels: np.ndarray  # (MAX_LEVELS, 3) int64
    sampler: np.ndarray  # (SAMPLER_WIDTH,) float32
    combine: Combine
    env_color: np.ndarray  # (4,) float32


class _UnitArguments(NamedTuple):
    """The kernel's arguments for a draw's units (one unit's worth of zeros for none)."""

    texels: tuple  # each unit's TextureDraw.texels
    levels: np.ndarray  # (units, MAX_LEVELS, 3)
    samplers: np.ndarray  # (units, SAMPLER_WIDTH)
    env_colors: np.ndarray  # (units, 4)
    combines: tuple  # each unit's Combine


def _unit_arguments(units: tuple[TextureDraw, ...]) -> _UnitArguments:
    if not units:
        units = (_NO_TEXTURE,)
    return _UnitArguments(
        tuple(unit.texels for unit in units),
        np.stack([unit.levels for unit in units]),
        np.stack([unit.sampler for unit in units]),
        np.stack([unit.env_color for unit in units]),
        tuple(unit.combine for unit in units),
    )


_NO_TEXTURE = TextureDraw(
    np.zeros(1, np.uint64),
    np.zeros((MAX_LEVELS, 3), np.int64),
    np.zeros(SAMPLER_WIDTH, np.float32),
    Combine(*[0] * len(Combine._fields)),
    np.zeros(4, np.float32),
)


# Primitives spread over fewer pixels than this (a glyph, a small quad) are drawn on the
# calling thread: handing bands to the other threads costs more than they would save.
SERIAL_PIXELS = 8192


def _spread(prims) -> int:
    """The pixels of the box around the live primitives' bounds."""
    live = prims.bounds[prims.live]
    if not len(live):
        return 0
    width = live[:, 2].max() - live[:, 0].min() + 1
    height = live[:, 3].max() - live[:, 1].min() + 1
    return int(max(width, 0) * max(height, 0))


class FragmentOps(NamedTuple):
    """A draw's alpha test, blending and logic op, each None where it is off."""

    alpha: tuple[int, float] | None = None  # the GL function and the reference
    # the GL function, reference, value mask, the three ops and the write mask
    stencil: tuple[int, int, int, int, int, int, int] | None = None
    blend: tuple[tuple, int, tuple] | None = None  # the four factors, equation, color
    logic_op: int | None = None  # GL_CLEAR .. GL_SET
    # the mode, density, start, end and RGBA color (state.FogState's)
    fog: tuple[int, float, float, float, tuple] | None = None


NO_OPS = FragmentOps()

# ARB_blend_func_extended's (GL 3.3), not in glemu's GL 1.x enums
GL_SRC1_COLOR, GL_ONE_MINUS_SRC1_COLOR, GL_ONE_MINUS_SRC1_ALPHA = 0x88F9, 0x88FA, 0x88FB

# The blend factors and equations glBlendFunc and glBlendEquation accept (Mesa's for a
# desktop context), with the codes of stages.factor_function and stages._EQUATIONS
# (FragmentKey's).
BLEND_FACTOR_CODES = {
    E.GL_ZERO: 0,
    E.GL_ONE: 1,
    E.GL_SRC_COLOR: 2,
    E.GL_ONE_MINUS_SRC_COLOR: 3,
    E.GL_DST_COLOR: 4,
    E.GL_ONE_MINUS_DST_COLOR: 5,
    E.GL_SRC_ALPHA: 6,
    E.GL_ONE_MINUS_SRC_ALPHA: 7,
    E.GL_DST_ALPHA: 8,
    E.GL_ONE_MINUS_DST_ALPHA: 9,
    E.GL_CONSTANT_COLOR: 10,
    E.GL_ONE_MINUS_CONSTANT_COLOR: 11,
    E.GL_CONSTANT_ALPHA: 12,
    E.GL_ONE_MINUS_CONSTANT_ALPHA: 13,
    E.GL_SRC_ALPHA_SATURATE: F_SATURATE,
    # the second source's (ARB_blend_func_extended): its color is 0 (api.fragment_ops)
    GL_SRC1_COLOR: F_SECOND_SOURCE,
    GL_ONE_MINUS_SRC1_COLOR: F_SECOND_SOURCE + 1,
    E.GL_SRC1_ALPHA: F_SECOND_SOURCE,  # GL 1.5's GL_SOURCE1_ALPHA
    GL_ONE_MINUS_SRC1_ALPHA: F_SECOND_SOURCE + 1,
}
BLEND_EQUATION_CODES = {
    E.GL_FUNC_ADD: EQ_ADD,
    E.GL_FUNC_SUBTRACT: EQ_SUBTRACT,
    E.GL_FUNC_REVERSE_SUBTRACT: EQ_REVERSE_SUBTRACT,
    E.GL_MIN: EQ_MIN,
    E.GL_MAX: EQ_MAX,
}


STENCIL_OP_CODES = {  # the ops glStencilOp accepts, with stages._stencil_op's codes
    E.GL_KEEP: SOP_KEEP,
    E.GL_ZERO: SOP_ZERO,
    E.GL_REPLACE: SOP_REPLACE,
    E.GL_INCR: SOP_INCR,
    E.GL_DECR: SOP_DECR,
    E.GL_INVERT: SOP_INVERT,
    E.GL_INCR_WRAP: SOP_INCR_WRAP,
    E.GL_DECR_WRAP: SOP_DECR_WRAP,
}


def unorm8_of(value: float) -> int:
    """A [0, 1] float in 8 bits as llvmpipe converts its constants: rne(float32(c * 255)),
    saturated, NaN 0."""
    scaled = np.float32(np.float32(value) * np.float32(255.0))
    return int(np.rint(scaled)) if scaled > 0 else 0


FOG_MODES = {E.GL_LINEAR: FOG_LINEAR, E.GL_EXP: FOG_EXP, E.GL_EXP2: FOG_EXP2}
_LOG2_E = 1.4426950408889634  # 1 / ln 2 (M_LOG2E)
_ONE_OVER_SQRT_LN2 = 1.2011224087864498


def pack_fog(fog: tuple[int, float, float, float, tuple] | None) -> np.ndarray:
    """The fog's uniforms (stages.FOG_*): Mesa's STATE_FOG_PARAMS_OPTIMIZED, in float32 as
    its C computes them (LINEAR's -1 / (end - start), 1 when end equals start, and end times
    minus that; the densities over ln 2 and over its square root), then the color."""
    packed = np.zeros(FOG_WIDTH, np.float32)
    if fog is None:
        return packed
    _, density, start, end, color = fog
    start32, end32 = np.float32(start), np.float32(end)
    with np.errstate(all="ignore"):  # infinite and NaN parameters give what C gives
        scale = np.float32(1.0) if end32 == start32 else np.float32(-1.0) / (end32 - start32)
        packed[FOG_SCALE] = scale
        packed[FOG_OFFSET] = end32 * -scale
        density32 = float(np.float32(density))  # a GLfloat times a double constant
        packed[FOG_EXP_DENSITY] = density32 * _LOG2_E
        packed[FOG_EXP2_DENSITY] = density32 * _ONE_OVER_SQRT_LN2
    packed[FOG_COLOR : FOG_COLOR + 3] = np.asarray(color[:3], np.float32)
    return packed


# The blend states with variants of their own (FragmentKey.blend_*, as llvmpipe keys its
# variants by the blend state): glBlendFunc's common pairs, added. Any other state draws
# with one variant that reads its factors and equation from the uniforms (BLEND_UNIFORM):
# a variant costs seconds to compile, and a program may blend in many states (the
# conformance scene blend_factors.py draws 225).
COMMON_BLENDS = {
    (E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA),  # translucency
    (E.GL_ONE, E.GL_ONE_MINUS_SRC_ALPHA),  # premultiplied translucency
    (E.GL_ONE, E.GL_ONE),  # additive: glows, particles
    (E.GL_SRC_ALPHA, E.GL_ONE),
    (E.GL_DST_COLOR, E.GL_ZERO),  # modulation: light maps
    (E.GL_ZERO, E.GL_SRC_COLOR),
}


def blend_choices(ops: FragmentOps) -> dict[str, int]:
    """The key's blending fields (FragmentKey.blend_*): GL's defaults (the key's) when
    blending is off or the logic op replaces it; the codes of a common state's factors
    and equation (MIN and MAX ignore the factors: they get ONE, so one variant serves
    each); BLEND_UNIFORM for any other."""
    if ops.blend is None or ops.logic_op is not None:
        return {}
    factors, equation, _ = ops.blend
    equation_code = BLEND_EQUATION_CODES[equation]
    if equation_code in (EQ_MIN, EQ_MAX):
        codes = [F_ONE] * 4
    elif equation_code == EQ_ADD and factors[:2] == factors[2:] and factors[:2] in COMMON_BLENDS:
        codes = [BLEND_FACTOR_CODES[factor] for factor in factors]
    else:
        codes, equation_code = [BLEND_UNIFORM] * 4, BLEND_UNIFORM
    names = ("blend_src_rgb", "blend_dst_rgb", "blend_src_alpha", "blend_dst_alpha")
    return {**dict(zip(names, codes, strict=True)), "blend_equation": equation_code}


def pack_ops(ops: FragmentOps) -> np.ndarray:
    """The uniforms of ``ops`` (stages.OP_*), zeros for what is off."""
    packed = np.zeros(OPS_WIDTH, np.int64)
    if ops.alpha is not None:
        func, ref = ops.alpha
        packed[OP_ALPHA_FUNC], packed[OP_ALPHA_REF] = func - E.GL_NEVER, unorm8_of(ref)
    if ops.blend is not None:
        factors, equation, color = ops.blend
        for slot, factor in zip(
            (OP_SRC_RGB, OP_DST_RGB, OP_SRC_ALPHA, OP_DST_ALPHA), factors, strict=True
        ):
            packed[slot] = BLEND_FACTOR_CODES[factor]
        packed[OP_EQUATION] = BLEND_EQUATION_CODES[equation]
        packed[OP_BLEND_COLOR : OP_BLEND_COLOR + 4] = [unorm8_of(c) for c in color]
    if ops.logic_op is not None:
        packed[OP_LOGIC] = ops.logic_op - E.GL_CLEAR
    if ops.stencil is not None:
        func, ref, value_mask, fail, depth_fail, depth_pass, write_mask = ops.stencil
        packed[OP_STENCIL_FUNC] = func - E.GL_NEVER
        packed[OP_STENCIL_REF] = min(max(ref, 0), 0xFF)  # the 8-bit buffer's range
        packed[OP_STENCIL_VALUE_MASK] = value_mask & 0xFF
        packed[OP_STENCIL_WRITE_MASK] = write_mask & 0xFF
        packed[OP_STENCIL_FAIL] = STENCIL_OP_CODES[fail]
        packed[OP_STENCIL_DEPTH_FAIL] = STENCIL_OP_CODES[depth_fail]
        packed[OP_STENCIL_DEPTH_PASS] = STENCIL_OP_CODES[depth_pass]
    return packed


class Fragments:
    """One draw's per-fragment state (the uniforms of its kernels) and buffers, shared by
    the triangles, lines and points it draws. ``colors`` are the color buffers drawn into
    (glDrawBuffer): none still runs the tests and their depth and stencil writes, two
    (GL_FRONT_AND_BACK) draw each with the depth and stencil buffers as they were before."""

    def __init__(
        self,
        *,
        depth_test: bool,
        depth_func: int,
        depth_write: bool,
        color_mask: tuple,
        colors: list[np.ndarray],
        depth: np.ndarray,
        stencil: np.ndarray,
        threads: int | None = None,
        stipple: np.ndarray | None = None,
        ops: FragmentOps = NO_OPS,
        textures: tuple[TextureDraw, ...] = (),
        samples: np.ndarray | None = None,
    ) -> None:
        pattern = _NO_STIPPLE if stipple is None else stipple
        # A copy of the kept words (which must stay as they are), writable: a read-only
        # array would be another compile of the kernels.
        self.stipple = _stipple_words(np.asarray(pattern, np.bool_).tobytes()).copy()
        self.depth_test = depth_test
        self.depth_func = depth_func
        self.depth_write = depth_write
        # Without a color buffer (GL_NONE) the kernel draws, every channel masked, into a
        # buffer no one reads.
        self.kept = color_mask_bits(color_mask) if colors else 0
        self.colors = colors or [np.zeros((depth.shape[0], depth.shape[1], 4), np.uint8)]
        self.depth = depth
        self.stencil = stencil
        self.bands = max(1, threads or thread_count())
        self.alpha_test = ops.alpha is not None
        self.stencil_test = ops.stencil is not None
        self.blend = ops.blend is not None and ops.logic_op is None  # the logic op wins
        self.blend_choices = blend_choices(ops)
        self.logic_op = ops.logic_op is not None
        self.ops = pack_ops(ops)
        self.fog_mode = FOG_OFF if ops.fog is None else FOG_MODES[ops.fog[0]]
        self.fog = pack_fog(ops.fog)
        self.textures = textures  # the units that apply a texture, in order
        self.unit_arguments = _unit_arguments(textures)
        # Each row's count of fragments passing the tests (occlusion queries'), int64.
        self.samples = np.zeros(depth.shape[0], np.int64) if samples is None else samples

    def run(
        self,
        prims,
        *,
        shading: int,
        colors: int = 1,
        phong: tuple | None = None,
        antialias: int = AA_OFF,
        pixels: np.ndarray | None = None,
        image_depth: bool = False,
    ) -> None:
        """Draw set-up primitives (``raster.SetUp``); ``phong`` is (lights, model,
        materials, material_rows) for SHADE_PHONG; ``antialias`` says whose coverage
        planes follow the colors (``key.AA_*``); ``pixels`` is SHADE_IMAGE's image
        (``stages.image_colors``), float32 (rows, columns, IMAGE_WIDTH), whose depths the
        fragments take with ``image_depth``."""
        key = FragmentKey(
            shading=shading,
            color_sum=colors == 2,
            polygon_stipple=bool(prims.stippled.any()),
            depth_test=self.depth_test,
            alpha_test=self.alpha_test,
            stencil_test=self.stencil_test,
            blend=self.blend,
            logic_op=self.logic_op,
            fog=self.fog_mode,
            antialias=antialias,
            texture_units=len(self.textures),
            image_depth=image_depth,
            **self.blend_choices,
        )
        if shading == SHADE_PHONG:
            assert phong is not None, "per-pixel lighting needs its lights and materials"
            lights, model, materials, rows = phong
        else:
            lights, model, materials, rows = _NO_LIGHTS, _NO_MODEL, _NO_MATERIALS, _NO_ROWS
        before = None
        if len(self.colors) > 1:
            before = self.depth.copy(), self.stencil.copy()
        for i, color in enumerate(self.colors):
            samples = self.samples
            if i:  # the fragments of both buffers count once
                self.depth[...], self.stencil[...] = before  # type: ignore[misc]
                samples = np.zeros_like(samples)
            self._run_into(color, key, prims, lights, model, materials, rows, pixels, samples)

    def _run_into(self, color, key, prims, lights, model, materials, rows, pixels, samples) -> None:
        units = self.unit_arguments
        run_parts(
            band_kernel(key),
            color.shape[0],
            prims.edges,
            prims.bounds,
            prims.planes,
            prims.live,
            prims.faces,
            prims.stippled,
            rows,
            self.stipple,
            self.depth_func,
            self.depth_write,
            self.kept,
            self.ops,
            self.fog,
            lights,
            model,
            materials,
            units.texels,
            units.levels,
            units.samplers,
            units.env_colors,
            units.combines,
            _NO_PIXELS if pixels is None else pixels,
            color,
            self.depth,
            self.stencil,
            samples,
            parts=self.bands if _spread(prims) >= SERIAL_PIXELS else 1,
            serial_below=0,
            per_part=functools.partial(row_work, color.shape[1]),
        )

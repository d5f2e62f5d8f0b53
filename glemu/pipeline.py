"""Primitive batches through stages 4-7: vertex stage, assembly and clipping, window
transform, rasterization into the current context's framebuffer.

Triangle batches are not drawn at once: they wait in ``Context.deferred_batches`` until a
command that may change state (``api.command``) or a read of the framebuffer, and are then
drawn together, one vertex stage and one rasterizer call for all of them (a gluSphere is one
batch per stack). Each keeps what it would have had alone: its own quad split, edge flags and
material, so the pixels are those of drawing the batches one by one.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import accumulate, chain, groupby

import numpy as np

from . import enums as E
from . import lighting as L
from . import matrices as M
from . import raster, raster_lines
from .api.clipping import clip_space_planes
from .batch import ATTRIBUTES, VertexBatch, Vertices, float64s
from .clip import (
    EDGE_0,
    EDGE_1,
    EDGE_2,
    FRUSTUM_PLANES,
    RESET_STIPPLE,
    clip_lines,
    clip_points,
    clip_triangles,
    outside,
    planes_with,
)
from .context import Context
from .fragment.kernels import Fragments
from .fragment.key import SHADE_FLAT, SHADE_INTERPOLATED, SHADE_PHONG
from .fragment.stages import DEPTH_MAX
from .polygon_modes import FILL, LINE, POINT, PolygonModes, draw_polygons
from .primitives import (
    LINE_MODES,
    TRIANGLE_MODES,
    batch_triangles,
    lines,
    points,
    triangle_flags,
)
from .state import Light

_CULL = {
    E.GL_FRONT: raster.CULL_FRONT,
    E.GL_BACK: raster.CULL_BACK,
    E.GL_FRONT_AND_BACK: raster.CULL_ALL,
}


@dataclass(frozen=True)
class Shaded:
    """The vertex stage's output: clip positions and the values the rasterizer takes."""

    clip: np.ndarray  # (n, 4), float32 values
    attributes: np.ndarray  # (n, 4 * colors per face [* 2 faces]), or (n, PHONG_WIDTH)
    shading: int  # fragment.key.SHADE_*
    colors: int = 1  # RGBA colors per face: 2 with a separate specular color
    two_sided: bool = False
    phong: tuple | None = None  # (lights, model, materials (k, 2, 17), each vertex's row)


def _shade_model(ctx: Context) -> int:
    model = ctx.lighting.shade_model
    if model == E.GL_FLAT:
        return SHADE_FLAT
    lit = ctx.enabled[E.GL_LIGHTING]
    if lit and (model == E.GL_PHONG_WIN or ctx.shading == "phong"):
        return SHADE_PHONG
    return SHADE_INTERPOLATED


def vertex_stage(
    ctx: Context,
    vertices: Vertices,
    per_pixel_allowed: bool,
    materials: tuple[np.ndarray, np.ndarray] | None = None,
    matrices: tuple[np.ndarray, list[tuple[int, np.ndarray]]] | None = None,
    color_varies: bool | None = None,
) -> Shaded:
    """Transform (float32, in Mesa's order: the combined modelview-projection) and light.

    ``materials`` is (table, rows): both faces' packed materials (k, 34) and each vertex's
    row in the table; by default the batch's own per-vertex materials, or the lighting
    state's for all. ``matrices`` is (projection, [(count, modelview), ...]):
    the first ``count`` vertices take the first modelview, and so on; by default all take
    the current ones. ``color_varies``: whether the primitives' vertices were given colors
    (GL_COLOR_MATERIAL then tracks them, else the material holds the color); by default,
    whether the vertices' colors are more than one constant row."""
    projection, modelviews = matrices or (ctx.projection, [(len(vertices), ctx.modelview)])
    positions = np.asarray(vertices.positions, np.float32)
    counts = [count for count, _ in modelviews]
    parts = list(accumulate(counts, initial=0))
    ranges = [
        (slice(first, last), modelview)
        for first, last, (_, modelview) in zip(parts[:-1], parts[1:], modelviews, strict=True)
    ]
    combined = [_combined(projection, modelview) for _, modelview in modelviews]
    clip = M.transform_spans(combined, counts, positions)
    shading = _shade_model(ctx)
    if not ctx.enabled[E.GL_LIGHTING]:
        return Shaded(clip, np.clip(vertices.color, 0.0, 1.0), shading)

    lighting = ctx.lighting
    # float64, as the lighting kernel takes them
    eye = M.transform_spans([m for _, m in modelviews], counts, positions).astype(np.float64)
    normals = _eye_normals(ctx, vertices.normal, ranges)
    lights = np.array(
        [
            _packed_light(light)
            for i, light in enumerate(lighting.lights)
            if ctx.enabled[E.GL_LIGHT0 + i]
        ]
    ).reshape(-1, L.LIGHT_WIDTH)
    separate = lighting.color_control == E.GL_SEPARATE_SPECULAR_COLOR
    # A constant color (a read-only view of one row, see batch.constant) goes to the kernels
    # as that row, not copied to every vertex: (n, 4) or (1, 4), as they take it.
    color = vertices.color
    constant_color = color.strides[0] == 0
    if color_varies is None:
        color_varies = not constant_color
    # GL_COLOR_MATERIAL takes the tracked terms from the vertices' colors where they were
    # given; otherwise Mesa lights with the material, into which the color was copied when it
    # changed (api/flush.py: a glMaterial given before glEnable(GL_COLOR_MATERIAL) stays).
    tracking = (
        (lighting.color_material_face, lighting.color_material_mode)
        if ctx.enabled[E.GL_COLOR_MATERIAL] and color_varies
        else None
    )
    model = L.pack_model(
        lighting.model_ambient, lighting.local_viewer, lighting.two_side, separate, tracking
    )
    if materials is None:
        if vertices.material is not None:
            materials = vertices.material, np.arange(len(vertices))
        else:
            materials = L.packed_materials(lighting)[None, :], np.zeros(len(vertices), np.int64)
    table, rows = materials
    # Contiguous and writable for the kernels: Numba compiles a kernel again (seconds, in
    # parallel ones) for each read-only argument, and batches keep theirs read-only.
    table = np.require(table[:, : 2 * L.MATERIAL_WIDTH], np.float64, "CW")
    table = table.reshape(-1, 2, L.MATERIAL_WIDTH)
    rows = np.require(rows, np.int64, "CW")
    colors = np.require(color[:1] if constant_color else color, np.float64, "CW")
    assert len(colors) in (1, len(positions)), "a color per vertex, or one for all"
    if shading == SHADE_PHONG and per_pixel_allowed:
        attributes = raster.phong_attributes(eye, normals, colors)
        return Shaded(
            clip,
            attributes,
            shading,
            two_sided=lighting.two_side,
            phong=(lights, model, table, rows),
        )
    if shading == SHADE_PHONG:
        shading = SHADE_INTERPOLATED  # lines and points are lit per vertex
    lit = L.light_vertices(eye, normals, colors, table, rows, lights, model)
    return Shaded(clip, lit, shading, colors=2 if separate else 1, two_sided=lighting.two_side)


# What a draw computes again from the same state, kept for the next draws (a program that
# flushes its batches often, say by a glEnable between objects, pays it at every draw):
# at most this many of each.
MAX_KEPT = 64
_COMBINED: dict[tuple[int, int], tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
_PACKED_LIGHTS: dict[bytes, np.ndarray] = {}


def _combined(projection: np.ndarray, modelview: np.ndarray) -> np.ndarray:
    """projection x modelview in float32 (Mesa's order); by identity, as matrix commands
    replace a stack's matrix, never change it in place (the pair is kept with the product,
    so the ids stay theirs)."""
    key = id(projection), id(modelview)
    held = _COMBINED.get(key)
    if held is None:
        if len(_COMBINED) >= MAX_KEPT:
            _COMBINED.clear()
        held = _COMBINED[key] = projection, modelview, M.multiply(projection, modelview)
    return held[2]


def _packed_light(light: Light) -> np.ndarray:
    """``lighting.pack_light`` of a light's state, by the bits of its values (lights are
    changed in place, and -0.0 is not 0.0)."""
    values = (
        *light.ambient, *light.diffuse, *light.specular, *light.position,
        *light.spot_direction, light.spot_exponent, light.spot_cutoff, *light.attenuation,
    )  # fmt: skip
    key = float64s(len(values)).pack(*values)
    row = _PACKED_LIGHTS.get(key)
    if row is None:
        if len(_PACKED_LIGHTS) >= MAX_KEPT:
            _PACKED_LIGHTS.clear()
        row = _PACKED_LIGHTS[key] = L.pack_light(
            light.ambient,
            light.diffuse,
            light.specular,
            light.position,
            light.spot_direction,
            light.spot_exponent,
            light.spot_cutoff,
            light.attenuation,
        )
    return row


# At most this many normals per product: numpy's BLAS multiplies longer arrays on threads
# of its own, which next to Numba's on a busy machine made 115,200 rows take 68 ms, not 0.6.
NORMAL_ROWS = 16384


def _eye_normals(
    ctx: Context, normals: np.ndarray, ranges: list[tuple[slice, np.ndarray]]
) -> np.ndarray:
    """Each range's normals in eye space under its modelview, by the inverse Mesa keeps
    for it (its analysis: the identity for a matrix it finds singular, infinities and NaNs
    through). Consecutive ranges whose inverses have the same upper 3x3 (a translation
    apart) go together, NORMAL_ROWS at a time (BLAS gives a row the same bits in any
    product)."""
    groups: list[list] = []
    for rows, modelview in ranges:
        inverse = np.ascontiguousarray(M.analysed_inverse(modelview)[:3, :3], np.float64)
        if groups and groups[-1][2].tobytes() == inverse.tobytes():
            groups[-1][1] = rows.stop
        else:
            groups.append([rows.start, rows.stop, inverse])
    out = np.empty((len(normals), 3))
    for first, stop, inverse in groups:
        for start in range(first, stop, NORMAL_ROWS):
            rows = slice(start, min(start + NORMAL_ROWS, stop))
            out[rows] = L.eye_normals(
                normals[rows],
                inverse,
                ctx.enabled[E.GL_NORMALIZE],
                ctx.enabled[E.GL_RESCALE_NORMAL],
            )
    return out


def window_coordinates(ctx: Context, clip: np.ndarray) -> np.ndarray:
    """(n, 4): x, y counted down from the top row, z in the depth range, and 1/w, as
    llvmpipe computes them: 1/w, then fma(ndc, scale, translate) in float32."""
    vp = ctx.viewport
    fb_height = ctx.framebuffer.height
    half_w, half_h = vp.width / 2.0, vp.height / 2.0
    # GL's y counts up from the bottom row; the framebuffer's rows count down, as llvmpipe
    # renders a window-system buffer with the viewport flipped.
    scale = np.array([half_w, -half_h, (vp.far - vp.near) / 2.0], np.float32)
    translate = np.array(
        [vp.x + half_w, fb_height - (vp.y + half_h), (vp.near + vp.far) / 2.0], np.float32
    )
    return raster.window_positions(np.ascontiguousarray(clip, np.float32), scale, translate)


def _scissored(ctx: Context, rect: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    """``rect`` (inclusive x0, y0, x1, y1, rows counted down) within the scissor box when
    the scissor test is on (an empty box gives an empty rectangle)."""
    if not ctx.enabled[E.GL_SCISSOR_TEST]:
        return rect
    x, y, width, height = ctx.scissor.box
    top = ctx.framebuffer.height - (y + height)
    return (
        max(rect[0], x),
        max(rect[1], top),
        min(rect[2], x + width - 1),
        min(rect[3], top + height - 1),
    )


def _clip_rect(ctx: Context) -> tuple[int, int, int, int]:
    """Inclusive pixel bounds (x0, y0, x1, y1), rows counted down, that triangles may touch:
    the viewport within the window, and the scissor box."""
    vp, fb = ctx.viewport, ctx.framebuffer
    x0 = max(vp.x, 0)
    x1 = min(vp.x + vp.width, fb.width) - 1
    y_top = fb.height - (vp.y + vp.height)
    y0 = max(y_top, 0)
    y1 = min(fb.height - vp.y, fb.height) - 1
    return _scissored(ctx, (x0, y0, x1, y1))


def _fragments(ctx: Context) -> Fragments:
    """The per-fragment operations and buffers of the draw."""
    fb = ctx.framebuffer
    depth_test = ctx.enabled[E.GL_DEPTH_TEST] and ctx.has_depth_buffer
    return Fragments(
        depth_test=depth_test,
        depth_func=ctx.depth.func - E.GL_NEVER,
        depth_write=depth_test and bool(ctx.depth.mask),
        color_mask=ctx.color_buffer.color_mask,
        color=fb.color,
        depth=fb.depth,
        threads=ctx.threads,
        stipple=ctx.polygon_stipple.pattern,
    )


def _framebuffer_rect(ctx: Context) -> tuple[int, int, int, int]:
    # Wide lines and points are not cut to the viewport: llvmpipe clips them to its draw
    # region, the framebuffer (and the scissor box).
    fb = ctx.framebuffer
    return _scissored(ctx, (0, 0, fb.width - 1, fb.height - 1))


def _clip_planes(ctx: Context, projection: np.ndarray | None = None) -> np.ndarray:
    """The clip volume's planes in clip space, under ``projection`` (default: the current
    one)."""
    return planes_with(clip_space_planes(ctx, ctx.projection if projection is None else projection))


def _line_stipple(ctx: Context) -> tuple[int, int] | None:
    """(factor, pattern) when lines are stippled; Mesa's state tracker treats an all-ones
    pattern as no stipple."""
    line = ctx.line
    if ctx.enabled[E.GL_LINE_STIPPLE] and line.stipple_pattern != 0xFFFF:
        return line.stipple_factor, line.stipple_pattern
    return None


def draw(ctx: Context, mode: int, vertices: Vertices) -> None:
    """Draw one batch of ``mode`` primitives into the framebuffer (triangles: later, with
    the batches that follow it; see the module's doc)."""
    if mode in TRIANGLE_MODES:
        _defer(ctx, (mode,), (len(vertices),), vertices)
        return
    ctx.finish_drawing()
    if not len(vertices):
        return
    if mode == E.GL_POINTS:
        _draw_points(ctx, vertices)
    elif mode in LINE_MODES:
        _draw_lines(ctx, mode, vertices)
    else:
        raise ValueError(f"not a primitive mode: {mode:#x}")


def draw_indexed(ctx: Context, mode: int, vertices: Vertices, elements: np.ndarray) -> None:
    """Draw ``mode`` (a triangle mode: lines and points are drawn vertex by vertex, see
    arrays._distinct) primitives of the vertices at ``elements``, an indexed draw's indices
    into ``vertices``: each vertex is transformed and lit once, however many elements name
    it, as Mesa's indexed draws are."""
    if mode not in TRIANGLE_MODES:
        raise ValueError(f"an indexed draw of triangles, not of {mode:#x}")
    _defer(ctx, (mode,), (len(elements),), vertices, elements=elements)


def draw_batches(
    ctx: Context, modes: tuple[int, ...], counts: tuple[int, ...], vertices: Vertices
) -> None:
    """Draw consecutive batches (``counts[k]`` vertices of ``modes[k]`` each) whose
    vertices follow each other in ``vertices``, as drawing them one by one would."""
    if TRIANGLE_MODES.issuperset(modes):
        _defer(ctx, modes, counts, vertices)
        return
    first = 0
    for mode, count in zip(modes, counts, strict=True):
        draw(ctx, mode, vertices.rows(first, first + count))
        first += count


# What waits in Context.deferred_batches: batches' modes and vertex counts, their
# vertices one after the other, their material spans, their projection, their modelview
# spans and their elements. A span is (count, value): the next ``count`` vertices are drawn
# under ``value``, a modelview or both faces' packed materials ((34,), or (count, 34) one
# row per vertex). Elements are None (the batch's counted vertices are its vertices, one
# each, in order), or for an indexed draw the index of the vertex each counted one is
# (``draw_indexed``).
Spans = list[tuple[int, np.ndarray]]
Deferred = tuple[
    tuple[int, ...], tuple[int, ...], Vertices, Spans, np.ndarray, Spans, np.ndarray | None
]


def _start_span(starts: list[tuple[int, np.ndarray]], first: int, value: np.ndarray) -> None:
    """``value`` holds from vertex ``first`` on (instead of the last value, if that held
    from there: a primitive without vertices came between)."""
    if starts[-1][0] == first:
        starts[-1] = first, value
    else:
        starts.append((first, value))


def _counted(starts: list[tuple[int, np.ndarray]], total: int) -> Spans:
    """Spans from (first vertex, value) pairs of ``total`` vertices."""
    ends = [first for first, _ in starts[1:]] + [total]
    return [(end - first, value) for (first, value), end in zip(starts, ends, strict=True)]


# Waiting batches are drawn once they hold this many vertices: enough to amortize a
# pipeline run, few enough to bound the memory a program that never reads back ties up.
MAX_DEFERRED_VERTICES = 1 << 18


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    """The same values to the bit (-0.0 is not 0.0: a matrix of either can transform a
    vertex to a different zero)."""
    return a is b or (a.shape == b.shape and a.tobytes() == b.tobytes())


def _defer(
    ctx: Context,
    modes: tuple[int, ...],
    counts: tuple[int, ...],
    vertices: Vertices,
    given: tuple[np.ndarray, Spans, Spans] | None = None,
    elements: np.ndarray | None = None,
) -> None:
    """Let triangle batches wait (``given``: the projection, and the modelview and
    material spans they were drawn under; by default the current ones, or the batch's
    per-vertex material; ``elements``: see Deferred)."""
    n = len(vertices)
    if not n:
        return
    # Matrix commands and glMaterial let batches wait, so each batch keeps the matrices and
    # the material it was given; batches are drawn together only under one projection.
    # The matrices themselves are kept: matrix commands replace a stack's matrix, never
    # change it in place (api/transform.py). A batch under the same modelview as the one
    # before shares it, so the vertex stage transforms such batches together.
    _settle_tail(ctx)
    if given is None:
        material = vertices.material
        if material is None:
            material = L.packed_materials(ctx.lighting)
        given = ctx.projection, [(n, ctx.modelview)], [(n, material)]
    _make_room(ctx, given[0], n)
    waiting = ctx.deferred_batches
    entry = _entry(modes, counts, vertices, given, elements, waiting[-1] if waiting else None)
    waiting.append(entry)
    ctx.deferred_vertices += n


def _entry(
    modes: tuple[int, ...],
    counts: tuple[int, ...],
    vertices: Vertices,
    given: tuple[np.ndarray, Spans, Spans],
    elements: np.ndarray | None,
    before: Deferred | None,
) -> Deferred:
    """The waiting entry of batches drawn under ``given`` (see ``_defer``) after the entry
    ``before``, with which they share equal matrices and materials."""
    projection, modelviews, materials = given
    if before is not None:
        projection = before[4]
        count, modelview = modelviews[0]
        if _same(before[5][-1][1], modelview):
            modelviews = [(count, before[5][-1][1]), *modelviews[1:]]
        # The same material as the batch before: the same array, one row of the table.
        count, material = materials[0]
        if material.ndim == 1 and _same(before[3][-1][1], material):
            materials = [(count, before[3][-1][1]), *materials[1:]]
    return modes, counts, vertices, materials, projection, modelviews, elements


def _make_room(ctx: Context, projection: np.ndarray, count: int) -> None:
    """Draw the waiting batches if ``count`` vertices under ``projection`` cannot join them."""
    waiting = ctx.deferred_batches
    if waiting and (
        not _same(waiting[-1][4], projection)
        or ctx.deferred_vertices + count > MAX_DEFERRED_VERTICES
    ):
        ctx.finish_drawing()


# -- immediate mode ----------------------------------------------------------------------


_ATTRIBUTE_SIZES = dict(ATTRIBUTES)


class ImmediateRun:
    """glBegin/glEnd primitives that wait to be drawn, their vertices collected in one
    batch: converted at each glEnd, resolved once when the run is drawn (per primitive,
    that work cost more than drawing). The program's own glBegin continues the run at the
    tail of ``Context.deferred_batches`` under the same projection: a current value changed
    between its primitives becomes an event of the batch, a modelview or material changed
    between them starts a span of the run's vertices drawn under it (matrices and materials
    are replaced when changed, never changed in place, so identity tells). Only the tail of
    the waiting batches is ever a run."""

    __slots__ = (
        "batch",
        "initial",
        "materials",
        "material_spans",
        "projection",
        "modelview",
        "modelview_spans",
        "continuable",
        "modes",
        "counts",
        "vertices",
        "current",
    )

    def __init__(self, ctx: Context, continuable: bool) -> None:
        self.batch = VertexBatch()
        self.initial = ctx.current_values()
        self.materials = tuple(ctx.lighting.materials)
        self.projection, self.modelview = ctx.projection, ctx.modelview
        # (first vertex, packed materials / modelview) from which on each holds.
        self.material_spans = [(0, L.packed_materials(ctx.lighting))]
        self.modelview_spans = [(0, self.modelview)]
        self.continuable = continuable
        self.modes: list[int] = []
        self.counts: list[int] = []
        self.vertices = 0  # in the primitives ended
        # The current values as the batch leaves them (the same tuples as the context's).
        self.current = dict(self.initial)

    @property
    def material(self) -> np.ndarray:
        """The packed materials the batch's glMaterial events change (they all come after
        the last material span began: see ``continues``)."""
        return self.material_spans[-1][1]

    def continues(self, ctx: Context, mode: int) -> bool:
        """Whether a glBegin(mode) of the program continues this run. Not across a
        material change once a primitive of the run called glMaterial: its events change
        the material they began under."""
        materials = ctx.lighting.materials
        return (
            self.continuable
            and mode in TRIANGLE_MODES
            and self.projection is ctx.projection
            and (
                (self.materials[0] is materials[0] and self.materials[1] is materials[1])
                or not self.batch.has_events("material")
            )
        )

    def catch_up(self, ctx: Context) -> None:
        """Events for the current values set since the run's last glEnd, spans for a new
        modelview or material."""
        current = ctx.current
        for name, value in self.current.items():
            now = getattr(current, name)
            if now is not value:
                self.batch.add_event(name, now)
                self.current[name] = now
        if ctx.modelview is not self.modelview:
            self.modelview = ctx.modelview
            _start_span(self.modelview_spans, self.vertices, self.modelview)
        materials = ctx.lighting.materials
        if self.materials[0] is not materials[0] or self.materials[1] is not materials[1]:
            self.materials = tuple(materials)
            _start_span(self.material_spans, self.vertices, L.packed_materials(ctx.lighting))

    def given(self, vertices: Vertices) -> tuple[np.ndarray, Spans, Spans]:
        """The projection, modelview spans and material spans of the resolved run."""
        materials = _counted(self.material_spans, self.vertices)
        if vertices.material is not None:  # per vertex from the last span's start on
            first = self.material_spans[-1][0]
            materials[-1] = (materials[-1][0], vertices.material[first:])
        return self.projection, _counted(self.modelview_spans, self.vertices), materials

    def end(self, ctx: Context) -> int:
        """glEnd: convert the primitive's numbers (raising as float() does, converting
        none), make the last values given current; returns the primitive's vertex count."""
        batch = self.batch
        changed, count = batch.convert()
        if batch.has_segments():
            # A list called inside the primitive: its values and the calls' in order (rare,
            # so such a run is not continued).
            self.continuable = False
            last = batch.last_values()
            count = batch.vertex_count() - self.vertices
        else:
            last = {}
            for name in changed:
                size = _ATTRIBUTE_SIZES.get(name)
                if size is not None:
                    last[name] = batch.last_converted(name, size)
        for name, value in last.items():
            setattr(ctx.current, name, value)
            self.current[name] = value
        return count


def begin_primitive(
    ctx: Context, mode: int, continuable: bool, new_run: bool = False
) -> ImmediateRun:
    """The run a glBegin(mode) collects into: the waiting one it continues, or a new one
    (``continuable``: whether later glBegins may continue it; ``new_run``: not this one)."""
    waiting = ctx.deferred_batches
    run = waiting[-1] if waiting else None
    if type(run) is ImmediateRun and continuable and not new_run and run.continues(ctx, mode):
        run.catch_up(ctx)
        return run
    return ImmediateRun(ctx, continuable)


def end_primitive(ctx: Context, run: ImmediateRun, mode: int) -> None:
    """glEnd of a primitive begun with ``begin_primitive``: triangles wait (in the run),
    lines and points are drawn now. Failing (a number float() refuses, an interrupt),
    the primitive is dropped: the run is left as it was before it, and ends."""
    primitives, vertices, waiting_vertices = len(run.modes), run.vertices, ctx.deferred_vertices
    waiting = ctx.deferred_batches
    run.batch.forget_undo()  # (an earlier primitive's conversion is not this one's to undo)
    try:
        count = run.end(ctx)
        if not count:
            return
        run.modes.append(mode)
        run.counts.append(count)
        run.vertices += count
        if waiting and waiting[-1] is run:
            ctx.deferred_vertices += count
    except BaseException:
        run.batch.undo_convert()
        run.batch.drop_unconverted()
        del run.modes[primitives:], run.counts[primitives:]
        run.vertices, ctx.deferred_vertices, run.continuable = vertices, waiting_vertices, False
        raise
    if waiting and waiting[-1] is run:
        if ctx.deferred_vertices > MAX_DEFERRED_VERTICES:
            ctx.finish_drawing()
    elif mode in TRIANGLE_MODES:
        _settle_tail(ctx)
        _make_room(ctx, run.projection, count)
        ctx.deferred_batches.append(run)
        ctx.deferred_vertices += count
    else:
        draw(ctx, mode, run.batch.resolve(run.initial, run.material))


def _settle_tail(ctx: Context) -> None:
    """A run at the tail of the waiting batches becomes a waiting entry like the others (in
    its place: it was let wait under the rules of ``_defer``)."""
    waiting = ctx.deferred_batches
    if not waiting or type(waiting[-1]) is not ImmediateRun:
        return
    run = waiting[-1]
    vertices = run.batch.resolve(run.initial, run.material)
    before = waiting[-2] if len(waiting) > 1 else None
    waiting[-1] = _entry(
        tuple(run.modes), tuple(run.counts), vertices, run.given(vertices), None, before
    )


def _draw_points(ctx: Context, vertices: Vertices) -> None:
    # Even an empty viewport draws points (all at its corner), as Mesa does.
    shaded = vertex_stage(ctx, vertices, per_pixel_allowed=False)
    kept = clip_points(shaded.clip, points(len(vertices)), _clip_planes(ctx))
    if len(kept) == 0:
        return
    raster_lines.rasterize_points(
        window_coordinates(ctx, shaded.clip),
        shaded.attributes[:, : 4 * shaded.colors],
        kept,
        _fragments(ctx),
        size=ctx.point.size,
        clip_rect=_framebuffer_rect(ctx),
        colors=shaded.colors,
    )


def _draw_lines(ctx: Context, mode: int, vertices: Vertices) -> None:
    shaded = vertex_stage(ctx, vertices, per_pixel_allowed=False)
    segments = lines(mode, len(vertices))
    if len(segments) == 0:
        return
    width = 4 * shaded.colors  # lines always show their front colors
    clipped, segments, source = clip_lines(
        np.concatenate([shaded.clip, shaded.attributes[:, :width]], axis=1),
        segments,
        _clip_planes(ctx),
    )
    if len(segments) == 0:
        return
    window, attributes = window_coordinates(ctx, clipped[:, :4]), clipped[:, 4:]
    stipple = _line_stipple(ctx)
    if stipple is not None:
        # GL_LINES restart the pattern at every segment, strips and loops only at their
        # first (draw_decompose's RESET_STIPPLE).
        reset = source == 0 if mode != E.GL_LINES else np.ones(len(source), np.bool_)
        window, attributes, segments, _ = raster_lines.stipple_lines(
            window, attributes, segments, reset, *stipple
        )
    raster_lines.rasterize_lines(
        window,
        attributes,
        segments,
        _fragments(ctx),
        width=ctx.line.width,
        flat=shaded.shading == SHADE_FLAT,
        clip_rect=_framebuffer_rect(ctx),
        colors=shaded.colors,
    )


_FILL_MODES = {E.GL_FILL: FILL, E.GL_LINE: LINE, E.GL_POINT: POINT}
# GL 2.1 section 2.6.2: edge flags mark the edges of polygons, separate triangles and separate
# quads; every edge of a strip or fan is a boundary edge (Mesa applies the flags to those
# too: conformance/MESA_DEVIATIONS.md).
# The modes whose vertices' edge flags hide edges: GL 2.1 section 2.6.2 names polygons,
# separate triangles and quads, and llvmpipe's unfilled stage applies them to strips and fans
# too (measured: conformance/MESA_DEVIATIONS.md, edge-flags-in-strips).
_FLAGGED_MODES = frozenset(
    {
        E.GL_TRIANGLES,
        E.GL_QUADS,
        E.GL_POLYGON,
        E.GL_TRIANGLE_STRIP,
        E.GL_TRIANGLE_FAN,
        E.GL_QUAD_STRIP,
    }
)
# Any of them offsets filled polygons in llvmpipe (polygon_modes.py).
_OFFSET_ENABLES = (
    E.GL_POLYGON_OFFSET_FILL,
    E.GL_POLYGON_OFFSET_LINE,
    E.GL_POLYGON_OFFSET_POINT,
)


def _polygon_modes(ctx: Context) -> PolygonModes | None:
    """The draw pipeline's view of the polygon state, or None when llvmpipe draws the
    triangles itself (every mode GL_FILL, no stipple: llvmpipe's need_pipeline)."""
    polygon = ctx.polygon
    culling = ctx.enabled[E.GL_CULL_FACE]
    cull_front = culling and polygon.cull_face_mode in (E.GL_FRONT, E.GL_FRONT_AND_BACK)
    cull_back = culling and polygon.cull_face_mode in (E.GL_BACK, E.GL_FRONT_AND_BACK)
    front, back = _FILL_MODES[polygon.front_mode], _FILL_MODES[polygon.back_mode]
    # The state tracker gives a culled face the other face's mode.
    if cull_front:
        front = back
    if cull_back:
        back = front
    stipple = ctx.enabled[E.GL_POLYGON_STIPPLE]
    if front == back == FILL and _line_stipple(ctx) is None and not stipple:
        return None
    return PolygonModes(
        front_mode=front,
        back_mode=back,
        front_ccw=polygon.front_face == E.GL_CCW,
        cull_front=cull_front,
        cull_back=cull_back,
        cull=_CULL[polygon.cull_face_mode] if culling else raster.CULL_NONE,
        offset=_offset(ctx),
        offset_modes=(
            ctx.enabled[E.GL_POLYGON_OFFSET_FILL],
            ctx.enabled[E.GL_POLYGON_OFFSET_LINE],
            ctx.enabled[E.GL_POLYGON_OFFSET_POINT],
        ),
        line_width=ctx.line.width,
        point_size=ctx.point.size,
        line_stipple=_line_stipple(ctx),
        polygon_stipple=stipple,
    )


def _offset(ctx: Context) -> tuple[float, float]:
    """(units, factor) of the polygon offset, units scaled to depth: units * 2 / (2^24 - 1)
    in float32 (llvmpipe's and draw's ``offset_units * mrd * 2``)."""
    units = float(np.float32(ctx.polygon.offset_units * (1.0 / DEPTH_MAX) * 2.0))
    return units, ctx.polygon.offset_factor


def draw_deferred(ctx: Context) -> None:
    """Draw the triangle batches waiting in ``ctx.deferred_batches``, as one (inside
    glBegin/glEnd, the run collecting the open primitive goes on waiting). Failing (an
    interrupt), the batches are dropped: a kernel's writes are whole, so each primitive is
    drawn or not."""
    waiting = ctx.deferred_batches
    kept = [waiting[-1]] if waiting[-1] is ctx.open_run else []
    try:
        if not kept:
            _settle_tail(ctx)
        deferred = waiting[: len(waiting) - len(kept)]
        ctx.deferred_batches, ctx.deferred_vertices = kept, kept[0].vertices if kept else 0
        if deferred and ctx.viewport.width != 0 and ctx.viewport.height != 0:
            _draw_triangles(ctx, deferred)
    except BaseException:
        ctx.deferred_batches, ctx.deferred_vertices = kept, kept[0].vertices if kept else 0
        raise


def after_exception(ctx: Context, inside: bool, ending: bool) -> None:
    """A command raised (its arguments, an interrupt, glemu's own error): leave ``ctx`` as
    GL would be. Unless the program's primitive is still open (``inside``: it was before
    the command, which was not glEnd: ``ending``), no primitive is open: one the command
    ended, began or was ending is dropped, with the numbers not yet converted (the run at
    the tail is not continued). No list is being executed, and the count of the waiting
    vertices is made again."""
    if ctx.primitive_mode is None or ending or not inside:
        waiting = ctx.deferred_batches
        for run in (ctx.open_run, waiting[-1] if waiting else None):
            if type(run) is ImmediateRun and run.batch.drop_unconverted():
                run.continuable = False  # (its current values may be ahead of its events)
        ctx.primitive_mode, ctx.batch, ctx.open_run = None, None, None
        if ctx.compiling is None:
            ctx.vertex_sink = None
    ctx.list_depth = 0  # (commands are called outside lists)
    ctx.deferred_vertices = sum(
        entry.vertices if type(entry) is ImmediateRun else len(entry[2])
        for entry in ctx.deferred_batches
    )


# Joined vertices of recent draws, kept for a draw of the same batches (a display list
# called every frame replays the same resolved vertices, batch.Segment.resolve, and its
# draws' Vertices, arrays.CompiledDraw.vertices): at most this many draws, and this many
# vertices in all. Immediate mode and vertex arrays outside lists make new vertices at
# every draw, so the set stays small: a miss costs one lookup.
MAX_JOINED_DRAWS = 8
MAX_JOINED_VERTICES = MAX_DEFERRED_VERTICES


def _joined(
    ctx: Context, deferred: list[Deferred]
) -> tuple[Vertices, tuple[np.ndarray, np.ndarray]]:
    """One batch's worth of vertices from several, and their materials as (table, each
    vertex's row): one row per run of batches with the same material, or per vertex for
    batches that changed it."""
    parts = [entry[2] for entry in deferred]
    tables, firsts, counts, per_vertex = [], [], [], []
    rows_in_tables = offset = 0
    last = None
    for entry in deferred:
        for n, material in entry[3]:
            if material.ndim == 2:  # glMaterial between the batch's vertices: a row per vertex
                tables.append(material)
                per_vertex.append((offset, n))
                rows_in_tables += n
            elif material is not last:  # _defer shares equal materials
                tables.append(material[None, :])
                rows_in_tables += 1
            last = material
            firsts.append(rows_in_tables - len(tables[-1]))
            counts.append(n)
            offset += n
    rows = np.repeat(np.array(firsts, np.int64), counts)
    for offset, n in per_vertex:  # row first + k for the span's vertex k
        rows[offset : offset + n] += np.arange(n)
    materials = (np.concatenate(tables), rows)
    if len(parts) == 1:
        return parts[0], materials
    kept = ctx.joined_vertices  # {ids of the parts: (parts, joined)}, oldest first
    key = tuple(map(id, parts))  # the parts are held with the entry, so ids stay theirs
    if key in kept:
        kept[key] = kept.pop(key)  # now the newest
        return kept[key][1], materials
    vertices = Vertices.joined(parts)
    kept[key] = (parts, vertices)
    total = sum(len(joined) for _, joined in kept.values())
    while len(kept) > MAX_JOINED_DRAWS or total > MAX_JOINED_VERTICES:
        oldest = next(iter(kept))
        total -= len(kept.pop(oldest)[1])
    return vertices, materials


def _element_vertices(deferred: list[Deferred]) -> np.ndarray | None:
    """The vertex (in the joined vertices) of each counted element of the batches; None when
    no batch is indexed (each one's vertices are its elements, in order)."""
    if all(entry[6] is None for entry in deferred):
        return None
    parts, offset = [], 0
    for entry in deferred:
        n, elements = len(entry[2]), entry[6]
        parts.append(np.arange(offset, offset + n) if elements is None else elements + offset)
        offset += n
    return np.concatenate(parts)


def _clipped(
    clip: np.ndarray,
    attributes: np.ndarray,
    tris: np.ndarray,
    planes: np.ndarray,
    beyond: np.ndarray,
    flags: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """Clip positions, attributes, triangles and flags after clipping (``flags``: the
    draw pipeline's edge flags, clipped in Mesa's order); no work when every vertex is
    finite and inside every plane (``beyond``)."""
    if not beyond.any() and np.isfinite(clip).all():
        return clip, attributes, tris, flags
    clipped, tris, clipped_flags = clip_triangles(
        np.concatenate([clip, attributes], axis=1), tris, planes, flags, flags is not None
    )
    return clipped[:, :4], clipped[:, 4:], tris, clipped_flags


def _triangle_flags(
    modes: tuple[int, ...], counts: tuple[int, ...], tris: np.ndarray, edge_flags: np.ndarray
) -> np.ndarray:
    """The draw pipeline's flags of each of ``tris``, the batches' triangles split as
    clipped ones are: boundary edges and primitive starts (primitives.triangle_flags), the
    vertices' edge flags and-ed in for the modes that have them."""
    parts = [triangle_flags(mode, count) for mode, count in zip(modes, counts, strict=True)]
    flags = np.concatenate(parts)
    flagged = np.repeat([mode in _FLAGGED_MODES for mode in modes], [len(p) for p in parts])
    # The edge from a triangle's vertex k is drawn when the primitive's edge is a boundary
    # and the vertex's edge flag is set (draw_pipe_unfilled.c).
    starts = edge_flags[tris[:, :3], 0] != 0.0
    edges = (starts * np.array([EDGE_0, EDGE_1, EDGE_2])).sum(axis=1) | RESET_STIPPLE
    return np.where(flagged, flags & edges, flags)


def _colored(entry: Deferred) -> bool:
    """Whether a batch's vertices were given colors (more than one constant row)."""
    return entry[2].color.strides[0] != 0


def _draw_triangles(ctx: Context, deferred: list[Deferred]) -> None:
    color_varies = None
    if ctx.enabled[E.GL_COLOR_MATERIAL] and ctx.enabled[E.GL_LIGHTING]:
        # Batches whose vertices were given colors and batches lit with the material (see
        # vertex_stage), each drawn as one; a color between primitives starts a new batch.
        groups = [list(g) for _, g in groupby(deferred, key=_colored)]
        if len(groups) > 1:
            for group in groups:
                _draw_triangles(ctx, group)
            return
        color_varies = _colored(deferred[0])
    vertices, materials = _joined(ctx, deferred)
    modes = _polygon_modes(ctx)
    # The draw pipeline takes over two-sided colors and the offset when it runs at all.
    through_draw = modes is not None and (
        modes.front_mode != FILL
        or modes.back_mode != FILL
        or modes.polygon_stipple
        or any(modes.offset_modes)
        or (ctx.lighting.two_side and ctx.enabled[E.GL_LIGHTING])
    )
    projection = deferred[0][4]
    modelviews: Spans = []
    for entry in deferred:  # consecutive spans under one (shared) modelview, as one
        for n, modelview in entry[5]:
            if modelviews and modelviews[-1][1] is modelview:
                modelviews[-1] = (modelviews[-1][0] + n, modelview)
            else:
                modelviews.append((n, modelview))
    shaded = vertex_stage(
        ctx, vertices, not through_draw, materials, (projection, modelviews), color_varies
    )
    clip = shaded.clip
    planes = _clip_planes(ctx, projection)
    # Clipping and two-sided lighting send Mesa's batch through its draw pipeline, which
    # splits quads differently (primitives.triangles).
    w = clip[:, 3]  # outside -w <= x, y, z <= w
    beyond = (np.abs(clip[:, 0]) > w) | (np.abs(clip[:, 1]) > w) | (np.abs(clip[:, 2]) > w)
    if len(planes) > len(FRUSTUM_PLANES):
        beyond |= outside(clip, planes[len(FRUSTUM_PLANES) :])
    batch_modes = tuple(chain.from_iterable(entry[0] for entry in deferred))
    counts = tuple(chain.from_iterable(entry[1] for entry in deferred))
    element_vertices = _element_vertices(deferred)
    if shaded.two_sided or through_draw:
        split = np.ones(len(counts), np.bool_)
    else:
        # Whether some vertex of each batch needs clipping (batches without vertices: no).
        firsts = np.cumsum((0,) + counts[:-1])
        beyond_elements = beyond if element_vertices is None else beyond[element_vertices]
        split = np.logical_or.reduceat(np.append(beyond_elements, False), firsts)
        split &= np.array(counts) > 0
    tris = batch_triangles(batch_modes, counts, split.tobytes())
    # A writable copy of the shared (read-only) assembly, which the kernels would compile
    # for again; for indexed batches, its rows mapped to vertex indices (a new array).
    tris = tris.copy() if element_vertices is None else element_vertices[tris]
    if len(tris) == 0:
        return
    if through_draw:
        assert modes is not None
        flags = _triangle_flags(batch_modes, counts, tris, vertices.edge_flag)
        positions, attributes, tris, flags = _clipped(
            clip, shaded.attributes, tris, planes, beyond, flags
        )
        draw_polygons(
            window_coordinates(ctx, positions),
            attributes,
            tris,
            flags,
            modes,
            _fragments(ctx),
            flat=shaded.shading == SHADE_FLAT,
            colors=shaded.colors,
            two_sided=shaded.two_sided,
            triangle_rect=_clip_rect(ctx),
            line_rect=_framebuffer_rect(ctx),
        )
        return
    positions, attributes, tris, _ = _clipped(clip, shaded.attributes, tris, planes, beyond)
    cull = _CULL[ctx.polygon.cull_face_mode] if ctx.enabled[E.GL_CULL_FACE] else raster.CULL_NONE
    phong = None
    if shaded.phong is not None:
        lights, model, table, rows = shaded.phong
        phong = (lights, model, table, np.ascontiguousarray(rows[tris[:, 3]], np.int64))
    raster.rasterize_triangles(
        window_coordinates(ctx, positions),
        attributes,
        tris,
        _fragments(ctx),
        cull=cull,
        front_ccw=ctx.polygon.front_face == E.GL_CCW,
        shading=shaded.shading,
        clip_rect=_clip_rect(ctx),
        two_sided=shaded.two_sided,
        colors=shaded.colors,
        phong=phong,
        offset=_offset(ctx) if any(ctx.enabled[cap] for cap in _OFFSET_ENABLES) else (0.0, 0.0),
        stippled=modes is not None and modes.polygon_stipple,
    )

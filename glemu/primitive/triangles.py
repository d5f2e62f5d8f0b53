"""Drawing triangle batches: the batches that waited together (``TriangleBatches``) joined,
through the vertex stage, assembled, clipped, and rasterized by llvmpipe's own path or, for
polygon modes, offsets, stipples and two-sided colors, by gallium draw's triangle stages
(``polygon_modes``). Each batch keeps what it would have had alone: its own quad split,
edge flags and material, so the pixels are those of drawing the batches one by one."""

from __future__ import annotations

from itertools import chain, groupby
from typing import NamedTuple

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..fragment.key import SHADE_FLAT
from ..framebuffer.buffers import DEPTH_MAX
from ..raster import lines as raster_lines
from ..raster import triangles as raster
from ..vertex.batch import Vertices
from ..vertex.stage import vertex_stage
from . import feedback
from .assembly import LISTED_QUADS, batch_triangles, triangle_flags
from .clip import EDGE_0, EDGE_1, EDGE_2, FRUSTUM_PLANES, RESET_STIPPLE, clip_triangles, outside
from .polygon_modes import FILL, LINE, POINT, PolygonModes, draw_polygons
from .runs import Spans
from .window import (
    clip_planes,
    clipped_window_coordinates,
    fragments,
    framebuffer_rect,
    line_stipple,
    triangle_rect,
    window_coordinates,
)


class TriangleBatches(NamedTuple):
    """Consecutive triangle batches drawn under one projection, as they wait in
    ``Context.deferred_batches`` (primitive/deferred.py)."""

    modes: tuple[int, ...]  # each batch's mode
    counts: tuple[int, ...]  # and its vertex count (its elements' for an indexed draw)
    vertices: Vertices  # the batches' vertices, one after the other
    materials: Spans  # both faces' packed materials
    projection: np.ndarray
    modelviews: Spans
    # None: the batches' counted vertices are their vertices, one each, in order; for an
    # indexed draw, the index of the vertex each counted one is (draw.draw_indexed).
    elements: np.ndarray | None


_CULL = {
    E.GL_FRONT: raster.CULL_FRONT,
    E.GL_BACK: raster.CULL_BACK,
    E.GL_FRONT_AND_BACK: raster.CULL_ALL,
}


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
        LISTED_QUADS,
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


def _polygon_modes(ctx: Context, always: bool = False) -> PolygonModes | None:
    """The draw pipeline's view of the polygon state, or None when llvmpipe draws the
    triangles itself (every mode GL_FILL, no stipple: llvmpipe's need_pipeline), unless
    ``always``."""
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
    if front == back == FILL and line_stipple(ctx) is None and not stipple and not always:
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
        # (the point parameters' distance attenuation is not applied to these points)
        point_size=raster_lines.clamped_point_size(
            ctx.point.size, ctx.point.size_min, ctx.point.size_max
        ),
        line_stipple=line_stipple(ctx),
        polygon_stipple=stipple,
        line_smooth=ctx.enabled[E.GL_LINE_SMOOTH],
        point_smooth=ctx.enabled[E.GL_POINT_SMOOTH],
    )


def _offset(ctx: Context) -> tuple[float, float]:
    """(units, factor) of the polygon offset, units scaled to depth: units * 2 / (2^24 - 1)
    in float32 (llvmpipe's and draw's ``offset_units * mrd * 2``)."""
    units = float(np.float32(ctx.polygon.offset_units * (1.0 / DEPTH_MAX) * 2.0))
    return units, ctx.polygon.offset_factor


# Joined vertices of recent draws, kept for a draw of the same batches (a display list
# called every frame replays the same resolved vertices, batch.Segment.resolve, and its
# draws' Vertices, arrays.CompiledDraw.vertices): at most this many draws, and this many
# vertices in all. Immediate mode and vertex arrays outside lists make new vertices at
# every draw, so the set stays small: a miss costs one lookup.
MAX_JOINED_DRAWS = 8
MAX_JOINED_VERTICES = 1 << 18  # as many as wait to be drawn at most (deferred.py)


def _joined(
    ctx: Context, deferred: list[TriangleBatches]
) -> tuple[Vertices, tuple[np.ndarray, np.ndarray]]:
    """One batch's worth of vertices from several, and their materials as (table, each
    vertex's row): one row per run of batches with the same material, or per vertex for
    batches that changed it."""
    parts = [entry.vertices for entry in deferred]
    tables, firsts, counts, per_vertex = [], [], [], []
    rows_in_tables = offset = 0
    last = None
    for entry in deferred:
        for n, material in entry.materials:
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


def _element_vertices(deferred: list[TriangleBatches]) -> np.ndarray | None:
    """The vertex (in the joined vertices) of each counted element of the batches; None when
    no batch is indexed (each one's vertices are its elements, in order)."""
    if all(entry.elements is None for entry in deferred):
        return None
    parts, offset = [], 0
    for entry in deferred:
        n, elements = len(entry.vertices), entry.elements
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
    float32: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """Clip positions, attributes, triangles and flags after clipping (``flags``: the
    draw pipeline's edge flags, clipped in Mesa's order; ``float32``: by Mesa's own
    arithmetic, see clip_triangles); no work when every vertex is finite and inside every
    plane (``beyond``)."""
    if not beyond.any() and np.isfinite(clip).all():
        return clip, attributes, tris, flags
    clipped, tris, clipped_flags = clip_triangles(
        np.concatenate([clip, attributes], axis=1), tris, planes, flags, flags is not None, float32
    )
    return clipped[:, :4], clipped[:, 4:], tris, clipped_flags


def _triangle_flags(
    modes: tuple[int, ...], counts: tuple[int, ...], tris: np.ndarray, edge_flags: np.ndarray
) -> np.ndarray:
    """The draw pipeline's flags of each of ``tris``, the batches' triangles split as
    clipped ones are: boundary edges and primitive starts (assembly.triangle_flags), the
    vertices' edge flags and-ed in for the modes that have them."""
    parts = [triangle_flags(mode, count) for mode, count in zip(modes, counts, strict=True)]
    flags = np.concatenate(parts)
    flagged = np.repeat([mode in _FLAGGED_MODES for mode in modes], [len(p) for p in parts])
    # The edge from a triangle's vertex k is drawn when the primitive's edge is a boundary
    # and the vertex's edge flag is set (draw_pipe_unfilled.c).
    starts = edge_flags[tris[:, :3], 0] != 0.0
    edges = (starts * np.array([EDGE_0, EDGE_1, EDGE_2])).sum(axis=1) | RESET_STIPPLE
    return np.where(flagged, flags & edges, flags)


def _batch_ends(deferred: list[TriangleBatches]) -> np.ndarray:
    """Where each batch's vertices end in the joined vertices (an indexed batch: its
    entry's), for telling a triangle's batch from its provoking vertex."""
    ends, offset = [], 0
    for entry in deferred:
        counts = entry.counts if entry.elements is None else (len(entry.vertices),)
        ends.extend(offset + np.cumsum(counts))
        offset += len(entry.vertices)
    return np.array(ends, np.int64)


def _colored(entry: TriangleBatches) -> bool:
    """Whether a batch's vertices were given colors (more than one constant row)."""
    return entry.vertices.color.strides[0] != 0


def draw_triangles(ctx: Context, deferred: list[TriangleBatches]) -> None:
    color_varies = None
    if ctx.enabled[E.GL_COLOR_MATERIAL] and ctx.enabled[E.GL_LIGHTING]:
        # Batches whose vertices were given colors and batches lit with the material (see
        # vertex_stage), each drawn as one; a color between primitives starts a new batch.
        groups = [list(g) for _, g in groupby(deferred, key=_colored)]
        if len(groups) > 1:
            for group in groups:
                draw_triangles(ctx, group)
            return
        color_varies = _colored(deferred[0])
    vertices, materials = _joined(ctx, deferred)
    # Outside GL_RENDER, triangles go through the draw module's stages to a sink.
    sunk = ctx.render_mode != E.GL_RENDER
    modes = _polygon_modes(ctx, always=sunk)
    # The draw pipeline takes over two-sided colors and the offset when it runs at all.
    through_draw = modes is not None and (
        sunk
        or modes.front_mode != FILL
        or modes.back_mode != FILL
        or modes.polygon_stipple
        or any(modes.offset_modes)
        or (ctx.lighting.two_side and ctx.enabled[E.GL_LIGHTING])
    )
    projection = deferred[0].projection
    modelviews: Spans = []
    for entry in deferred:  # consecutive spans under one (shared) modelview, as one
        for n, modelview in entry.modelviews:
            if modelviews and modelviews[-1][1] is modelview:
                modelviews[-1] = (modelviews[-1][0] + n, modelview)
            else:
                modelviews.append((n, modelview))
    shaded = vertex_stage(
        ctx, vertices, not through_draw, materials, (projection, modelviews), color_varies
    )
    clip = shaded.clip
    planes = clip_planes(ctx, projection)
    # Clipping and two-sided lighting send Mesa's batch through its draw pipeline, which
    # splits quads differently (assembly.triangles).
    w = clip[:, 3]  # outside -w <= x, y, z <= w
    beyond = (np.abs(clip[:, 0]) > w) | (np.abs(clip[:, 1]) > w) | (np.abs(clip[:, 2]) > w)
    if len(planes) > len(FRUSTUM_PLANES):
        beyond |= outside(clip, planes[len(FRUSTUM_PLANES) :])
    batch_modes = tuple(chain.from_iterable(entry.modes for entry in deferred))
    counts = tuple(chain.from_iterable(entry.counts for entry in deferred))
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
            clip, shaded.attributes, tris, planes, beyond, flags, float32=sunk
        )
        if sunk:
            feedback.triangles(
                ctx,
                clipped_window_coordinates(ctx, positions, len(clip)),
                attributes,
                tris,
                flags,
                modes,
                batch_ends=_batch_ends(deferred),
                flat=shaded.shading == SHADE_FLAT,
                colors=shaded.colors,
                two_sided=shaded.two_sided,
                trailing=shaded.trailing,
                texture=shaded.texture_units > 0,
            )
            return
        draw_polygons(
            window_coordinates(ctx, positions),
            attributes,
            tris,
            flags,
            modes,
            fragments(ctx),
            flat=shaded.shading == SHADE_FLAT,
            colors=shaded.colors,
            two_sided=shaded.two_sided,
            trailing=shaded.trailing,
            triangle_rect=triangle_rect(ctx),
            line_rect=framebuffer_rect(ctx),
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
        fragments(ctx),
        cull=cull,
        front_ccw=ctx.polygon.front_face == E.GL_CCW,
        shading=shaded.shading,
        clip_rect=triangle_rect(ctx),
        two_sided=shaded.two_sided,
        colors=shaded.colors,
        phong=phong,
        offset=_offset(ctx) if any(ctx.enabled[cap] for cap in _OFFSET_ENABLES) else (0.0, 0.0),
        stippled=modes is not None and modes.polygon_stipple,
        trailing=shaded.trailing,
    )

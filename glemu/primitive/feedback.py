"""Stage 5d, the sinks of GL_SELECT and GL_FEEDBACK: where assembled, clipped primitives go
instead of the rasterizer (GL 2.1 sections 5.2 and 5.3), as Mesa's state tracker takes them
(``st_cb_feedback.c``): through a draw module of its own whose last stage records them.

That draw module runs clipping, then only the triangle stages its state asks for (its wide
lines and points, line stipple and polygon stipple are off, and no smooth-line or -point
stage is installed): cull (when culling, or when a stage below needs the facing), two-side,
offset (its minimum resolvable depth is 0: only the slope factor moves z; a zero-area
triangle's NaN slope saturates its z to 0), flat shading (only with the unfilled stage:
flat-shaded filled triangles keep each vertex's colors), unfilled. Selection records the
depth of each vertex of what reaches the end; feedback writes its tokens, each vertex as x,
y (GL's, counting up: the framebuffer height minus the flipped y, in float32), z, w (1 over
1/w), the primary color and the texture coordinates (the vertex's own unless a texture
applies, which brings texgen and the texture matrix).
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.state import FEEDBACK_TYPES
from .clip import RESET_STIPPLE
from .polygon_modes import FILL, LINE, PolygonModes, corner_values, facing, offsets, outlines

# What a record of the sinks is; a RESET is no primitive but the unfilled stage's call to
# reset the line stipple, which makes the next line a GL_LINE_RESET_TOKEN.
RESET, POINT_RECORD, LINE_RECORD, TRIANGLE_RECORD = 0, 1, 2, 3


def vertex_values(
    ctx: Context, positions: np.ndarray, color: np.ndarray, texcoord: np.ndarray | None
) -> np.ndarray:
    """(n, k) float32: each vertex as a feedback vertex of the buffer's type (Mesa's
    ``_mesa_feedback_vertex``) from its ``positions`` (n, 4: x, y in GL's window
    coordinates, z, w), ``color`` (n, 4) and ``texcoord`` (n, 4; None for types without
    them)."""
    has_z, has_w, has_color, has_texture = FEEDBACK_TYPES[ctx.feedback.type]
    parts = [np.asarray(positions, np.float32)[:, [0, 1, 2, 3][: 2 + has_z + has_w]]]
    if has_color:
        parts.append(np.asarray(color, np.float32))
    if has_texture:
        assert texcoord is not None, "a texture type's vertices carry texture coordinates"
        parts.append(np.asarray(texcoord, np.float32))
    return np.concatenate(parts, axis=1)


def raster_token(ctx: Context, token: int) -> None:
    """A pixel rectangle's token and the raster position's vertex (its w as kept)."""
    raster = ctx.raster
    vertex = vertex_values(ctx, [raster.position], [raster.color], [raster.texcoords[0]])
    ctx.feedback.write(np.concatenate([np.float32([token]), vertex[0]]))


def record(
    ctx: Context,
    window: np.ndarray,
    values: np.ndarray,
    texcoord_column: int | None,
    kinds: np.ndarray,
    corners: np.ndarray,
) -> None:
    """Select or feed back the primitives ``kinds`` (RESET, POINT_RECORD, ...) in order, the
    ``corners`` (m, 3) of each (their vertices in ``window`` and ``values``, -1 past their
    count). ``values`` holds each vertex's primary color first, its texture coordinates at
    ``texcoord_column`` (None: the current ones)."""
    if ctx.render_mode == E.GL_SELECT:
        used = corners[kinds != RESET]
        ctx.selection.update_hit(window[used[used >= 0], 2].astype(np.float32))
        return
    texcoord = None
    if FEEDBACK_TYPES[ctx.feedback.type][3]:
        if texcoord_column is None:
            texcoord = np.broadcast_to(np.asarray(ctx.current.texcoord), (len(window), 4))
        else:
            texcoord = values[:, texcoord_column : texcoord_column + 4]
    w32 = window.astype(np.float32)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        y = np.float32(ctx.framebuffer.height) - w32[:, 1]  # GL's y, counted up
        positions = np.stack([w32[:, 0], y, w32[:, 2], np.float32(1.0) / w32[:, 3]], axis=1)
    vertex = vertex_values(ctx, positions, values[:, :4], texcoord)
    ctx.feedback.write(_tokens(ctx, kinds, corners, vertex))


def _tokens(ctx: Context, kinds: np.ndarray, corners: np.ndarray, vertex: np.ndarray) -> np.ndarray:
    """The feedback values of the records: a token (and for a polygon its count, 3), then
    its vertices; a line after a RESET (or a reset pending from before) is a reset line."""
    line = kinds == LINE_RECORD
    resets = np.cumsum(kinds == RESET)
    lines_before = np.cumsum(line) - line
    reset_line = np.zeros(len(kinds), np.bool_)
    if line.any():
        line_at = np.flatnonzero(line)
        previous = np.r_[-1, line_at[:-1]]
        before = np.where(previous >= 0, resets[np.maximum(previous, 0)], 0)
        pending = np.where(lines_before[line_at] == 0, ctx.feedback.line_reset, False)
        reset_line[line_at] = pending | (resets[line_at] > before)
        ctx.feedback.line_reset = bool(resets[-1] > resets[line_at[-1]])
    elif len(kinds):
        ctx.feedback.line_reset |= bool(resets[-1])
    kept = kinds != RESET
    kinds, corners, reset_line = kinds[kept], corners[kept], reset_line[kept]
    k = vertex.shape[1]
    count = np.where(kinds == TRIANGLE_RECORD, 3, kinds)  # vertices: 1, 2 or 3
    header = 1 + (kinds == TRIANGLE_RECORD)
    lengths = header + count * k
    starts = np.cumsum(lengths) - lengths
    out = np.empty(int(lengths.sum()), np.float32)
    token = np.where(kinds == TRIANGLE_RECORD, E.GL_POLYGON_TOKEN, E.GL_POINT_TOKEN)
    token = np.where(kinds == LINE_RECORD, E.GL_LINE_TOKEN, token)
    out[starts] = np.where(reset_line, E.GL_LINE_RESET_TOKEN, token)
    polygons = kinds == TRIANGLE_RECORD
    out[starts[polygons] + 1] = 3.0
    for j in range(3):
        has = count > j
        at = (starts[has] + header[has] + j * k)[:, None] + np.arange(k)
        out[at] = vertex[corners[has, j]]
    return out


def points(ctx: Context, window: np.ndarray, values: np.ndarray, texcoords: int | None,
           kept: np.ndarray) -> None:  # fmt: skip
    """The points ``kept`` (vertex indices), clipped."""
    corners = np.full((len(kept), 3), -1, np.int64)
    corners[:, 0] = kept
    record(ctx, window, values, texcoords, np.full(len(kept), POINT_RECORD), corners)


def lines(
    ctx: Context,
    window: np.ndarray,
    values: np.ndarray,
    texcoords: int | None,
    segments: np.ndarray,
    flat: bool,
    colors: int,
    first_new: int,
) -> None:
    """The clipped lines ``segments`` (rows v0, v1, provoking; vertices from ``first_new``
    on made by the clipper). With ``flat`` shading a line's colors (``colors`` RGBA of them)
    are its provoking vertex's where the clipper made the end (draw_pipe_clip's copy_flat),
    and at both ends where the unfilled stage, and so the flat-shading stage, runs (a
    polygon mode other than GL_FILL, whatever the primitive)."""
    if flat:
        polygon = ctx.polygon
        unfilled = (polygon.front_mode, polygon.back_mode) != (E.GL_FILL, E.GL_FILL)
        ends = segments[:, :2].reshape(-1)
        provoking = np.repeat(segments[:, 2], 2)
        copied = np.ones(len(ends), np.bool_) if unfilled else ends >= first_new
        own = values[ends]
        own[copied, : 4 * colors] = values[provoking[copied], : 4 * colors]
        window, values = window[ends], own
        segments = np.arange(len(ends)).reshape(-1, 2)
    corners = np.full((len(segments), 3), -1, np.int64)
    corners[:, :2] = segments[:, :2]
    record(ctx, window, values, texcoords, np.full(len(segments), LINE_RECORD), corners)


def triangles(
    ctx: Context,
    window: np.ndarray,
    attributes: np.ndarray,
    tris: np.ndarray,
    flags: np.ndarray,
    modes: PolygonModes,
    *,
    flat: bool,
    colors: int,
    two_sided: bool,
    trailing: int,
    texture: bool,
    batch_ends: np.ndarray,
) -> None:
    """Clipped triangles (rows v0, v1, v2, provoking; ``flags`` from the clipper) through
    the draw module's triangle stages (the module docstring), to the sink. ``attributes``
    as ``polygon_modes.draw_polygons`` takes them; ``texture``: whether the trailing values
    start with the texture coordinates; ``batch_ends``: where each batch's vertices end
    (the offset stage decides once per draw, by the mode of its first triangle)."""
    unfilled = modes.front_mode != FILL or modes.back_mode != FILL
    offset_on = any(modes.offset_modes)
    culling = modes.cull_front or modes.cull_back
    det, corners = facing(window, tris)
    if culling or unfilled or offset_on or two_sided:  # draw_pipe_cull runs
        ccw = det < 0.0
        front = ccw == modes.front_ccw
        # A zero-area triangle counts as back-facing, and is drawn unless back faces are culled.
        culled = np.where(
            det != 0.0, np.where(front, modes.cull_front, modes.cull_back), modes.cull_back
        )
        keep = ~culled
        tris, flags, det, corners = tris[keep], flags[keep], det[keep], corners[keep]
    m = len(tris)
    if m == 0:
        return
    front_ccw = modes.front_ccw
    back = (det * (-1.0 if front_ccw else 1.0)) < 0.0 if two_sided else None  # draw_pipe_twoside
    values = corner_values(attributes, tris, back, flat and unfilled, colors, trailing)
    if flat and not unfilled:
        # The clipper gives the clipped polygon's first vertex, the provoking vertex of each
        # of its triangles, the provoking vertex's colors. (Its other new vertices keep what
        # the clipper's scratch vertices held: stale memory in Mesa, not reproduced.)
        provoking = corner_values(attributes, tris, back, True, colors, trailing)
        values[2::3, : 4 * colors] = provoking[2::3, : 4 * colors]
    cw = det >= 0.0  # draw_pipe_unfilled: its mode by the sign of det
    mode = np.where(cw == front_ccw, modes.back_mode, modes.front_mode)
    if offset_on:
        # draw_pipe_offset: the factor by the triangle's mode's enable; units times a
        # minimum resolvable depth of 0.
        enabled = np.array(modes.offset_modes)[np.select([mode == FILL, mode == LINE], [0, 1], 2)]
        # draw_pipe_offset's offset_first_tri: each draw's first triangle decides for all.
        batch = np.searchsorted(batch_ends, tris[:, 3], side="right")
        starts = np.flatnonzero(np.r_[True, batch[1:] != batch[:-1]])
        enabled = np.repeat(enabled[starts], np.diff(np.r_[starts, m]))
        factor = np.where(enabled, np.float32(modes.offset[1]), np.float32(0.0))
        z = offsets(corners, det, 0.0, 1.0) * factor.astype(np.float32)
        with np.errstate(invalid="ignore"):
            shifted = corners[:, :, 2] + z[:, None]
            corners[:, :, 2] = np.where(shifted > 0, np.where(shifted < 1, shifted, 1), 0)
    corner_window = corners.reshape(3 * m, 4).astype(np.float64)

    # The records in drawing order, keyed 4 t + i for the i-th of triangle t's (a RESET
    # before its lines).
    t_line, line_corners, t_point, i_point = outlines(mode, flags)
    filled = np.flatnonzero(mode == FILL)
    starting = np.flatnonzero((mode == LINE) & ((flags & RESET_STIPPLE) != 0))
    keys = np.concatenate([
        4 * filled,
        4 * starting,
        4 * t_line + 1 + np.arange(len(t_line)) - np.searchsorted(t_line, t_line),
        4 * t_point + 1 + i_point,
    ])  # fmt: skip
    kinds = np.concatenate([
        np.full(len(filled), TRIANGLE_RECORD),
        np.full(len(starting), RESET),
        np.full(len(t_line), LINE_RECORD),
        np.full(len(t_point), POINT_RECORD),
    ])  # fmt: skip
    rows = np.full((len(keys), 3), -1, np.int64)
    rows[: len(filled)] = 3 * filled[:, None] + np.arange(3)
    first_line = len(filled) + len(starting)
    rows[first_line : first_line + len(t_line), :2] = line_corners
    rows[first_line + len(t_line) :, 0] = 3 * t_point + i_point
    order = np.argsort(keys, kind="stable")
    texcoords = 4 * colors if texture else None
    record(ctx, corner_window, values, texcoords, kinds[order], rows[order])

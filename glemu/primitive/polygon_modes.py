"""Stage 5c, polygons through gallium's draw pipeline: what llvmpipe does not do itself.

llvmpipe hands polygons to the draw module's pipeline (``draw_pipe_*.c``) when a polygon
mode is not GL_FILL or a stipple is enabled, and then that pipeline, not llvmpipe's setup,
applies two-sided colors and the polygon offset. After clipping (``clip.clip_triangles``
in Mesa's order, with edge flags) each triangle passes, in order:

* cull: the facing from the float32 determinant of the window positions; zero drops it.
* two-side: a back-facing triangle takes its back colors.
* offset: z += units + max(|dz/dx|, |dz/dy|) * factor at each vertex, clamped to [0, 1],
  when enabled for the mode the triangle is drawn in.
* flat shade: every vertex takes the provoking vertex's colors.
* unfilled: GL_FILL stays a triangle; GL_LINE gives its boundary edges v2-v0, v0-v1, v1-v2
  (edge flags set); GL_POINT its vertices that start a boundary edge.

The lines then take the line stipple (a triangle or point resets its counter), and every
primitive goes to llvmpipe's own setup in the order made, drawn in one pass.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fragment.kernels import Fragments
from ..fragment.key import AA_LINE, AA_POINT, SHADE_FLAT, SHADE_INTERPOLATED
from ..raster import lines as raster_lines
from ..raster import smooth
from ..raster import triangles as raster
from .clip import EDGE_0, EDGE_1, EDGE_2, RESET_STIPPLE

FILL, LINE, POINT = 0, 1, 2


@dataclass(frozen=True)
class PolygonModes:
    """What the stages need of the GL state (see ``primitive.triangles._polygon_modes``)."""

    front_mode: int  # FILL, LINE or POINT, after culling has merged the modes
    back_mode: int
    front_ccw: bool
    cull_front: bool
    cull_back: bool
    cull: int  # raster.CULL_*, which llvmpipe's own setup applies again to filled ones
    offset: tuple[float, float]  # (units in depth units, factor)
    offset_modes: tuple[bool, bool, bool]  # enabled for FILL, LINE, POINT
    line_width: float
    point_size: float  # clamped to the point parameters' minimum and maximum
    line_stipple: tuple[int, int] | None  # (factor, pattern)
    polygon_stipple: bool
    line_smooth: bool = False
    point_smooth: bool = False


def facing(window: np.ndarray, tris: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """draw_pipe_cull.c: the determinant of (v0 - v2, v1 - v2) in float32, and the vertices."""
    w = window.astype(np.float32)
    v0, v1, v2 = w[tris[:, 0]], w[tris[:, 1]], w[tris[:, 2]]
    # A vertex at w = 1e-45 has an infinite window position (1/w overflows); its triangle
    # gets a NaN determinant here and is dropped by the setup, without a warning.
    with np.errstate(invalid="ignore", over="ignore"):
        ex, ey = v0[:, 0] - v2[:, 0], v0[:, 1] - v2[:, 1]
        fx, fy = v1[:, 0] - v2[:, 0], v1[:, 1] - v2[:, 1]
        det = ex * fy - ey * fx
    return det, np.stack([v0, v1, v2], axis=1)


def offsets(corners: np.ndarray, det: np.ndarray, units: float, factor: float) -> np.ndarray:
    """draw_pipe_offset.c's depth offset of each triangle, in float32."""
    v0, v1, v2 = corners[:, 0], corners[:, 1], corners[:, 2]
    e = v0[:, :3] - v2[:, :3]
    f = v1[:, :3] - v2[:, :3]
    with np.errstate(all="ignore"):
        inv_det = np.float32(1.0) / det
        a = e[:, 1] * f[:, 2] - e[:, 2] * f[:, 1]
        b = e[:, 2] * f[:, 0] - e[:, 0] * f[:, 2]
        dzdx = np.abs(a * inv_det)
        dzdy = np.abs(b * inv_det)
        steepest = np.where(dzdx > dzdy, dzdx, dzdy)  # MAX2
        return np.float32(units) + steepest * np.float32(factor)


def corner_values(
    attributes: np.ndarray,
    tris: np.ndarray,
    back: np.ndarray | None,
    flat: bool,
    colors: int,
    trailing: int,
) -> np.ndarray:
    """(3 m, columns): each triangle's own copies of its vertices' values, as the stages
    leave them: the colors of its face (``back``: which triangles take the back colors,
    None without two-sided colors), flat shaded from the provoking vertex when ``flat``,
    then the ``trailing`` values of each vertex."""
    width = 4 * colors
    values = attributes[tris[:, :3]]  # (m, 3, columns): every triangle's own vertices
    if flat:
        values = np.repeat(attributes[tris[:, 3]][:, None, :], 3, axis=1)
    if back is not None:
        values = np.where(
            back[:, None, None], values[:, :, width : 2 * width], values[:, :, :width]
        )
    values = values[:, :, :width]
    if trailing:
        trailing_values = attributes[tris[:, :3]][:, :, -trailing:]
        values = np.concatenate([values, trailing_values], axis=2)
    return values.reshape(3 * len(tris), values.shape[2])


def outlines(
    mode: np.ndarray, flags: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """draw_pipe_unfilled's lines and points of the triangles drawn as LINE or POINT
    (``mode``, their ``flags``), in drawing order, as (triangle of each line, the line's two
    corners (3 t + k), triangle of each point, the point's corner k): lines v2-v0, v0-v1,
    v1-v2 where their edge is a boundary edge, points at the vertices starting one."""
    base = 3 * np.arange(len(mode))
    line_bits = np.array([EDGE_2, EDGE_0, EDGE_1])
    line_ends = np.array([[2, 0], [0, 1], [1, 2]])
    drawn = (mode == LINE)[:, None] & ((flags[:, None] & line_bits) != 0)
    t_line, i_line = np.nonzero(drawn)
    lines = base[t_line, None] + line_ends[i_line]
    point_bits = np.array([EDGE_0, EDGE_1, EDGE_2])
    t_point, i_point = np.nonzero((mode == POINT)[:, None] & ((flags[:, None] & point_bits) != 0))
    return t_line, lines, t_point, i_point


def draw_polygons(
    window: np.ndarray,
    attributes: np.ndarray,
    tris: np.ndarray,
    flags: np.ndarray,
    modes: PolygonModes,
    fragments: Fragments,
    *,
    flat: bool,
    colors: int,
    two_sided: bool,
    triangle_rect: tuple[int, int, int, int],
    line_rect: tuple[int, int, int, int],
    trailing: int = 0,
) -> None:
    """Draw clipped triangles (rows v0, v1, v2, provoking; ``flags`` from the clipper) by
    the stages above. ``window`` (n, 4) is x, y (down), z, 1/w; ``attributes`` the colors
    (``colors`` RGBA per face, the back face's after the front's when ``two_sided``), then
    then ``trailing`` values (the texture and fog coordinates: each vertex its own, flat or
    not)."""
    det, corners = facing(window, tris)
    front = (det < 0.0) == modes.front_ccw  # counter-clockwise in GL's frame
    keep = (det != 0.0) & ~np.where(front, modes.cull_front, modes.cull_back)
    tris, flags, det, corners = tris[keep], flags[keep], det[keep], corners[keep]
    front = front[keep]
    m = len(tris)
    if m == 0:
        return
    mode = np.where(front, modes.front_mode, modes.back_mode)

    values = corner_values(attributes, tris, ~front if two_sided else None, flat, colors, trailing)

    # llvmpipe offsets a filled polygon when any of the three enables is on (measured:
    # conformance/MESA_DEVIATIONS.md, offset-without-fill-enable); lines and points by theirs.
    offset_on = np.array([any(modes.offset_modes), *modes.offset_modes[1:]])[mode]
    if offset_on.any():
        z = offsets(corners, det, *modes.offset)
        with np.errstate(invalid="ignore"):
            shifted = np.clip(corners[:, :, 2] + z[:, None], np.float32(0), np.float32(1))
        corners[:, :, 2] = np.where(offset_on[:, None], shifted, corners[:, :, 2])
    corner_window = corners.reshape(3 * m, 4).astype(np.float64)

    # The primitives in drawing order: key 3 t + i for the i-th of triangle t's.
    base = 3 * np.arange(m)
    filled = np.flatnonzero(mode == FILL)
    t_line, lines, t_point, i_point = outlines(mode, flags)

    keys = {
        "tri": 3 * filled,
        "line": 3 * t_line + np.arange(len(t_line)) - np.searchsorted(t_line, t_line),
        "point": 3 * t_point + i_point,
    }
    line_window, line_values = corner_window, values
    line_rows = np.concatenate([lines, lines[:, 1:2]], axis=1).astype(np.int64)
    if modes.line_stipple is not None and len(line_rows):
        # The counter restarts at an outline that begins a primitive (the triangle's
        # RESET_STIPPLE) and at every triangle or point drawn (draw_pipe_stipple.c).
        restarts = np.cumsum(
            (mode == FILL)
            | ((mode == LINE) & ((flags & RESET_STIPPLE) != 0))
            | np.isin(np.arange(m), t_point)
        )
        previous = np.r_[-1, t_line[:-1]]
        before = np.where(previous >= 0, restarts[np.maximum(previous, 0)], 0)
        reset = (t_line != previous) & (restarts[t_line] > before)
        line_window, line_values, line_rows, source = raster_lines.stipple_lines(
            corner_window, values, line_rows, reset, *modes.line_stipple, smooth=modes.line_smooth
        )
        keys["line"] = keys["line"][source]  # a line's dashes are drawn in its place

    parts = []
    if len(filled):
        rows = np.stack([base[filled], base[filled] + 1, base[filled] + 2, base[filled] + 2], 1)
        tri_setup = raster.setup_triangles(
            corner_window,
            values,
            rows,
            cull=modes.cull,
            front_ccw=modes.front_ccw,
            shading=SHADE_FLAT if flat else SHADE_INTERPOLATED,
            clip_rect=triangle_rect,
            colors=colors,
            stippled=modes.polygon_stipple,
            trailing=trailing,
        )
        parts.append((tri_setup, keys["tri"]))
    # Smooth outlines and points are triangles with coverage planes, drawn by a kernel of
    # their own after the rest (their order among the others is lost where they overlap).
    smooth_parts = []
    if len(line_rows):
        line_args = (line_window, line_values, line_rows)
        line_setup = dict(width=modes.line_width, flat=flat, clip_rect=line_rect, trailing=trailing)
        if modes.line_smooth:
            setup = smooth.setup_smooth_lines(*line_args, colors=colors, **line_setup)
            smooth_parts.append((setup, AA_LINE))
        else:
            parts.append((raster_lines.setup_lines(*line_args, **line_setup), keys["line"]))
    if len(t_point):
        point_args = (corner_window, values, base[t_point] + i_point)
        sizes = np.full(len(corner_window), modes.point_size, np.float32)
        point_setup = dict(clip_rect=line_rect, trailing=trailing)
        if modes.point_smooth:
            radii = smooth.point_radii(sizes, per_vertex=False)
            setup = smooth.setup_smooth_points(
                *point_args, radii=radii, colors=colors, **point_setup
            )
            smooth_parts.append((setup, AA_POINT))
        else:
            setup = raster_lines.setup_points(*point_args, sizes=sizes, **point_setup)
            parts.append((setup, keys["point"]))
    shading = SHADE_FLAT if flat else SHADE_INTERPOLATED
    if parts:
        _draw_merged(parts, fragments, shading, colors)
    for setup, antialias in smooth_parts:
        aa_shading = SHADE_FLAT if antialias == AA_POINT else shading
        fragments.run(setup, shading=aa_shading, colors=colors, antialias=antialias)


def _draw_merged(parts: list, fragments: Fragments, shading: int, colors: int) -> None:
    """Draw the set-up primitives of ``parts`` ((SetUp, drawing-order keys)) as one, in
    the order of their keys."""
    order = np.concatenate([k for _, k in parts])
    rank = np.empty(len(order), np.int64)
    rank[np.argsort(order, kind="stable")] = np.arange(len(order))
    offsets = np.cumsum([0] + [len(k) for _, k in parts])
    merged = raster.interleave(
        [(setup, rank[offsets[i] : offsets[i + 1]]) for i, (setup, _) in enumerate(parts)],
        len(order),
    )
    fragments.run(merged, shading=shading, colors=colors)

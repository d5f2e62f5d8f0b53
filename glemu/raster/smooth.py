"""Stage 6 for smooth (antialiased) points and lines, as llvmpipe draws them: gallium
draw's aapoint and aaline stages (``draw_pipe_aapoint.c``, ``draw_pipe_aaline.c``) turn
each into a quad of two triangles, rasterized with the triangles' fill rule, whose
corners carry coverage coordinates after the colors (before the texture and fog
coordinates); the fragment stage turns them into alpha (``fragment/stages.py:
coverage_row``). See
``../shared/MESA_NOTES_TIER2.md`` section 12. Everything is float32 as in draw's C.

* A line of length L becomes a rectangle 2 hw wide (hw = 1 for widths up to 1, else
  width/2 + 1/2) reaching 1/2 pixel past each end; its coordinates (p, hw, a, hl) are the
  distance across from the line, hw, the distance along from the middle (scaled so that
  it is hl at the rectangle's ends) and hl = L/2 + 1/2 (L < 1: hl = L).
* A point becomes the square of half-side r around it (``point_radii``); its coordinates
  (u, v, k) are (-1..1, -1..1) across the square and k = (1 - 1/r)^2.
"""

from __future__ import annotations

import math
from typing import Any

import numba as nb
import numpy as np

from ..core.state import LINE_WIDTH_RANGE
from ..fragment.kernels import Fragments
from ..fragment.key import AA_LINE, AA_POINT, SHADE_FLAT, SHADE_INTERPOLATED
from .lines import mesa_clamp
from .triangles import CULL_NONE, WX, WY, SetUp, setup_triangles

LINE_COVERAGE, POINT_COVERAGE = 4, 3  # coordinates per corner


@nb.njit(cache=True)
def _line_quads(window, attributes, lines, colors, flat, half_width, out_window, out_attributes):
    """Each line s (v0, v1, provoking) as corners 4s..4s+3 (aaline_line's v[0..3]: two at
    v0 and two at v1, on either side of the line)."""
    half = np.float32(0.5)
    t_w = np.float32(half_width)
    for s in range(lines.shape[0]):
        i0, i1, provoking = lines[s, 0], lines[s, 1], lines[s, 2]
        x0, y0 = np.float32(window[i0, WX]), np.float32(window[i0, WY])
        dx = np.float32(window[i1, WX]) - x0
        dy = np.float32(window[i1, WY]) - y0
        angle = math.atan2(dy, dx)
        c_a, s_a = math.cos(angle), math.sin(angle)
        half_length = half * np.float32(math.sqrt(dx * dx + dy * dy))
        if half_length < half:
            half_length = half_length * np.float32(2.0)
        else:
            half_length = half_length + half
        for corner in range(4):
            end = i0 if corner < 2 else i1
            along = -half if corner < 2 else half  # t_l back from v0, on past v1
            across = t_w if corner % 2 == 0 else -t_w
            v = 4 * s + corner
            out_window[v] = window[end]
            out_window[v, WX] = np.float32(window[end, WX]) + (along * c_a - across * s_a)
            out_window[v, WY] = np.float32(window[end, WY]) + (along * s_a + across * c_a)
            source = provoking if flat else end
            out_attributes[v, :colors] = attributes[source, :colors]
            out_attributes[v, colors] = -t_w if corner % 2 == 0 else t_w
            out_attributes[v, colors + 1] = t_w
            out_attributes[v, colors + 2] = -half_length if corner < 2 else half_length
            out_attributes[v, colors + 3] = half_length
            out_attributes[v, colors + 4 :] = attributes[end, colors:]  # the fog coordinate


@nb.njit(cache=True)
def _point_quads(window, attributes, points, colors, radii, out_window, out_attributes):
    """Each point s as corners 4s..4s+3 (aapoint_point's v[0..3], counter-clockwise from
    (-r, -r)), r its vertex's in ``radii``."""
    one = np.float32(1.0)
    for s in range(points.shape[0]):
        i = points[s]
        r = np.float32(radii[i])
        k = one / r
        k = one - np.float32(2.0) * k + k * k
        for corner in range(4):
            u = -one if corner == 0 or corner == 3 else one
            v = -one if corner < 2 else one
            c = 4 * s + corner
            out_window[c] = window[i]
            out_window[c, WX] = np.float32(window[i, WX]) + u * r
            out_window[c, WY] = np.float32(window[i, WY]) + v * r
            out_attributes[c, :colors] = attributes[i, :colors]
            out_attributes[c, colors] = u
            out_attributes[c, colors + 1] = v
            out_attributes[c, colors + 2] = k
            out_attributes[c, colors + 3 :] = attributes[i, colors:]


def _quad_triangles(count: int, order: tuple) -> np.ndarray:
    """(2 count, 4) triangles of ``count`` quads of 4 corners each, ``order`` the corners of
    the two triangles, each its own provoking vertex (the quad's corners share colors)."""
    base = 4 * np.arange(count, dtype=np.int64)[:, None, None]
    corners = base + np.asarray(order, np.int64)[None]
    triangles = np.concatenate([corners, corners[:, :, :1]], axis=2)
    return triangles.reshape(-1, 4)


def setup_smooth_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    *,
    width: float,
    flat: bool,
    clip_rect: tuple[int, int, int, int],
    colors: int = 1,
    trailing: int = 0,
) -> SetUp:
    """Set up ``lines`` (m, 3: v0, v1, provoking) smooth, as triangles; the arguments are
    ``raster.lines.setup_lines``'. Drawn with ``antialias=AA_LINE``."""
    width = mesa_clamp(width, *LINE_WIDTH_RANGE)
    half_width = 1.0 if width <= 1.0 else 0.5 * np.float32(width) + 0.5
    m, color_width = len(lines), 4 * colors
    quad_window = np.empty((4 * m, 4))
    quad_attributes = np.empty((4 * m, attributes.shape[1] + LINE_COVERAGE))
    _line_quads(
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(lines, np.int64),
        color_width,
        flat,
        np.float32(half_width),
        quad_window,
        quad_attributes,
    )
    # aaline_line's triangles (v2, v1, v0) and (v3, v1, v2)
    triangles = _quad_triangles(m, ((2, 1, 0), (3, 1, 2)))
    return _setup(quad_window, quad_attributes, triangles, flat, colors, trailing, clip_rect,
                  LINE_COVERAGE)  # fmt: skip


def point_radii(sizes: np.ndarray, per_vertex: bool) -> np.ndarray:
    """aapoint's radius of each vertex's point: half its size when the vertex program gives
    each its own (the point parameters' attenuation), else 1 for sizes up to 2 and half
    the size above."""
    sizes = np.asarray(sizes, np.float32)
    if per_vertex:
        return np.float32(0.5) * sizes
    return np.where(sizes <= 2.0, np.float32(1.0), np.float32(0.5) * sizes)


def setup_smooth_points(
    window: np.ndarray,
    attributes: np.ndarray,
    points: np.ndarray,
    *,
    radii: np.ndarray,
    clip_rect: tuple[int, int, int, int],
    colors: int = 1,
    trailing: int = 0,
) -> SetUp:
    """Set up ``points`` (m vertex indices) smooth, as triangles, ``radii`` (n) each
    vertex's (``point_radii``); the other arguments are ``raster.lines.setup_points``'.
    Drawn with ``antialias=AA_POINT``, flat."""
    m = len(points)
    quad_window = np.empty((4 * m, 4))
    quad_attributes = np.empty((4 * m, attributes.shape[1] + POINT_COVERAGE))
    _point_quads(
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(points, np.int64),
        4 * colors,
        np.ascontiguousarray(radii, np.float32),
        quad_window,
        quad_attributes,
    )
    triangles = _quad_triangles(m, ((0, 1, 2), (0, 2, 3)))  # aapoint_point's
    return _setup(quad_window, quad_attributes, triangles, True, colors, trailing, clip_rect,
                  POINT_COVERAGE)  # fmt: skip


def _setup(window, attributes, triangles, flat, colors, trailing, clip_rect, coverage) -> SetUp:
    return setup_triangles(
        window,
        attributes,
        triangles,
        cull=CULL_NONE,
        front_ccw=True,
        shading=SHADE_FLAT if flat else SHADE_INTERPOLATED,
        clip_rect=clip_rect,
        colors=colors,
        trailing=trailing,
        coverage=coverage,
    )


def rasterize_smooth_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    fragments: Fragments,
    *,
    flat: bool,
    colors: int = 1,
    **setup: Any,
) -> None:
    """Set up and draw ``lines`` smooth (see ``setup_smooth_lines``)."""
    if len(lines):
        prims = setup_smooth_lines(window, attributes, lines, flat=flat, colors=colors, **setup)
        shading = SHADE_FLAT if flat else SHADE_INTERPOLATED
        fragments.run(prims, shading=shading, colors=colors, antialias=AA_LINE)


def rasterize_smooth_points(
    window: np.ndarray,
    attributes: np.ndarray,
    points: np.ndarray,
    fragments: Fragments,
    *,
    colors: int = 1,
    **setup: Any,
) -> None:
    """Set up and draw ``points`` smooth (see ``setup_smooth_points``)."""
    if len(points):
        prims = setup_smooth_points(window, attributes, points, colors=colors, **setup)
        fragments.run(prims, shading=SHADE_FLAT, colors=colors, antialias=AA_POINT)

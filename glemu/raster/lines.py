"""Stage 6 and 7, lines and points: llvmpipe's setup of non-smooth lines and of GL's legacy
(non-sprite) points, then the triangle kernel's per-band scan and fragment operations.

The frame is ``raster``'s: window coordinates with y pointing down. llvmpipe draws both
primitives itself (its draw-module thresholds for wide lines and points are 10000), so
everything here follows ``lp_setup_line.c`` and ``lp_setup_point.c``, with their float32
arithmetic and ``util_iround`` (``f + 0.5`` in float32, then truncation, on x86-64):

* A line (``try_setup_line``) is a parallelogram of integer width ``iround(width)`` along
  the minor axis, its two ends across the major axis at the vertices. An end whose pixel
  the diamond-exit test and Mesa's guess of the parallelogram's coverage disagree on moves
  along the line to that pixel's far border, so the first pixel is drawn when either says
  so and the last only when both do. The guesses are Mesa 22.3's: later Mesa changed them
  for ends exactly on a pixel center's row or column. The four edges are 1/256-pixel
  integer planes with the triangles' tie rules. Attributes vary along the major axis only,
  perspective-correct, flat from the provoking vertex; their planes are float32 in
  ``linear_coef``'s order (an alpha landing on an 8-bit tie rounds as Mesa's does).
* A point (``try_setup_point``, legacy branch) is a square of ``size`` rounded to an
  integer (halves down, at least 1) placed from the center's 1/256 position: odd sizes
  around ``floor(x)``, even sizes from ``floor(x + 1/2) - size/2``. Its colors and depth
  are the vertex's.

Neither is cut to the viewport: a wide line or point drawn near the viewport's edge reaches
past it, clipped only by the framebuffer (the draw region without a scissor), as Mesa draws.
Both become (edges, bounds, planes, live) for the fragment stage (``glemu.fragment``), so
pixels see primitives in submission order whatever the number of bands.
"""

from __future__ import annotations

from typing import Any

import numba as nb
import numpy as np

from ..core.state import LINE_WIDTH_RANGE
from ..fragment.kernels import Fragments
from ..fragment.key import SHADE_FLAT, SHADE_INTERPOLATED
from ..jit.threads import run_parts
from .triangles import FIXED_ONE, WINV_W, WX, WY, WZ, SetUp, in_range

_HALF = np.float32(0.5)


@nb.njit(cache=True, inline="always")
def _iround(f: np.float32) -> int:
    # util_iround without x87: the half is added in float32, then the C cast truncates.
    if f >= np.float32(0.0):
        return int(np.float32(f + _HALF))
    return int(np.float32(f - _HALF))


@nb.njit(cache=True, inline="always")
def _snap(v: np.float32) -> int:
    return _iround(np.float32(FIXED_ONE) * v)


@nb.njit(cache=True, inline="always")
def _frac(v: np.float32) -> np.float32:
    return v - np.float32(np.floor(v))


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _setup_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    fixed_width: int,
    flat: bool,
    smooth_from: int,
    clip_rect: np.ndarray,
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
    start: int,
    stop: int,
) -> None:
    """Lines [start, stop), each (v1, v2, provoking): edges (m, 4, 3), bounds (m, 4),
    planes (m, 2 + k, 3) and live (m), as ``raster._setup`` makes them for triangles;
    ``flat`` makes the attributes before column ``smooth_from`` (the colors, not the
    texture and fog coordinates) the provoking vertex's."""
    k = attributes.shape[1]
    half = _HALF
    zero = np.float32(0.0)
    one = np.float32(1.0)
    half_width = fixed_width // 2
    for t in range(start, stop):
        live[t] = False
        i1, i2 = lines[t, 0], lines[t, 1]
        if not (in_range(window[i1]) and in_range(window[i2])):
            continue
        x1, y1 = np.float32(window[i1, WX]), np.float32(window[i1, WY])
        x2, y2 = np.float32(window[i2, WX]), np.float32(window[i2, WY])
        dx = x1 - x2
        dy = y1 - y2
        area = dx * dx + dy * dy
        if area == zero:
            continue
        # Offsets of the ends from their pixels' centers, in [-1/2, 1/2).
        x1diff = _frac(x1) - half
        y1diff = _frac(y1) - half
        x2diff = _frac(x2) - half
        y2diff = _frac(y2) - half
        x_off = y_off = x_off_end = y_off_end = zero
        if abs(dx) >= abs(dy):
            dydx = dy / dx
            if y2diff == -half and dy < zero:
                y2diff = half
            # Diamond exit: a pixel is the line's when the line leaves its diamond, so the
            # first pixel when the line starts inside or crosses out, the last when the line
            # crosses it and ends outside. (Mesa's sign(v) is v >= 0.)
            if abs(x1diff) + abs(y1diff) < half:
                draw_start = True
            elif (x1diff >= zero) == (-dx >= zero):
                draw_start = False
            elif (-y1diff >= zero) != (dy >= zero):
                draw_start = True
            else:
                crossing = _frac(y1) + x1diff * dydx
                draw_start = zero < crossing < one
            if abs(x2diff) + abs(y2diff) < half:
                draw_end = False
            elif (x2diff >= zero) != (-dx >= zero):
                draw_end = False
            elif (-y2diff >= zero) == (dy >= zero):
                draw_end = True
            else:
                crossing = _frac(y2) + x2diff * dydx
                draw_end = zero < crossing < one
            # The parallelogram runs from its right end (a) to its left end (b). Mesa guesses
            # from the end's offset whether the plain parallelogram covers the end's pixel
            # center; where the diamond test disagrees, the end moves to the far border.
            if dx < zero:
                ax, ay, bx, by = x2, y2, x1, y1
                if (x1diff <= zero) != draw_start:
                    x_off_end = -x1diff - half
                    y_off_end = x_off_end * dydx
                if (x2diff >= zero) != draw_end:
                    x_off = -x2diff - half
                    y_off = x_off * dydx
            else:
                ax, ay, bx, by = x1, y1, x2, y2
                if (x1diff > zero) != draw_start:
                    x_off = -x1diff + half
                    y_off = x_off * dydx
                if (x2diff <= zero) != draw_end:
                    x_off_end = -x2diff + half
                    y_off_end = x_off_end * dydx
            xa = _snap(ax + x_off - half)
            xb = _snap(bx + x_off_end - half)
            ya = _snap(ay + y_off - half)
            yb = _snap(by + y_off_end - half)
            xs = (xa, xb, xb, xa)
            ys = (ya - half_width, yb - half_width, yb + half_width, ya + half_width)
            # Attributes vary along x only (lp_setup_line's "wide-lines formula").
            grad_x = dx * (one + dydx * dydx)
            grad_y = zero
        else:
            dxdy = dx / dy
            if x2diff == -half and dx < zero:
                x2diff = half
            if abs(x1diff) + abs(y1diff) < half:
                draw_start = True
            elif (-y1diff >= zero) == (dy >= zero):
                draw_start = False
            elif (x1diff >= zero) != (-dx >= zero):
                draw_start = True
            else:
                crossing = _frac(x1) + y1diff * dxdy
                draw_start = zero < crossing < one
            if abs(x2diff) + abs(y2diff) < half:
                draw_end = False
            elif (-y2diff >= zero) != (dy >= zero):
                draw_end = False
            elif (x2diff >= zero) == (-dx >= zero):
                draw_end = True
            else:
                crossing = _frac(x2) + y2diff * dxdy
                draw_end = zero <= crossing < one  # Mesa's test is not symmetric here
            # From the top end (a) to the bottom end (b).
            if dy > zero:
                ax, ay, bx, by = x2, y2, x1, y1
                if (y1diff >= zero) != draw_start:
                    y_off_end = -y1diff + half
                    x_off_end = y_off_end * dxdy
                if (y2diff <= zero) != draw_end:
                    y_off = -y2diff + half
                    x_off = y_off * dxdy
            else:
                ax, ay, bx, by = x1, y1, x2, y2
                if (y1diff < zero) != draw_start:
                    y_off = -y1diff - half
                    x_off = y_off * dxdy
                if (y2diff >= zero) != draw_end:
                    y_off_end = -y2diff - half
                    x_off_end = y_off_end * dxdy
            xa = _snap(ax + x_off - half)
            xb = _snap(bx + x_off_end - half)
            ya = _snap(ay + y_off - half)
            yb = _snap(by + y_off_end - half)
            xs = (xa - half_width, xb - half_width, xb + half_width, xa + half_width)
            ys = (ya, yb, yb, ya)
            grad_x = zero
            grad_y = dy * (one + dxdy * dxdy)

        xmin = min(min(xs[0], xs[1]), min(xs[2], xs[3]))
        xmax = max(max(xs[0], xs[1]), max(xs[2], xs[3]))
        ymin = min(min(ys[0], ys[1]), min(ys[2], ys[3]))
        ymax = max(max(ys[0], ys[1]), max(ys[2], ys[3]))
        # Mesa's bounding box for the bottom-left fill convention, inclusive.
        bounds[t, 0] = max(clip_rect[0], (xmin + FIXED_ONE - 1) >> 8)
        bounds[t, 1] = max(clip_rect[1], (ymin + FIXED_ONE) >> 8)
        bounds[t, 2] = min(clip_rect[2], ((xmax + FIXED_ONE - 1) >> 8) - 1)
        bounds[t, 3] = min(clip_rect[3], ((ymax + FIXED_ONE) >> 8) - 1)
        if bounds[t, 0] > bounds[t, 2] or bounds[t, 1] > bounds[t, 3]:
            continue

        for e in range(4):
            n = (e + 1) & 3
            dcdx = ys[e] - ys[n]
            dcdy = xs[e] - xs[n]
            c = dcdx * xs[e] - dcdy * ys[e]
            # Ties: left edges, and bottom edges in GL's frame, are inside.
            if dcdx < 0 or (dcdx == 0 and dcdy < 0):
                c += 1
            # Inside where c + dcdy Y - dcdx X > 0 at pixel centers (X, Y) = 256 (x, y).
            edges[t, e, 0] = -dcdx * FIXED_ONE
            edges[t, e, 1] = dcdy * FIXED_ONE
            edges[t, e, 2] = c

        # Planes through the first vertex, relative to pixel (0, 0)'s center, in float32 in
        # llvmpipe's order (linear_coef, perspective_coef): a product rounded at each step,
        # no fused multiply-add. The ends' offsets above move the edges only.
        scale = one / area
        fx1 = x1 - half
        fy1 = y1 - half
        provoking = lines[t, 2]
        for p in range(2 + k):
            if p == 0:
                v1 = np.float32(window[i1, WINV_W])
                v2 = np.float32(window[i2, WINV_W])
            elif p == 1:
                v1 = np.float32(window[i1, WZ])
                v2 = np.float32(window[i2, WZ])
            elif flat and p - 2 < smooth_from:
                # constant_coef: the provoking vertex's value, whatever it is (inf too).
                planes[t, p, 0] = np.float32(attributes[provoking, p - 2])
                planes[t, p, 1] = zero
                planes[t, p, 2] = zero
                continue
            else:
                v1 = np.float32(attributes[i1, p - 2]) * np.float32(window[i1, WINV_W])
                v2 = np.float32(attributes[i2, p - 2]) * np.float32(window[i2, WINV_W])
            da = v1 - v2
            slope_x = da * grad_x * scale
            slope_y = da * grad_y * scale
            planes[t, p, 0] = v1 - (slope_x * fx1 + slope_y * fy1)
            planes[t, p, 1] = slope_x
            planes[t, p, 2] = slope_y
        live[t] = True


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _setup_points(
    window: np.ndarray,
    attributes: np.ndarray,
    points: np.ndarray,
    sizes: np.ndarray,
    clip_rect: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
    start: int,
    stop: int,
) -> None:
    """Points [start, stop), each a vertex index: its square (of the vertex's side in
    ``sizes``) as bounds (m, 4) and constant planes."""
    k = attributes.shape[1]
    for t in range(start, stop):
        live[t] = False
        i = points[t]
        size = sizes[i]
        if not in_range(window[i]):
            continue
        # The center at 1/256 pixel, without the half-pixel offset; y moves up by one unit
        # for the bottom-left fill convention ("adj" in try_setup_point).
        x0 = _snap(np.float32(window[i, WX]))
        y0 = _snap(np.float32(window[i, WY])) - 1
        if size & 1:
            left = (x0 >> 8) - (size - 1) // 2
            top = (y0 >> 8) - (size - 1) // 2
        else:
            left = ((x0 + FIXED_ONE // 2) >> 8) - size // 2
            top = ((y0 + FIXED_ONE // 2) >> 8) - size // 2
        bounds[t, 0] = max(clip_rect[0], left)
        bounds[t, 1] = max(clip_rect[1], top)
        bounds[t, 2] = min(clip_rect[2], left + size - 1)
        bounds[t, 3] = min(clip_rect[3], top + size - 1)
        if bounds[t, 0] > bounds[t, 2] or bounds[t, 1] > bounds[t, 3]:
            continue
        # 1/w is 1, so that the constant colors also come out of perspective-correct
        # interpolation (when points are drawn among lines and triangles).
        planes[t, 0, 0] = 1.0
        planes[t, 1, 0] = window[i, WZ]
        for c in range(k):
            planes[t, 2 + c, 0] = attributes[i, c]
        for p in range(2 + k):
            planes[t, p, 1] = 0.0
            planes[t, p, 2] = 0.0
        live[t] = True


def mesa_clamp(value: float, low: float, high: float) -> float:
    # Mesa's CLAMP macro: NaN fails "value > low" and becomes the lower bound.
    if value > low:
        return high if value > high else value
    return low


def line_fixed_width(width: float) -> int:
    """The width a line is drawn with, in 1/256 pixels: GL_LINE_WIDTH clamped to the
    range (state tracker), then rounded to a whole number of pixels (llvmpipe)."""
    width = mesa_clamp(width, *LINE_WIDTH_RANGE)
    return _iround(np.float32(width)) * FIXED_ONE


def clamped_point_size(size: float, low: float, high: float) -> float:
    """GL_POINT_SIZE as the state tracker gives it to llvmpipe: clamped to GL_POINT_SIZE_MIN
    and GL_POINT_SIZE_MAX (a NaN to the minimum)."""
    return mesa_clamp(size, low, high)


def point_pixel_sizes(sizes: np.ndarray) -> np.ndarray:
    """The side of each point's square in pixels, as lp_setup_point takes a size: rounded
    in 1/256 pixels to a whole pixel with halves going down, at least 1."""
    with np.errstate(invalid="ignore", over="ignore"):
        scaled = np.float32(FIXED_ONE) * np.minimum(np.asarray(sizes, np.float32), 2**20)
        snapped = np.trunc(scaled + np.float32(0.5)).astype(np.int64)  # util_iround, f >= 0
    fixed = (snapped + FIXED_ONE // 2 - 1) & ~(FIXED_ONE - 1)
    return np.maximum(FIXED_ONE, fixed) // FIXED_ONE


def setup_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    *,
    width: float,
    flat: bool,
    clip_rect: tuple[int, int, int, int],
    trailing: int = 0,
) -> SetUp:
    """Set up ``lines`` (m, 3: v1, v2, provoking).

    ``window`` (n, 4) holds x, y (down), z in [0, 1] and 1/w per vertex; ``attributes``
    (n, k) the RGBA colors (primary, then secondary), then ``trailing`` values never flat
    (the texture coordinates, the fog coordinate);
    ``width`` is GL_LINE_WIDTH as set; ``clip_rect`` the inclusive pixel columns and rows
    (x0, y0, x1, y1) that may be written.
    """
    m = len(lines)
    prims = SetUp.empty(m, 4, 2 + attributes.shape[1])
    if m == 0:
        return prims
    run_parts(
        _setup_lines,
        m,
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(lines, np.int64),
        line_fixed_width(width),
        flat,
        attributes.shape[1] - trailing,
        np.asarray(clip_rect, np.int64),
        prims.edges,
        prims.bounds,
        prims.planes,
        prims.live,
    )
    return prims


def setup_points(
    window: np.ndarray,
    attributes: np.ndarray,
    points: np.ndarray,
    *,
    sizes: np.ndarray,
    clip_rect: tuple[int, int, int, int],
    trailing: int = 0,
) -> SetUp:
    """Set up ``points`` (m vertex indices) as squares, with no edges and constant values
    (the trailing ones too: a point has one of each); ``sizes`` (n) each vertex's point size
    (``primitive.points_lines.point_sizes``), the other arguments are those of
    ``setup_lines``."""
    m = len(points)
    prims = SetUp.empty(m, 0, 2 + attributes.shape[1])
    if m == 0:
        return prims
    run_parts(
        _setup_points,
        m,
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(points, np.int64),
        point_pixel_sizes(sizes),
        np.asarray(clip_rect, np.int64),
        prims.bounds,
        prims.planes,
        prims.live,
    )
    return prims


def rasterize_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    fragments: Fragments,
    *,
    flat: bool,
    colors: int = 1,
    **setup: Any,
) -> None:
    """Set up and draw ``lines`` (see ``setup_lines``)."""
    if len(lines) == 0:
        return
    prims = setup_lines(window, attributes, lines, flat=flat, **setup)
    shading = SHADE_FLAT if flat else SHADE_INTERPOLATED
    fragments.run(prims, shading=shading, colors=colors)


def rasterize_points(
    window: np.ndarray,
    attributes: np.ndarray,
    points: np.ndarray,
    fragments: Fragments,
    *,
    colors: int = 1,
    **setup: Any,
) -> None:
    """Set up and draw ``points`` (see ``setup_points``): their values are constant."""
    if len(points) == 0:
        return
    prims = setup_points(window, attributes, points, **setup)
    fragments.run(prims, shading=SHADE_FLAT, colors=colors)


@nb.njit(cache=True)
def _stipple_segments(
    window: np.ndarray,
    lines: np.ndarray,
    reset: np.ndarray,
    factor: int,
    pattern: int,
    smooth: bool,
    out: np.ndarray,
) -> int:
    """draw_pipe_stipple.c's stipple_line over the lines in order: the runs of set pattern
    bits as (line, t0, t1) rows of ``out`` (written while there is room); returns the number
    of runs. One pattern bit covers ``factor`` pixels along the major axis (a ``smooth``
    line's: along the line itself); the counter starts again at lines marked in ``reset``
    and continues over the others."""
    count = 0
    counter = 0
    for s in range(lines.shape[0]):
        if reset[s]:
            counter = 0
        i0, i1 = lines[s, 0], lines[s, 1]
        dx = abs(np.float32(window[i0, WX]) - np.float32(window[i1, WX]))
        dy = abs(np.float32(window[i0, WY]) - np.float32(window[i1, WY]))
        length = np.float32(np.sqrt(dx * dx + dy * dy)) if smooth else max(dx, dy)
        steps = int(np.ceil(length)) if np.isfinite(length) else 0
        on = False
        start = np.float32(0.0)
        for i in range(steps):
            bit = ((counter // factor) & 15) if counter >= 0 else 0
            result = (pattern >> bit) & 1 == 1
            if result != on:
                if on:
                    if count < out.shape[0]:
                        out[count, 0] = s
                        out[count, 1] = start / length
                        out[count, 2] = np.float32(i) / length
                    count += 1
                else:
                    start = np.float32(i)
                on = result
            counter += 1
        if on and start < length:
            if count < out.shape[0]:
                out[count, 0] = s
                out[count, 1] = start / length
                out[count, 2] = 1.0
            count += 1
    return count


def stipple_lines(
    window: np.ndarray,
    attributes: np.ndarray,
    lines: np.ndarray,
    reset: np.ndarray,
    factor: int,
    pattern: int,
    smooth: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The line stipple: each line (v1, v2, provoking) of ``window`` (after the window
    transform) becomes its dashes, measured along the line when it is ``smooth``. Ends
    that move are interpolated linearly in window space, every value alike, in float32
    (draw's screen_interp); returns (window, attributes, dashes, the line of each dash)
    with the new ends appended."""
    runs = np.zeros((max(16, 2 * len(lines)), 3), np.float32)
    count = _stipple_segments(window, lines, reset, factor, pattern, smooth, runs)
    if count > len(runs):
        runs = np.zeros((count, 3), np.float32)
        _stipple_segments(window, lines, reset, factor, pattern, smooth, runs)
    runs = runs[:count]
    segment = lines[runs[:, 0].astype(np.int64)]
    values = np.concatenate([window, attributes], axis=1).astype(np.float32)
    first, second = values[segment[:, 0]], values[segment[:, 1]]
    ends = []
    for column in (1, 2):
        t = runs[:, column : column + 1]
        with np.errstate(invalid="ignore", over="ignore"):
            ends.append(first + t * (second - first))
    n = len(window)
    k = len(runs)
    values = np.concatenate([values, ends[0], ends[1]]).astype(np.float64)
    # Ends at t = 0 and t = 1 stay the original vertices, as emit_segment keeps them.
    start = np.where(runs[:, 1] > 0.0, n + np.arange(k), segment[:, 0])
    end = np.where(runs[:, 2] < 1.0, n + k + np.arange(k), segment[:, 1])
    dashes = np.stack([start, end, segment[:, 2]], axis=1).astype(np.int64)
    return values[:, :4], values[:, 4:], dashes, runs[:, 0].astype(np.int64)

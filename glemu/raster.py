"""Stage 6 and 7, triangles: llvmpipe's scan conversion, then the per-fragment operations.

Coordinates here are window coordinates with y pointing down (row 0 at the top), the frame
llvmpipe rasterizes a window-system buffer in; ``pipeline`` flips y before calling in.

* Vertices snap to 1/256 pixel: ``X = rint(256 (x - 0.5))`` in float32 as llvmpipe does, so
  pixel centers land on integers.
* Edge functions are exact 64-bit integers. A pixel center exactly on an edge belongs to the
  triangle when the edge is a left edge, or a horizontal edge at the triangle's bottom
  (GL's lower-left origin: llvmpipe's ``bottom_edge_rule``).
* Zero snapped area draws nothing; the sign of the snapped area is the facing.
* Attributes are planes through the unsnapped float positions, perspective-correct (a/w and
  1/w interpolated) unless flat; depth is linear in window space, clamped to [0, 1] and
  stored as 24-bit integers.

The work is split in two kernels: ``_setup`` (per triangle, in parallel) and ``_rasterize``
(per band of rows, in parallel, every band visiting the triangles in order), so each pixel
sees the triangles in submission order whatever the number of threads.
"""

from __future__ import annotations

import numba as nb
import numpy as np

FIXED_ONE = 256  # 1/256 pixel subpixel precision (8 bits)
DEPTH_MAX = float((1 << 24) - 1)

# Face culling, as _setup takes it.
CULL_NONE, CULL_FRONT, CULL_BACK, CULL_ALL = 0, 1, 2, 3

# Depth functions, in the order of GL_NEVER .. GL_ALWAYS (0x0200 + i).
DEPTH_NEVER, DEPTH_LESS, DEPTH_EQUAL, DEPTH_LEQUAL = 0, 1, 2, 3
DEPTH_GREATER, DEPTH_NOTEQUAL, DEPTH_GEQUAL, DEPTH_ALWAYS = 4, 5, 6, 7

# Columns of the per-vertex window array.
WX, WY, WZ, WINV_W = 0, 1, 2, 3


@nb.njit(cache=True, inline="always")
def _snap(v: float) -> int:
    # float32 arithmetic, then round half to even (lrintf), as llvmpipe snaps.
    return int(np.rint(np.float32(np.float32(v) - np.float32(0.5)) * np.float32(FIXED_ONE)))


@nb.njit(cache=True, inline="always")
def _in_range(vertex: np.ndarray) -> bool:
    # Far beyond any viewport (|x|, |y| < 2^16 after clipping), small enough for int64 edges.
    limit = 1 << 20
    return (
        abs(vertex[WX]) < limit
        and abs(vertex[WY]) < limit
        and np.isfinite(vertex[WZ])
        and np.isfinite(vertex[WINV_W])
    )


@nb.njit(cache=True, inline="always")
def _depth_passes(func: int, z: int, stored: int) -> bool:
    if func == DEPTH_LESS:
        return z < stored
    if func == DEPTH_LEQUAL:
        return z <= stored
    if func == DEPTH_GREATER:
        return z > stored
    if func == DEPTH_GEQUAL:
        return z >= stored
    if func == DEPTH_EQUAL:
        return z == stored
    if func == DEPTH_NOTEQUAL:
        return z != stored
    return func == DEPTH_ALWAYS


@nb.njit(cache=True, parallel=True)
def _setup(
    window: np.ndarray,
    attributes: np.ndarray,
    triangles: np.ndarray,
    cull: int,
    front_is_clockwise: bool,
    flat: bool,
    clip_rect: np.ndarray,
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
) -> None:
    """Per triangle: edges (m, 3, 3) int64 rows (A, B, C) with a pixel inside where
    A X + B Y + C > 0 at its center; bounds (m, 4) pixel rows/columns; planes (m, 2 + k, 3)
    for 1/w, z and each attribute (times 1/w unless flat); live (m) whether to draw."""
    m = triangles.shape[0]
    k = attributes.shape[1]
    for t in nb.prange(m):
        live[t] = False
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        if not (_in_range(window[i0]) and _in_range(window[i1]) and _in_range(window[i2])):
            continue  # only a vertex at w = 0 gets here; it has no window position
        x0, y0 = _snap(window[i0, WX]), _snap(window[i0, WY])
        x1, y1 = _snap(window[i1, WX]), _snap(window[i1, WY])
        x2, y2 = _snap(window[i2, WX]), _snap(window[i2, WY])
        # Twice the signed area in the y-down frame; negative means counter-clockwise as
        # GL sees the window (y up).
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if area == 0:
            continue
        clockwise = area > 0
        front = clockwise == front_is_clockwise
        if cull == CULL_ALL or (cull == CULL_FRONT and front) or (cull == CULL_BACK and not front):
            continue
        if area < 0:  # orient every triangle the same way: interior on the positive side
            i1, i2 = i2, i1
            x1, y1, x2, y2 = x2, y2, x1, y1
        xs = (x0, x1, x2)
        ys = (y0, y1, y2)
        for e in range(3):
            xa, ya = xs[e], ys[e]
            xb, yb = xs[(e + 1) % 3], ys[(e + 1) % 3]
            a = ya - yb
            b = xb - xa
            c = -(a * xa + b * ya)
            # Ties: a left edge (a > 0 here) or a horizontal bottom edge is inside.
            if a > 0 or (a == 0 and b < 0):
                c += 1
            edges[t, e, 0] = a * FIXED_ONE
            edges[t, e, 1] = b * FIXED_ONE
            edges[t, e, 2] = c
        xmin = min(x0, min(x1, x2))
        xmax = max(x0, max(x1, x2))
        ymin = min(y0, min(y1, y2))
        ymax = max(y0, max(y1, y2))
        # Pixel centers are at integer multiples of FIXED_ONE.
        bounds[t, 0] = max(clip_rect[0], -((-xmin) // FIXED_ONE))
        bounds[t, 1] = max(clip_rect[1], -((-ymin) // FIXED_ONE))
        bounds[t, 2] = min(clip_rect[2], xmax // FIXED_ONE)
        bounds[t, 3] = min(clip_rect[3], ymax // FIXED_ONE)
        if bounds[t, 0] > bounds[t, 2] or bounds[t, 1] > bounds[t, 3]:
            continue

        # Planes through the float positions, relative to pixel (0, 0)'s center.
        fx0 = window[i0, WX] - 0.5
        fy0 = window[i0, WY] - 0.5
        ex1 = window[i1, WX] - window[i0, WX]
        ey1 = window[i1, WY] - window[i0, WY]
        ex2 = window[i2, WX] - window[i0, WX]
        ey2 = window[i2, WY] - window[i0, WY]
        det = ex1 * ey2 - ex2 * ey1
        if det == 0.0 or not np.isfinite(det):
            continue
        inv_det = 1.0 / det
        for p in range(2 + k):
            provoking = triangles[t, 3]
            if p == 0:
                v0, v1, v2 = window[i0, WINV_W], window[i1, WINV_W], window[i2, WINV_W]
            elif p == 1:
                v0, v1, v2 = window[i0, WZ], window[i1, WZ], window[i2, WZ]
            elif flat:
                v0 = v1 = v2 = attributes[provoking, p - 2]
            else:
                v0 = attributes[i0, p - 2] * window[i0, WINV_W]
                v1 = attributes[i1, p - 2] * window[i1, WINV_W]
                v2 = attributes[i2, p - 2] * window[i2, WINV_W]
            d1 = v1 - v0
            d2 = v2 - v0
            dx = (d1 * ey2 - d2 * ey1) * inv_det
            dy = (d2 * ex1 - d1 * ex2) * inv_det
            planes[t, p, 0] = v0 - dx * fx0 - dy * fy0
            planes[t, p, 1] = dx
            planes[t, p, 2] = dy
        live[t] = True


@nb.njit(cache=True, inline="always")
def _unorm8(c: float) -> np.uint8:
    if not c > 0.0:
        return np.uint8(0)
    if c >= 1.0:
        return np.uint8(255)
    return np.uint8(np.rint(c * 255.0))


@nb.njit(cache=True, parallel=True)
def _rasterize(
    edges: np.ndarray,
    bounds: np.ndarray,
    planes: np.ndarray,
    live: np.ndarray,
    flat: bool,
    depth_test: bool,
    depth_func: int,
    depth_write: bool,
    color_mask: np.ndarray,
    color: np.ndarray,
    depth: np.ndarray,
    bands: int,
) -> None:
    height = color.shape[0]
    m = edges.shape[0]
    rows_per_band = (height + bands - 1) // bands
    for band in nb.prange(bands):
        band_top = band * rows_per_band
        band_bottom = min(height, band_top + rows_per_band) - 1
        rgba = np.empty(4)
        for t in range(m):
            if not live[t]:
                continue
            y_start = max(bounds[t, 1], band_top)
            y_end = min(bounds[t, 3], band_bottom)
            for y in range(y_start, y_end + 1):
                x_first = bounds[t, 0]
                x_last = bounds[t, 2]
                for e in range(3):
                    a = edges[t, e, 0]
                    rhs = -(edges[t, e, 1] * y + edges[t, e, 2])  # inside where a x > rhs
                    if a > 0:
                        x_first = max(x_first, rhs // a + 1)
                    elif a < 0:
                        x_last = min(x_last, -(rhs // -a) - 1)
                    elif rhs >= 0:
                        x_last = x_first - 1
                for x in range(x_first, x_last + 1):
                    z = planes[t, 1, 0] + planes[t, 1, 1] * x + planes[t, 1, 2] * y
                    z = min(max(z, 0.0), 1.0)
                    z24 = np.uint32(np.rint(z * DEPTH_MAX))
                    if depth_test:
                        if not _depth_passes(depth_func, z24, depth[y, x]):
                            continue
                        if depth_write:
                            depth[y, x] = z24
                    if flat:
                        for c in range(4):
                            rgba[c] = planes[t, 2 + c, 0]
                    else:
                        inv_w = planes[t, 0, 0] + planes[t, 0, 1] * x + planes[t, 0, 2] * y
                        for c in range(4):
                            p = 2 + c
                            value = planes[t, p, 0] + planes[t, p, 1] * x + planes[t, p, 2] * y
                            rgba[c] = value / inv_w
                    for c in range(4):
                        if color_mask[c]:
                            color[y, x, c] = _unorm8(rgba[c])


def rasterize_triangles(
    window: np.ndarray,
    attributes: np.ndarray,
    triangles: np.ndarray,
    *,
    cull: int,
    front_is_clockwise: bool,
    flat: bool,
    clip_rect: tuple[int, int, int, int],
    depth_test: bool,
    depth_func: int,
    depth_write: bool,
    color_mask: tuple,
    color: np.ndarray,
    depth: np.ndarray,
    threads: int | None = None,
) -> None:
    """Draw ``triangles`` (m, 4: v0, v1, v2, provoking) into ``color`` and ``depth``.

    ``window`` (n, 4) holds x, y (down), z in [0, 1] and 1/w per vertex; ``attributes``
    (n, 4) the RGBA colors; ``clip_rect`` the inclusive pixel columns and rows (x0, y0, x1, y1)
    that may be written.
    """
    m = len(triangles)
    if m == 0:
        return
    k = attributes.shape[1]
    edges = np.empty((m, 3, 3), np.int64)
    bounds = np.empty((m, 4), np.int64)
    planes = np.empty((m, 2 + k, 3), np.float64)
    live = np.empty(m, np.bool_)
    _setup(
        np.ascontiguousarray(window, np.float64),
        np.ascontiguousarray(attributes, np.float64),
        np.ascontiguousarray(triangles, np.int64),
        cull,
        front_is_clockwise,
        flat,
        np.asarray(clip_rect, np.int64),
        edges,
        bounds,
        planes,
        live,
    )
    bands = threads or nb.get_num_threads()
    _rasterize(
        edges,
        bounds,
        planes,
        live,
        flat,
        depth_test,
        depth_func,
        depth_write,
        np.asarray(color_mask, np.bool_),
        color,
        depth,
        max(1, bands),
    )

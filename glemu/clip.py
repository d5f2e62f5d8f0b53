"""Stage 5b, clipping: triangles against the six frustum planes, in clip space.

The planes and the interpolation follow gallium's draw module (``draw_pipe_clip.c``): a new
vertex is always interpolated from the vertex outside the plane towards the one inside, so
an edge shared by two triangles is cut at the same point for both. A clipped triangle
becomes a fan, and every piece keeps the original provoking vertex for flat shading.
Triangles with a non-finite coordinate are dropped.
"""

from __future__ import annotations

import numba as nb
import numpy as np

# (a, b, c, d): inside where a x + b y + c z + d w >= 0. Mesa's order: right, left, top,
# bottom, near, far.
FRUSTUM_PLANES = np.array(
    [
        [-1.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 1.0],
        [0.0, -1.0, 0.0, 1.0],
        [0.0, 1.0, 0.0, 1.0],
        [0.0, 0.0, 1.0, 1.0],
        [0.0, 0.0, -1.0, 1.0],
    ]
)

_NONFINITE = 1 << 30
_MAX_POLYGON = 3 + 2 * 8  # room for every plane, with margin, in a clipped polygon


@nb.njit(cache=True)
def _outcodes(vertices: np.ndarray, planes: np.ndarray) -> np.ndarray:
    n = vertices.shape[0]
    codes = np.zeros(n, np.int64)
    for v in range(n):
        code = 0
        for k in range(4):
            if not np.isfinite(vertices[v, k]):
                code = _NONFINITE
        if code == 0:
            for p in range(planes.shape[0]):
                d = (
                    planes[p, 0] * vertices[v, 0]
                    + planes[p, 1] * vertices[v, 1]
                    + planes[p, 2] * vertices[v, 2]
                    + planes[p, 3] * vertices[v, 3]
                )
                if d < 0.0:
                    code |= 1 << p
        codes[v] = code
    return codes


@nb.njit(cache=True)
def _clip_kernel(
    vertices: np.ndarray, triangles: np.ndarray, planes: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """vertices (n, 4 + k): clip position then attributes; triangles (m, 4)."""
    n, width = vertices.shape
    m = triangles.shape[0]
    codes = _outcodes(vertices, planes)

    kept = 0
    to_clip = 0
    for t in range(m):
        a, b, c = codes[triangles[t, 0]], codes[triangles[t, 1]], codes[triangles[t, 2]]
        if (a | b | c) & _NONFINITE or (a & b & c) != 0:
            continue
        if (a | b | c) == 0:
            kept += 1
        else:
            to_clip += 1

    out_vertices = np.empty((n + to_clip * 2 * planes.shape[0], width))
    out_vertices[:n] = vertices
    out_triangles = np.empty((kept + to_clip * (_MAX_POLYGON - 2), 4), np.int64)
    nv = n
    nt = 0
    polygon = np.empty(_MAX_POLYGON, np.int64)
    clipped = np.empty(_MAX_POLYGON, np.int64)
    for t in range(m):
        a, b, c = codes[triangles[t, 0]], codes[triangles[t, 1]], codes[triangles[t, 2]]
        if (a | b | c) & _NONFINITE or (a & b & c) != 0:
            continue
        if (a | b | c) == 0:
            out_triangles[nt] = triangles[t]
            nt += 1
            continue
        count = 3
        for i in range(3):
            polygon[i] = triangles[t, i]
        for p in range(planes.shape[0]):
            if not ((a | b | c) >> p) & 1:
                continue
            new_count = 0
            for i in range(count):
                current = polygon[i]
                previous = polygon[i - 1] if i > 0 else polygon[count - 1]
                d_cur = 0.0
                d_prev = 0.0
                for k in range(4):
                    d_cur += planes[p, k] * out_vertices[current, k]
                    d_prev += planes[p, k] * out_vertices[previous, k]
                if d_prev >= 0.0:
                    clipped[new_count] = previous
                    new_count += 1
                if (d_cur < 0.0) != (d_prev < 0.0):
                    # Interpolate from the outside vertex towards the inside one.
                    if d_cur < 0.0:
                        outside, inside, d_out, d_in = current, previous, d_cur, d_prev
                    else:
                        outside, inside, d_out, d_in = previous, current, d_prev, d_cur
                    s = d_out / (d_out - d_in)
                    for k in range(width):
                        out_vertices[nv, k] = out_vertices[outside, k] + s * (
                            out_vertices[inside, k] - out_vertices[outside, k]
                        )
                    clipped[new_count] = nv
                    new_count += 1
                    nv += 1
            count = new_count
            for i in range(count):
                polygon[i] = clipped[i]
            if count < 3:
                break
        for i in range(2, count):
            out_triangles[nt, 0] = polygon[0]
            out_triangles[nt, 1] = polygon[i - 1]
            out_triangles[nt, 2] = polygon[i]
            out_triangles[nt, 3] = triangles[t, 3]
            nt += 1
    return out_vertices[:nv], out_triangles[:nt]


def clip_triangles(vertices: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Clip ``triangles`` (rows v0, v1, v2, provoking) over ``vertices`` (clip xyzw, then
    attributes); returns the vertices, with the new ones appended, and the triangles left."""
    return _clip_kernel(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(triangles, dtype=np.int64),
        FRUSTUM_PLANES,
    )

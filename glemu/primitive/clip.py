"""Stage 5b, clipping: triangles, lines and points against the six frustum planes and the
enabled user planes (after them, as gallium numbers them), in clip space.

The planes follow gallium's draw module (``draw_pipe_clip.c``); where a triangle's edge
crosses a plane the new vertex is computed from the edge's two vertices and the plane alone
(``_cut_edge``), so an edge shared by two triangles is cut at the same point for both. A
clipped triangle becomes a fan, and every piece keeps the original provoking vertex for
flat shading.
A line is cut once at each end, at the largest parameter any plane asks for there
(``do_clip_line``); a point is kept only when its position is inside every plane
(``clip_point``), whatever its size. Primitives with a non-finite coordinate are dropped.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..vertex import matrices as M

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

_FRUSTUM = len(FRUSTUM_PLANES)
_NONFINITE = 1 << 30
_MAX_POLYGON = 3 + 6 + 8  # a clipped triangle gains at most one vertex per plane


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
                if not d >= 0.0:  # a NaN distance (a NaN user plane) is outside, as in Mesa
                    code |= 1 << p
        codes[v] = code
    return codes


@nb.njit(cache=True, inline="always")
def _cut_edge(
    vertices: np.ndarray,
    new: int,
    inside: int,
    outside: int,
    d_in: float,
    d_out: float,
    plane: np.ndarray,
    exact: bool,
) -> None:
    """The point where the edge crosses ``plane``, into row ``new``. It is interpolated
    from the inside vertex (Mesa goes from the outside one): with a vertex at 1e30 the
    difference is what keeps the point on the edge instead of cancelling to zero. With
    ``exact`` (a frustum plane) the coordinate the plane bounds is then set exactly on it
    (x = w for the right plane...). Every triangle sharing the edge computes the same
    point."""
    s = d_in / (d_in - d_out)
    for k in range(vertices.shape[1]):
        vertices[new, k] = vertices[inside, k] + s * (vertices[outside, k] - vertices[inside, k])
    if exact:
        for axis in range(3):
            if plane[axis] != 0.0:
                vertices[new, axis] = -vertices[new, 3] * plane[3] / plane[axis]


# Triangle flags, as draw_decompose passes them: the edge from vertex k to vertex k + 1 is a
# boundary edge (EDGE_k, together with the starting vertex's edge flag), and the line
# stipple restarts at this triangle.
EDGE_0, EDGE_1, EDGE_2, RESET_STIPPLE = 1, 2, 4, 8
EDGES = EDGE_0 | EDGE_1 | EDGE_2


@nb.njit(cache=True, inline="always")
def _distance32(plane: np.ndarray, vertices: np.ndarray, v: int) -> float:
    """draw_pipe_clip's dot4 of a plane and a clip position: float32, summed left to right."""
    f32 = np.float32
    d = f32(f32(plane[0]) * f32(vertices[v, 0]))
    for k in range(1, 4):
        d = f32(d + f32(f32(plane[k]) * f32(vertices[v, k])))
    return d


@nb.njit(cache=True, inline="always")
def _distance(plane: np.ndarray, vertices: np.ndarray, v: int, float32: bool) -> float:
    """The signed distance of vertex ``v`` to ``plane``: draw_pipe_clip's with ``float32``,
    else in double."""
    if float32:
        return _distance32(plane, vertices, v)
    d = 0.0
    for k in range(4):
        d += plane[k] * vertices[v, k]
    return d


@nb.njit(cache=True, inline="always")
def _interpolate32(vertices: np.ndarray, new: int, base: int, other: int, t: float) -> None:
    """draw_pipe_clip's interp: every value from ``base`` toward ``other`` by ``t``, in
    float32."""
    f32 = np.float32
    for k in range(vertices.shape[1]):
        difference = f32(f32(vertices[other, k]) - f32(vertices[base, k]))
        vertices[new, k] = f32(f32(vertices[base, k]) + f32(f32(t) * difference))


@nb.njit(cache=True, inline="always")
def _with_room(vertices: np.ndarray, extra: int) -> np.ndarray:
    """A copy of ``vertices`` with ``extra`` rows after them for the clipped ones. Copied in
    loops: an array-to-array assignment compiles numpy's shape-mismatch error with its
    message formatting (seconds of a cold start)."""
    n, width = vertices.shape
    out = np.empty((n + extra, width))
    for v in range(n):
        for k in range(width):
            out[v, k] = vertices[v, k]
    return out


@nb.njit(cache=True)
def _clip_kernel(
    vertices: np.ndarray,
    triangles: np.ndarray,
    flags: np.ndarray,
    planes: np.ndarray,
    mesa_order: bool,
    float32: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """vertices (n, 4 + k): clip position then attributes; triangles (m, 4); flags (m) the
    EDGE_* bits already masked by the vertices' edge flags, and RESET_STIPPLE. Planes past
    the six of FRUSTUM_PLANES are user planes. With ``float32`` the new vertices are
    draw_pipe_clip's, float for float (see ``clip_triangles``).

    A clipped triangle becomes a fan over its polygon. With ``mesa_order`` the polygon and
    the fan follow draw_pipe_clip.c (polygon from the first vertex, triangles (p[i-1], p[i],
    p[0])), which decides the order and direction of unfilled polygons' edges; edges along
    a frustum plane are not boundary edges, edges along a user plane are (as NVIDIA draws
    them, and Mesa after it)."""
    n = vertices.shape[0]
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

    out_vertices = _with_room(vertices, to_clip * 2 * planes.shape[0])
    capacity = kept + to_clip * (_MAX_POLYGON - 2)
    out_triangles = np.empty((capacity, 4), np.int64)
    out_flags = np.empty(capacity, np.int64)
    nv = n
    nt = 0
    polygon = np.empty(_MAX_POLYGON, np.int64)
    clipped = np.empty(_MAX_POLYGON, np.int64)
    edges = np.empty(_MAX_POLYGON, np.bool_)  # edges[i]: the edge from polygon[i] is drawn
    clipped_edges = np.empty(_MAX_POLYGON, np.bool_)
    shift = 1 if mesa_order else 0
    for t in range(m):
        a, b, c = codes[triangles[t, 0]], codes[triangles[t, 1]], codes[triangles[t, 2]]
        if (a | b | c) & _NONFINITE or (a & b & c) != 0:
            continue
        if (a | b | c) == 0:
            for k in range(4):
                out_triangles[nt, k] = triangles[t, k]
            out_flags[nt] = flags[t]
            nt += 1
            continue
        count = 3
        for i in range(3):
            polygon[i] = triangles[t, i]
            edges[i] = ((flags[t] >> i) & 1) != 0
        for p in range(planes.shape[0]):
            if not ((a | b | c) >> p) & 1:
                continue
            user = p >= _FRUSTUM
            new_count = 0
            for i in range(count):
                # Each edge (previous -> current) once; Mesa's order starts at vertex 0.
                j = (i - 1 + shift) % count
                previous = polygon[j]
                current = polygon[(i + shift) % count]
                d_cur = _distance(planes[p], out_vertices, current, float32)
                d_prev = _distance(planes[p], out_vertices, previous, float32)
                if d_prev >= 0.0:
                    clipped[new_count] = previous
                    clipped_edges[new_count] = edges[j]
                    new_count += 1
                if (d_cur < 0.0) != (d_prev < 0.0):
                    if d_cur < 0.0:
                        outside, inside, d_out, d_in = current, previous, d_cur, d_prev
                        # Leaving: the new edge runs along the plane.
                        clipped_edges[new_count] = user
                    else:
                        outside, inside, d_out, d_in = previous, current, d_prev, d_cur
                        clipped_edges[new_count] = edges[j]  # entering: on the old edge
                    if float32:
                        # From the vertex nearer the plane (the inside one on a tie), by
                        # its distance over the difference, as draw_pipe_clip does.
                        near, far, d_near, d_far = inside, outside, d_in, d_out
                        if -d_out < d_in:
                            near, far, d_near, d_far = outside, inside, d_out, d_in
                        fraction = np.float32(d_near / np.float32(d_near - d_far))
                        _interpolate32(out_vertices, nv, near, far, fraction)
                    else:
                        _cut_edge(
                            out_vertices, nv, inside, outside, d_in, d_out, planes[p], not user
                        )
                    clipped[new_count] = nv
                    new_count += 1
                    nv += 1
            count = new_count
            for i in range(count):
                polygon[i] = clipped[i]
                edges[i] = clipped_edges[i]
            if count < 3:
                break
        for i in range(2, count):
            last = i == count - 1
            if mesa_order:
                out_triangles[nt, 0] = polygon[i - 1]
                out_triangles[nt, 1] = polygon[i]
                out_triangles[nt, 2] = polygon[0]
                bits = (EDGE_0 if edges[i - 1] else 0) | (EDGE_1 if last and edges[i] else 0)
                bits |= EDGE_2 if i == 2 and edges[0] else 0
            else:
                out_triangles[nt, 0] = polygon[0]
                out_triangles[nt, 1] = polygon[i - 1]
                out_triangles[nt, 2] = polygon[i]
                bits = (EDGE_0 if i == 2 and edges[0] else 0) | (EDGE_1 if edges[i - 1] else 0)
                bits |= EDGE_2 if last and edges[i] else 0
            out_flags[nt] = bits | (RESET_STIPPLE if i == 2 else 0)
            out_triangles[nt, 3] = triangles[t, 3]
            nt += 1
    return out_vertices[:nv], out_triangles[:nt], out_flags[:nt]


def planes_with(user_planes: np.ndarray | None) -> np.ndarray:
    """The frustum's planes followed by the enabled user planes (clip space, (k, 4))."""
    if user_planes is None or len(user_planes) == 0:
        return FRUSTUM_PLANES
    return np.ascontiguousarray(np.concatenate([FRUSTUM_PLANES, user_planes]), np.float64)


def outside(clip: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """(n,) whether each clip position is outside some plane (or not finite)."""
    return _outcodes(np.ascontiguousarray(clip[:, :4], np.float64), planes) != 0


def clip_triangles(
    vertices: np.ndarray,
    triangles: np.ndarray,
    planes: np.ndarray = FRUSTUM_PLANES,
    flags: np.ndarray | None = None,
    mesa_order: bool = False,
    float32: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Clip ``triangles`` (rows v0, v1, v2, provoking) over ``vertices`` (clip xyzw, then
    attributes) against ``planes`` (see ``planes_with``); returns the vertices, with the
    new ones appended, the triangles left and their flags (EDGE_*, RESET_STIPPLE; all
    edges when ``flags`` is None). ``float32`` makes the new vertices as gallium draw's
    clipper does, float32 throughout (distances, fraction, interpolation from the vertex
    nearer the plane, nothing put on the plane): exact for what selection and feedback
    report, where glemu's own (double precision, from the inside vertex, on the plane) keeps
    huge coordinates' pieces in shape for drawing."""
    if flags is None:
        flags = np.full(len(triangles), EDGES | RESET_STIPPLE, np.int64)
    return _clip_kernel(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(triangles, dtype=np.int64),
        np.ascontiguousarray(flags, dtype=np.int64),
        planes,
        mesa_order,
        float32,
    )


@nb.njit(cache=True)
def _clip_lines_kernel(
    vertices: np.ndarray, lines: np.ndarray, planes: np.ndarray, float32: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """vertices (n, 4 + k): clip position then attributes; lines (m, 3); ``float32``: as
    draw_pipe_clip computes, float32 throughout."""
    n, width = vertices.shape
    m = lines.shape[0]
    codes = _outcodes(vertices, planes)
    out_vertices = _with_room(vertices, 2 * m)
    out_lines = np.empty((m, 3), np.int64)
    kept = np.empty(m, np.int64)
    nv = n
    nl = 0
    for s in range(m):
        i0, i1 = lines[s, 0], lines[s, 1]
        a, b = codes[i0], codes[i1]
        if (a | b) & _NONFINITE or (a & b) != 0:
            continue
        if (a | b) == 0:
            for k in range(3):
                out_lines[nl, k] = lines[s, k]
            kept[nl] = s
            nl += 1
            continue
        # Each end moves in by the largest fraction of the segment that any plane it is
        # outside of cuts off, both measured on the original segment.
        t0 = 0.0
        t1 = 0.0
        finite = True
        for p in range(planes.shape[0]):
            if not ((a | b) >> p) & 1:
                continue
            d0 = _distance(planes[p], vertices, i0, float32)
            d1 = _distance(planes[p], vertices, i1, float32)
            if not (np.isfinite(d0) and np.isfinite(d1)):
                finite = False
                break
            if d1 < 0.0:
                t = d1 / (d1 - d0)
                t1 = max(t1, np.float32(t) if float32 else t)
            if d0 < 0.0:
                t = d0 / (d0 - d1)
                t0 = max(t0, np.float32(t) if float32 else t)
            total = t0 + t1
            if (np.float32(total) if float32 else total) >= 1.0:
                break
        total = t0 + t1
        if not finite or (np.float32(total) if float32 else total) >= 1.0:
            continue
        ends = [i0, i1]
        for e in range(2):
            if (a, b)[e] == 0:
                continue
            outside, inside = (i0, i1) if e == 0 else (i1, i0)
            t = t0 if e == 0 else t1
            if float32:
                _interpolate32(out_vertices, nv, outside, inside, t)
            else:
                for k in range(width):
                    out_vertices[nv, k] = vertices[outside, k] + t * (
                        vertices[inside, k] - vertices[outside, k]
                    )
            ends[e] = nv
            nv += 1
        out_lines[nl, 0] = ends[0]
        out_lines[nl, 1] = ends[1]
        out_lines[nl, 2] = lines[s, 2]  # flat shading keeps the original provoking vertex
        kept[nl] = s
        nl += 1
    return out_vertices[:nv], out_lines[:nl], kept[:nl]


def clip_lines(
    vertices: np.ndarray,
    lines: np.ndarray,
    planes: np.ndarray = FRUSTUM_PLANES,
    float32: bool = False,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Clip ``lines`` (rows v0, v1, provoking) over ``vertices`` (clip xyzw, then
    attributes) against ``planes``; returns the vertices, with the new ends appended, the
    lines left and the index in ``lines`` of each."""
    return _clip_lines_kernel(
        np.ascontiguousarray(vertices, dtype=np.float64),
        np.ascontiguousarray(lines, dtype=np.int64),
        planes,
        float32,
    )


def clip_points(
    vertices: np.ndarray, points: np.ndarray, planes: np.ndarray = FRUSTUM_PLANES
) -> np.ndarray:
    """The ``points`` (vertex indices) whose clip position is finite and inside all
    ``planes``; a wide point whose center is outside is dropped whole, as Mesa drops it."""
    return points[~outside(vertices, planes)[points]]


# -- user planes --------------------------------------------------------------------------


def row_times_matrix(plane: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """plane^T M in float32, summed left to right as Mesa's _mesa_transform_vector does."""
    p = plane.astype(np.float32)
    m = matrix.astype(np.float32)
    with np.errstate(all="ignore"):
        return ((p[0] * m[0] + p[1] * m[1]) + p[2] * m[2]) + p[3] * m[3]


_NO_PLANES = np.empty((0, 4))
_NO_PLANES.flags.writeable = False


def clip_space_planes(ctx: Context, projection: M.Matrix) -> np.ndarray:
    """(k, 4) the enabled planes, in index order, in clip space: the eye plane times Mesa's
    inverse of the projection the primitives were given (its _ClipUserPlane)."""
    inverse = M.analysed_inverse(projection)
    planes = [
        row_times_matrix(np.array(plane), inverse)
        for i, plane in enumerate(ctx.transform.clip_planes)
        if ctx.enabled[E.GL_CLIP_PLANE0 + i]
    ]
    return np.array(planes, np.float64).reshape(-1, 4) if planes else _NO_PLANES

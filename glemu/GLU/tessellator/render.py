"""libGLU's projection onto the sweep plane (``libtess/normal.c``) and its output of the
tessellation as callbacks (``render.c``): the single-contour fan it tries first, then the
greedy fans, strips and lonely triangles of the mesh, or its boundary loops. Each function
takes the GLUtesselator (``tess``), whose begin, vertex, edge_flag and end it calls."""

from __future__ import annotations

from typing import Any

from ...core.enums import GL_LINE_LOOP, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP, GL_TRIANGLES
from ..constants import (
    GLU_TESS_MAX_COORD,
    GLU_TESS_WINDING_ABS_GEQ_TWO,
    GLU_TESS_WINDING_NEGATIVE,
    GLU_TESS_WINDING_POSITIVE,
)
from .mesh import Face, HalfEdge, Mesh

_SIGN_INCONSISTENT = 2


def _long_axis(v: list[float]) -> int:
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(mesh: Mesh) -> list[float]:
    """The normal of the largest triangle on the two vertices farthest apart along an
    axis (normal.c's ComputeNormal)."""
    vertices = mesh.vertices()
    max_val = [-2 * GLU_TESS_MAX_COORD] * 3
    min_val = [2 * GLU_TESS_MAX_COORD] * 3
    max_vert: list[Any] = [None] * 3
    min_vert: list[Any] = [None] * 3
    for v in vertices:
        for i in range(3):
            c = v.coords[i]
            if c < min_val[i]:
                min_val[i], min_vert[i] = c, v
            if c > max_val[i]:
                max_val[i], max_vert[i] = c, v
    i = 0
    if max_val[1] - min_val[1] > max_val[0] - min_val[0]:
        i = 1
    if max_val[2] - min_val[2] > max_val[i] - min_val[i]:
        i = 2
    if min_val[i] >= max_val[i]:
        return [0.0, 0.0, 1.0]  # all vertices at one place
    norm = [0.0, 0.0, 0.0]
    max_len2 = 0.0
    v1, v2 = min_vert[i].coords, max_vert[i].coords
    d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]]
    for v in vertices:
        c = v.coords
        d2 = [c[0] - v2[0], c[1] - v2[1], c[2] - v2[2]]
        n = [
            d1[1] * d2[2] - d1[2] * d2[1],
            d1[2] * d2[0] - d1[0] * d2[2],
            d1[0] * d2[1] - d1[1] * d2[0],
        ]
        length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if length2 > max_len2:
            max_len2 = length2
            norm = n
    if max_len2 <= 0:  # all on one line: any normal will do
        norm = [0.0, 0.0, 0.0]
        norm[_long_axis(d1)] = 1.0
    return norm


def _check_orientation(tess: Any) -> None:
    """Flip t when the contours' signed area is negative (a computed normal)."""
    mesh = tess.mesh
    area = 0.0
    f = mesh.f_head.next
    while f is not mesh.f_head:
        e = f.an_edge
        if e.winding > 0:
            while True:
                area += (e.org.s - e.dst.s) * (e.org.t + e.dst.t)
                e = e.lnext
                if e is f.an_edge:
                    break
        f = f.next
    if area < 0:
        for v in mesh.vertices():
            v.t = -v.t


def project_polygon(tess: Any) -> None:
    """Each vertex's (s, t): its coordinates on the two axes other than the normal's
    longest (__gl_projectPolygon, not TRUE_PROJECT)."""
    norm = list(tess.normal)
    computed = norm == [0, 0, 0]
    if computed:
        norm = _compute_normal(tess.mesh)
    i = _long_axis(norm)
    s_unit = [0.0, 0.0, 0.0]
    t_unit = [0.0, 0.0, 0.0]
    s_unit[(i + 1) % 3] = 1.0
    t_unit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    t_unit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    for v in tess.mesh.vertices():
        c = v.coords
        v.s = c[0] * s_unit[0] + c[1] * s_unit[1] + c[2] * s_unit[2]
        v.t = c[0] * t_unit[0] + c[1] * t_unit[1] + c[2] * t_unit[2]
    if computed:
        _check_orientation(tess)


# -- the single contour as one fan (render.c's __gl_renderCache) ---------------------------------


def _cache_normal(cache: list, norm: list[float], check: bool) -> int:
    """Without ``check``, the sum of the fan's triangle normals (back-facing ones reversed)
    into ``norm``; with it, the fan's orientation against ``norm``: 1 CCW, -1 CW, 0 all
    degenerate, or _SIGN_INCONSISTENT."""
    if not check:
        norm[0] = norm[1] = norm[2] = 0.0
    v0 = cache[0][0]
    vc = cache[1][0]
    xc, yc, zc = vc[0] - v0[0], vc[1] - v0[1], vc[2] - v0[2]
    sign = 0
    for coords, _ in cache[2:]:
        xp, yp, zp = xc, yc, zc
        xc, yc, zc = coords[0] - v0[0], coords[1] - v0[1], coords[2] - v0[2]
        n = (yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc)
        dot = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2]
        if not check:
            if dot >= 0:
                norm[0] += n[0]
                norm[1] += n[1]
                norm[2] += n[2]
            else:
                norm[0] -= n[0]
                norm[1] -= n[1]
                norm[2] -= n[2]
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return _SIGN_INCONSISTENT
                sign = 1
            else:
                if sign > 0:
                    return _SIGN_INCONSISTENT
                sign = -1
    return sign


def render_cache(tess: Any) -> bool:
    """The cached contour as one fan when it is convex enough; False when it is not."""
    cache = tess.cache
    if len(cache) < 3:
        return True
    norm = list(tess.normal)
    if norm == [0, 0, 0]:
        _cache_normal(cache, norm, False)
    sign = _cache_normal(cache, norm, True)
    if sign == _SIGN_INCONSISTENT:
        return False
    if sign == 0:
        return True
    rule = tess.winding_rule
    if (
        (rule == GLU_TESS_WINDING_POSITIVE and sign < 0)
        or (rule == GLU_TESS_WINDING_NEGATIVE and sign > 0)
        or rule == GLU_TESS_WINDING_ABS_GEQ_TWO
    ):
        return True  # nothing inside
    if tess.boundary_only:
        mode = GL_LINE_LOOP
    else:
        mode = GL_TRIANGLE_FAN if len(cache) > 3 else GL_TRIANGLES
    tess.begin(mode)
    tess.vertex(cache[0][1])
    for _, data in cache[1:] if sign > 0 else cache[:0:-1]:
        tess.vertex(data)
    tess.end()
    return True


# -- the mesh as fans, strips and triangles (__gl_renderMesh) -------------------------------------


def _marked(f: Face | None) -> bool:
    return not f.inside or f.marked


def _free_trail(trail: Face | None) -> None:
    while trail is not None:
        trail.marked = False
        trail = trail.trail


def _walk(e: HalfEdge, side: str, steps: tuple[str, ...], trail: Face | None) -> tuple:
    """From ``e``, each unmarked face on its ``side`` ("lface", "rface") marked and put on
    the trail, stepping ``e`` along the links ``steps`` in turn until a face is marked:
    (the faces counted, the last edge, the trail)."""
    count = 0
    while True:
        face = getattr(e, side)
        if _marked(face):
            return count, e, trail
        face.trail, trail, face.marked = trail, face, True
        e = getattr(e, steps[count % len(steps)])
        count += 1


def _maximum_fan(e_orig: HalfEdge) -> tuple[int, HalfEdge, str]:
    """The fan around e_orig.org through e_orig's face, walked both ways."""
    left, _, trail = _walk(e_orig, "lface", ("onext",), None)
    right, e, trail = _walk(e_orig, "rface", ("oprev",), trail)
    _free_trail(trail)
    return left + right, e, "fan"


def _maximum_strip(e_orig: HalfEdge) -> tuple[int, HalfEdge, str]:
    """The strip through e_orig's face, walked both ways; an even count on one side keeps
    the triangles CCW."""
    tail_size, e_tail, trail = _walk(e_orig, "lface", ("dprev", "onext"), None)
    head_size, e_head, trail = _walk(e_orig, "rface", ("oprev", "dnext"), trail)
    size = tail_size + head_size
    if tail_size & 1 == 0:
        start = e_tail.sym
    elif head_size & 1 == 0:
        start = e_head
    else:  # both odd: shorten one, from e_head so that e_orig's face stays in
        size -= 1
        start = e_head.onext
    _free_trail(trail)
    return size, start, "strip"


# How the fans and strips go from one triangle to the next: the link to the next edge, and
# the end of it that is the next vertex.
_FAN_STEPS = (("onext", "dst"),)
_STRIP_STEPS = (("dprev", "org"), ("onext", "dst"))


def _render_group(tess: Any, mode: int, e: HalfEdge, steps: tuple) -> None:
    """A fan or strip from edge ``e``, as far as its faces are unmarked (RenderFan,
    RenderStrip)."""
    tess.begin(mode)
    tess.vertex(e.org.data)
    tess.vertex(e.dst.data)
    k = 0
    while not _marked(e.lface):
        e.lface.marked = True
        link, end = steps[k % len(steps)]
        e = getattr(e, link)
        tess.vertex(getattr(e, end).data)
        k += 1
    tess.end()


def _render_lonely_triangles(tess: Any, f: Face | None) -> None:
    edge_state = -1  # an edge flag before the first vertex
    tess.begin(GL_TRIANGLES)
    while f is not None:
        e = f.an_edge
        while True:
            if tess.flag_boundary:
                new_state = int(not e.rface.inside)
                if edge_state != new_state:
                    edge_state = new_state
                    tess.edge_flag(edge_state)
            tess.vertex(e.org.data)
            e = e.lnext
            if e is f.an_edge:
                break
        f = f.trail
    tess.end()


def render_mesh(tess: Any, mesh: Mesh) -> None:
    """Each inside face in the largest fan or strip of unmarked faces through it (all
    separate triangles when edge flags are wanted), the lone triangles last."""
    f = mesh.f_head.next
    while f is not mesh.f_head:
        f.marked = False
        f = f.next
    lonely = None
    f = mesh.f_head.next
    while f is not mesh.f_head:
        if f.inside and not f.marked:
            e = f.an_edge
            best: tuple[int, HalfEdge, str] = (1, e, "triangle")
            if not tess.flag_boundary:
                for candidate in (
                    _maximum_fan(e),
                    _maximum_fan(e.lnext),
                    _maximum_fan(e.lprev),
                    _maximum_strip(e),
                    _maximum_strip(e.lnext),
                    _maximum_strip(e.lprev),
                ):
                    if candidate[0] > best[0]:
                        best = candidate
            _, start, kind = best
            if kind == "fan":
                _render_group(tess, GL_TRIANGLE_FAN, start, _FAN_STEPS)
            elif kind == "strip":
                _render_group(tess, GL_TRIANGLE_STRIP, start, _STRIP_STEPS)
            else:
                start.lface.trail, lonely, start.lface.marked = lonely, start.lface, True
        f = f.next
    if lonely is not None:
        _render_lonely_triangles(tess, lonely)


def render_boundary(tess: Any, mesh: Mesh) -> None:
    """Each inside face's boundary as a line loop."""
    f = mesh.f_head.next
    while f is not mesh.f_head:
        if f.inside:
            tess.begin(GL_LINE_LOOP)
            e = f.an_edge
            while True:
                tess.vertex(e.org.data)
                e = e.lnext
                if e is f.an_edge:
                    break
            tess.end()
        f = f.next

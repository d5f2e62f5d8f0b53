"""libGLU's half-edge mesh (``libtess/mesh.c``) and its geometric predicates (``geom.c``).

The mesh is Guibas and Stolfi's quad-edge structure as libtess keeps it: every edge is a
pair of half-edges, each with its origin vertex, its left face, the next edge CCW around
its origin (``onext``) and around its left face (``lnext``). Vertices, faces and edges are
also in circular lists whose order the sweep and the rendering walk, so each operation here
links new items where libGLU links them. An edge pair's first half-edge is the one C
allocates first (``first``): libGLU compares the two addresses to find it.

The predicates compute in doubles with libGLU's expressions, operation for operation: which
side of an edge a vertex lies on decides the output, so they must round as C rounds.
"""

# ruff: noqa: N802 - libGLU's names for its predicates

from __future__ import annotations

import struct
from typing import Any


def float32(x: float) -> float:
    """``x`` rounded to a GLfloat, as C stores a double in a float."""
    return struct.unpack("f", struct.pack("f", x))[0]


class Vertex:
    __slots__ = ("next", "prev", "an_edge", "data", "coords", "s", "t", "pq_handle")

    def __init__(self) -> None:
        self.next: Vertex = self
        self.prev: Vertex = self
        self.an_edge: HalfEdge | None = None
        self.data: Any = None
        self.coords = [0.0, 0.0, 0.0]
        self.s = 0.0
        self.t = 0.0
        self.pq_handle = 0


class Face:
    __slots__ = ("next", "prev", "an_edge", "trail", "marked", "inside")

    def __init__(self) -> None:
        self.next: Face = self
        self.prev: Face = self
        self.an_edge: HalfEdge | None = None
        self.trail: Face | None = None
        self.marked = False
        self.inside = False


class HalfEdge:
    __slots__ = ("next", "sym", "onext", "lnext", "org", "lface", "active_region", "winding")
    __slots__ += ("first",)

    def __init__(self, first: bool) -> None:
        self.next: HalfEdge = self
        self.sym: HalfEdge = self
        self.onext: HalfEdge = self
        self.lnext: HalfEdge = self
        self.org: Vertex | None = None
        self.lface: Face | None = None
        self.active_region: Any = None
        self.winding = 0
        self.first = first

    # mesh.h's derived links
    @property
    def dst(self) -> Vertex:
        return self.sym.org

    @property
    def rface(self) -> Face:
        return self.sym.lface

    @property
    def oprev(self) -> HalfEdge:
        return self.sym.lnext

    @property
    def lprev(self) -> HalfEdge:
        return self.onext.sym

    @property
    def dprev(self) -> HalfEdge:
        return self.lnext.sym

    @property
    def rprev(self) -> HalfEdge:
        return self.sym.onext

    @property
    def dnext(self) -> HalfEdge:
        return self.sym.onext.sym


class Mesh:
    """The dummy heads of the vertex, face and edge lists (__gl_meshNewMesh)."""

    def __init__(self) -> None:
        self.v_head = Vertex()
        self.f_head = Face()
        self.e_head = HalfEdge(True)
        e_head_sym = HalfEdge(False)
        self.e_head.sym = e_head_sym
        e_head_sym.sym = self.e_head
        self.e_head.onext = self.e_head.lnext = None  # type: ignore[assignment]
        e_head_sym.onext = e_head_sym.lnext = None  # type: ignore[assignment]

    def vertices(self) -> list[Vertex]:
        out, v = [], self.v_head.next
        while v is not self.v_head:
            out.append(v)
            v = v.next
        return out


# -- the primitives: each a step of mesh.c ---------------------------------------------------


def _make_edge(e_next: HalfEdge) -> HalfEdge:
    """A new edge pair, its own loop, inserted in the edge list before ``e_next``'s pair."""
    e, e_sym = HalfEdge(True), HalfEdge(False)
    if not e_next.first:
        e_next = e_next.sym
    e_prev = e_next.sym.next
    e_sym.next = e_prev
    e_prev.sym.next = e
    e.next = e_next
    e_next.sym.next = e_sym
    e.sym, e_sym.sym = e_sym, e
    e.onext, e.lnext = e, e_sym
    e_sym.onext, e_sym.lnext = e_sym, e
    return e


def _splice(a: HalfEdge, b: HalfEdge) -> None:
    a_onext, b_onext = a.onext, b.onext
    a_onext.sym.lnext = b
    b_onext.sym.lnext = a
    a.onext = b_onext
    b.onext = a_onext


def _make_vertex(e_orig: HalfEdge, v_next: Vertex) -> None:
    """A new vertex, origin of ``e_orig``'s vertex loop, inserted before ``v_next``."""
    v_new = Vertex()
    v_prev = v_next.prev
    v_new.prev, v_prev.next = v_prev, v_new
    v_new.next, v_next.prev = v_next, v_new
    v_new.an_edge = e_orig
    e = e_orig
    while True:
        e.org = v_new
        e = e.onext
        if e is e_orig:
            break


def _make_face(e_orig: HalfEdge, f_next: Face) -> None:
    """A new face, left of ``e_orig``'s loop, inserted before ``f_next`` (whose inside flag
    it takes)."""
    f_new = Face()
    f_prev = f_next.prev
    f_new.prev, f_prev.next = f_prev, f_new
    f_new.next, f_next.prev = f_next, f_new
    f_new.an_edge = e_orig
    f_new.inside = f_next.inside
    e = e_orig
    while True:
        e.lface = f_new
        e = e.lnext
        if e is e_orig:
            break


def _kill_edge(e_del: HalfEdge) -> None:
    if not e_del.first:
        e_del = e_del.sym
    e_next, e_prev = e_del.next, e_del.sym.next
    e_next.sym.next = e_prev
    e_prev.sym.next = e_next


def _kill_vertex(v_del: Vertex, new_org: Vertex | None) -> None:
    e = e_start = v_del.an_edge
    while True:
        e.org = new_org
        e = e.onext
        if e is e_start:
            break
    v_prev, v_next = v_del.prev, v_del.next
    v_next.prev = v_prev
    v_prev.next = v_next


def _kill_face(f_del: Face, new_lface: Face | None) -> None:
    e = e_start = f_del.an_edge
    while True:
        e.lface = new_lface
        e = e.lnext
        if e is e_start:
            break
    f_prev, f_next = f_del.prev, f_del.next
    f_next.prev = f_prev
    f_prev.next = f_next


# -- the operations the tessellator uses ----------------------------------------------------


def make_edge(mesh: Mesh) -> HalfEdge:
    """One edge, two vertices and a loop (__gl_meshMakeEdge)."""
    e = _make_edge(mesh.e_head)
    _make_vertex(e, mesh.v_head)
    _make_vertex(e.sym, mesh.v_head)
    _make_face(e, mesh.f_head)
    return e


def splice(e_org: HalfEdge, e_dst: HalfEdge) -> None:
    """Exchange ``e_org.onext`` and ``e_dst.onext``, merging or splitting vertices and
    loops (__gl_meshSplice)."""
    if e_org is e_dst:
        return
    joining_vertices = joining_loops = False
    if e_dst.org is not e_org.org:
        joining_vertices = True
        _kill_vertex(e_dst.org, e_org.org)
    if e_dst.lface is not e_org.lface:
        joining_loops = True
        _kill_face(e_dst.lface, e_org.lface)
    _splice(e_dst, e_org)
    if not joining_vertices:
        _make_vertex(e_dst, e_org.org)
        e_org.org.an_edge = e_org
    if not joining_loops:
        _make_face(e_dst, e_org.lface)
        e_org.lface.an_edge = e_org


def delete(e_del: HalfEdge) -> None:
    """Remove an edge, joining or splitting loops and dropping isolated vertices
    (__gl_meshDelete)."""
    e_del_sym = e_del.sym
    joining_loops = False
    if e_del.lface is not e_del.rface:
        joining_loops = True
        _kill_face(e_del.lface, e_del.rface)
    if e_del.onext is e_del:
        _kill_vertex(e_del.org, None)
    else:
        e_del.rface.an_edge = e_del.oprev
        e_del.org.an_edge = e_del.onext
        _splice(e_del, e_del.oprev)
        if not joining_loops:
            _make_face(e_del, e_del.lface)
    if e_del_sym.onext is e_del_sym:
        _kill_vertex(e_del_sym.org, None)
        _kill_face(e_del_sym.lface, None)
    else:
        e_del.lface.an_edge = e_del_sym.oprev
        e_del_sym.org.an_edge = e_del_sym.onext
        _splice(e_del_sym, e_del_sym.oprev)
    _kill_edge(e_del)


def add_edge_vertex(e_org: HalfEdge) -> HalfEdge:
    """A new edge ``e_org.lnext`` to a new vertex (__gl_meshAddEdgeVertex)."""
    e_new = _make_edge(e_org)
    e_new_sym = e_new.sym
    _splice(e_new, e_org.lnext)
    e_new.org = e_org.dst
    _make_vertex(e_new_sym, e_new.org)
    e_new.lface = e_new_sym.lface = e_org.lface
    return e_new


def split_edge(e_org: HalfEdge) -> HalfEdge:
    """Split ``e_org`` in two at a new vertex; the second half is returned
    (__gl_meshSplitEdge)."""
    e_new = add_edge_vertex(e_org).sym
    _splice(e_org.sym, e_org.sym.oprev)
    _splice(e_org.sym, e_new)
    e_org.sym.org = e_new.org
    e_new.dst.an_edge = e_new.sym
    e_new.sym.lface = e_org.rface
    e_new.winding = e_org.winding
    e_new.sym.winding = e_org.sym.winding
    return e_new


def connect(e_org: HalfEdge, e_dst: HalfEdge) -> HalfEdge:
    """A new edge from ``e_org.dst`` to ``e_dst.org`` (__gl_meshConnect)."""
    e_new = _make_edge(e_org)
    e_new_sym = e_new.sym
    joining_loops = False
    if e_dst.lface is not e_org.lface:
        joining_loops = True
        _kill_face(e_dst.lface, e_org.lface)
    _splice(e_new, e_org.lnext)
    _splice(e_new_sym, e_dst)
    e_new.org = e_org.dst
    e_new_sym.org = e_dst.org
    e_new.lface = e_new_sym.lface = e_org.lface
    e_org.lface.an_edge = e_new_sym
    if not joining_loops:
        _make_face(e_new, e_org.lface)
    return e_new


# -- geom.c ------------------------------------------------------------------------------------


def VertEq(u: Any, v: Any) -> bool:
    return u.s == v.s and u.t == v.t


def VertLeq(u: Any, v: Any) -> bool:
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def EdgeEval(u: Any, v: Any, w: Any) -> float:
    """The signed distance from the edge uw to v, at v's s."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        if gap_l < gap_r:
            return (v.t - u.t) + (u.t - w.t) * (gap_l / (gap_l + gap_r))
        return (v.t - w.t) + (w.t - u.t) * (gap_r / (gap_l + gap_r))
    return 0.0


def EdgeSign(u: Any, v: Any, w: Any) -> float:
    """A number of EdgeEval's sign, cheaper."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        return (v.t - w.t) * gap_l + (v.t - u.t) * gap_r
    return 0.0


def EdgeGoesLeft(e: HalfEdge) -> bool:
    return VertLeq(e.dst, e.org)


def EdgeGoesRight(e: HalfEdge) -> bool:
    return VertLeq(e.org, e.dst)


def VertL1dist(u: Any, v: Any) -> float:
    return abs(u.s - v.s) + abs(u.t - v.t)


def _interpolate(a: float, x: float, b: float, y: float) -> float:
    """(b*x + a*y) / (a+b), libGLU's stable RealInterpolate (negative weights as 0)."""
    a = 0.0 if a < 0 else a
    b = 0.0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


class _Transposed:
    """A vertex with s and t exchanged: libGLU's TransLeq, TransEval and TransSign are
    VertLeq, EdgeEval and EdgeSign of these."""

    __slots__ = ("s", "t")

    def __init__(self, v: Any) -> None:
        self.s, self.t = v.t, v.s


def _intersect_s(o1: Any, d1: Any, o2: Any, d2: Any) -> tuple[float, list]:
    """The s of the intersection of (o1, d1) and (o2, d2), interpolated between the middle
    two of the four vertices in VertLeq order; and the four in the order this left them
    (libGLU's t starts from that order)."""
    if not VertLeq(o1, d1):
        o1, d1 = d1, o1
    if not VertLeq(o2, d2):
        o2, d2 = d2, o2
    if not VertLeq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    order = [o1, d1, o2, d2]
    if not VertLeq(o2, d1):
        return (o2.s + d1.s) / 2, order  # no intersection: do our best
    if VertLeq(d1, d2):
        z1 = EdgeEval(o1, o2, d1)
        z2 = EdgeEval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        return _interpolate(z1, o2.s, z2, d1.s), order
    z1 = EdgeSign(o1, o2, d1)
    z2 = -EdgeSign(o1, d2, d1)
    if z1 + z2 < 0:
        z1, z2 = -z1, -z2
    return _interpolate(z1, o2.s, z2, d2.s), order


def edge_intersect(o1: Any, d1: Any, o2: Any, d2: Any, v: Any) -> None:
    """The intersection of the edges (o1, d1) and (o2, d2) into ``v.s`` and ``v.t``
    (__gl_edgeIntersect): s from the middle two vertices in VertLeq order, then t alike in
    TransLeq order."""
    v.s, order = _intersect_s(o1, d1, o2, d2)
    v.t, _ = _intersect_s(*(_Transposed(u) for u in order))

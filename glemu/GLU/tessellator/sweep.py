"""libGLU's sweep (``libtess/sweep.c``) and monotone tessellation (``tessmono.c``).

``Sweep(tess).run()`` (__gl_computeInterior) sweeps a line left to right (in s, then t)
across the projected contours, splitting edges where they cross (asking the client's
combine callback for each new vertex) and merging coincident vertices, until the mesh's
faces are monotone regions, each marked inside or outside by the winding rule.
``tessellate_interior`` then cuts the inside regions into triangles, and
``set_winding_number`` keeps only the boundary.

The steps are libGLU's, case for case, including the repairs it makes after rounding
errors (CheckForRightSplice, CheckForLeftSplice) and the degenerate branches its release
build reaches with its assertions compiled out.
"""

# ruff: noqa: N802, N803, N806 - libGLU's names

from __future__ import annotations

from typing import Any

from ..constants import (
    GLU_TESS_MAX_COORD,
    GLU_TESS_NEED_COMBINE_CALLBACK,
    GLU_TESS_WINDING_NEGATIVE,
    GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_ODD,
    GLU_TESS_WINDING_POSITIVE,
)
from . import mesh as M
from .mesh import (
    EdgeEval,
    EdgeGoesLeft,
    EdgeGoesRight,
    EdgeSign,
    HalfEdge,
    VertEq,
    Vertex,
    VertL1dist,
    VertLeq,
    float32,
)
from .queue import Dictionary, PriorityQueue

_SENTINEL_COORD = 4 * GLU_TESS_MAX_COORD


class ActiveRegion:
    """The region of the sweep line below the edge ``e_up`` (directed right to left)."""

    __slots__ = ("e_up", "node_up", "winding_number", "inside", "sentinel", "dirty")
    __slots__ += ("fix_upper_edge",)

    def __init__(self, e_up: HalfEdge) -> None:
        self.e_up = e_up
        self.node_up: Any = None
        self.winding_number = 0
        self.inside = False
        self.sentinel = False
        self.dirty = False
        self.fix_upper_edge = False


class _Point:
    """A stack vertex of libGLU's (the intersection candidate, a dictionary search key)."""

    __slots__ = ("s", "t")


def _add_winding(e_dst: HalfEdge, e_src: HalfEdge) -> None:
    e_dst.winding += e_src.winding
    e_dst.sym.winding += e_src.sym.winding


def is_winding_inside(rule: int, n: int) -> bool:
    if rule == GLU_TESS_WINDING_ODD:
        return n & 1 == 1
    if rule == GLU_TESS_WINDING_NONZERO:
        return n != 0
    if rule == GLU_TESS_WINDING_POSITIVE:
        return n > 0
    if rule == GLU_TESS_WINDING_NEGATIVE:
        return n < 0
    return n >= 2 or n <= -2  # GLU_TESS_WINDING_ABS_GEQ_TWO


class Sweep:
    """One run of __gl_computeInterior over ``tess.mesh`` (``tess`` a GLUtesselator, whose
    combine and error callbacks it calls)."""

    def __init__(self, tess: Any) -> None:
        self.tess = tess
        self.mesh = tess.mesh
        self.rule = tess.winding_rule
        self.event: Any = None
        self.pq = PriorityQueue()
        self.dict = Dictionary(self.edge_leq)

    # -- the dictionary ------------------------------------------------------------------

    @staticmethod
    def below(reg: ActiveRegion) -> ActiveRegion:
        return reg.node_up.prev.key

    @staticmethod
    def above(reg: ActiveRegion) -> ActiveRegion:
        return reg.node_up.next.key

    def edge_leq(self, reg1: ActiveRegion, reg2: ActiveRegion) -> bool:
        """Whether reg1's upper edge is below reg2's at the sweep event (by slope when
        both end there)."""
        event = self.event
        e1, e2 = reg1.e_up, reg2.e_up
        if e1.dst is event:
            if e2.dst is event:
                if VertLeq(e1.org, e2.org):
                    return EdgeSign(e2.dst, e1.org, e2.org) <= 0
                return EdgeSign(e1.dst, e2.org, e1.org) >= 0
            return EdgeSign(e2.dst, event, e2.org) <= 0
        if e2.dst is event:
            return EdgeSign(e1.dst, event, e1.org) >= 0
        t1 = EdgeEval(e1.dst, event, e1.org)
        t2 = EdgeEval(e2.dst, event, e2.org)
        return t1 >= t2

    def delete_region(self, reg: ActiveRegion) -> None:
        reg.e_up.active_region = None
        Dictionary.delete(reg.node_up)

    def fix_upper_edge(self, reg: ActiveRegion, new_edge: HalfEdge) -> None:
        M.delete(reg.e_up)
        reg.fix_upper_edge = False
        reg.e_up = new_edge
        new_edge.active_region = reg

    def top_left_region(self, reg: ActiveRegion) -> ActiveRegion:
        org = reg.e_up.org
        while True:
            reg = self.above(reg)
            if reg.e_up.org is not org:
                break
        if reg.fix_upper_edge:
            e = M.connect(self.below(reg).e_up.sym, reg.e_up.lnext)
            self.fix_upper_edge(reg, e)
            reg = self.above(reg)
        return reg

    def top_right_region(self, reg: ActiveRegion) -> ActiveRegion:
        dst = reg.e_up.dst
        while True:
            reg = self.above(reg)
            if reg.e_up.dst is not dst:
                return reg

    def add_region_below(self, reg_above: ActiveRegion, e_new_up: HalfEdge) -> ActiveRegion:
        reg_new = ActiveRegion(e_new_up)
        reg_new.node_up = self.dict.insert_before(reg_above.node_up, reg_new)
        e_new_up.active_region = reg_new
        return reg_new

    def compute_winding(self, reg: ActiveRegion) -> None:
        reg.winding_number = self.above(reg).winding_number + reg.e_up.winding
        reg.inside = is_winding_inside(self.rule, reg.winding_number)

    def finish_region(self, reg: ActiveRegion) -> None:
        e = reg.e_up
        f = e.lface
        f.inside = reg.inside
        f.an_edge = e
        self.delete_region(reg)

    def finish_left_regions(
        self, reg_first: ActiveRegion, reg_last: ActiveRegion | None
    ) -> HalfEdge:
        reg_prev = reg_first
        e_prev = reg_first.e_up
        while reg_prev is not reg_last:
            reg_prev.fix_upper_edge = False
            reg = self.below(reg_prev)
            e = reg.e_up
            if e.org is not e_prev.org:
                if not reg.fix_upper_edge:
                    self.finish_region(reg_prev)
                    break
                e = M.connect(e_prev.lprev, e.sym)
                self.fix_upper_edge(reg, e)
            if e_prev.onext is not e:
                M.splice(e.oprev, e)
                M.splice(e_prev, e)
            self.finish_region(reg_prev)
            e_prev = reg.e_up
            reg_prev = reg
        return e_prev

    def add_right_edges(
        self,
        reg_up: ActiveRegion,
        e_first: HalfEdge,
        e_last: HalfEdge,
        e_top_left: HalfEdge | None,
        clean_up: bool,
    ) -> None:
        e = e_first
        while True:
            self.add_region_below(reg_up, e.sym)
            e = e.onext
            if e is e_last:
                break
        if e_top_left is None:
            e_top_left = self.below(reg_up).e_up.rprev
        reg_prev = reg_up
        e_prev = e_top_left
        first_time = True
        while True:
            reg = self.below(reg_prev)
            e = reg.e_up.sym
            if e.org is not e_prev.org:
                break
            if e.onext is not e_prev:
                M.splice(e.oprev, e)
                M.splice(e_prev.oprev, e)
            reg.winding_number = reg_prev.winding_number - e.winding
            reg.inside = is_winding_inside(self.rule, reg.winding_number)
            reg_prev.dirty = True
            if not first_time and self.check_for_right_splice(reg_prev):
                _add_winding(e, e_prev)
                self.delete_region(reg_prev)
                M.delete(e_prev)
            first_time = False
            reg_prev = reg
            e_prev = e
        reg_prev.dirty = True
        if clean_up:
            self.walk_dirty_regions(reg_prev)

    # -- new vertices and the combine callback ----------------------------------------------

    def call_combine(self, isect: Vertex, data: list, weights: list, needed: bool) -> None:
        tess = self.tess
        coords = list(isect.coords)
        given, result = tess.combine(coords, data, weights)
        isect.data = result
        if not given:
            if not needed:
                isect.data = data[0]
            elif not tess.fatal_error:
                tess.error(GLU_TESS_NEED_COMBINE_CALLBACK)
                tess.fatal_error = True

    def splice_merge_vertices(self, e1: HalfEdge, e2: HalfEdge) -> None:
        """e1.org and e2.org, at the same place, merged into e1.org."""
        data = [e1.org.data, e2.org.data, None, None]
        self.call_combine(e1.org, data, [0.5, 0.5, 0.0, 0.0], False)
        M.splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect: Vertex, org: Vertex, dst: Vertex) -> tuple[float, float]:
        t1 = VertL1dist(org, isect)
        t2 = VertL1dist(dst, isect)
        w0 = float32(_divide(0.5 * t2, t1 + t2))
        w1 = float32(_divide(0.5 * t1, t1 + t2))
        c, o, d = isect.coords, org.coords, dst.coords
        for i in range(3):
            c[i] += w0 * o[i] + w1 * d[i]
        return w0, w1

    def get_intersect_data(
        self, isect: Vertex, org_up: Vertex, dst_up: Vertex, org_lo: Vertex, dst_lo: Vertex
    ) -> None:
        data = [org_up.data, dst_up.data, org_lo.data, dst_lo.data]
        isect.coords = [0.0, 0.0, 0.0]
        weights = [*self._vertex_weights(isect, org_up, dst_up)]
        weights += self._vertex_weights(isect, org_lo, dst_lo)
        self.call_combine(isect, data, weights, True)

    # -- keeping the dictionary ordered --------------------------------------------------------

    def dirty_with_above(self, reg_up: ActiveRegion) -> None:
        reg_up.dirty = True
        above = self.above(reg_up)
        if above is not None:
            above.dirty = True

    def check_for_right_splice(self, reg_up: ActiveRegion) -> bool:
        reg_lo = self.below(reg_up)
        e_up, e_lo = reg_up.e_up, reg_lo.e_up
        if VertLeq(e_up.org, e_lo.org):
            if EdgeSign(e_lo.dst, e_up.org, e_lo.org) > 0:
                return False
            if not VertEq(e_up.org, e_lo.org):
                M.split_edge(e_lo.sym)
                M.splice(e_up, e_lo.oprev)
                reg_up.dirty = reg_lo.dirty = True
            elif e_up.org is not e_lo.org:
                self.pq.delete(e_up.org.pq_handle)
                self.splice_merge_vertices(e_lo.oprev, e_up)
        else:
            if EdgeSign(e_up.dst, e_lo.org, e_up.org) < 0:
                return False
            self.dirty_with_above(reg_up)
            M.split_edge(e_up.sym)
            M.splice(e_lo.oprev, e_up)
        return True

    def check_for_left_splice(self, reg_up: ActiveRegion) -> bool:
        reg_lo = self.below(reg_up)
        e_up, e_lo = reg_up.e_up, reg_lo.e_up
        if VertLeq(e_up.dst, e_lo.dst):
            if EdgeSign(e_up.dst, e_lo.dst, e_up.org) < 0:
                return False
            self.dirty_with_above(reg_up)
            e = M.split_edge(e_up)
            M.splice(e_lo.sym, e)
            e.lface.inside = reg_up.inside
        else:
            if EdgeSign(e_lo.dst, e_up.dst, e_lo.org) > 0:
                return False
            reg_up.dirty = reg_lo.dirty = True
            e = M.split_edge(e_lo)
            M.splice(e_up.lnext, e_lo.sym)
            e.rface.inside = reg_up.inside
        return True

    def check_for_intersect(self, reg_up: ActiveRegion) -> bool:
        """Split reg_up's edges where they cross; True when that led to a recursive
        add_right_edges (which walked the dirty regions already)."""
        reg_lo = self.below(reg_up)
        e_up, e_lo = reg_up.e_up, reg_lo.e_up
        org_up, org_lo = e_up.org, e_lo.org
        dst_up, dst_lo = e_up.dst, e_lo.dst
        event = self.event
        if org_up is org_lo:
            return False
        t_min_up = org_up.t if org_up.t <= dst_up.t else dst_up.t
        t_max_lo = org_lo.t if org_lo.t >= dst_lo.t else dst_lo.t
        if t_min_up > t_max_lo:
            return False
        if VertLeq(org_up, org_lo):
            if EdgeSign(dst_lo, org_up, org_lo) > 0:
                return False
        elif EdgeSign(dst_up, org_lo, org_up) < 0:
            return False

        isect = _Point()
        M.edge_intersect(dst_up, org_up, dst_lo, org_lo, isect)
        if VertLeq(isect, event):
            isect.s, isect.t = event.s, event.t
        org_min = org_up if VertLeq(org_up, org_lo) else org_lo
        if VertLeq(org_min, isect):
            isect.s, isect.t = org_min.s, org_min.t

        if VertEq(isect, org_up) or VertEq(isect, org_lo):
            self.check_for_right_splice(reg_up)
            return False

        if (not VertEq(dst_up, event) and EdgeSign(dst_up, event, isect) >= 0) or (
            not VertEq(dst_lo, event) and EdgeSign(dst_lo, event, isect) <= 0
        ):
            # The new edges would pass on the wrong side of the event (rounding).
            if dst_lo is event:
                M.split_edge(e_up.sym)
                M.splice(e_lo.sym, e_up)
                reg_up = self.top_left_region(reg_up)
                e_up = self.below(reg_up).e_up
                self.finish_left_regions(self.below(reg_up), reg_lo)
                self.add_right_edges(reg_up, e_up.oprev, e_up, e_up, True)
                return True
            if dst_up is event:
                M.split_edge(e_lo.sym)
                M.splice(e_up.lnext, e_lo.oprev)
                reg_lo = reg_up
                reg_up = self.top_right_region(reg_up)
                e = self.below(reg_up).e_up.rprev
                reg_lo.e_up = e_lo.oprev
                e_lo = self.finish_left_regions(reg_lo, None)
                self.add_right_edges(reg_up, e_lo.onext, e_up.rprev, e, True)
                return True
            # Called from connect_right_vertex: split the edge, which it will splice.
            if EdgeSign(dst_up, event, isect) >= 0:
                self.above(reg_up).dirty = reg_up.dirty = True
                M.split_edge(e_up.sym)
                e_up.org.s, e_up.org.t = event.s, event.t
            if EdgeSign(dst_lo, event, isect) <= 0:
                reg_up.dirty = reg_lo.dirty = True
                M.split_edge(e_lo.sym)
                e_lo.org.s, e_lo.org.t = event.s, event.t
            return False

        # The general case: split both edges and splice them at the new vertex.
        M.split_edge(e_up.sym)
        M.split_edge(e_lo.sym)
        M.splice(e_lo.oprev, e_up)
        e_up.org.s, e_up.org.t = isect.s, isect.t
        e_up.org.pq_handle = self.pq.insert(e_up.org)
        self.get_intersect_data(e_up.org, org_up, dst_up, org_lo, dst_lo)
        self.above(reg_up).dirty = reg_up.dirty = reg_lo.dirty = True
        return False

    def walk_dirty_regions(self, reg_up: ActiveRegion) -> None:
        reg_lo = self.below(reg_up)
        while True:
            while reg_lo.dirty:
                reg_up = reg_lo
                reg_lo = self.below(reg_lo)
            if not reg_up.dirty:
                reg_lo = reg_up
                reg_up = self.above(reg_up)
                if reg_up is None or not reg_up.dirty:
                    return
            reg_up.dirty = False
            e_up, e_lo = reg_up.e_up, reg_lo.e_up
            if e_up.dst is not e_lo.dst:
                if self.check_for_left_splice(reg_up):
                    if reg_lo.fix_upper_edge:
                        self.delete_region(reg_lo)
                        M.delete(e_lo)
                        reg_lo = self.below(reg_up)
                        e_lo = reg_lo.e_up
                    elif reg_up.fix_upper_edge:
                        self.delete_region(reg_up)
                        M.delete(e_up)
                        reg_up = self.above(reg_lo)
                        e_up = reg_up.e_up
            if e_up.org is not e_lo.org:
                if (
                    e_up.dst is not e_lo.dst
                    and not reg_up.fix_upper_edge
                    and not reg_lo.fix_upper_edge
                    and (e_up.dst is self.event or e_lo.dst is self.event)
                ):
                    if self.check_for_intersect(reg_up):
                        return
                else:
                    self.check_for_right_splice(reg_up)
            if e_up.org is e_lo.org and e_up.dst is e_lo.dst:
                _add_winding(e_lo, e_up)
                self.delete_region(reg_up)
                M.delete(e_up)
                reg_up = self.above(reg_lo)

    # -- the sweep events -----------------------------------------------------------------------

    def connect_right_vertex(self, reg_up: ActiveRegion, e_bottom_left: HalfEdge) -> None:
        """An event with only left-going edges: join it to the unprocessed mesh by a
        temporary edge (fix_upper_edge) to the nearer chain."""
        e_top_left = e_bottom_left.onext
        reg_lo = self.below(reg_up)
        e_up, e_lo = reg_up.e_up, reg_lo.e_up
        degenerate = False
        if e_up.dst is not e_lo.dst:
            self.check_for_intersect(reg_up)
        if VertEq(e_up.org, self.event):
            M.splice(e_top_left.oprev, e_up)
            reg_up = self.top_left_region(reg_up)
            e_top_left = self.below(reg_up).e_up
            self.finish_left_regions(self.below(reg_up), reg_lo)
            degenerate = True
        if VertEq(e_lo.org, self.event):
            M.splice(e_bottom_left, e_lo.oprev)
            e_bottom_left = self.finish_left_regions(reg_lo, None)
            degenerate = True
        if degenerate:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)
            return
        e_new = e_lo.oprev if VertLeq(e_lo.org, e_up.org) else e_up
        e_new = M.connect(e_bottom_left.lprev, e_new)
        self.add_right_edges(reg_up, e_new, e_new.onext, e_new.onext, False)
        e_new.sym.active_region.fix_upper_edge = True
        self.walk_dirty_regions(reg_up)

    def connect_left_degenerate(self, reg_up: ActiveRegion, v_event: Vertex) -> None:
        """The event lies on an edge or vertex already processed."""
        e = reg_up.e_up
        if VertEq(e.org, v_event):
            self.splice_merge_vertices(e, v_event.an_edge)
            return
        if not VertEq(e.dst, v_event):
            M.split_edge(e.sym)
            if reg_up.fix_upper_edge:
                M.delete(e.onext)
                reg_up.fix_upper_edge = False
            M.splice(v_event.an_edge, e)
            self.sweep_event(v_event)
            return
        reg_up = self.top_right_region(reg_up)
        reg = self.below(reg_up)
        e_top_right = reg.e_up.sym
        e_top_left = e_last = e_top_right.onext
        if reg.fix_upper_edge:
            self.delete_region(reg)
            M.delete(e_top_right)
            e_top_right = e_top_left.oprev
        M.splice(v_event.an_edge, e_top_right)
        if not EdgeGoesLeft(e_top_left):
            e_top_left = None
        self.add_right_edges(reg_up, e_top_right.onext, e_last, e_top_left, True)

    def connect_left_vertex(self, v_event: Vertex) -> None:
        """An event with only right-going edges: split its region by an edge to the
        rightmost processed vertex of either chain, when the region is inside."""
        key = ActiveRegion(v_event.an_edge.sym)
        reg_up = self.dict.search(key).key
        if reg_up is None:
            return
        reg_lo = self.below(reg_up)
        if reg_lo is None:
            return
        e_up, e_lo = reg_up.e_up, reg_lo.e_up
        if EdgeSign(e_up.dst, v_event, e_up.org) == 0:
            self.connect_left_degenerate(reg_up, v_event)
            return
        reg = reg_up if VertLeq(e_lo.dst, e_up.dst) else reg_lo
        if reg_up.inside or reg.fix_upper_edge:
            if reg is reg_up:
                e_new = M.connect(v_event.an_edge.sym, e_up.lnext)
            else:
                e_new = M.connect(e_lo.dnext, v_event.an_edge).sym
            if reg.fix_upper_edge:
                self.fix_upper_edge(reg, e_new)
            else:
                self.compute_winding(self.add_region_below(reg_up, e_new))
            self.sweep_event(v_event)
        else:
            self.add_right_edges(reg_up, v_event.an_edge, v_event.an_edge, None, True)

    def sweep_event(self, v_event: Vertex) -> None:
        self.event = v_event
        e = v_event.an_edge
        while e.active_region is None:
            e = e.onext
            if e is v_event.an_edge:
                self.connect_left_vertex(v_event)
                return
        reg_up = self.top_left_region(e.active_region)
        reg = self.below(reg_up)
        e_top_left = reg.e_up
        e_bottom_left = self.finish_left_regions(reg, None)
        if e_bottom_left.onext is e_top_left:
            self.connect_right_vertex(reg_up, e_bottom_left)
        else:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)

    # -- the whole sweep ---------------------------------------------------------------------

    def add_sentinel(self, t: float) -> None:
        e = M.make_edge(self.mesh)
        e.org.s, e.org.t = _SENTINEL_COORD, t
        e.dst.s, e.dst.t = -_SENTINEL_COORD, t
        self.event = e.dst
        reg = ActiveRegion(e)
        reg.sentinel = True
        reg.node_up = self.dict.insert(reg)

    def remove_degenerate_edges(self) -> None:
        """Zero-length edges and contours of fewer than 3 vertices out."""
        e_head = self.mesh.e_head
        e = e_head.next
        while e is not e_head:
            e_next = e.next
            e_lnext = e.lnext
            if VertEq(e.org, e.dst) and e.lnext.lnext is not e:
                self.splice_merge_vertices(e_lnext, e)
                M.delete(e)
                e = e_lnext
                e_lnext = e.lnext
            if e_lnext.lnext is e:
                if e_lnext is not e:
                    if e_lnext is e_next or e_lnext is e_next.sym:
                        e_next = e_next.next
                    M.delete(e_lnext)
                if e is e_next or e is e_next.sym:
                    e_next = e_next.next
                M.delete(e)
            e = e_next

    def run(self) -> None:
        self.tess.fatal_error = False
        self.remove_degenerate_edges()
        for v in self.mesh.vertices():
            v.pq_handle = self.pq.insert(v)
        self.pq.init()
        self.add_sentinel(-_SENTINEL_COORD)
        self.add_sentinel(_SENTINEL_COORD)
        pq = self.pq
        while (v := pq.extract_min()) is not None:
            while True:
                v_next = pq.minimum()
                if v_next is None or not VertEq(v_next, v):
                    break
                v_next = pq.extract_min()
                self.splice_merge_vertices(v.an_edge, v_next.an_edge)
            self.sweep_event(v)
        while (reg := self.dict.head.next.key) is not None:
            self.delete_region(reg)
        remove_degenerate_faces(self.mesh)


def _divide(a: float, b: float) -> float:
    """a / b with IEEE's results for b == 0, as C divides."""
    if b == 0:
        return float("nan") if a == 0 or a != a else float("inf") if a > 0 else float("-inf")
    return a / b


def remove_degenerate_faces(mesh: M.Mesh) -> None:
    f = mesh.f_head.next
    while f is not mesh.f_head:
        f_next = f.next
        e = f.an_edge
        if e.lnext.lnext is e:
            _add_winding(e.onext, e)
            M.delete(e)
        f = f_next


def tessellate_mono_region(face: M.Face) -> None:
    """Triangles of a monotone region, from its right end leftwards (tessmono.c)."""
    up = face.an_edge
    while VertLeq(up.dst, up.org):
        up = up.lprev
    while VertLeq(up.org, up.dst):
        up = up.lnext
    lo = up.lprev
    while up.lnext is not lo:
        if VertLeq(up.dst, lo.org):
            while lo.lnext is not up and (
                EdgeGoesLeft(lo.lnext) or EdgeSign(lo.org, lo.dst, lo.lnext.dst) <= 0
            ):
                lo = M.connect(lo.lnext, lo).sym
            lo = lo.lprev
        else:
            while lo.lnext is not up and (
                EdgeGoesRight(up.lprev) or EdgeSign(up.dst, up.org, up.lprev.org) >= 0
            ):
                up = M.connect(up, up.lprev).sym
            up = up.lnext
    while lo.lnext.lnext is not up:
        lo = M.connect(lo.lnext, lo).sym


def tessellate_interior(mesh: M.Mesh) -> None:
    f = mesh.f_head.next
    while f is not mesh.f_head:
        f_next = f.next
        if f.inside:
            tessellate_mono_region(f)
        f = f_next


def set_winding_number(mesh: M.Mesh, value: int, keep_only_boundary: bool) -> None:
    """Inside regions' edges given winding ``value``, the others 0 (or, keeping only the
    boundary, deleted)."""
    e = mesh.e_head.next
    while e is not mesh.e_head:
        e_next = e.next
        if e.rface.inside != e.lface.inside:
            e.winding = value if e.lface.inside else -value
        elif not keep_only_boundary:
            e.winding = 0
        else:
            M.delete(e)
        e = e_next

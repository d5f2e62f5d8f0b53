"""libGLU 9.0's trim regions (``internals/arc.h``, ``bin.cc``, ``arctess.cc``,
``splitarcs.cc``, ``intersect.cc``, ``ccw.cc``): a region of the (s, t) domain is a bin
of Jordan arcs, each arc a piecewise-linear run of trim vertices, linked head to tail into
loops. A bin is split by an isoparametric line as libGLU splits it: arcs crossing the line
are cut there (a new vertex interpolated, or an existing one on the line), the pieces on
each side linked back into loops by new boundary arcs. A region is the untrimmed domain's
border (``border``) or the user's trim loops, their curves tessellated and every arc broken
into s- and t-monotone arcs first (``decompose``). Every coordinate is a float, as libGLU
computes it.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

F32 = np.float32
ARC_NONE, ARC_RIGHT, ARC_TOP, ARC_LEFT, ARC_BOTTOM = 0, 1, 2, 3, 4


class TrimError(Exception):
    """libGLU's longjmp out of the subdivider with a NURBS error number."""

    def __init__(self, number: int) -> None:
        super().__init__(number)
        self.number = number


class Arc:
    """A Jordan arc: its trim vertices ((s, t) float pairs), its loop neighbours (``prev``,
    ``next``), its bin link, its side, and libGLU's bezier, mark and tail flags."""

    __slots__ = ("prev", "next", "link", "pts", "side", "bezier", "mark", "itail", "curve")

    def __init__(self, side: int, pts: list | None = None) -> None:
        self.prev = self.next = self.link = None
        self.pts = pts
        self.side = side
        self.bezier = self.mark = self.itail = False
        self.curve: tuple | None = None  # a trim curve's Bezier segment: (points, mapdesc)

    def copy_with(self, pts: list) -> Arc:
        """Arc::Arc(jarc, pwlarc): the same flags, other vertices."""
        arc = Arc(self.side, pts)
        arc.bezier, arc.mark, arc.itail = self.bezier, self.mark, self.itail
        return arc

    def tail(self) -> tuple:
        return self.pts[0]

    def head(self) -> tuple:
        return self.next.pts[0]

    def append(self, other: Arc | None) -> Arc:
        if other is not None:
            self.next = other.next
            self.prev = other
            self.next.prev = self.prev.next = self
        else:
            self.next = self.prev = self
        return self


class Bin:
    """A list of arcs through their ``link``, the last added first."""

    def __init__(self) -> None:
        self.head: Arc | None = None
        self.current: Arc | None = None

    def add(self, arc: Arc) -> None:
        arc.link = self.head
        self.head = arc

    def remove(self) -> Arc | None:
        arc = self.head
        if arc is not None:
            self.head = arc.link
        return arc

    def __iter__(self):
        self.current = self.head
        while self.current is not None:
            arc = self.current
            self.current = arc.link
            yield arc

    def __bool__(self) -> bool:
        return self.head is not None

    def drain(self):
        while (arc := self.remove()) is not None:
            yield arc

    def remove_this(self, arc: Arc) -> None:
        """Bin::remove_this_arc."""
        previous, item = None, self.head
        while item is not None and item is not arc:
            previous, item = item, item.link
        if item is None:
            return
        if item is self.current:
            self.current = item.link
        if previous is None:
            self.head = item.link
        else:
            previous.link = item.link

    def markall(self) -> None:
        for arc in self:
            arc.mark = True

    def adopt(self) -> None:
        """Each arc left here joins the bin of the first arc after it in its loop that is
        in another bin."""
        self.markall()
        for orphan in self.drain():
            parent = orphan.next
            while parent is not orphan:
                if not parent.mark:
                    orphan.link = parent.link
                    parent.link = orphan
                    orphan.mark = False
                    break
                parent = parent.next


def bezier(arc: Arc, s1: F32, s2: F32, t1: F32, t2: F32) -> None:
    """ArcTessellator::bezier: an untessellated border arc, its two end points."""
    arc.pts = [(F32(s1), F32(t1)), (F32(s2), F32(t2))]
    arc.bezier = True


def _steps(large: F32, small: F32, rate: F32) -> int:
    with np.errstate(all="ignore"):
        return max(1, 1 + c_int(F32(F32(large - small) / rate)))


def c_int(value: F32) -> int:
    """C's (int) of a float on x86-64: truncated, INT_MIN for NaN and out of range."""
    x = float(value)
    return int(x) if -(2.0**31) < x < 2.0**31 else -(2**31)


def pwl_side(arc: Arc, side: int, fixed: F32, a: F32, b: F32, rate: F32) -> None:
    """ArcTessellator's pwl_left / pwl_right / pwl_top / pwl_bottom: the side from ``a`` to
    ``b`` (t for left and right, s for top and bottom) at ``fixed`` in the other, in steps of
    at most ``rate``, accumulated from the low end."""
    low, high = (b, a) if side in (ARC_LEFT, ARC_TOP) else (a, b)
    n = _steps(high, low, rate)
    with np.errstate(all="ignore"):
        step = F32(F32(high - low) / F32(n))
        values = []
        value = F32(low)
        for _ in range(n):
            values.append(value)
            value = F32(value + step)
    if side in (ARC_LEFT, ARC_TOP):  # descending: the high end first, exact
        values = [F32(high), *values[::-1]]
    else:
        values = [*values, F32(high)]
    if side in (ARC_LEFT, ARC_RIGHT):
        arc.pts = [(F32(fixed), v) for v in values]
    else:
        arc.pts = [(v, F32(fixed)) for v in values]
    arc.bezier = False
    arc.side = side


def border(smin: F32, smax: F32, tmin: F32, tmax: F32) -> Bin:
    """Subdivider::makeBorderTrim: the domain's border as four bezier arcs, one loop."""
    region = Bin()
    previous = None
    for side, s1, s2, t1, t2 in (
        (ARC_BOTTOM, smin, smax, tmin, tmin),
        (ARC_RIGHT, smax, smax, tmin, tmax),
        (ARC_TOP, smax, smin, tmax, tmax),
        (ARC_LEFT, smin, smin, tmax, tmin),
    ):
        arc = Arc(side)
        bezier(arc, s1, s2, t1, t2)
        region.add(arc)
        previous = arc.append(previous)
    return region


def area(a: tuple, b: tuple, c: tuple) -> F32:
    """polyUtil's area: twice the signed area of a, b, c."""
    return F32(F32(F32(b[0] - a[0]) * F32(c[1] - a[1])) - F32(F32(c[0] - a[0]) * F32(b[1] - a[1])))


def _ccw(a: tuple, b: tuple, c: tuple) -> int:
    """Subdivider::ccw: 1 counter-clockwise, 0 clockwise, -1 ill-conditioned."""
    d = F32(
        F32(F32(a[0] * F32(b[1] - c[1])) + F32(b[0] * F32(c[1] - a[1])))
        + F32(c[0] * F32(a[1] - b[1]))
    )
    if abs(float(d)) < 0.0001:
        return -1
    return 0 if d < 0.0 else 1


def _bbox(sa: F32, sb: F32, sc: F32) -> int:
    if sa < sb:
        return -1 if sc <= sa else (1 if sb <= sc else 0)
    if sa > sb:
        return 1 if sc >= sa else (-1 if sb >= sc else 0)
    return 1 if sc > sa else (-1 if sb > sc else 0)


def ccw_turn(j1: Arc, j2: Arc, p: int, right: bool) -> int:
    """Subdivider::ccwTurn_sr / _sl (p 0) and _tr / _tl (p 1, their answers the other way):
    whether the turn from arc j1 into j2 at their common vertex is counter-clockwise."""
    q = 1 - p
    flip = p == 1  # the t forms answer as the s forms' opposite
    v1, v1last, v2, v2last = len(j1.pts) - 1, 0, 0, len(j2.pts) - 1
    a, b = j1.pts, j2.pts
    v1n, v2n = v1 - 1, v2 + 1

    def answer(value: int) -> int:
        return value ^ 1 if flip else value

    if a[v1][p] == a[v1n][p] and b[v2][p] == b[v2n][p]:
        return 0
    if right:
        if b[v2n][p] < b[v2][p] or a[v1n][p] < a[v1][p]:
            raise TrimError(28)
    elif b[v2n][p] > b[v2][p] or a[v1n][p] > a[v1][p]:
        raise TrimError(28)
    before = 0 if right else 1  # (j1's vertex below j2's in the other coordinate)
    if a[v1][q] < b[v2][q]:
        return answer(before)
    if a[v1][q] > b[v2][q]:
        return answer(1 - before)
    while True:
        first = a[v1n][p] < b[v2n][p] if right else a[v1n][p] > b[v2n][p]
        second = a[v1n][p] > b[v2n][p] if right else a[v1n][p] < b[v2n][p]
        if first:
            box = (
                _bbox(b[v2][q], b[v2n][q], a[v1n][q])
                if right
                else _bbox(b[v2n][q], b[v2][q], a[v1n][q])
            )
            if box == 0:
                sgn = _ccw(a[v1n], b[v2], b[v2n])
                if sgn != -1:
                    return sgn
                v1 = v1n
                v1n -= 1
                if v1 == v1last:
                    return 0
                continue
            return answer(before if box == -1 else 1 - before)
        if second:
            box = (
                _bbox(a[v1][q], a[v1n][q], b[v2n][q])
                if right
                else _bbox(a[v1n][q], a[v1][q], b[v2n][q])
            )
            if box == 0:
                sgn = _ccw(a[v1n], a[v1], b[v2n])
                if sgn != -1:
                    return sgn
                v2 = v2n
                v2n += 1
                if v2 == v2last:
                    return 0
                continue
            return answer(1 - before if box == -1 else before)
        if a[v1n][q] < b[v2n][q]:
            return answer(before)
        if a[v1n][q] > b[v2n][q]:
            return answer(1 - before)
        v2 = v2n
        v2n += 1
        if v2 == v2last:
            return 0


class Splitter:
    """The part of libGLU's Subdivider that splits bins: its arc type (new boundary arcs
    bezier or tessellated at ``stepsizes``) and whether an edge cut shows its degenerate
    triangle (``triangle``, the backend's)."""

    def __init__(self, triangle: Callable[[tuple, tuple, tuple], None]) -> None:
        self.triangle = triangle
        self.bezier_arcs = True
        self.degenerate = False
        self.stepsizes = [F32(0.0)] * 4

    # -- cutting an arc (intersect.cc) ------------------------------------------------------

    def arc_split(self, arc: Arc, param: int, value: F32, increasing: bool) -> None:
        v = arc.pts
        n = len(v)
        if increasing:
            low, high = 0, n - 1
            while high - low > 1:
                mid = (high + low) // 2
                if v[mid][param] > value:
                    high = mid
                elif v[mid][param] < value:
                    low = mid
                else:
                    self._cut_at_vertex(arc, mid)
                    return
            lower, upper, i, j = low, high, high, low
        else:
            high, low = 0, n - 1
            while low - high > 1:
                mid = (high + low) // 2
                if v[mid][param] > value:
                    high = mid
                elif v[mid][param] < value:
                    low = mid
                else:
                    self._cut_at_vertex(arc, mid)
                    return
            lower, upper, i, j = low, high, low, high
        new = _interpolate(v[lower], v[upper], param, value)
        if self.degenerate:
            self.triangle(v[i], new, v[j])
        piece = arc.copy_with([new, *v[i:]])
        arc.pts = [*v[: j + 1], new]
        _insert_after(arc, piece)

    @staticmethod
    def _cut_at_vertex(arc: Arc, index: int) -> None:
        piece = arc.copy_with(arc.pts[index:])
        arc.pts = arc.pts[: index + 1]
        _insert_after(arc, piece)

    # -- splitting a bin (splitarcs.cc, intersect.cc's partition and classify) --------------

    def split(self, source: Bin, left: Bin, right: Bin, param: int, value: F32) -> None:
        intersections, unknown = Bin(), Bin()
        self._partition(source, left, intersections, right, unknown, param, value)
        arcs = list(intersections.drain())
        if len(arcs) % 2:
            raise TrimError(29)
        _qsort(arcs, lambda a, b: self._compare(a, b, param))
        check = self._check_s if param == 0 else self._check_t
        for k in range(0, len(arcs), 2):
            check(arcs[k], arcs[k + 1])
        for k in range(0, len(arcs), 2):
            self._join(left, right, arcs[k], arcs[k + 1], param)
        for arc in arcs:
            if arc.head()[param] <= value and arc.tail()[param] <= value:
                left.add(arc)
            else:
                right.add(arc)
        unknown.adopt()

    def _partition(
        self,
        source: Bin,
        left: Bin,
        intersections: Bin,
        right: Bin,
        unknown: Bin,
        param: int,
        value: F32,
    ) -> None:
        head_left, head_right, tail_left, tail_right = Bin(), Bin(), Bin(), Bin()
        for arc in source.drain():
            tdiff = F32(arc.tail()[param] - value)
            hdiff = F32(arc.head()[param] - value)
            if tdiff > 0.0:
                if hdiff > 0.0:
                    right.add(arc)
                elif hdiff == 0.0:
                    tail_right.add(arc)
                else:
                    self.arc_split(arc, param, value, False)
                    tail_right.add(arc)
                    head_left.add(arc.next)
            elif tdiff == 0.0:
                if hdiff > 0.0:
                    head_right.add(arc)
                elif hdiff == 0.0:
                    unknown.add(arc)
                else:
                    head_left.add(arc)
            elif hdiff > 0.0:
                self.arc_split(arc, param, value, True)
                tail_left.add(arc)
                head_right.add(arc.next)
            elif hdiff == 0.0:
                tail_left.add(arc)
            else:
                left.add(arc)
        self._classify(head_left, intersections, left, value, param, head=True, on_left=True)
        self._classify(tail_left, intersections, left, value, param, head=False, on_left=True)
        self._classify(head_right, intersections, right, value, param, head=True, on_left=False)
        self._classify(tail_right, intersections, right, value, param, head=False, on_left=False)

    def _classify(
        self, arcs: Bin, inside: Bin, out: Bin, value: F32, p: int, head: bool, on_left: bool
    ) -> None:
        """classify_headonleft_s and its seven siblings: each arc touching the line goes to
        the intersections or stays on its side."""
        q = 1 - p
        for j in arcs.drain():
            if head:  # tail on the line: the arc before decides
                j.itail = True
                other = j.prev
                diff = F32(other.tail()[p] - value)
                turn = (other, j)
            else:  # head on the line: the arc after decides
                j.itail = False
                other = j.next
                diff = F32(other.head()[p] - value)
                turn = (j, other)
            if diff == 0.0:  # it ends on the line too: the way it runs decides
                descending = bool(other.tail()[q] > other.head()[q])
                goes_in = descending == on_left if p == 0 else descending != on_left
            elif (diff > 0.0) == on_left:  # it is across the line
                goes_in = not head
            else:
                goes_in = not ccw_turn(*turn, p, right=not on_left)
            (inside if goes_in else out).add(j)

    def _compare(self, a: Arc, b: Arc, param: int) -> int:
        """ArcSdirSorter / ArcTdirSorter::qscmp."""
        q = 1 - param
        v1 = 0 if a.itail else len(a.pts) - 1
        v2 = 0 if b.itail else len(b.pts) - 1
        diff = F32(a.pts[v1][q] - b.pts[v2][q])
        sign = 1 if param == 0 else -1
        if diff < 0.0:
            return -sign
        if diff > 0.0:
            return sign
        if v1 == 0:
            if b.tail()[param] < a.tail()[param]:
                return 1 if ccw_turn(b, a, param, right=False) else -1
            return -1 if ccw_turn(b, a, param, right=True) else 1
        if b.head()[param] < a.head()[param]:
            return -1 if ccw_turn(a, b, param, right=False) else 1
        return 1 if ccw_turn(a, b, param, right=True) else -1

    @staticmethod
    def _check_s(a: Arc, b: Arc) -> None:
        if not a.tail()[0] < a.head()[0] or not b.tail()[0] > b.head()[0]:
            raise TrimError(28)

    @staticmethod
    def _check_t(a: Arc, b: Arc) -> None:
        if not a.tail()[1] < a.head()[1] or not b.tail()[1] > b.head()[1]:
            raise TrimError(28)

    def _join(self, left: Bin, right: Bin, j1: Arc, j2: Arc, param: int) -> None:
        """join_s / join_t: two new boundary arcs along the line between the cut arcs."""
        if not j1.itail:
            j1 = j1.next
        if not j2.itail:
            j2 = j2.next
        if param == 0:
            s, t1, t2 = j1.tail()[0], j1.tail()[1], j2.tail()[1]
            if t1 == t2:
                _simple_link(j1, j2)
                return
            up, down = Arc(ARC_RIGHT), Arc(ARC_LEFT)
            if self.bezier_arcs:
                bezier(up, s, s, t1, t2)
                bezier(down, s, s, t2, t1)
            else:
                pwl_side(up, ARC_RIGHT, s, t1, t2, self.stepsizes[0])
                pwl_side(down, ARC_LEFT, s, t2, t1, self.stepsizes[2])
        else:
            s1, s2, t = j1.tail()[0], j2.tail()[0], j1.tail()[1]
            if s1 == s2:
                _simple_link(j1, j2)
                return
            up, down = Arc(ARC_TOP), Arc(ARC_BOTTOM)
            if self.bezier_arcs:
                bezier(up, s1, s2, t, t)
                bezier(down, s2, s1, t, t)
            else:
                pwl_side(up, ARC_TOP, t, s1, s2, self.stepsizes[1])
                pwl_side(down, ARC_BOTTOM, t, s2, s1, self.stepsizes[3])
        up.next, down.next = j2, j1
        up.prev, down.prev = j1.prev, j2.prev
        down.next.prev = down
        up.next.prev = up
        down.prev.next = down
        up.prev.next = up
        left.add(up)
        right.add(down)


def _interpolate(low: tuple, high: tuple, p: int, value: F32) -> tuple:
    """vert_interp: the point of the edge at ``value`` in coordinate p."""
    q = 1 - p
    if low[q] != high[q]:
        with np.errstate(all="ignore"):
            ratio = F32(F32(value - low[p]) / F32(high[p] - low[p]))
            other = F32(low[q] + F32(ratio * F32(high[q] - low[q])))
    else:
        other = low[q]
    return (F32(value), other) if p == 0 else (other, F32(value))


def _insert_after(arc: Arc, piece: Arc) -> None:
    piece.next = arc.next
    piece.next.prev = piece
    arc.next = piece
    piece.prev = arc


def _simple_link(j1: Arc, j2: Arc) -> None:
    tmp = j2.prev
    j2.prev = j1.prev
    j1.prev = tmp
    j2.prev.next = j2
    j1.prev.next = j1


def _qsort(items: list, compare: Callable[[Arc, Arc], int]) -> None:
    """libGLU's Sorter::qs1 (the historical Unix qsort), in place."""

    def rotate(i: int, j: int, k: int) -> None:  # qstexc: i <- k, k <- j, j <- i
        tmp = items[i]
        items[i] = items[k]
        items[k] = items[j]
        items[j] = tmp

    def qs1(a: int, end: int) -> None:
        while True:
            n = end - a
            if n <= 1:
                return
            lp = hp = a + n // 2
            i, j = a, end - 1
            while True:
                if i < lp:
                    c = compare(items[i], items[lp])
                    if c == 0:
                        lp -= 1
                        items[i], items[lp] = items[lp], items[i]
                        continue
                    if c < 0:
                        i += 1
                        continue
                moved = False
                while j > hp:
                    c = compare(items[hp], items[j])
                    if c == 0:
                        hp += 1
                        items[hp], items[j] = items[j], items[hp]
                        continue
                    if c > 0:
                        if i == lp:
                            hp += 1
                            rotate(i, hp, j)
                            i = lp = lp + 1
                            continue
                        items[i], items[j] = items[j], items[i]
                        j -= 1
                        i += 1
                        moved = True
                        break
                    j -= 1
                if moved:
                    continue
                if i == lp:
                    if lp - a >= end - hp:
                        qs1(hp + 1, end)
                        end = lp
                    else:
                        qs1(a, lp)
                        a = hp + 1
                    break
                lp -= 1
                rotate(j, lp, i)
                j = hp = hp - 1

    qs1(0, len(items))


# -- trim loops (monotonizer.cc, arctess.cc's tessellateLinear and tessellateNonlinear) ------


def _power_coefficients(points: np.ndarray, coord: int) -> list:
    """ArcTessellator::trim_power_coeffs: the Bezier coordinate in the power basis."""
    order = len(points)
    out = []
    for row in range(order):
        total = F32(0.0)
        for k in range(order):
            c = (-1) ** (row + k + order - 1) if k <= order - 1 - row else 0
            m = c * math.comb(order - 1, row) * math.comb(order - 1 - row, k) if c else 0
            total = F32(total + F32(F32(m) * points[k, coord]))
        out.append(total)
    return out


def tessellate_curve(arc: Arc, geo_step: F32, velocity: Callable[..., F32]) -> None:
    """Subdivider::tessellate of a trim curve's Bezier segment: a line in steps of
    ``geo_step``; a curve in steps of its parameter of at most ``geo_step`` over its largest
    velocity, as many as its control points' extent allows."""
    points, mapdesc = arc.curve
    rational = mapdesc.rational
    with np.errstate(all="ignore"):
        top = velocity(points, mapdesc)
        arc_step = F32(1.0 / float(top)) if top > 1.0 else F32(1.0)
        if len(points) == 2:
            (s1, t1), (s2, t2) = (_point(p, rational) for p in points)
            if s1 == s2:
                side = ARC_RIGHT if t1 < t2 else ARC_LEFT
                pwl_side(arc, side, s1, t1, t2, geo_step)
            elif t1 == t2:
                side = ARC_BOTTOM if s1 < s2 else ARC_TOP
                pwl_side(arc, side, t1, s1, s2, geo_step)
            else:
                _pwl(arc, s1, s2, t1, t2, geo_step)
            return
        step = F32(geo_step * arc_step)
        lows, highs = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
        size = F32(highs[0] - lows[0])
        if size < F32(highs[1] - lows[1]):
            size = F32(highs[1] - lows[1])
        n = max(c_int(F32(size / step)), 1)
        dp = F32(1.0 / n)
        coeffs = [_power_coefficients(points, c) for c in range(3 if rational else 2)]
        pts = [_point(points[0], rational)]
        for k in range(1, n):
            p = F32(dp * F32(k))
            values = []
            for c in coeffs:
                x = c[0]
                for term in c[1:]:
                    x = F32(F32(x * p) + term)
                values.append(x)
            if rational:
                pts.append((F32(values[0] / values[2]), F32(values[1] / values[2])))
            else:
                pts.append((values[0], values[1]))
        pts.append(_point(points[-1], rational))
    arc.pts = pts


def _point(p: np.ndarray, rational: bool) -> tuple:
    if rational:
        with np.errstate(all="ignore"):
            return (F32(p[0] / p[2]), F32(p[1] / p[2]))
    return (F32(p[0]), F32(p[1]))


def _pwl(arc: Arc, s1: F32, s2: F32, t1: F32, t2: F32, rate: F32) -> None:
    """ArcTessellator::pwl: a slanted line in equal steps."""
    sn = 1 + c_int(F32(F32(abs(F32(s2 - s1))) / rate))
    tn = 1 + c_int(F32(F32(abs(F32(t2 - t1))) / rate))
    n = max(1, max(sn, tn))
    ds, dt = F32(F32(s2 - s1) / F32(n)), F32(F32(t2 - t1) / F32(n))
    pts = []
    for _ in range(n):
        pts.append((s1, t1))
        s1, t1 = F32(s1 + ds), F32(t1 + dt)
    arc.pts = [*pts, (F32(s2), F32(t2))]
    arc.bezier = False
    arc.side = ARC_NONE


def _disconnected(arc: Arc) -> bool:
    """Arc::isDisconnected: whether the arc does not start where the one before ends (the
    two points averaged when they nearly meet)."""
    if arc.pts is None or arc.prev.pts is None:
        return False
    p0, p1 = arc.pts[0], arc.prev.pts[-1]
    for k in (0, 1):
        if F32(p0[k] - p1[k]) > 0.00001 or F32(p1[k] - p0[k]) > 0.00001:
            return True
    mid = tuple(F32(float(F32(p1[k] + p0[k])) * 0.5) for k in (0, 1))
    arc.pts[0] = mid
    arc.prev.pts[-1] = mid
    return False


def decompose(region: Bin, geo_step: F32, velocity: Callable[..., F32]) -> None:
    """Subdivider::decompose: the trim curves tessellated, every arc broken into s- and
    t-monotone arcs (degenerate ones dropped); TrimError 31 for a loop not closed."""
    for arc in region:
        if arc.pts is None:
            tessellate_curve(arc, geo_step, velocity)
            if _disconnected(arc) or _disconnected(arc.next):
                raise TrimError(31)
    for arc in region:
        _monotonize(arc, region)


def _direction(diff: F32) -> int:
    return 0 if diff == 0 else (-1 if diff < 0.0 else 1)


def _monotonize(arc: Arc, region: Bin) -> None:
    v = arc.pts
    side = arc.side
    sdir = tdir = None
    degenerate = True
    first = 0
    current = arc
    last = len(v) - 1
    for i in range(last):
        still = True
        change = False
        for k in (0, 1):
            d = _direction(F32(v[i + 1][k] - v[i][k]))
            if k == 0:
                if sdir != d:
                    sdir, change = d, True
            elif tdir != d:
                tdir, change = d, True
            if d != 0:
                still = False
        if change:
            if not degenerate:
                current.pts = v[first : i + 1]
                current = Arc(side).append(current)
                region.add(current)
            first = i
            degenerate = still
    current.pts = v[first : last + 1]
    if degenerate:
        current.prev.next = current.next
        current.next.prev = current.prev
        region.remove_this(current)

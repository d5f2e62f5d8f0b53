"""A NURBS knot vector checked and its spline converted into Bezier segments by knot
insertion, as libGLU 9.0's ``Knotvector::validate`` and ``Quilt::toBezier``
(``internals/knotvector.cc``, ``tobezier.cc``) do it for a curve or a surface, in float arithmetic
operation for operation, so that the segments' control points are libGLU's to the bit."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

F32 = np.float32
MAXORDER = 24  # libGLU's largest spline order
_TOLERANCE = 1.0e-5  # knots closer than this coincide


def identical(x: np.float32, y: np.float32) -> bool:
    """libGLU's ``identical``: one-sided, x - y below the tolerance."""
    return float(F32(x - y)) < _TOLERANCE


def validate(knots: np.ndarray, order: int) -> int:
    """0, or the number of the GLU_NURBS_ERROR the knot vector makes (1 to 5)."""
    last = len(knots) - 1
    if not 1 <= order <= MAXORDER:
        return 1  # spline order un-supported
    if len(knots) < 2 * order:
        return 2  # too few knots
    if identical(knots[last - (order - 1)], knots[order - 1]):
        return 3  # valid knot range is empty
    if any(knots[i] > knots[i + 1] for i in range(last)):
        return 4  # decreasing knot sequence
    multi = 1
    for k in range(last, 0, -1):  # the first knot is not counted
        if float(F32(knots[k] - knots[k - 1])) < _TOLERANCE:
            multi += 1
            continue
        if multi > order:
            return 5  # knot multiplicity greater than the order
        multi = 1
    return 5 if multi > order else 0


@dataclass
class Quilt:
    """A spline as Bezier segments (libGLU's one-dimensional ``Quilt``): segment i's
    ``order`` control points start at point ``offset + i * order`` of ``points`` (one row
    of ``ncoords`` floats each) and span ``breakpoints[i]`` to ``breakpoints[i + 1]``."""

    type: int
    points: np.ndarray
    order: int
    offset: int
    breakpoints: list

    @property
    def width(self) -> int:
        return len(self.breakpoints) - 1

    def segment(self, index: int) -> np.ndarray:
        start = self.offset + index * self.order
        return self.points[start : start + self.order]


def _control_points(
    control: np.ndarray, stride: int, ncoords: int, first: int, count: int
) -> np.ndarray:
    """``count`` points of ``ncoords`` floats from point ``first`` of ``control`` read with
    ``stride`` floats between points (zeros past the end: what C would read is not known)."""
    index = (first + np.arange(count))[:, None] * stride + np.arange(ncoords)
    inside = (index >= 0) & (index < len(control))
    points = np.zeros(index.shape, F32)
    points[inside] = control[index[inside]]
    return points


@dataclass
class _Knotspec:
    """One dimension's knot insertion (libGLU's Knotspec after ``select``): the breakpoints
    ([value, multiplicity, deficit]), the blending factors, and which control points are
    read (``preoffset``, ``prewidth``) and where the Bezier points land (``postoffset``,
    ``postwidth``)."""

    breaks: list
    factors: list
    preoffset: int
    prewidth: int
    postoffset: int
    postwidth: int

    @property
    def size(self) -> int:
        return max(self.postwidth + self.postoffset, self.prewidth)

    def insert(self, points: np.ndarray) -> None:
        """The knots inserted along the first axis of ``points``, in place."""
        _insert(
            points,
            self.factors,
            self.breaks,
            self.prewidth - 1,
            self.postwidth + self.postoffset - 1,
        )


def _knotspec(knots: np.ndarray, order: int) -> _Knotspec:
    """libGLU's Knotspec ``preselect``, ``select`` (``breakpoints``, ``knots``,
    ``factors``) of a validated knot vector of float32 ``knots``."""
    n = len(knots)
    # preselect: klast after the knots of the last breakpoint, kfirst after the first's.
    klast, kval = n - order, knots[n - order]
    while klast != n and identical(knots[klast], kval):
        klast += 1
    kfirst, kval = order - 1, knots[order - 1]
    while kfirst != n and identical(knots[kfirst], kval):
        kfirst += 1
    k = kfirst - 1
    while k >= 0 and identical(kval, knots[k]):
        k -= 1
    # breakpoints: [value, multiplicity, deficit], the first with the first knots' count
    breaks = [[kval, kfirst - (k + 1), 0]]
    kleft = kright = kfirst
    while kright != klast:
        if identical(knots[kright], breaks[-1][0]):
            breaks[-1][1] += 1
        else:
            breaks[-1][2] = order - breaks[-1][1]
            breaks.append([knots[kright], 1, 0])
        kright += 1
    breaks[-1][2] = order - breaks[-1][1]
    bend = len(breaks) - 1
    # knots: the subsequence the insertion works on
    out = [knots[i] for i in range(kleft - order, kright + breaks[bend][2])]
    # factors: each inserted knot's blending factors, the last breakpoint first
    factors = []
    mid = (len(out) - 1) - order + breaks[bend][1]
    with np.errstate(all="ignore"):
        for value, multi, deficit in reversed(breaks):
            mid -= multi
            inserted = deficit - 1
            if inserted <= 0:
                continue
            kf = (mid - inserted) + (order - 1)
            for kl in range(kf + inserted, kf, -1):
                kh = mid
                for kt in range(kl, kf, -1):
                    factors.append(F32(F32(value - out[kh]) / F32(out[kt] - out[kh])))
                    kh -= 1
                out[kl] = value
    postoffset = breaks[0][2] - 1 if breaks[0][2] > 1 else 0
    return _Knotspec(breaks, factors, kleft - order, len(out) - order, postoffset, bend * order)


def to_bezier(
    type: int, knots: np.ndarray, control: np.ndarray, stride: int, order: int, ncoords: int
) -> Quilt:
    """The Bezier segments of the spline (a validated knot vector of float32 ``knots``,
    float32 ``control`` points ``stride`` floats apart): libGLU's Knotspec ``copy`` and
    ``insert`` after its selection."""
    spec = _knotspec(knots, order)
    points = np.zeros((spec.size, ncoords), F32)
    points[: spec.prewidth] = _control_points(
        control, stride, ncoords, spec.preoffset, spec.prewidth
    )
    spec.insert(points)
    return Quilt(type, points, order, spec.postoffset, [b[0] for b in spec.breaks])


@dataclass
class Quilt2:
    """A surface spline as Bezier patches (libGLU's two-dimensional ``Quilt``): patch (i, j)
    is the ``orders`` control points from ``offsets + (i, j) * orders`` of ``points`` (s,
    t, coordinates) over ``breakpoints[0][i:i + 2]`` by ``breakpoints[1][j:j + 2]``."""

    type: int
    points: np.ndarray
    orders: tuple
    offsets: tuple
    breakpoints: tuple

    def widths(self, axis: int) -> int:
        return len(self.breakpoints[axis]) - 1

    def patch(self, i: int, j: int) -> np.ndarray:
        (so, to), (s0, t0) = self.orders, self.offsets
        return self.points[s0 + i * so : s0 + (i + 1) * so, t0 + j * to : t0 + (j + 1) * to]


def to_bezier_2d(
    type: int,
    knots: tuple,
    control: np.ndarray,
    strides: tuple,
    orders: tuple,
    ncoords: int,
) -> Quilt2:
    """The Bezier patches of a surface spline (``knots``, ``strides`` and ``orders`` in s
    and t): the knots inserted in s for every t, then in t (Splinespec::transform's order),
    each a linear blend of whole points, as libGLU's Knotspec::insert makes them."""
    specs = [_knotspec(k, o) for k, o in zip(knots, orders, strict=True)]
    s, t = specs
    index = (
        (s.preoffset + np.arange(s.prewidth))[:, None, None] * strides[0]
        + (t.preoffset + np.arange(t.prewidth))[None, :, None] * strides[1]
        + np.arange(ncoords)
    )
    inside = (index >= 0) & (index < len(control))
    points = np.zeros((s.size, t.size, ncoords), F32)
    block = np.zeros(index.shape, F32)
    block[inside] = control[index[inside]]
    points[: s.prewidth, : t.prewidth] = block
    s.insert(points)
    t.insert(points.transpose(1, 0, 2))
    breakpoints = tuple([b[0] for b in spec.breaks] for spec in specs)
    return Quilt2(type, points, tuple(orders), (s.postoffset, t.postoffset), breakpoints)


def _insert(points: np.ndarray, factors: list, breaks: list, src: int, dst: int) -> None:
    """libGLU's Knotspec::insert: from the last point down, each breakpoint's deficit of
    knots inserted, the points moved up to their Bezier places."""
    fptr = iter(factors)

    def blend(p1: int, p2: int) -> None:
        a = next(fptr)
        points[p1] = a * points[p1] + F32(1.0 - float(a)) * points[p2]

    with np.errstate(all="ignore"):
        pend = src - breaks[-1][2]
        while src != pend:
            p1 = src
            for p2 in range(src - 1, pend, -1):
                blend(p1, p2)
                p1 = p2
            pend += 1
        for _value, multi, deficit in reversed(breaks[:-1]):
            for _ in range(multi):
                points[dst] = points[src]
                dst -= 1
                src -= 1
            pend = src - deficit
            while src != pend:
                points[dst] = points[src]
                p1 = src
                for p2 in range(src - 1, pend, -1):
                    blend(p1, p2)
                    p1 = p2
                pend += 1
                dst -= 1

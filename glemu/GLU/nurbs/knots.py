"""A NURBS knot vector checked and its spline converted into Bezier segments by knot
insertion, as libGLU 9.0's ``Knotvector::validate`` and ``Quilt::toBezier``
(``internals/knotvector.cc``, ``tobezier.cc``) do it for a curve, in float arithmetic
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


def to_bezier(
    type: int, knots: np.ndarray, control: np.ndarray, stride: int, order: int, ncoords: int
) -> Quilt:
    """The Bezier segments of the spline (a validated knot vector of float32 ``knots``,
    float32 ``control`` points ``stride`` floats apart): libGLU's Knotspec ``preselect``,
    ``select`` (``breakpoints``, ``knots``, ``factors``), ``copy`` and ``insert``."""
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
    preoffset = kleft - order
    postwidth = bend * order
    prewidth = len(out) - order
    postoffset = breaks[0][2] - 1 if breaks[0][2] > 1 else 0
    # copy the points the segments come from, then insert the knots in place
    points = np.zeros((max(postwidth + postoffset, prewidth), ncoords), F32)
    points[:prewidth] = _control_points(control, stride, ncoords, preoffset, prewidth)
    _insert(points, factors, breaks, prewidth - 1, postwidth + postoffset - 1)
    return Quilt(type, points, order, postoffset, [b[0] for b in breaks])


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

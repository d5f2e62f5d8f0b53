"""How libGLU 9.0 draws a NURBS curve once it is Bezier segments (``internals/curvesub.cc``,
``curvelist.cc``, ``curve.cc``, ``mapdesc.cc``, ``mapdescv.cc``, ``backend.cc``): for each
span between breakpoints, each quilt's segment is loaded as a map, and the span is
subdivided (at most ``maxsubdivisions`` times, halving) until the step its sampling method
asks for (from the control points in sampling space: pixels under the default
GLU_PATH_LENGTH) is no smaller than the span over GLU_U_STEP; then the span is evaluated
as a grid of ``1 + span / step`` steps. In float arithmetic, as libGLU computes it, so that
the grid counts are libGLU's."""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from .knots import F32, Quilt

MAXCOORDS = 5
CULL_TRIVIAL_REJECT, CULL_TRIVIAL_ACCEPT, CULL_ACCEPT = 0, 1, 2
N_NOSAMPLING, N_FIXEDRATE, N_DOMAINDISTANCE = 0.0, 3.0, 2.0
N_PARAMETRICDISTANCE, N_PATHLENGTH, N_SURFACEAREA = 5.0, 6.0, 7.0
N_OBJECTSPACE_PARA, N_OBJECTSPACE_PATH = 8.0, 9.0
RANGE_SAMPLING = (
    N_PARAMETRICDISTANCE,
    N_PATHLENGTH,
    N_SURFACEAREA,
    N_OBJECTSPACE_PARA,
    N_OBJECTSPACE_PATH,
)


class Mapdesc:
    """libGLU's map description of one map type, with Mapdesc's defaults."""

    def __init__(self, rational: int, ncoords: int) -> None:
        self.rational = bool(rational)
        self.ncoords = ncoords
        self.hcoords = ncoords + (0 if rational else 1)
        self.inhcoords = ncoords - (1 if rational else 0)
        self.pixel_tolerance = F32(1.0)
        self.error_tolerance = F32(1.0)
        self.culling = F32(0.0)
        self.sampling_method = F32(N_NOSAMPLING)
        self.s_steps = self.t_steps = self.maxrate = F32(0.0)
        self.smat = np.eye(self.hcoords, dtype=F32)
        self.cmat = np.eye(self.hcoords, dtype=F32)

    def set_steps(self, u: bool, value: np.float32) -> None:
        """GLU_U_STEP's count (``u``) or GLU_V_STEP's."""
        value = max(value, F32(0.0))  # (a negative count is 0)
        if u:
            self.s_steps = self.maxrate = value
        else:
            self.t_steps = value


class Backend(Protocol):
    """What libGLU's Backend does with a curve: its GL calls, or its callbacks."""

    def begin_curve(self) -> None: ...
    def map(self, quilt: Quilt, index: int, low: Any, high: Any, ncoords: int) -> None: ...
    def grid(self, low: Any, high: Any, nu: int) -> None: ...
    def mesh(self, start: int, n: int) -> None: ...
    def end_curve(self) -> None: ...


def c_long(value: np.float32) -> int:
    """C's (long) of a float as GCC compiles it on x86-64: truncated, LONG_MIN for NaN and
    out of range."""
    x = float(value)
    if math.isnan(x) or not -(2.0**63) <= x < 2.0**63:
        return -(2**63)
    return int(x)


def c_int(value: int) -> int:
    """C's (GLint) of a long: its low 32 bits, signed."""
    value &= 0xFFFFFFFF
    return value - (1 << 32) if value >= 1 << 31 else value


def sign(x: np.float32) -> int:
    return 1 if x > 0 else (-1 if x < 0 else 0)


def transform(mapdesc: Mapdesc, matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Mapdesc::xformMat of a vertex map (4 homogeneous coordinates): each point times the
    matrix, a row of MAXCOORDS floats."""
    out = np.zeros((len(points), MAXCOORDS), F32)
    for i, p in enumerate(points):
        if mapdesc.rational:  # x, y, z, w
            row = p[0] * matrix[0] + p[1] * matrix[1] + p[2] * matrix[2] + p[3] * matrix[3]
        else:  # x, y, z and 1
            row = p[0] * matrix[0] + p[1] * matrix[1] + p[2] * matrix[2] + matrix[3]
        out[i, :4] = row
    return out


def _clipbits(p: np.ndarray, nc: int) -> int:
    pw = p[nc]
    nw = -pw
    if pw == 0.0:
        return (1 << (nc * 2)) - 1
    bits = 0
    for i in range(nc):
        low, high = (nw, pw) if pw > 0.0 else (pw, nw)
        if p[i] >= low:
            bits |= 1 << (2 * i)
        if p[i] <= high:
            bits |= 1 << (2 * i + 1)
    return bits


def cull_check(points: np.ndarray, nc: int) -> int:
    """Mapdesc::cullCheck: whether the (culling-space) points are all outside one clip
    plane, all inside, or across."""
    mask = (1 << (nc * 2)) - 1
    inbits, outbits = mask, 0
    for p in points:
        bits = _clipbits(p, nc)
        outbits |= bits
        inbits &= bits
        if outbits == mask and inbits != mask:
            return CULL_ACCEPT
    if outbits != mask:
        return CULL_TRIVIAL_REJECT
    return CULL_TRIVIAL_ACCEPT if inbits == mask else CULL_ACCEPT


def _subdivide(src: np.ndarray, dst: np.ndarray, v: np.float32) -> None:
    """Mapdesc::subdivide: de Casteljau at v, the lower half into ``dst``, the upper in place."""
    mv = F32(1.0 - float(v))
    order = len(src)
    for m in range(order):
        dst[m] = src[0]
        for i in range(order - m - 1):
            src[i] = src[i] * mv + src[i + 1] * v


def partial_velocity(
    mapdesc: Mapdesc, points: np.ndarray, partial: int, span: np.float32
) -> np.float32:
    """Mapdesc::calcPartialVelocity: the largest magnitude of the curve's ``partial``-th
    derivative over its control points (inhomogeneous)."""
    nc = mapdesc.inhcoords
    tmp = points[:, :nc].copy()
    ncols = len(tmp)
    for t in range(partial):
        for j in range(ncols - t - 1):
            tmp[j] = tmp[j + 1] - tmp[j]
    largest = F32(0.0)
    for j in range(max(ncols - partial, 0)):
        mag = F32(0.0)
        for k in range(nc):
            mag = F32(mag + tmp[j, k] * tmp[j, k])
        if mag > largest:
            largest = mag
    fac = F32(1.0)
    invt = F32(1.0 / float(span))
    for t in range(ncols - 1, ncols - 1 - partial, -1):
        fac = F32(fac * F32(F32(t) * invt))
    return F32(fac * np.sqrt(largest))


class Curve:
    """One quilt's segment over a span (libGLU's ``Curve``): its control points in sampling
    and culling space, its range (low, high, length) and its step."""

    def __init__(self, quilt: Quilt, mapdesc: Mapdesc, index: int) -> None:
        self.mapdesc = mapdesc
        self.needs_sampling = mapdesc.sampling_method in RANGE_SAMPLING
        self.cullval = CULL_ACCEPT if mapdesc.culling != 0.0 else CULL_TRIVIAL_ACCEPT
        self.order = quilt.order
        points = quilt.segment(index)
        zeros = np.zeros((self.order, MAXCOORDS), F32)
        self.spts = transform(mapdesc, mapdesc.smat, points) if self.needs_sampling else zeros
        cull = self.cullval == CULL_ACCEPT
        self.cpts = transform(mapdesc, mapdesc.cmat, points) if cull else zeros.copy()
        low, high = quilt.breakpoints[index], quilt.breakpoints[index + 1]
        self.range = [low, high, F32(high - low)]
        self.stepsize = F32(0.0)
        self.minstepsize = F32(0.0)

    def split(self, value: np.float32) -> Curve:
        """The part below ``value`` (returned), this curve keeping the part above."""
        lower = object.__new__(Curve)
        lower.mapdesc, lower.needs_sampling = self.mapdesc, self.needs_sampling
        lower.order, lower.cullval = self.order, self.cullval
        lower.spts, lower.cpts = self.spts.copy(), self.cpts.copy()
        lower.stepsize = lower.minstepsize = F32(0.0)
        with np.errstate(all="ignore"):
            d = F32(F32(value - self.range[0]) / self.range[2])
        if self.needs_sampling:
            _subdivide(self.spts, lower.spts, d)
        if self.cullval == CULL_ACCEPT:
            _subdivide(self.cpts, lower.cpts, d)
        lower.range = [self.range[0], value, F32(value - self.range[0])]
        self.range[0] = value
        self.range[2] = F32(self.range[1] - value)
        return lower

    def set_stepsize(self, rate: np.float32) -> None:
        self.stepsize = F32(self.range[2] / rate) if rate >= 1.0 else self.range[2]
        self.minstepsize = self.stepsize

    def get_stepsize(self) -> None:
        """Curve::getstepsize: the step the sampling method asks for, and the least the
        GLU_U_STEP rate allows."""
        self.minstepsize = F32(0.0)
        mapdesc = self.mapdesc
        method, span = mapdesc.sampling_method, self.range[2]
        if method == N_FIXEDRATE:
            self.set_stepsize(mapdesc.maxrate)
            return
        if method == N_DOMAINDISTANCE:
            self.set_stepsize(F32(mapdesc.maxrate * span))
            return
        projected = self._projected()
        if projected is None or method not in (N_PARAMETRICDISTANCE, N_PATHLENGTH):
            self.set_stepsize(mapdesc.maxrate)  # (crossing infinity, or no such method)
            return
        t = mapdesc.pixel_tolerance
        with np.errstate(all="ignore"):
            if method == N_PARAMETRICDISTANCE:
                d = partial_velocity(mapdesc, projected, 2, span)
                self.stepsize = F32(np.sqrt(F32(8.0 * float(t) / float(d)))) if d > 0 else span
            else:  # t bounds the path (arc) length between samples
                d = partial_velocity(mapdesc, projected, 1, span)
                self.stepsize = F32(t / d) if d > 0 else span
            rate = mapdesc.maxrate
            self.minstepsize = F32(span / rate) if rate > 0.0 else F32(0.0)

    def _projected(self) -> np.ndarray | None:
        """Mapdesc::project: the sampling-space points divided by w; None when the w are
        not all of one sign."""
        nc = self.mapdesc.inhcoords
        s = sign(self.spts[0, nc])
        out = np.zeros((self.order, MAXCOORDS), F32)
        with np.errstate(all="ignore"):
            for i, p in enumerate(self.spts):
                if sign(p[nc]) != s:
                    return None
                out[i, :nc] = p[:nc] / p[nc]
        return out

    def clamp(self) -> None:
        """Curve::clamp with GLU's clamp factor, N_NOCLAMPING (0, which GLU never sets): a
        step below the least allowed becomes 0, so the span is subdivided."""
        if self.stepsize < self.minstepsize:
            self.stepsize = F32(0.0 * self.minstepsize)

    def needs_subdivision(self) -> bool:
        return bool(self.stepsize < self.minstepsize)

    def cull_check(self) -> int:
        if self.cullval == CULL_ACCEPT:
            self.cullval = cull_check(self.cpts, self.mapdesc.inhcoords)
        return self.cullval


class Curvelist:
    """The curves of every quilt over one span (libGLU's ``Curvelist``)."""

    def __init__(self, curves: list[Curve], low: np.float32, high: np.float32) -> None:
        self.curves = curves
        self.range = [low, high, F32(high - low)]
        self.stepsize = F32(0.0)
        self.subdivide = False

    @classmethod
    def of_quilts(cls, quilts: list, low: np.float32, high: np.float32) -> Curvelist:
        curves = []
        for quilt, mapdesc, index in quilts:  # (libGLU builds the list backwards)
            curve = Curve(quilt, mapdesc, index)
            if curve.range[0] != low:  # libGLU keeps the part below low (its slip)
                curve = curve.split(low)
            if curve.range[1] != high:  # and the part above high
                curve.split(high)
            curves.insert(0, curve)
        return cls(curves, low, high)

    def split(self, value: np.float32) -> Curvelist:
        lower = []
        for curve in self.curves:
            lower.insert(0, curve.split(value))
        result = Curvelist(lower, self.range[0], value)
        self.range[0] = value
        self.range[2] = F32(self.range[1] - value)
        return result

    def cull_check(self) -> int:
        if any(c.cull_check() == CULL_TRIVIAL_REJECT for c in self.curves):
            return CULL_TRIVIAL_REJECT
        return CULL_ACCEPT

    def get_stepsize(self) -> None:
        self.stepsize = self.range[2]
        self.subdivide = False
        for curve in self.curves:
            curve.get_stepsize()
            curve.clamp()
            if curve.stepsize < self.stepsize:
                self.stepsize = curve.stepsize
            if curve.needs_subdivision():
                self.subdivide = True
                break


def _sampling_split(backend: Backend, curves: Curvelist, subdivisions: int) -> None:
    if curves.cull_check() == CULL_TRIVIAL_REJECT:
        return
    curves.get_stepsize()
    if curves.subdivide and subdivisions > 0:
        mid = F32(float(F32(curves.range[0] + curves.range[1])) * 0.5)
        lower = curves.split(mid)
        _sampling_split(backend, lower, subdivisions - 1)
        _sampling_split(backend, curves, subdivisions - 1)
        return
    with np.errstate(all="ignore"):
        nu = 1 + c_long(F32(curves.range[2] / curves.stepsize))
    backend.grid(curves.range[0], curves.range[1], nu)
    backend.mesh(0, nu)


def _breakpoints(quilts: list[Quilt]) -> list:
    """Quilt::getRange: every quilt's breakpoints, sorted and unique, within the range
    they all cover."""
    low = max(q.breakpoints[0] for q in quilts)
    high = min(q.breakpoints[-1] for q in quilts)
    points = sorted({float(b) for q in quilts for b in q.breakpoints})
    return [F32(p) for p in points if low <= p <= high]


def _select(quilt: Quilt, low: np.float32, high: np.float32) -> int:
    """Quilt::select: the segment that holds the span."""
    for j in range(quilt.width - 1, -1, -1):
        if quilt.breakpoints[j] <= low and high <= quilt.breakpoints[j + 1]:
            return j
    return -1


def draw_curves(backend: Backend, quilts: list, maxsubdivisions: int) -> None:
    """Subdivider::drawCurves of the quilts ((quilt, mapdesc) in libGLU's list order: the
    last given first)."""
    breaks = _breakpoints([q for q, _ in quilts])
    backend.begin_curve()
    for low, high in zip(breaks, breaks[1:], strict=False):
        selected = []
        for quilt, mapdesc in quilts:
            index = _select(quilt, low, high)
            low_knot, high_knot = quilt.breakpoints[index], quilt.breakpoints[index + 1]
            backend.map(quilt, index, low_knot, high_knot, mapdesc.ncoords)
            selected.append((quilt, mapdesc, index))
        _sampling_split(backend, Curvelist.of_quilts(selected, low, high), maxsubdivisions)
    backend.end_curve()

"""How libGLU 9.0 draws a NURBS surface once its quilts are Bezier patches
(``internals/subdivider.cc``, ``patch.cc``, ``patchlist.cc``, ``mapdescv.cc``,
``slicer.cc``, ``backend.cc``, ``interface/glsurfeval.cc``).

Untrimmed under GLU_DOMAIN_DISTANCE with a filled or polygon-outlined display, each patch is
one glMapGrid2 and glEvalMesh2 of GLU_U_STEP and GLU_V_STEP steps per unit. Otherwise the
trim loops, or the domain's border, become a trim region (``trims``), split at the breakpoints
into one region per patch; each patch's sampling (from its control points in sampling
space, as ``Patch.get_stepsize``) sets the steps of its sides and interior, and the region
is halved (at most 6 times) while a patch's step is below its range over GLU_U_STEP /
GLU_V_STEP, each cut through a side drawing libGLU's degenerate triangle. Each rectangle
left is drawn as ``slicer.cc``'s triangulateRect or triangulateRectGen draws it: fans along
its sides, and a glEvalMesh2 (or quad strip) inside; a region of another shape (only a
trimmed surface has them) goes where ``slicer.cc``'s slice_new sends it: fanned as a
monotone polygon (``nurbtess``) or sampled on its grid (``samplemono``, its fans then its
grid blocks' glEvalMesh2). GLU_OUTLINE_PATCH draws each patch's sides as line strips
instead. All in float arithmetic, as libGLU computes it.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from . import curves as C
from . import nurbtess as N
from . import samplemono as M
from . import trims as T
from .knots import Quilt2

F32 = np.float32
MAXCOORDS = C.MAXCOORDS
N_FILL, N_OUTLINE_POLY, N_OUTLINE_PATCH = 1.0, 2.0, 5.0


class Backend(Protocol):
    """What libGLU's surface Backend does: its GL calls."""

    def begin_surface(self, wire: bool) -> None: ...
    def map(self, quilt: Quilt2, i: int, j: int) -> None: ...
    def grid(self, u0: F32, u1: F32, nu: int, v0: F32, v1: F32, nv: int) -> None: ...
    def mesh(self, u: int, v: int, n: int, m: int) -> None: ...
    def begin(self, mode: str) -> None: ...
    def coord(self, u: F32, v: F32) -> None: ...
    def end(self) -> None: ...
    def end_surface(self) -> None: ...


def _sqrtf(x: Any) -> F32:
    with np.errstate(all="ignore"):
        return np.sqrt(F32(x))


class _Spec:
    """Patchspec: a direction's range (low, high, length), steps and subdivision flag."""

    def __init__(self, low: F32, high: F32, order: int) -> None:
        self.range = [F32(low), F32(high), F32(high - low)]
        self.order = order
        self.stepsize = self.minstepsize = F32(0.0)
        self.sidestep = [F32(0.0), F32(0.0)]
        self.needs = False

    def copy(self) -> _Spec:
        other = _Spec(self.range[0], self.range[1], self.order)
        other.range = list(self.range)
        other.stepsize, other.minstepsize = self.stepsize, self.minstepsize
        other.sidestep, other.needs = list(self.sidestep), self.needs
        return other

    def single(self) -> None:
        self.stepsize = self.sidestep[0] = self.sidestep[1] = F32(abs(self.range[2]))

    def fixed(self, rate: F32) -> None:
        with np.errstate(all="ignore"):
            step = F32(self.range[2] / rate) if rate >= 1.0 else self.range[2]
        step = F32(-step) if step < 0.0 else step
        self.stepsize = self.sidestep[0] = self.sidestep[1] = self.minstepsize = step

    def cut(self, value: F32) -> _Spec:
        """This direction below ``value`` (returned), this one keeping the part above."""
        lower = self.copy()
        lower.range = [self.range[0], F32(value), F32(value - self.range[0])]
        self.range[0] = F32(value)
        self.range[2] = F32(self.range[1] - value)
        return lower


def _transform(mapdesc: C.Mapdesc, matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    so, to = points.shape[:2]
    flat = C.transform(mapdesc, matrix, points.reshape(so * to, -1))
    return flat.reshape(so, to, MAXCOORDS)


def _subdivide(src: np.ndarray, dst: np.ndarray, v: F32, axis: int) -> None:
    """Mapdesc::subdivide of a patch along ``axis``: de Casteljau at v for every row."""
    mv = F32(1.0 - float(v))
    s = src if axis == 0 else src.transpose(1, 0, 2)
    d = dst if axis == 0 else dst.transpose(1, 0, 2)
    order = s.shape[0]
    for m in range(order):
        d[m] = s[0]
        for i in range(order - m - 1):
            s[i] = s[i] * mv + s[i + 1] * v


class Patch:
    """One quilt's patch over a cell (libGLU's Patch): its control points in sampling and
    culling space, its two directions."""

    def __init__(self, quilt: Quilt2, mapdesc: C.Mapdesc, pta: list, ptb: list) -> None:
        self.mapdesc = mapdesc
        self.cullval = C.CULL_ACCEPT if mapdesc.culling != 0.0 else C.CULL_TRIVIAL_ACCEPT
        self.needs_sampling = mapdesc.sampling_method in C.RANGE_SAMPLING
        i, j = select(quilt, pta, ptb)
        points = quilt.patch(i, j)
        so, to = quilt.orders
        zeros = np.zeros((so, to, MAXCOORDS), F32)
        self.spts = _transform(mapdesc, mapdesc.smat, points) if self.needs_sampling else zeros
        cull = self.cullval == C.CULL_ACCEPT
        self.cpts = _transform(mapdesc, mapdesc.cmat, points) if cull else zeros.copy()
        sb, tb = quilt.breakpoints
        self.spec = [_Spec(sb[i], sb[i + 1], so), _Spec(tb[j], tb[j + 1], to)]
        for axis in (0, 1):  # libGLU keeps the part below pta (its slip), above ptb
            if self.spec[axis].range[0] != pta[axis]:
                self._become(self.split(axis, pta[axis]))
            if self.spec[axis].range[1] != ptb[axis]:
                self.split(axis, ptb[axis])

    def _become(self, other: Patch) -> None:
        self.__dict__.update(other.__dict__)

    def split(self, axis: int, value: F32) -> Patch:
        """Patch::Patch(upper, param, value): the part below ``value`` (returned), this
        patch keeping the part above."""
        lower = object.__new__(Patch)
        lower.mapdesc, lower.cullval = self.mapdesc, self.cullval
        lower.needs_sampling = self.needs_sampling
        lower.spts, lower.cpts = self.spts.copy(), self.cpts.copy()
        spec = self.spec[axis]
        with np.errstate(all="ignore"):
            d = F32(F32(value - spec.range[0]) / spec.range[2])
        if self.needs_sampling:
            _subdivide(self.spts, lower.spts, d, axis)
        if self.cullval == C.CULL_ACCEPT:
            _subdivide(self.cpts, lower.cpts, d, axis)
        lower.spec = [s.copy() for s in self.spec]
        lower.spec[axis] = spec.cut(value)
        return lower

    def cull_check(self) -> int:
        if self.cullval == C.CULL_ACCEPT:
            points = self.cpts.reshape(-1, MAXCOORDS)
            self.cullval = C.cull_check(points, self.mapdesc.inhcoords)
        return self.cullval

    def get_stepsize(self) -> None:
        """Patch::getstepsize."""
        s, t = self.spec
        s.minstepsize = t.minstepsize = F32(0.0)
        s.needs = t.needs = False
        md = self.mapdesc
        method = md.sampling_method
        with np.errstate(all="ignore"):
            if method == C.N_FIXEDRATE:
                s.fixed(md.s_steps)
                t.fixed(md.t_steps)
            elif method == C.N_DOMAINDISTANCE:
                s.fixed(F32(md.s_steps * s.range[2]))
                t.fixed(F32(md.t_steps * t.range[2]))
            elif not self.needs_sampling:
                s.single()
                t.single()
            else:
                self._sampled_stepsize(s, t)
        if s.stepsize < s.minstepsize:
            s.needs = True
        if t.stepsize < t.minstepsize:
            t.needs = True
        self.needs_sampling = self.needs_sampling and (s.needs or t.needs)

    def _sampled_stepsize(self, s: _Spec, t: _Spec) -> None:
        md = self.mapdesc
        projected = _project(self.spts, md.inhcoords)
        if projected is None:  # crossing infinity
            s.fixed(md.s_steps)
            t.fixed(md.t_steps)
            return
        t1 = md.pixel_tolerance
        s.minstepsize = F32(s.range[2] / md.s_steps) if md.s_steps > 0.0 else F32(0.0)
        t.minstepsize = F32(t.range[2] / md.t_steps) if md.t_steps > 0.0 else F32(0.0)
        sr, tr = s.range[2], t.range[2]
        nc = md.inhcoords
        if md.sampling_method in (C.N_PARAMETRICDISTANCE, C.N_OBJECTSPACE_PARA):
            _parametric(s, t, projected, nc, md.error_tolerance)
        elif md.sampling_method in (C.N_PATHLENGTH, C.N_OBJECTSPACE_PATH):
            ms, msv = _velocity(projected, nc, 1, 0, sr, tr, 0)
            mt, mtv = _velocity(projected, nc, 0, 1, sr, tr, 1)
            if ms != 0.0 and mt != 0.0:
                ds = F32(float(t1) / (2.0 * float(ms)))
                dt = F32(float(t1) / (2.0 * float(mt)))
                _set_path(s, ds if ds < sr else sr, msv, t1)
                _set_path(t, dt if dt < tr else tr, mtv, t1)
            elif ms != 0.0:
                _set_path(s, F32(t1 / ms) if t1 < F32(ms * sr) else sr, msv, t1)
                t.single()
            elif mt != 0.0:
                s.single()
                _set_path(t, F32(t1 / mt) if t1 < F32(mt * tr) else tr, mtv, t1)
            else:
                s.single()
                t.single()
        else:
            s.single()
            t.single()


def _set_path(spec: _Spec, step: F32, sides: list, t1: F32) -> None:
    """The path-length step (already the range's when it was not smaller) and the sides'."""
    r = spec.range[2]
    spec.stepsize = step
    for k in (0, 1):
        spec.sidestep[k] = F32(t1 / sides[k]) if F32(sides[k] * r) > t1 else r


def _parametric(s: _Spec, t: _Spec, p: np.ndarray, nc: int, t2: F32) -> None:
    """Patch::getstepsize's parametric-error bound (t2 the distance to the surface)."""
    sr, tr = s.range[2], t.range[2]
    ss, ssv = _velocity(p, nc, 2, 0, sr, tr, 0)
    st, _ = _velocity(p, nc, 1, 1, sr, tr, -1)
    tt, ttv = _velocity(p, nc, 0, 2, sr, tr, 1)
    ss, st, tt = abs(ss), abs(st), abs(tt)
    t2d = float(t2)

    def sides(spec: _Spec, v: list) -> None:
        cutoff = F32(2.0 * t2d / float(F32(spec.range[2] * spec.range[2])))
        for k in (0, 1):
            spec.sidestep[k] = (
                _sqrtf(F32(2.0 * t2d / float(v[k]))) if v[k] > cutoff else spec.range[2]
            )

    if ss != 0.0 and tt != 0.0:
        ttq, ssq = _sqrtf(ss), _sqrtf(tt)
        ds = _sqrtf(F32(F32(F32(F32(4 * t2) * ttq)) / F32(F32(ss * ttq) + F32(st * ssq))))
        dt = _sqrtf(F32(F32(F32(F32(4 * t2) * ssq)) / F32(F32(tt * ssq) + F32(st * ttq))))
        s.stepsize = ds if ds < sr else sr
        sides(s, ssv)
        t.stepsize = dt if dt < tr else tr
        sides(t, ttv)
    elif ss != 0.0:
        x = F32(tr * st)
        root = _sqrtf(F32(float(F32(x * x)) + 8.0 * t2d * float(ss)))
        ds = F32(F32(root - x) / ss)
        s.stepsize = ds if ds < sr else sr
        sides(s, ssv)
        t.single()
    elif tt != 0.0:
        x = F32(sr * st)
        root = _sqrtf(F32(float(F32(x * x)) + 8.0 * t2d * float(tt)))
        dt = F32(F32(root - x) / tt)
        s.single()
        t.stepsize = dt if dt < tr else tr
        sides(t, ttv)
    elif 4.0 * t2d > float(F32(F32(st * sr) * tr)):
        s.single()
        t.single()
    else:
        area = F32(4.0 * t2d / float(st))
        ds = _sqrtf(F32(F32(area * sr) / tr))
        dt = _sqrtf(F32(F32(area * tr) / sr))
        s.stepsize = ds if ds < sr else sr
        t.stepsize = dt if dt < tr else tr
        s.sidestep = [sr, sr]
        t.sidestep = [tr, tr]


def _project(points: np.ndarray, nc: int) -> np.ndarray | None:
    """Mapdesc::project: the points divided by w; None when the w are not of one sign."""
    w = points[..., nc]
    s = C.sign(points[0, 0, nc])
    if any(C.sign(x) != s for x in w.reshape(-1)):
        return None
    out = np.zeros(points.shape, F32)
    with np.errstate(all="ignore"):
        out[..., :nc] = points[..., :nc] / w[..., None]
    return out


def _velocity(
    p: np.ndarray, nc: int, sp: int, tp: int, srange: F32, trange: F32, side: int
) -> tuple:
    """Mapdesc::calcPartialVelocity of a patch: the largest magnitude of the (sp, tp)
    partial derivative, and of its first and last columns (side 0) or rows (side 1)."""
    nrows, ncols = p.shape[:2]
    tmp = p[:, :, :nc].copy()
    for last in range(nrows - 1, nrows - 1 - sp, -1):
        for i in range(last):
            tmp[i] = tmp[i + 1] - tmp[i]
    rows = nrows - sp
    for last in range(ncols - 1, ncols - 1 - tp, -1):
        for j in range(last):
            tmp[:rows, j] = tmp[:rows, j + 1] - tmp[:rows, j]
    cols = ncols - tp
    mag = np.zeros((max(rows, 0), max(cols, 0)), F32)
    for k in range(nc):
        mag = mag + tmp[:rows, :cols, k] * tmp[:rows, :cols, k]
    largest = F32(max(F32(0.0), mag.max())) if mag.size else F32(0.0)
    fac = F32(1.0)
    with np.errstate(all="ignore"):
        invs, invt = F32(1.0 / float(srange)), F32(1.0 / float(trange))
        for k in range(nrows - 1, nrows - 1 - sp, -1):
            fac = F32(fac * F32(F32(k) * invs))
        for k in range(ncols - 1, ncols - 1 - tp, -1):
            fac = F32(fac * F32(F32(k) * invt))
        dist = [F32(0.0), F32(0.0)]
        if side == 0:
            lines = (mag[:, 0], mag[:, cols - 1])
        elif side == 1:
            lines = (mag[0, :], mag[rows - 1, :])
        else:
            lines = ()
        for k, line in enumerate(lines):
            if line.size:
                dist[k] = F32(fac * _sqrtf(max(F32(0.0), line.max())))
        return F32(fac * _sqrtf(largest)), dist


def select(quilt: Quilt2, pta: list, ptb: list) -> tuple:
    """Quilt::select: the patch that holds the cell."""
    found = []
    for axis in (0, 1):
        b = quilt.breakpoints[axis]
        index = -1
        for j in range(len(b) - 2, -1, -1):
            if b[j] <= pta[axis] and ptb[axis] <= b[j + 1]:
                index = j
                break
        found.append(index)
    return tuple(found)


class Patchlist:
    """The patches of every quilt over one cell, in libGLU's order, and the cell's
    directions."""

    def __init__(self, patches: list, spec: list) -> None:
        self.patches = patches
        self.spec = spec

    @classmethod
    def of_quilts(cls, quilts: list, pta: list, ptb: list) -> Patchlist:
        patches = [Patch(q, md, pta, ptb) for q, md in quilts][::-1]
        spec = [_Spec(pta[0], ptb[0], 0), _Spec(pta[1], ptb[1], 0)]
        return cls(patches, spec)

    def split(self, axis: int, value: F32) -> Patchlist:
        lower = [p.split(axis, value) for p in self.patches][::-1]
        specs = [s.copy() for s in self.spec]
        specs[axis] = self.spec[axis].cut(value)
        return Patchlist(lower, specs)

    def cull_check(self) -> int:
        for patch in self.patches:
            if patch.cull_check() == C.CULL_TRIVIAL_REJECT:
                return C.CULL_TRIVIAL_REJECT
        return C.CULL_ACCEPT

    def get_stepsize(self) -> None:
        for spec in self.spec:
            spec.stepsize = spec.range[2]
            spec.sidestep = [spec.range[2], spec.range[2]]
        for patch in self.patches:
            patch.get_stepsize()
            for mine, theirs in zip(self.spec, patch.spec, strict=True):
                if theirs.stepsize < mine.stepsize:
                    mine.stepsize = theirs.stepsize
                for k in (0, 1):
                    if theirs.sidestep[k] < mine.sidestep[k]:
                        mine.sidestep[k] = theirs.sidestep[k]

    def needs_sampling_subdivision(self) -> bool:
        """Patchlist::needsSamplingSubdivision, whose t flag reads the patches' s flags."""
        s = any(p.spec[0].needs for p in self.patches)
        self.spec[0].needs = self.spec[1].needs = s
        return s

    def orders(self) -> tuple:
        first = self.patches[0]
        return first.spec[0].order, first.spec[1].order


def _breakpoints(quilts: list, axis: int) -> tuple:
    """Quilt::getRange in one direction: the range all quilts cover, and every quilt's
    breakpoints sorted and unique, the list's start and end within that range."""
    low = max(q.breakpoints[axis][0] for q, _ in quilts)
    high = min(q.breakpoints[axis][-1] for q, _ in quilts)
    points = sorted({float(b) for q, _ in quilts for b in q.breakpoints[axis]})
    points = [F32(x) for x in points]
    start = next(i for i, x in enumerate(points) if x == low)
    end = len(points)
    while points[end - 1] != high:
        end -= 1
    return low, high, points, start, end


class Surface:
    """Subdivider::drawSurfaces and what it calls, for one untrimmed surface."""

    def __init__(self, backend: Backend, quilts: list, display: float, domain: tuple) -> None:
        self.backend = backend
        self.quilts = quilts  # (quilt, mapdesc), libGLU's order: the last given first
        self.display = display
        self.domain_rates = domain  # (is domain distance sampling, u rate, v rate)
        self.splitter = T.Splitter(self._triangle)
        self.du = self.dv = F32(0.0)
        self.linear = (False, False)

    def draw(self, trims: T.Bin | None, velocity: Any) -> None:
        """drawSurfaces: the trim loops' region (decomposed into monotone arcs at the
        quilts' finest rate), or the border's; ``velocity`` a trim segment's."""
        for quilt, mapdesc in self.quilts:
            if mapdesc.culling != 0.0 and _quilt_culled(quilt, mapdesc):
                return
        s0, s1, self.spts, sstart, send = _breakpoints(self.quilts, 0)
        t0, t1, self.tpts, tstart, tend = _breakpoints(self.quilts, 1)
        self.sbounds, self.tbounds = (sstart, send), (tstart, tend)
        domain, urate, vrate = self.domain_rates
        optimize = domain and self.display != N_OUTLINE_PATCH and trims is None
        if trims is not None:
            rates = self._rates()
            T.decompose(trims, rates[0] if rates[0] < rates[1] else rates[1], velocity)
            region = trims
        else:
            region = T.Bin() if optimize else T.border(s0, s1, t0, t1)
        self.backend.begin_surface(self.display != N_FILL)
        if optimize:
            self._draw_grids(urate, vrate)
        else:
            self.splitter.bezier_arcs, self.splitter.degenerate = True, False
            self._split_in_s(region, sstart, send)
        self.backend.end_surface()

    def _rates(self) -> list:
        """Quilt::findRates: each quilt's finest step over every cell (its patches' and the
        later quilts'), per unit of a cell's side up to 1, from 0.4 of its range."""
        rates = None
        sstart, send = self.sbounds
        tstart, tend = self.tbounds
        for k, (quilt, _) in enumerate(self.quilts):
            step = [F32(0.4 * float(F32(b[-1] - b[0]))) for b in quilt.breakpoints]
            for i in range(sstart, send - 1):
                for j in range(tstart, tend - 1):
                    pta = [self.spts[i], self.tpts[j]]
                    ptb = [self.spts[i + 1], self.tpts[j + 1]]
                    patches = Patchlist.of_quilts(self.quilts[k:], pta, ptb)
                    patches.get_stepsize()
                    for axis in (0, 1):
                        edge = F32(min(float(abs(F32(ptb[axis] - pta[axis]))), 1.0))
                        with np.errstate(all="ignore"):
                            value = F32(patches.spec[axis].stepsize / edge)
                        if value < step[axis]:
                            step[axis] = value
            if rates is None:
                rates = step
            else:
                rates = [step[a] if step[a] < rates[a] else rates[a] for a in (0, 1)]
        return rates

    def _download(self, pta: list, ptb: list) -> None:
        for quilt, _ in self.quilts:
            self.backend.map(quilt, *select(quilt, pta, ptb))

    def _draw_grids(self, urate: F32, vrate: F32) -> None:
        sstart, send = self.sbounds
        tstart, tend = self.tbounds
        for i in range(sstart, send - 1):
            for j in range(tstart, tend - 1):
                pta = [self.spts[i], self.tpts[j]]
                ptb = [self.spts[i + 1], self.tpts[j + 1]]
                self._download(pta, ptb)
                with np.errstate(all="ignore"):
                    nu = T.c_int(F32(urate * F32(ptb[0] - pta[0])))
                    nv = T.c_int(F32(vrate * F32(ptb[1] - pta[1])))
                nu, nv = max(nu, 1), max(nv, 1)
                self.backend.grid(pta[0], ptb[0], nu, ptb[1], pta[1], nv)
                self.backend.mesh(0, 0, nu, nv)

    # -- splitting at the breakpoints (splitInS, splitInT) ----------------------------------

    def _bisect(self, source: T.Bin, points: list, start: int, end: int, param: int, leaf) -> None:
        """splitInS / splitInT / monosplitInS / monosplitInT: the region split at the middle
        value of ``points[start:end]`` in ``param``, each side again, down to ``leaf``."""
        if not source:
            return
        if start != end:
            i = start + (end - start) // 2
            left, right = T.Bin(), T.Bin()
            self.splitter.split(source, left, right, param, points[i])
            self._bisect(left, points, start, i, param, leaf)
            self._bisect(right, points, i + 1, end, param, leaf)
        else:
            leaf(source, start)

    def _split_in_s(self, source: T.Bin, start: int, end: int) -> None:
        self._bisect(source, self.spts, start, end, 0, self._s_leaf)

    def _s_leaf(self, source: T.Bin, s_index: int) -> None:
        if s_index not in self.sbounds:  # (else outside the surface: dropped)
            self.splitter.bezier_arcs, self.splitter.degenerate = True, False
            tstart, tend = self.tbounds
            self._bisect(source, self.tpts, tstart, tend, 1, lambda r, j: self._cell(r, s_index, j))

    def _cell(self, source: T.Bin, s_index: int, start: int) -> None:
        if start not in self.tbounds:
            self.splitter.bezier_arcs, self.splitter.degenerate = True, True
            pta = [self.spts[s_index - 1], self.tpts[start - 1]]
            ptb = [self.spts[s_index], self.tpts[start]]
            self._download(pta, ptb)
            patches = Patchlist.of_quilts(self.quilts, pta, ptb)
            self._sampling_split(source, patches, C_MAX_SUBDIVISIONS, 0)
            self.splitter.bezier_arcs, self.splitter.degenerate = True, False

    # -- sampling (samplingSplit, tessellation) ---------------------------------------------

    def _sampling_split(self, source: T.Bin, patches: Patchlist, depth: int, param: int) -> None:
        if not source:
            return
        if patches.cull_check() == C.CULL_TRIVIAL_REJECT:
            return
        patches.get_stepsize()
        if self.display == N_OUTLINE_PATCH:
            self._tessellation(source, patches)
            self._outline(source)
            return
        self._tessellation(source, patches)
        if patches.needs_sampling_subdivision() and depth > 0:
            param = 1 - param  # (both flags are the s flag: see needs_sampling_subdivision)
            spec = patches.spec[param]
            mid = F32(float(F32(spec.range[0] + spec.range[1])) * 0.5)
            left, right = T.Bin(), T.Bin()
            self.splitter.split(source, left, right, param, mid)
            lower = patches.split(param, mid)
            self._sampling_split(left, lower, depth - 1, param)
            self._sampling_split(right, patches, depth - 1, param)
        else:
            self.splitter.bezier_arcs, self.splitter.degenerate = False, True
            self._monotone(source)
            self.splitter.bezier_arcs, self.splitter.degenerate = True, True

    def _tessellation(self, region: T.Bin, patches: Patchlist) -> None:
        s, t = patches.spec
        rates = {T.ARC_RIGHT: t.sidestep[1], T.ARC_TOP: s.sidestep[1]}
        rates |= {T.ARC_LEFT: t.sidestep[0], T.ARC_BOTTOM: s.sidestep[0]}
        for arc in region:
            if arc.bezier:
                (s1, t1), (s2, t2) = arc.pts
                if arc.side in (T.ARC_LEFT, T.ARC_RIGHT):
                    T.pwl_side(arc, arc.side, s1, t1, t2, rates[arc.side])
                else:
                    T.pwl_side(arc, arc.side, t1, s1, s2, rates[arc.side])
        self.du, self.dv = s.stepsize, t.stepsize
        uorder, vorder = patches.orders()
        self.linear = (uorder == 2, vorder == 2)
        self.splitter.stepsizes = [t.stepsize, s.stepsize, t.stepsize, s.stepsize]

    # -- the monotone regions (nonSamplingSplit, findIrregular, monosplit, render) ----------

    def _monotone(self, source: T.Bin, param: int = 0) -> None:
        """findIrregularS and monosplitInS (param 0), then findIrregularT and monosplitInT,
        then render."""
        points = _irregular(source, param)
        leaf = (lambda r, _: self._monotone(r, 1)) if param == 0 else (lambda r, _: self._render(r))
        self._bisect(source, points, 0, len(points), param, leaf)

    def _render(self, region: T.Bin) -> None:
        for head, _ in _loops(region, forward=True):
            self._slice(head)

    def _outline(self, region: T.Bin) -> None:
        for _, arcs in _loops(region, forward=False):
            for arc in arcs:
                self.backend.begin("line")
                for u, v in reversed(arc.pts):
                    self.backend.coord(u, v)
                self.backend.end()

    def _triangle(self, a: tuple, b: tuple, c: tuple) -> None:
        self.backend.begin("fan")
        for u, v in (a, b, c):
            self.backend.coord(u, v)
        self.backend.end()

    # -- slicer.cc ------------------------------------------------------------------------

    def _slice(self, loop: T.Arc) -> None:
        arcs = [loop]
        arc = loop.next
        while arc is not loop:
            arcs.append(arc)
            arc = arc.next
        us = [a.tail()[0] for a in arcs]
        vs = [a.tail()[1] for a in arcs]
        umin, umax, vmin, vmax = (
            min(us, key=float),
            max(us, key=float),
            min(vs, key=float),
            max(vs, key=float),
        )
        if umax == umin:
            return
        du, dv = abs(self.du), abs(self.dv)
        with np.errstate(all="ignore"):
            ulines = 2 if du > F32(umax - umin) else 3 + T.c_int(F32(F32(umax - umin) / du))
            vlines = 2 if dv >= F32(vmax - vmin) else 2 + T.c_int(F32(F32(vmax - vmin) / dv))
        ulinear, vlinear = self.linear
        if _is_rect(arcs):
            if ulines <= 2 or vlines <= 2:
                self._rect(loop, 1 if vlinear else (-1 if ulinear else 0))
            else:
                self._rect_grid(loop, ulines - 2, vlines - 2)
        elif ((ulines <= 2 or vlines <= 2) and ulinear) or (
            not ulinear and not vlinear and ulines == 2 and vlines > 2
        ):
            N.mono_triangulation([a.pts for a in arcs], N.comp_y, self._fan)
        else:  # sampleMonoPoly, then evalStream's fans and evalRBArray's grid and meshes
            lines = N.lines_of([a.pts for a in arcs])
            grid = M.Grid(ulines, vlines, umin, umax, vmin, vmax)
            blocks = M.sample_mono_poly(lines, grid, ulinear, vlinear, self._fan)
            self.backend.grid(umin, umax, ulines - 1, vmax, vmin, vlines - 1)
            for high, low, lefts, rights in blocks:
                for k, i in enumerate(range(high, low, -1)):
                    self.backend.mesh(lefts[k + 1], vlines - 1 - i, rights[k + 1] - lefts[k + 1], 1)

    def _rect(self, loop: T.Arc, tb_or_lr: int) -> None:
        """triangulateRect: the sides' fans and a quad strip."""
        if loop.tail()[1] == loop.head()[1]:
            top = loop if loop.tail()[1] > loop.prev.prev.tail()[1] else loop.prev.prev
        else:
            top = loop.next if loop.tail()[0] > loop.prev.prev.tail()[0] else loop.prev
        left = top.next
        bot = left.next
        right = bot.next
        sides = (top.pts, bot.pts, left.pts, right.pts)
        across = (left.pts, right.pts, bot.pts, top.pts)
        if tb_or_lr == 1:
            self._rect_aux(*sides)
        elif tb_or_lr == -1:
            self._rect_aux(*across)
        elif len(top.pts) + len(bot.pts) < len(left.pts) + len(right.pts):
            self._rect_aux(*across)
        else:
            self._rect_aux(*sides)

    def _fan(self, points: list) -> None:
        self.backend.begin("fan")
        for u, v in points:
            self.backend.coord(u, v)
        self.backend.end()

    def _rect_aux(self, top: list, bot: list, left: list, right: list) -> None:
        nt, nb = len(top), len(bot)
        if nt == 2:
            self._fan([top[0], *left, *bot[1 : nb - 1]])
            self._fan([bot[nb - 2], *right])
            return
        if nb == 2:
            self._fan([bot[0], *right, *top[1 : nt - 1]])
            self._fan([top[nt - 2], *left])
            return
        d = len(left) // 2
        self._fan([top[nt - 2], *left[: d + 1]])
        self._fan([bot[1], top[nt - 2], *left[d:]])
        d = len(right) // 2
        if d < len(right) - 1:
            self._fan([top[1], *right[d:]])
        self._fan([bot[nb - 2], *right[: d + 1], top[1]])
        topd_left, topd_right = nt - 2, 1
        botd_left, botd_right = 1, nb - 2
        if nt < nb:
            delta = nb - nt
            u = delta // 2
            botd_left = 1 + u
            botd_right = nb - 2 - (delta - u)
            if botd_left > 1:
                self._fan([top[nt - 2], *bot[1 : botd_left + 1]])
            if botd_right < nb - 2:
                self._fan([top[1], *bot[botd_right : nb - 1]])
        elif nt > nb:
            delta = nt - nb
            u = delta // 2
            topd_left = nt - 2 - u
            topd_right = 1 + delta - u
            if topd_left < nt - 2:
                self._fan([bot[1], *top[topd_left : nt - 1]])
            if topd_right > 1:
                self._fan([bot[nb - 2], *top[1 : topd_right + 1]])
        if topd_left <= topd_right:
            return
        self.backend.begin("quad_strip")
        j = botd_left
        for i in range(topd_left, topd_right - 1, -1):
            self.backend.coord(*top[i])
            self.backend.coord(*bot[j])
            j += 1
        self.backend.end()

    def _rect_grid(self, loop: T.Arc, nu: int, nv: int) -> None:
        """triangulateRectGen: strips from each side to the grid inside, and its mesh."""
        if abs(float(F32(loop.tail()[1] - loop.head()[1]))) <= 0.00001:
            top = loop if loop.tail()[1] > loop.prev.prev.tail()[1] else loop.prev.prev
        else:
            top = loop.next if loop.tail()[0] > loop.prev.prev.tail()[0] else loop.prev
        left = top.next
        bot = left.next
        right = bot.next
        with np.errstate(all="ignore"):
            ustep = F32(F32(right.tail()[0] - left.tail()[0]) / F32(F32(nu) + F32(1)))
            vstep = F32(F32(top.tail()[1] - bot.tail()[1]) / F32(F32(nv) + F32(1)))
            uvals, vvals = [], []
            value = F32(left.tail()[0] + ustep)
            for _ in range(nu):
                uvals.append(value)
                value = F32(value + ustep)
            value = F32(bot.tail()[1] + vstep)
            for _ in range(nv):
                vvals.append(value)
                value = F32(value + vstep)
        self._strip_u([p[0] for p in reversed(top.pts)], top.pts[0][1], uvals, vvals[-1])
        self._strip_u(uvals, vvals[0], [p[0] for p in bot.pts], bot.pts[0][1])
        self._strip_v([p[1] for p in reversed(left.pts)], left.pts[0][0], vvals, uvals[0])
        self._strip_v(vvals, uvals[-1], [p[1] for p in right.pts], right.pts[0][0])
        if nu > 1 and nv > 1:
            self.backend.grid(uvals[0], uvals[-1], nu - 1, vvals[-1], vvals[0], nv - 1)
            self.backend.mesh(0, 0, nu - 1, nv - 1)

    def _strip_u(self, upper: list, vu: F32, lower: list, vl: F32) -> None:
        """OpenGLSurfaceEvaluator::evalUStrip: fans between two rows of u values."""
        N.xy_mono([(x, vu) for x in upper], [(x, vl) for x in lower], 0, self._fan)

    def _strip_v(self, left: list, ul: F32, right: list, ur: F32) -> None:
        """evalVStrip: fans between two columns of v values."""
        N.xy_mono([(ul, x) for x in left], [(ur, x) for x in right], 1, self._fan)


C_MAX_SUBDIVISIONS = 6  # renderhints' N_SUBDIVISIONS, which GLU never sets


def _loops(region: T.Bin, forward: bool):
    """Subdivider::render's and outline's walk: each loop once, from its first arc in the
    bin, its arcs in order (``forward``) or backwards, their marks cleared."""
    region.markall()
    for head in region:
        if head.mark:
            arcs, arc = [], head
            while True:
                arc.mark = False
                arcs.append(arc)
                arc = arc.next if forward else arc.prev
                if arc is head:
                    break
            yield head, arcs


def _is_rect(arcs: list) -> bool:
    if len(arcs) != 4:
        return False
    loop = arcs[0]

    def flat(arc: T.Arc, k: int) -> bool:
        return abs(float(F32(arc.tail()[k] - arc.head()[k]))) <= 0.00001

    pp = loop.prev.prev
    if flat(loop, 0) and flat(loop.next, 1) and flat(loop.prev, 1) and flat(pp, 0):
        return True
    return flat(loop, 1) and flat(loop.next, 0) and flat(loop.prev, 0) and flat(pp, 1)


def _irregular(region: T.Bin, param: int) -> list:
    """findIrregularS (param 0) and findIrregularT: the values where the region is not
    monotone, sorted and unique."""
    found = []
    for arc in region:
        a, b, c = arc.prev.tail(), arc.tail(), arc.head()
        if param == 0:
            if b[1] == a[1] and b[1] == c[1]:
                continue
            if (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1]):
                if a[0] == c[0] and a[1] == c[1]:
                    if len(arc.pts) > 2:
                        c = arc.pts[-2]
                    else:
                        a = arc.prev.pts[-2]
                if T.area(a, b, c) < 0:
                    found.append(b[0])
        else:
            if b[0] == a[0] and b[0] == c[0]:
                continue
            low = b[0] <= a[0] and b[0] <= c[0]
            high = b[0] >= a[0] and b[0] >= c[0]
            if not (low or high):
                continue
            if a[1] != b[1] and b[1] != c[1]:
                continue
            if not T.ccw_turn(arc.prev, arc, 0, right=low):
                found.append(b[1])
    return [F32(x) for x in sorted({float(x) for x in found})]


def _quilt_culled(quilt: Quilt2, mapdesc: C.Mapdesc) -> bool:
    """Quilt::isCulled: the whole quilt's control points outside one clip plane."""
    so, to = quilt.orders
    s0, t0 = quilt.offsets
    points = quilt.points[s0 : s0 + so * quilt.widths(0), t0 : t0 + to * quilt.widths(1)]
    culled = _transform(mapdesc, mapdesc.cmat, points).reshape(-1, MAXCOORDS)
    return C.cull_check(culled, mapdesc.inhcoords) == C.CULL_TRIVIAL_REJECT

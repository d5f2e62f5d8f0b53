"""A surface in GLU_NURBS_TESSELLATOR mode, as libGLU 9.0's OpenGLSurfaceEvaluator with
``output_triangles`` does it (``interface/glsurfeval.cc``, ``bezierPatchMesh.cc``,
``insurfeval.cc``): the primitives the subdivider makes are recorded as (u, v) strips into
one patch mesh per cell (a cell's maps go into the mesh being filled until a map of a kind
it already has starts the next, put in front), a mesh's grid as quad strips; at the
surface's end every mesh, the last first, is evaluated in float and handed to the
callbacks: texture coordinate, color, then the normal (of the normal map, or from the
vertex map's partial derivatives when a normal callback is set) and the vertex."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ... import GL
from .knots import Quilt2

F32 = np.float32
_KINDS = {GL.GL_MAP2_VERTEX_3: 0, GL.GL_MAP2_VERTEX_4: 0, GL.GL_MAP2_NORMAL: 1}
_KINDS |= {GL.GL_MAP2_INDEX: 2, GL.GL_MAP2_COLOR_4: 2}
_KINDS |= {getattr(GL, f"GL_MAP2_TEXTURE_COORD_{n}"): 3 for n in (1, 2, 3, 4)}
_PRIMITIVES = {"fan": GL.GL_TRIANGLE_FAN, "quad_strip": GL.GL_QUAD_STRIP}
_MYZERO, _MYDELTA = 0.000001, 0.001  # insurfeval.cc's AVOID_ZERO_NORMAL


class _Mesh:
    """A bezierPatchMesh: up to one patch of each kind, and its strips."""

    def __init__(self) -> None:
        self.patches: list = [None] * 4
        self.strips: list = []  # (GL primitive, [(u, v), ...])


class _Machine:
    """A surfEvalMachine: one map's patch and its cached Bernstein coefficients."""

    def __init__(self, patch: tuple) -> None:
        self.points, self.u1, self.u2, self.v1, self.v2 = patch
        self.k = self.points.shape[2]
        self.uprime = self.vprime = F32(-1.0)
        self.ucoeff = self.vcoeff = self.uderiv = self.vderiv = None

    def evaluate(self, u: F32, v: F32, derivatives: bool) -> tuple:
        """inDoDomain2EM (and inDoDomain2WithDerivsEM): the point, and its u and v
        partials."""
        with np.errstate(all="ignore"):
            up = F32(F32(u - self.u1) / F32(self.u2 - self.u1))
            vp = F32(F32(v - self.v1) / F32(self.v2 - self.v1))
        uorder, vorder = self.points.shape[:2]
        if self.uprime != up:
            self.ucoeff, self.uderiv = _bernstein(uorder, up, derivatives)
            self.uprime = up
        if self.vprime != vp:
            self.vcoeff, self.vderiv = _bernstein(vorder, vp, derivatives)
            self.vprime = vp
        point = np.zeros(self.k, F32)
        du, dv = np.zeros(self.k, F32), np.zeros(self.k, F32)
        with np.errstate(all="ignore"):
            for j in range(self.k):
                r = F32(0.0)
                for row in range(uorder):
                    data = self.points[row, :, j]
                    p = F32(self.vcoeff[0] * data[0])
                    pdv = F32(self.vderiv[0] * data[0]) if derivatives else F32(0.0)
                    for col in range(1, vorder):
                        p = F32(p + F32(self.vcoeff[col] * data[col]))
                        if derivatives:
                            pdv = F32(pdv + F32(self.vderiv[col] * data[col]))
                    r = F32(r + F32(self.ucoeff[row] * p))
                    if derivatives:
                        du[j] = F32(du[j] + F32(self.uderiv[row] * p))
                        dv[j] = F32(dv[j] + F32(self.ucoeff[row] * pdv))
                point[j] = r
        return point, du, dv


def _bernstein(order: int, t: F32, derivatives: bool) -> tuple:
    """inPreEvaluate, or inPreEvaluateWithDeriv: the Bernstein polynomials of degree
    order - 1 at t (and their derivatives)."""
    mt = F32(F32(1.0) - t)
    if order == 1:
        return [F32(1.0)], [F32(0.0)]
    coeff = [mt, t] + [F32(0.0)] * (order - 2)

    def step(i: int) -> None:
        oldval = F32(coeff[0] * t)
        coeff[0] = F32(mt * coeff[0])
        for j in range(1, i):
            temp = oldval
            oldval = F32(coeff[j] * t)
            coeff[j] = F32(temp + F32(mt * coeff[j]))
        coeff[i] = oldval

    if not derivatives or order == 2:
        for i in range(2, order):
            step(i)
        return coeff, [F32(-1.0), F32(1.0)] if order == 2 else None
    for i in range(2, order - 1):
        step(i)
    deriv = [F32(-coeff[0])] + [F32(0.0)] * (order - 1)
    for j in range(1, order - 1):
        deriv[j] = F32(coeff[j - 1] - coeff[j])
    deriv[order - 1] = coeff[order - 2]
    step(order - 1)
    return coeff, deriv


class SurfaceTessellator:
    """The surface Backend of GLU_NURBS_TESSELLATOR mode: the subdivider's calls recorded,
    evaluated at the end into ``emit`` (the renderer's callbacks: kind, values)."""

    def __init__(self, emit: Callable[..., None], normal_callback: bool) -> None:
        self.emit = emit
        self.auto_normal = normal_callback
        self.meshes: list[_Mesh] = []  # the last made first
        self.grid_values: tuple = ()
        self.strip: list | None = None

    def begin_surface(self, wire: bool) -> None:
        GL.glPushAttrib(GL.GL_EVAL_BIT)

    def map(self, quilt: Quilt2, i: int, j: int) -> None:
        kind = _KINDS.get(quilt.type)
        sb, tb = quilt.breakpoints
        patch = (quilt.patch(i, j), sb[i], sb[i + 1], tb[j], tb[j + 1])
        if kind is None or not self.meshes or self.meshes[0].patches[kind] is not None:
            self.meshes.insert(0, _Mesh())
        if kind is not None:
            self.meshes[0].patches[kind] = patch
        GL.glEnable(quilt.type)

    def grid(self, u0: Any, u1: Any, nu: int, v0: Any, v1: Any, nv: int) -> None:
        self.grid_values = (F32(u0), F32(u1), nu, F32(v0), F32(v1), nv)

    def mesh(self, u: int, v: int, n: int, m: int) -> None:
        """mapmesh2f: the grid's quads as quad strips, along the longer direction."""
        u0, u1, nu, v0, v1, nv = self.grid_values
        if nu == 0 or nv == 0:
            return
        with np.errstate(all="ignore"):
            du, dv = F32(F32(u1 - u0) / F32(nu)), F32(F32(v1 - v0) / F32(nv))

            def at(i: int, first: F32, last: F32, steps: int, d: F32) -> F32:
                return last if i == steps else F32(first + F32(F32(i) * d))

            along_u = nu >= nv  # the strips run along the longer direction
            axes = [(u, n, u0, u1, nu, du), (v, m, v0, v1, nv, dv)]
            (start, count, *outer), (low, span, *inner) = axes if along_u else axes[::-1]
            for i in range(start, start + count):
                a, b = at(i, *outer), at(i + 1, *outer)
                self.begin("quad_strip")
                for j in range(low + span, low - 1, -1):
                    c = at(j, *inner)
                    for x, y in ((a, c), (b, c)) if along_u else ((c, b), (c, a)):
                        self.coord(x, y)
                self.end()

    def begin(self, mode: str) -> None:
        self.strip = [_PRIMITIVES.get(mode, GL.GL_LINE_STRIP), []]

    def coord(self, u: Any, v: Any) -> None:
        self.strip[1].append((F32(u), F32(v)))

    def end(self) -> None:
        if self.strip[1]:
            self.meshes[0].strips.append(tuple(self.strip))

    def end_surface(self) -> None:
        machines: list = [None] * 4
        for mesh in self.meshes:
            for kind, patch in enumerate(mesh.patches):
                if patch is not None:
                    machines[kind] = _Machine(patch)
            for primitive, coords in mesh.strips:
                self.emit("begin", primitive)
                for u, v in coords:
                    self._evaluate(machines, u, v)
                self.emit("end")
        GL.glPopAttrib()

    def _evaluate(self, machines: list, u: F32, v: F32) -> None:
        """inDoEvalCoord2EM."""
        vertex, normal, color, texture = machines
        if texture is not None:
            self.emit("texture", texture.evaluate(u, v, False)[0])
        if color is not None:
            self.emit("color", color.evaluate(u, v, False)[0])
        if normal is not None:
            self.emit("normal", normal.evaluate(u, v, False)[0])
            if vertex is not None:
                self._vertex(vertex.evaluate(u, v, False)[0], vertex.k, u, v)
        elif self.auto_normal and vertex is not None:
            point, du, dv = vertex.evaluate(u, v, True)
            if vertex.k == 4:
                _first_partials(point, du, dv)
            if all(abs(float(x)) <= _MYZERO for x in dv[:3]):
                u = _nudge(u, vertex.u1, vertex.u2)
                dv = vertex.evaluate(u, v, True)[2]
                if vertex.k == 4:
                    _first_partials(point, du, dv)
            elif all(abs(float(x)) <= _MYZERO for x in du[:3]):
                v = _nudge(v, vertex.v1, vertex.v2)
                du = vertex.evaluate(u, v, True)[1]
                if vertex.k == 4:
                    _first_partials(point, du, dv)
            self.emit("normal", _normal(du, dv))
            self._vertex(point, vertex.k, u, v)
        elif vertex is not None:
            self._vertex(vertex.evaluate(u, v, False)[0], vertex.k, u, v)

    def _vertex(self, point: np.ndarray, k: int, u: F32, v: F32) -> None:
        values = np.zeros(5, F32)
        values[:k] = point
        if k == 4:
            with np.errstate(all="ignore"):
                values[:3] = values[:3] / values[3]
        values[3], values[4] = u, v
        self.emit("vertex", values)


def _nudge(x: F32, low: F32, high: F32) -> F32:
    """AVOID_ZERO_NORMAL's step away from a degenerate partial, inward."""
    d = float(_MYDELTA) * float(F32(high - low))
    return F32(float(x) + d) if float(x) - d < float(low) else F32(float(x) - d)


def _first_partials(p: np.ndarray, pu: np.ndarray, pv: np.ndarray) -> None:
    """inComputeFirstPartials: the rational partials' numerators, in place."""
    for d in (pu, pv):
        for i in range(3):
            d[i] = F32(F32(d[i] * p[3]) - F32(d[3] * p[i]))


def _normal(pu: np.ndarray, pv: np.ndarray) -> np.ndarray:
    """inComputeNormal2: pu x pv, normalized."""
    n = np.array(
        [
            F32(F32(pu[1] * pv[2]) - F32(pu[2] * pv[1])),
            F32(F32(pu[2] * pv[0]) - F32(pu[0] * pv[2])),
            F32(F32(pu[0] * pv[1]) - F32(pu[1] * pv[0])),
        ],
        F32,
    )
    total = F32(F32(F32(n[0] * n[0]) + F32(n[1] * n[1])) + F32(n[2] * n[2]))
    mag = F32(math.sqrt(float(total)))
    if mag > 0.0:
        with np.errstate(all="ignore"):
            n = n / mag
    return n

"""GLU's NURBS renderer: SGI libGLU 9.0's ``libnurbs`` for curves, called as PyOpenGL 4.0
calls it (``OpenGL/GLU/glunurbs.py``).

``GLUnurbs`` holds what libGLU's ``GLUnurbs`` holds: a map description per map type
(``curves.Mapdesc``: its sampling method, tolerances, steps, culling, and its sampling and
culling matrices), the display mode, the auto-load flag, the mode (GLU_NURBS_RENDERER or
GLU_NURBS_TESSELLATOR), the callbacks and their user data, and the curve being given.
gluNurbsProperty and gluGetNurbsProperty are ``glinterface.cc``'s, values and errors.

A curve is libGLU's from gluNurbsCurve on: its knots checked (``knots.validate``) and its
spline converted into Bezier segments (``knots.to_bezier``), then at gluEndCurve (or at
once, outside gluBeginCurve) drawn as ``curves.draw_curves`` samples it: in
GL_NURBS_RENDERER mode through the GL evaluators, the GL calls libGLU makes
(glPushAttrib(GL_EVAL_BIT), glMap1f and glEnable of each segment, glMapGrid1f and
glEvalMesh1(GL_LINE) of each span, glPopAttrib), so the pixels are Mesa's of libGLU's
calls; in GL_NURBS_TESSELLATOR mode evaluated as libGLU's ``incurveeval.cc`` does, into the
GLU_NURBS_BEGIN / VERTEX / NORMAL / COLOR / TEXTURE_COORD / END callbacks (or their _DATA
forms). The GL calls are C calls (``library_calls``): no GLError is raised for them.
A surface is drawn at gluEndSurface as ``surfaces.Surface`` draws it: through the GL
evaluators as libGLU's OpenGLSurfaceEvaluator does, or in GLU_NURBS_TESSELLATOR mode into
the callbacks as ``patchmesh`` evaluates it; its trim loops (gluBeginTrim, gluPwlCurve,
gluNurbsCurve, gluEndTrim) make the region it covers (``trims``), whose pieces are
triangulated as libGLU's ``slicer.cc`` and ``nurbtess`` do (``nurbtess``, ``samplemono``).
"""

# ruff: noqa: N802, N803 - GLU's names

from __future__ import annotations

import ctypes
import sys
import traceback
from collections.abc import Callable
from typing import Any

import numpy as np

from ... import GL
from ...api import evaluators as _evaluators
from ...api.command import library_calls
from ...pyopengl.error import GLUError
from ..constants import (
    GLU_AUTO_LOAD_MATRIX,
    GLU_CULLING,
    GLU_DISPLAY_MODE,
    GLU_DOMAIN_DISTANCE,
    GLU_FILL,
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_MAP1_TRIM_2,
    GLU_MAP1_TRIM_3,
    GLU_NURBS_BEGIN,
    GLU_NURBS_BEGIN_DATA,
    GLU_NURBS_COLOR,
    GLU_NURBS_COLOR_DATA,
    GLU_NURBS_END,
    GLU_NURBS_END_DATA,
    GLU_NURBS_ERROR,
    GLU_NURBS_ERROR1,
    GLU_NURBS_MODE,
    GLU_NURBS_NORMAL,
    GLU_NURBS_NORMAL_DATA,
    GLU_NURBS_RENDERER,
    GLU_NURBS_TESSELLATOR,
    GLU_NURBS_TEXTURE_COORD,
    GLU_NURBS_TEXTURE_COORD_DATA,
    GLU_NURBS_VERTEX,
    GLU_NURBS_VERTEX_DATA,
    GLU_OBJECT_PARAMETRIC_ERROR,
    GLU_OBJECT_PATH_LENGTH,
    GLU_OUTLINE_PATCH,
    GLU_OUTLINE_POLYGON,
    GLU_PARAMETRIC_ERROR,
    GLU_PARAMETRIC_TOLERANCE,
    GLU_PATH_LENGTH,
    GLU_SAMPLING_METHOD,
    GLU_SAMPLING_TOLERANCE,
    GLU_U_STEP,
    GLU_V_STEP,
)
from ..quadrics import gl_enum, store
from . import curves as C
from . import knots as K
from . import patchmesh as P
from . import surfaces as S
from . import trims

__all__ = ["GLUnurbs", "GLUnurbsObj", "gluBeginCurve", "gluDeleteNurbsRenderer", "gluEndCurve"]
__all__ += ["gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluNewNurbsRenderer"]
__all__ += ["gluNurbsCallback", "gluNurbsCallbackData", "gluNurbsCallbackDataEXT"]
__all__ += ["gluNurbsCurve", "gluNurbsProperty"]
__all__ += ["gluBeginSurface", "gluEndSurface", "gluNurbsSurface"]
__all__ += ["gluBeginTrim", "gluEndTrim", "gluPwlCurve"]

F32 = np.float32

# libGLU's maps: (type, rational, coordinates), as GLUnurbs's constructor defines them, and
# the trimming curves' N_P2D and N_P2DR.
_N_P2D, _N_P2DR = 0x8, 0xD
_MAPS = [(_N_P2D, 0, 2), (_N_P2DR, 1, 3)]
_MAPS += [(GL.GL_MAP2_NORMAL, 0, 3), (GL.GL_MAP1_NORMAL, 0, 3)]
for _n in (1, 2, 3, 4):
    for _prefix in ("GL_MAP2_TEXTURE_COORD_", "GL_MAP1_TEXTURE_COORD_"):
        _MAPS.append((getattr(GL, f"{_prefix}{_n}"), int(_n == 4), _n))
_MAPS += [(GL.GL_MAP2_VERTEX_4, 1, 4), (GL.GL_MAP1_VERTEX_4, 1, 4)]
_MAPS += [(GL.GL_MAP2_VERTEX_3, 0, 3), (GL.GL_MAP1_VERTEX_3, 0, 3)]
_MAPS += [(GL.GL_MAP2_COLOR_4, 0, 4), (GL.GL_MAP1_COLOR_4, 0, 4)]
_MAPS += [(GL.GL_MAP2_INDEX, 0, 1), (GL.GL_MAP1_INDEX, 0, 1)]
# The maps gluNurbsProperty sets: the vertex maps (the getters read GL_MAP2_VERTEX_3's).
_VERTEX_MAPS = (GL.GL_MAP2_VERTEX_3, GL.GL_MAP2_VERTEX_4, GL.GL_MAP1_VERTEX_3, GL.GL_MAP1_VERTEX_4)

# nurbsconsts.h's display modes and culling values
_N_FILL, _N_OUTLINE_POLY, _N_OUTLINE_PATCH = 1.0, 2.0, 5.0
_N_CULLINGON, _N_NOCULLING = 1.0, 0.0
_MAX_SUBDIVISIONS = 6  # renderhints' N_SUBDIVISIONS, which GLU never sets
_METHODS = {  # GLU's sampling method: libGLU's
    GLU_PATH_LENGTH: C.N_PATHLENGTH,
    GLU_PARAMETRIC_ERROR: C.N_PARAMETRICDISTANCE,
    GLU_DOMAIN_DISTANCE: C.N_DOMAINDISTANCE,
    GLU_OBJECT_PARAMETRIC_ERROR: C.N_OBJECTSPACE_PARA,
    GLU_OBJECT_PATH_LENGTH: C.N_OBJECTSPACE_PATH,
}

# PyOpenGL's callbacks for a nurb: each "which" and the values its wrapper hands the
# Python function (None: the C arguments as they are).
_VECTOR_SIZES = {
    GLU_NURBS_VERTEX: 3,
    GLU_NURBS_VERTEX_DATA: 3,
    GLU_NURBS_NORMAL: 3,
    GLU_NURBS_NORMAL_DATA: 3,
    GLU_NURBS_COLOR: 4,
    GLU_NURBS_COLOR_DATA: 4,
}
_WRAPPED = set(_VECTOR_SIZES) | {GLU_NURBS_BEGIN_DATA, GLU_NURBS_END_DATA}
_WRAPPED |= {GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA}
_CALLBACKS = _WRAPPED | {GLU_NURBS_BEGIN, GLU_NURBS_END, GLU_NURBS_ERROR}


class GLUnurbs:
    """A NURBS renderer, with gluNewNurbsRenderer's defaults."""

    def __init__(self) -> None:
        self.maps = {t: C.Mapdesc(rational, n) for t, rational, n in _MAPS}
        for mapdesc in self.vertex_maps():
            mapdesc.sampling_method = F32(C.N_PATHLENGTH)
            mapdesc.pixel_tolerance = F32(50.0)
            mapdesc.error_tolerance = F32(0.5)
            mapdesc.set_steps(True, F32(100.0))
            mapdesc.set_steps(False, F32(100.0))
        self.display = F32(_N_FILL)
        self.autoload = True
        self.tessellating = False
        self.callbacks: dict[int, Callable[..., Any]] = {}
        self.user_data: Any = None
        self.in_curve = 0
        self.curve: list = [None, []]
        self.in_surface = 0
        self.in_trim = False
        self.trims: list = []  # each loop's curves
        self.quilts: list = []  # the surface's, libGLU's order: the last given first
        self.data_valid = True
        # The untrimmed case's domain-distance grids: on once GLU_DOMAIN_DISTANCE is set
        # (never off again, as libGLU's flag), at GLU_U_STEP and GLU_V_STEP as given.
        self.domain_distance = False
        self.domain_rates = [F32(100.0), F32(100.0)]

    def vertex_maps(self) -> list[C.Mapdesc]:
        return [self.maps[t] for t in _VERTEX_MAPS]

    # -- errors and callbacks, as libGLU and ctypes call them --------------------------------

    def post_error(self, code: int) -> None:
        if GLU_NURBS_ERROR in self.callbacks:
            self.call(GLU_NURBS_ERROR, code)

    def emit_surface(self, kind: str, *values: Any) -> None:
        """A surface evaluator's callback: begin, end, or a point's values."""
        if kind == "begin":
            self.emit(GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, int(values[0]))
        elif kind == "end":
            self.emit(GLU_NURBS_END, GLU_NURBS_END_DATA)
        else:
            plain, data_form = _SURFACE_OUTPUTS[kind]
            self.emit(plain, data_form, _Values(values[0]))

    def nurbs_error(self, number: int) -> None:
        """libGLU's errorHandler: NURBS error ``number`` as GLU_NURBS_ERROR<number>."""
        self.post_error(GLU_NURBS_ERROR1 + number - 1)

    def call(self, which: int, *args: Any) -> None:
        function = self.callbacks[which]
        try:
            function(*args)
        except (Exception, SystemExit):  # ctypes ignores sys.exit() too; not Ctrl-C here
            print(f"Exception ignored on calling ctypes callback function: {function!r}",
                  file=sys.stderr)  # fmt: skip
            traceback.print_exc()

    def emit(self, plain: int, data_form: int, *args: Any) -> None:
        """The _DATA form with the user data if there is one, else the plain form."""
        if data_form in self.callbacks:
            self.call(data_form, *args, self.user_data)
        elif plain in self.callbacks:
            self.call(plain, *args)

    # -- matrices (glrenderer.cc) -------------------------------------------------------------

    def load_gl_matrices(self) -> None:
        with library_calls():
            self._load_gl_matrices()

    def _load_gl_matrices(self) -> None:
        model = np.array(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), F32).reshape(4, 4)
        projection = np.array(GL.glGetFloatv(GL.GL_PROJECTION_MATRIX), F32).reshape(4, 4)
        viewport = [int(v) for v in np.asarray(GL.glGetIntegerv(GL.GL_VIEWPORT)).reshape(-1)]
        self.use_matrices(model, projection, viewport)

    def use_matrices(self, model: np.ndarray, projection: np.ndarray, viewport: list) -> None:
        """GLUnurbs::useGLMatrices: the culling matrix model x projection (row vectors) and
        the sampling matrix, that one scaled to pixels in x and y, with no z."""
        vmat = _multiply(model, projection)
        sampling = vmat.copy()
        sampling[:, 0] = vmat[:, 0] * F32(0.5 * float(F32(viewport[2])))
        sampling[:, 1] = vmat[:, 1] * F32(0.5 * float(F32(viewport[3])))
        sampling[:, 2] = 0.0
        for mapdesc in self.vertex_maps():
            mapdesc.cmat = vmat.copy()
            mapdesc.smat = sampling.copy()

    # -- curves and trims (nurbsinterfac.cc, nurbstess.cc) ------------------------------------

    def begin_curve(self) -> None:
        if self.in_curve:
            self.nurbs_error(6)
            self.end_curve()
        self.in_curve = 1
        self.curve = [None, []]  # its kind ("nurbs" or "pwl") and parts, in the order given
        if self.in_trim:
            self.trims[-1].append(self.curve)
        else:
            if self.autoload:  # bgnrender
                self.load_gl_matrices()
            self.data_valid = True

    def nurbs_curve(
        self, knots: np.ndarray, stride: int, control: Any, order: int, type: int
    ) -> None:
        """NurbsTessellator::nurbscurve (its NULL-points and negative-stride errors cannot
        come through PyOpenGL's form)."""
        type = {GLU_MAP1_TRIM_2: _N_P2D, GLU_MAP1_TRIM_3: _N_P2DR}.get(type, type)
        mapdesc = self.maps.get(type)
        if mapdesc is None:
            self.nurbs_error(35)
            self.data_valid = False
            return
        status = K.validate(knots, order)
        if status:
            self.nurbs_error(status)
            return
        quilt = K.to_bezier(type, knots, control, stride, order, mapdesc.ncoords)
        self._curve_part("nurbs", (quilt, mapdesc), 24)

    def pwl_curve(self, points: np.ndarray) -> None:
        """NurbsTessellator::pwlcurve of GLU_MAP1_TRIM_2 points (the one type PyOpenGL's
        gluPwlCurve passes), a point the same as the one before (to 1e-5) dropped."""
        kept: list = []
        for s_, t_ in points:
            if kept and abs(float(F32(kept[-1][0] - s_))) <= 0.00001:
                if abs(float(F32(kept[-1][1] - t_))) <= 0.00001:
                    continue
            kept.append((F32(s_), F32(t_)))
        if not self.in_trim:
            self.nurbs_error(19)
            return
        self._curve_part("pwl", kept, 21)

    def _curve_part(self, kind: str, part: Any, mixed_error: int) -> None:
        """do_nurbscurve / do_pwlcurve: the part added to the curve being given (begun and
        ended around it when none is)."""
        if not self.in_curve:
            self.begin_curve()
            self.in_curve = 2
        if self.curve[0] is None:
            self.curve[0] = kind
        elif self.curve[0] != kind:
            self.nurbs_error(mixed_error)
            self.data_valid = False
            return
        self.curve[1].append(part)
        if self.in_curve == 2:
            self.end_curve()

    def end_curve(self) -> None:
        if not self.in_curve:
            self.nurbs_error(7)
            return
        self.in_curve = 0
        if self.in_trim:
            return
        kind, parts = self.curve
        if not self.data_valid:
            return
        if kind != "nurbs":
            self.nurbs_error(9)  # (a curve of no gluNurbsCurve)
            return
        backend = _Tessellator(self) if self.tessellating else _Renderer()
        with library_calls():
            C.draw_curves(backend, parts[::-1], _MAX_SUBDIVISIONS)

    def begin_trim(self) -> None:
        if not self.in_surface:
            self.nurbs_error(15)
            self.begin_surface()
            self.in_surface = 2
        if self.in_trim:
            self.nurbs_error(16)
            self.end_trim()
        self.in_trim = True
        self.trims.append([])

    def end_trim(self) -> None:
        if not self.in_trim:
            self.nurbs_error(17)
            return
        self.in_trim = False
        if not self.trims[-1]:
            self.nurbs_error(18)
            self.data_valid = False

    def trim_region(self) -> trims.Bin:
        """Subdivider::addArc of each loop's curves: a pwl curve's points as one arc, a
        NURBS curve's Bezier segments as an arc each (of each curve, its first part only, as
        libGLU reads it)."""
        region = trims.Bin()
        for loop in self.trims:
            previous = None
            for kind, parts in loop:
                if not parts:
                    continue
                if kind == "pwl":
                    arcs = [trims.Arc(trims.ARC_NONE, list(parts[0]))]
                else:
                    quilt, mapdesc = parts[0]
                    arcs = []
                    for index in range(quilt.width):
                        arc = trims.Arc(trims.ARC_NONE)
                        arc.curve = (quilt.segment(index), mapdesc)
                        arcs.append(arc)
                for arc in arcs:
                    region.add(arc)
                    previous = arc.append(previous)
        return region

    # -- surfaces (nurbsinterfac.cc, nurbstess.cc) --------------------------------------------

    def begin_surface(self) -> None:
        if self.in_surface:
            self.nurbs_error(27)
            self.end_surface()
        self.in_surface = 1
        if self.autoload:  # bgnrender
            self.load_gl_matrices()
        self.data_valid = True
        self.quilts = []
        self.trims = []

    def nurbs_surface(
        self, knots: tuple, strides: tuple, control: np.ndarray, orders: tuple, type: int
    ) -> None:
        """NurbsTessellator::nurbssurface: the s knots checked, then the t knots."""
        mapdesc = self.maps.get(type)
        if mapdesc is None:
            self.nurbs_error(35)
            self.data_valid = False
            return
        for axis_knots, order in zip(knots, orders, strict=True):
            status = K.validate(axis_knots, order)
            if status:
                self.nurbs_error(status)
                return
        quilt = K.to_bezier_2d(type, knots, control, strides, orders, mapdesc.ncoords)
        if not self.in_surface:
            self.begin_surface()
            self.in_surface = 2
        self.quilts.insert(0, (quilt, mapdesc))
        if self.in_surface == 2:
            self.end_surface()

    def end_surface(self) -> None:
        if self.in_trim:
            self.nurbs_error(12)
            self.end_trim()
        if not self.in_surface:
            self.nurbs_error(13)
            return
        self.in_surface = 0
        quilts, self.quilts = self.quilts, []
        if not self.data_valid or not quilts:
            return
        region = self.trim_region() if self.trims else None
        if self.tessellating:
            normals = {GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA} & set(self.callbacks)
            backend = P.SurfaceTessellator(self.emit_surface, bool(normals))
        else:
            backend = _SurfaceRenderer()
        domain = (self.domain_distance, *self.domain_rates)
        surface = S.Surface(backend, quilts, float(self.display), domain)
        with library_calls():
            try:
                surface.draw(region, self._trim_velocity)
            except trims.TrimError:
                # libGLU's longjmp to the setjmp of its mysetjmp, a function that has
                # returned (GCC never inlines a function calling setjmp), lands after the
                # drawSurfaces call that reused its stack slot: the drawing stops, what was
                # drawn stays drawn, and the error is never reported (an unclosed trim loop
                # draws nothing, silently).
                pass

    @staticmethod
    def _trim_velocity(points: np.ndarray, mapdesc: C.Mapdesc) -> np.float32:
        """Mapdesc::calcVelocityRational / Nonrational of a trim curve's segment: its
        largest first derivative over [0, 1]."""
        if mapdesc.rational:
            nc = mapdesc.inhcoords
            with np.errstate(all="ignore"):
                points = points[:, :nc] / points[:, nc : nc + 1]
        return C.partial_velocity(mapdesc, points, 1, F32(1.0))


def _multiply(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """libGLU's multmatrix4d: each row of ``left`` times ``right``, in float, in order."""
    return (
        left[:, 0:1] * right[0]
        + left[:, 1:2] * right[1]
        + left[:, 2:3] * right[2]
        + (left[:, 3:4] * right[3])
    )


class _Renderer:
    """libGLU's Backend with its OpenGLCurveEvaluator drawing: the GL evaluators."""

    def begin_curve(self) -> None:
        GL.glPushAttrib(GL.GL_EVAL_BIT)

    def map(self, quilt: K.Quilt, index: int, low: Any, high: Any, ncoords: int) -> None:
        points = quilt.segment(index).reshape(-1)
        _evaluators.glMap1f(quilt.type, float(low), float(high), ncoords, quilt.order, points)
        GL.glEnable(quilt.type)

    def grid(self, low: Any, high: Any, nu: int) -> None:
        GL.glMapGrid1f(C.c_int(nu), float(low), float(high))

    def mesh(self, start: int, n: int) -> None:
        GL.glEvalMesh1(GL.GL_LINE, C.c_int(start), C.c_int(start + n))

    def end_curve(self) -> None:
        GL.glPopAttrib()


class _SurfaceRenderer:
    """libGLU's Backend with its OpenGLSurfaceEvaluator drawing: the GL evaluators, the
    polygon mode of the display mode for the surface, given back after it."""

    def __init__(self) -> None:
        self.wire = False
        self.modes = (GL.GL_FILL, GL.GL_FILL)

    def begin_surface(self, wire: bool) -> None:
        GL.glPushAttrib(GL.GL_EVAL_BIT)
        self.modes = tuple(int(m) for m in np.asarray(GL.glGetIntegerv(GL.GL_POLYGON_MODE))[:2])
        self.wire = wire
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_LINE if wire else GL.GL_FILL)

    def map(self, quilt: K.Quilt2, i: int, j: int) -> None:
        points = quilt.patch(i, j)
        (so, to), k = quilt.orders, points.shape[2]
        sb, tb = quilt.breakpoints
        low, high = float(sb[i]), float(sb[i + 1])
        _evaluators.glMap2f(
            quilt.type, low, high, to * k, so, float(tb[j]), float(tb[j + 1]), k, to,
            np.ascontiguousarray(points).reshape(-1),
        )  # fmt: skip
        GL.glEnable(quilt.type)

    def grid(self, u0: Any, u1: Any, nu: int, v0: Any, v1: Any, nv: int) -> None:
        GL.glMapGrid2d(nu, float(u0), float(u1), nv, float(v0), float(v1))

    def mesh(self, u: int, v: int, n: int, m: int) -> None:
        GL.glEvalMesh2(GL.GL_LINE if self.wire else GL.GL_FILL, u, u + n, v, v + m)

    def begin(self, mode: str) -> None:
        kinds = {"fan": GL.GL_TRIANGLE_FAN, "quad_strip": GL.GL_QUAD_STRIP}
        GL.glBegin(kinds.get(mode, GL.GL_LINE_STRIP))

    def coord(self, u: Any, v: Any) -> None:
        GL.glEvalCoord2f(float(u), float(v))

    def end(self) -> None:
        GL.glEnd()

    def end_surface(self) -> None:
        GL.glPopAttrib()
        GL.glPolygonMode(GL.GL_FRONT, self.modes[0])
        GL.glPolygonMode(GL.GL_BACK, self.modes[1])


# OpenGLCurveEvaluator's maps in callback mode: 0 vertex, 1 normal, 2 color, 3 texture
_WHICH = {
    GL.GL_MAP1_VERTEX_3: (0, 3),
    GL.GL_MAP1_VERTEX_4: (0, 4),
    GL.GL_MAP1_INDEX: (2, 1),
    GL.GL_MAP1_COLOR_4: (2, 4),
    GL.GL_MAP1_NORMAL: (1, 3),
    GL.GL_MAP1_TEXTURE_COORD_1: (3, 1),
    GL.GL_MAP1_TEXTURE_COORD_2: (3, 2),
    GL.GL_MAP1_TEXTURE_COORD_3: (3, 3),
    GL.GL_MAP1_TEXTURE_COORD_4: (3, 4),
}
# The callbacks of each map, in the order inDoEvalCoord1 calls them.
_OUTPUTS = (
    (3, GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA),
    (2, GLU_NURBS_COLOR, GLU_NURBS_COLOR_DATA),
    (1, GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA),
    (0, GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA),
)


_SURFACE_OUTPUTS = {
    "texture": (GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA),
    "color": (GLU_NURBS_COLOR, GLU_NURBS_COLOR_DATA),
    "normal": (GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA),
    "vertex": (GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA),
}


class _Tessellator:
    """libGLU's OpenGLCurveEvaluator in GLU_NURBS_TESSELLATOR mode (``incurveeval.cc``):
    each segment's maps kept, each grid point evaluated in float and handed to the
    callbacks. The maps are still enabled in GL, as libGLU's Backend::curvpts does."""

    def __init__(self, nurb: GLUnurbs) -> None:
        self.nurb = nurb
        self.maps: dict[int, tuple] = {}
        self.grid_values = (F32(0.0), F32(0.0), 0)

    def begin_curve(self) -> None:
        self.maps = {}

    def map(self, quilt: K.Quilt, index: int, low: Any, high: Any, ncoords: int) -> None:
        which, dimension = _WHICH.get(quilt.type, (0, 0))
        points = quilt.segment(index)[:, :dimension]
        self.maps[which] = (F32(low), F32(high), points)
        GL.glEnable(quilt.type)

    def grid(self, low: Any, high: Any, nu: int) -> None:
        self.grid_values = (F32(low), F32(high), C.c_int(nu))

    def mesh(self, start: int, n: int) -> None:
        u0, u1, nu = self.grid_values
        if nu == 0:
            return
        with np.errstate(all="ignore"):
            du = F32(F32(u1 - u0) / F32(nu))
            self.nurb.emit(GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, GL.GL_LINE_STRIP)
            for i in range(C.c_int(start), C.c_int(start + n) + 1):
                u = u1 if i == nu else F32(u0 + F32(F32(i) * du))
                for which, plain, data_form in _OUTPUTS:
                    if which in self.maps:
                        values = _evaluate(*self.maps[which], u)
                        self.nurb.emit(plain, data_form, _Values(values))
            self.nurb.emit(GLU_NURBS_END, GLU_NURBS_END_DATA)

    def end_curve(self) -> None:
        pass


class _Values:
    """An evaluated point as libGLU's callbacks get it: a float array in C memory."""

    def __init__(self, values: np.ndarray) -> None:
        self.array = (ctypes.c_float * max(4, len(values)))(*[float(v) for v in values])


def _evaluate(low: np.float32, high: np.float32, points: np.ndarray, u: np.float32) -> np.ndarray:
    """inDoDomain1: the Bezier segment at u by its Bernstein coefficients, in float."""
    v = F32(F32(u - low) / F32(high - low))
    coeff = _bernstein(len(points), v)
    result = np.zeros(points.shape[1], F32)
    for row in range(len(points)):
        result = result + coeff[row] * points[row]
    return result


def _bernstein(order: int, v: np.float32) -> list:
    """inPreEvaluate: the Bernstein polynomials of degree order - 1 at v."""
    if order == 1:
        return [F32(1.0)]
    one_minus = F32(1.0 - float(v))
    coeff = [one_minus, v] + [F32(0.0)] * (order - 2)
    for i in range(2, order):
        oldval = F32(coeff[0] * v)
        coeff[0] = F32(one_minus * coeff[0])
        for j in range(1, i):
            temp = oldval
            oldval = F32(coeff[j] * v)
            coeff[j] = F32(temp + F32(one_minus * coeff[j]))
        coeff[i] = oldval
    return coeff


GLUnurbsObj = GLUnurbs


# -- the GLU entry points ------------------------------------------------------------------


def _nurb(nurb: Any, name: str) -> GLUnurbs:
    if not isinstance(nurb, GLUnurbs):
        raise TypeError(f"{name}: expected a NURBS renderer from gluNewNurbsRenderer, got {nurb!r}")
    return nurb


def gluNewNurbsRenderer() -> GLUnurbs:
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluDeleteNurbsRenderer")


def gluNurbsProperty(nurb: GLUnurbs, property: int, value: float) -> None:
    """glinterface.cc's gluNurbsProperty: a bad value or name reported through the error
    callback (the value a GLfloat, as ctypes passes it)."""
    nurb = _nurb(nurb, "gluNurbsProperty")
    property, value = gl_enum(property), F32(value)
    maps = nurb.vertex_maps()
    if property == GLU_AUTO_LOAD_MATRIX:
        nurb.autoload = value != 0
    elif property == GLU_CULLING:
        for mapdesc in maps:
            mapdesc.culling = F32(_N_CULLINGON if value != 0.0 else _N_NOCULLING)
    elif property == GLU_SAMPLING_METHOD:
        method = _METHODS.get(float(value))
        if method is None:
            nurb.post_error(GLU_INVALID_VALUE)
            return
        if method == C.N_DOMAINDISTANCE:
            nurb.domain_distance = True
        if method in (C.N_OBJECTSPACE_PARA, C.N_OBJECTSPACE_PATH):
            nurb.autoload = False  # object space: the sampling matrix is the identity
            for mapdesc in maps:
                mapdesc.smat = np.eye(mapdesc.hcoords, dtype=F32)
        for mapdesc in maps:
            mapdesc.sampling_method = F32(method)
    elif property == GLU_SAMPLING_TOLERANCE:
        for mapdesc in maps:
            mapdesc.pixel_tolerance = value
    elif property == GLU_PARAMETRIC_TOLERANCE:
        for mapdesc in maps:
            mapdesc.error_tolerance = value
    elif property == GLU_DISPLAY_MODE:
        modes = {GLU_FILL: _N_FILL, GLU_OUTLINE_POLYGON: _N_OUTLINE_POLY}
        mode = {**modes, GLU_OUTLINE_PATCH: _N_OUTLINE_PATCH}.get(float(value))
        if mode is None:
            nurb.post_error(GLU_INVALID_VALUE)
            return
        nurb.display = F32(mode)
    elif property in (GLU_U_STEP, GLU_V_STEP):
        for mapdesc in maps:
            mapdesc.set_steps(property == GLU_U_STEP, value)
        nurb.domain_rates[property == GLU_V_STEP] = value
    elif property == GLU_NURBS_MODE:
        if value == GLU_NURBS_RENDERER:
            nurb.tessellating = False
        elif value == GLU_NURBS_TESSELLATOR:
            nurb.tessellating = True
        else:
            nurb.post_error(GLU_INVALID_ENUM)
    else:
        nurb.post_error(GLU_INVALID_ENUM)


def _property(nurb: GLUnurbs, property: int) -> float | None:
    mapdesc = nurb.maps[GL.GL_MAP2_VERTEX_3]
    if property == GLU_AUTO_LOAD_MATRIX:
        return float(nurb.autoload)
    if property == GLU_CULLING:
        return float(mapdesc.culling == _N_CULLINGON)
    if property == GLU_SAMPLING_METHOD:
        methods = {method: name for name, method in _METHODS.items()}
        return float(methods.get(float(mapdesc.sampling_method), mapdesc.sampling_method))
    if property == GLU_SAMPLING_TOLERANCE:
        return float(mapdesc.pixel_tolerance)
    if property == GLU_PARAMETRIC_TOLERANCE:
        return float(mapdesc.error_tolerance)
    if property == GLU_U_STEP:
        return float(mapdesc.s_steps)
    if property == GLU_V_STEP:
        return float(mapdesc.t_steps)
    if property == GLU_DISPLAY_MODE:
        modes = {_N_FILL: GLU_FILL, _N_OUTLINE_POLY: GLU_OUTLINE_POLYGON}
        return float(modes.get(float(nurb.display), GLU_OUTLINE_PATCH))
    if property == GLU_NURBS_MODE:
        return float(GLU_NURBS_TESSELLATOR if nurb.tessellating else GLU_NURBS_RENDERER)
    nurb.post_error(GLU_INVALID_ENUM)
    return None


def gluGetNurbsProperty(nurb: GLUnurbs, property: int, value: Any = None) -> float | None:
    """The property's value (0.0 and GLU_INVALID_ENUM for another name); with ``value`` (a
    GLfloat or an array), stored there instead, as PyOpenGL passes it to libGLU."""
    nurb = _nurb(nurb, "gluGetNurbsProperty")
    result = _property(nurb, gl_enum(property))
    if value is None:
        return float(F32(result or 0.0))
    if result is not None:  # (libGLU leaves it for another name)
        store(value, result)
    return None


def gluLoadSamplingMatrices(nurb: GLUnurbs, model: Any, perspective: Any, view: Any) -> None:
    """The culling and sampling matrices from these (GLfloat[16], GLint[4]) rather than
    GL's (which gluBeginCurve reads again while GLU_AUTO_LOAD_MATRIX is on)."""
    nurb = _nurb(nurb, "gluLoadSamplingMatrices")
    model = _floats(model, 16).reshape(4, 4)
    perspective = _floats(perspective, 16).reshape(4, 4)
    viewport = [int(v) for v in np.asarray(view).reshape(-1)[:4]]
    nurb.use_matrices(model, perspective, viewport)


def _floats(values: Any, count: int) -> np.ndarray:
    array = np.asarray(values, np.float64).reshape(-1).astype(F32)
    if len(array) < count:
        raise ValueError(f"Expected {count} values, got {len(array)}")
    return array[:count]


def gluNurbsCallback(
    nurb: GLUnurbs, which: int, function: Callable[..., Any] | None
) -> Callable[..., Any] | None:
    """Set the callback ``which``: PyOpenGL refuses a name it has no type for (ValueError)
    and None for an unwrapped one (TypeError); a wrapped None fails at each call."""
    nurb = _nurb(nurb, "gluNurbsCallback")
    if which not in _CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    which = int(which)
    if which not in _WRAPPED and not callable(function):
        raise TypeError("argument must be callable or integer function address")
    nurb.callbacks[which] = _wrapped(which, function)
    return function


def _wrapped(which: int, function: Any) -> Callable[..., Any]:
    """The Python function as PyOpenGL's GLUnurbs wrapper calls it: the vertex, normal and
    color as float32 arrays of 3, 3 and 4, the texture coordinate as a ctypes pointer."""
    size = _VECTOR_SIZES.get(which)
    if size is not None:
        return lambda values, *data: function(np.array(values.array[:size], F32), *data)
    if which in (GLU_NURBS_TEXTURE_COORD, GLU_NURBS_TEXTURE_COORD_DATA):
        pointer = ctypes.POINTER(ctypes.c_float)
        return lambda values, *data: function(ctypes.cast(values.array, pointer), *data)
    return function


def gluNurbsCallbackData(nurb: GLUnurbs, userData: Any) -> None:
    """The object the _DATA callbacks get last."""
    _nurb(nurb, "gluNurbsCallbackData").user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluBeginCurve(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluBeginCurve").begin_curve()


def gluEndCurve(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluEndCurve").end_curve()


def gluNurbsCurve(nurb: GLUnurbs, knots: Any, control: Any, type: int) -> None:
    """PyOpenGL's form: the knot count, the stride (the control array's second dimension)
    and the order (knots less control points) from the arrays, checked as PyOpenGL does
    (GLUError) before libGLU checks them."""
    nurb = _nurb(nurb, "gluNurbsCurve")
    knots = np.asarray(knots, np.float64).reshape(-1).astype(F32)
    control = np.asarray(control, np.float64).astype(F32)
    if control.ndim != 2:
        raise GLUError("Need a 2-dimensional control array")
    length, step = control.shape
    order = len(knots) - length
    _check_order(order, len(knots), "order of NURBS curve")
    for knot in knots[1:]:  # (PyOpenGL compares each with the first knot only)
        if knot < knots[0]:
            raise GLUError(f"knots of NURBS curve has decreasing knot {knot} after {knots[0]}")
    nurb.nurbs_curve(knots, step, control.reshape(-1), order, gl_enum(type))


def _check_order(order: int, count: int, name: str) -> None:
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > 8:  # PyOpenGL's MAX_ORDER
        raise GLUError(f"{name} should be 8 or less, is {order}")
    if count < 2 * order:
        raise GLUError(
            f"Knotcount must be at least 2x {name} is {count} should be at least {2 * order}"
        )


def gluBeginSurface(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluBeginSurface").begin_surface()


def gluEndSurface(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluEndSurface").end_surface()


def gluNurbsSurface(nurb: GLUnurbs, sKnots: Any, tKnots: Any, control: Any, type: int) -> None:
    """PyOpenGL's form: the orders (knots less control points in s and t) and strides from
    the (s, t, coordinates) control array, checked as PyOpenGL checks them (GLUError)."""
    nurb = _nurb(nurb, "gluNurbsSurface")
    knots = tuple(np.asarray(k, np.float64).reshape(-1).astype(F32) for k in (sKnots, tKnots))
    control = np.asarray(control, np.float64).astype(F32)
    if control.ndim != 3:
        raise GLUError("Need a 3-dimensional control array")
    length, width, step = control.shape
    orders = (len(knots[0]) - length, len(knots[1]) - width)
    for axis, name in enumerate("st"):
        _check_order(orders[axis], len(knots[axis]), f"{name}Order of NURBS surface")
    for axis, name in enumerate("st"):
        for knot in knots[axis][1:]:
            if knot < knots[axis][0]:
                raise GLUError(
                    f"{name}Knots of NURBS surface has decreasing knot {knot} after "
                    f"{knots[axis][0]}"
                )
    strides = (width * step, step)
    nurb.nurbs_surface(knots, strides, control.reshape(-1), orders, gl_enum(type))


def gluBeginTrim(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluBeginTrim").begin_trim()


def gluEndTrim(nurb: GLUnurbs) -> None:
    _nurb(nurb, "gluEndTrim").end_trim()


def gluPwlCurve(nurb: GLUnurbs, data: Any, type: int) -> None:
    """PyOpenGL's form: the points from the array, two floats each. PyOpenGL 4.0 reads
    any other type than GLU_MAP1_TRIM_2 through a misspelt name, GLU_MAP_TRIM_3, and fails
    with its AttributeError."""
    nurb = _nurb(nurb, "gluPwlCurve")
    values = np.asarray(data, np.float64).reshape(-1).astype(F32)
    if gl_enum(type) != GLU_MAP1_TRIM_2:
        raise AttributeError("module 'OpenGL.raw.GLU' has no attribute 'GLU_MAP_TRIM_3'")
    nurb.pwl_curve(values[: len(values) // 2 * 2].reshape(-1, 2))

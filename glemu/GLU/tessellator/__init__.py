"""GLU's polygon tessellator: SGI libGLU 9.0's ``libtess``, called as PyOpenGL 4.0 calls it.

``GLUtesselator`` holds libtess's state (``tess.c``): the state machine that reports a
missing gluTessBeginPolygon & co. through the error callback and supplies the call, the
first contour's vertices cached for the convex fast path, the mesh the later ones build,
the properties and the callbacks. gluTessEndPolygon runs libGLU's steps: the single-fan
try (``render.render_cache``), the projection (``render.project_polygon``), the sweep
(``sweep.Sweep``), the monotone tessellation or boundary extraction, and the output.

The callbacks see what PyOpenGL's ``OpenGL/GLU/tess.py`` hands them: the Python object
given to gluTessVertex (or returned by a combine callback) as a vertex's data; a combine
callback gets the new vertex's coordinates (a float64 array of 3), the four vertices' data
(a list, None where libGLU passes NULL) and their weights (a float32 array of 4), and what
it returns becomes the new vertex's data (None too); the _DATA forms get the polygon data
last (None when the polygon was begun by gluBeginPolygon, and then the vertex callback
gets its vertex alone). As under ctypes, an exception raised in a callback (sys.exit's
SystemExit too, but not KeyboardInterrupt) is printed and ignored: libGLU goes on (a
combine callback that raised gave no data). PyOpenGL wraps the
data forms, GLU_TESS_VERTEX and GLU_TESS_COMBINE in Python functions, so passing None for
one of those leaves a callback that fails each call (and still takes the place of the
other form); None for GLU_TESS_BEGIN, EDGE_FLAG, END or ERROR is a TypeError.
"""

# ruff: noqa: N802, N803 - GLU's names

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable
from typing import Any

import numpy as np

from ..constants import (
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_TESS_BEGIN,
    GLU_TESS_BEGIN_DATA,
    GLU_TESS_BOUNDARY_ONLY,
    GLU_TESS_COMBINE,
    GLU_TESS_COMBINE_DATA,
    GLU_TESS_COORD_TOO_LARGE,
    GLU_TESS_EDGE_FLAG,
    GLU_TESS_EDGE_FLAG_DATA,
    GLU_TESS_END,
    GLU_TESS_END_DATA,
    GLU_TESS_ERROR,
    GLU_TESS_ERROR_DATA,
    GLU_TESS_MAX_COORD,
    GLU_TESS_MISSING_BEGIN_CONTOUR,
    GLU_TESS_MISSING_BEGIN_POLYGON,
    GLU_TESS_MISSING_END_CONTOUR,
    GLU_TESS_MISSING_END_POLYGON,
    GLU_TESS_TOLERANCE,
    GLU_TESS_VERTEX,
    GLU_TESS_VERTEX_DATA,
    GLU_TESS_WINDING_ABS_GEQ_TWO,
    GLU_TESS_WINDING_ODD,
    GLU_TESS_WINDING_RULE,
)
from ..quadrics import gl_enum, store
from . import mesh as M
from . import render, sweep

__all__ = ["GLUtesselator", "GLUtesselatorObj", "GLUtriangulatorObj", "gluBeginPolygon"]
__all__ += ["gluDeleteTess", "gluEndPolygon", "gluGetTessProperty", "gluNewTess"]
__all__ += ["gluNextContour", "gluTessBeginContour", "gluTessBeginPolygon", "gluTessCallback"]
__all__ += ["gluTessEndContour", "gluTessEndPolygon", "gluTessNormal", "gluTessProperty"]
__all__ += ["gluTessVertex"]

_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2
_MAX_CACHE = 100  # TESS_MAX_CACHE: the vertices of a first contour kept for the fast path
_NULL = object()  # C's NULL polygon data, which the _DATA callbacks see as None

# The callbacks PyOpenGL wraps in Python functions (the others go to ctypes as they are).
_WRAPPED = {GLU_TESS_VERTEX, GLU_TESS_COMBINE}
_WRAPPED |= {GLU_TESS_BEGIN_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_VERTEX_DATA}
_WRAPPED |= {GLU_TESS_END_DATA, GLU_TESS_COMBINE_DATA, GLU_TESS_ERROR_DATA}
_CALLBACKS = _WRAPPED | {GLU_TESS_BEGIN, GLU_TESS_EDGE_FLAG, GLU_TESS_END, GLU_TESS_ERROR}
_OUTPUT = {GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_END, GLU_TESS_END_DATA}
_OUTPUT |= {GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA}


class _Failed(Exception):
    """A callback raised (already reported)."""


class GLUtesselator:
    """A tessellator object, with gluNewTess's defaults."""

    def __init__(self) -> None:
        self.state = _DORMANT
        self.normal = (0.0, 0.0, 0.0)
        self.tolerance = 0.0
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.flag_boundary = False
        self.callbacks: dict[int, Callable[..., Any] | None] = {}
        self.polygon_data: Any = _NULL
        self.mesh: M.Mesh | None = None
        self.last_edge: M.HalfEdge | None = None
        self.cache: list[tuple[list[float], Any]] = []
        self.empty_cache = False
        self.fatal_error = False

    def gluTessVertex(self, location: Any, data: Any = None) -> None:
        """PyOpenGL's method form of gluTessVertex."""
        gluTessVertex(self, location, data)

    def gluTessBeginPolygon(self, data: Any) -> None:
        """PyOpenGL's method form of gluTessBeginPolygon."""
        gluTessBeginPolygon(self, data)

    # -- the callbacks, as libGLU's CALL_*_OR_*_DATA macros call them ----------------------

    def _call(self, which: int, *args: Any) -> Any:
        function = self.callbacks[which]
        try:
            return function(*args)  # type: ignore[misc]
        except (Exception, SystemExit):  # ctypes ignores sys.exit() too; not Ctrl-C here
            print(f"Exception ignored on calling ctypes callback function: {function!r}",
                  file=sys.stderr)  # fmt: skip
            traceback.print_exc()
            raise _Failed from None

    def _emit(self, which: int, data_form: int, *args: Any) -> None:
        try:
            if data_form in self.callbacks:
                data = None if self.polygon_data is _NULL else self.polygon_data
                self._call(data_form, *args, data)
            elif which in self.callbacks:
                self._call(which, *args)
        except _Failed:
            pass

    def begin(self, mode: int) -> None:
        self._emit(GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, mode)

    def edge_flag(self, flag: int) -> None:
        self._emit(GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA, flag)

    def end(self) -> None:
        self._emit(GLU_TESS_END, GLU_TESS_END_DATA)

    def error(self, code: int) -> None:
        self._emit(GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, code)

    def vertex(self, data: Any) -> None:
        if GLU_TESS_VERTEX_DATA in self.callbacks and self.polygon_data is _NULL:
            try:  # PyOpenGL's wrapper leaves a NULL polygon data out
                self._call(GLU_TESS_VERTEX_DATA, data)
            except _Failed:
                pass
        else:
            self._emit(GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, data)

    def combine(self, coords: list[float], data: list, weights: list[float]) -> tuple[bool, Any]:
        """(whether the callback gave data, the data)."""
        which = GLU_TESS_COMBINE_DATA if GLU_TESS_COMBINE_DATA in self.callbacks else None
        if which is None and GLU_TESS_COMBINE in self.callbacks:
            which = GLU_TESS_COMBINE
        if which is None:
            return False, None
        args: list[Any] = [np.array(coords, np.float64), list(data)]
        args.append(np.array(weights, np.float32))
        if which == GLU_TESS_COMBINE_DATA:
            args.append(None if self.polygon_data is _NULL else self.polygon_data)
        try:
            return True, self._call(which, *args)
        except _Failed:
            return False, None

    # -- tess.c's state machine ---------------------------------------------------------

    def require(self, state: int) -> None:
        """Step to ``state`` one level at a time, reporting each missing call."""
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(_NULL)
                else:
                    self.error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(GLU_TESS_MISSING_END_CONTOUR)
                self.end_contour()
            else:
                self.error(GLU_TESS_MISSING_END_POLYGON)
                self.state, self.last_edge, self.mesh = _DORMANT, None, None

    def begin_polygon(self, data: Any) -> None:
        self.require(_DORMANT)
        self.state = _IN_POLYGON
        self.cache = []
        self.empty_cache = False
        self.mesh = None
        self.polygon_data = data

    def begin_contour(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _IN_CONTOUR
        self.last_edge = None
        if self.cache:
            # The cache holds an earlier contour: a vertex now starts the mesh.
            self.empty_cache = True

    def end_contour(self) -> None:
        self.require(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def _add_vertex(self, coords: list[float], data: Any) -> None:
        e = self.last_edge
        if e is None:
            e = M.make_edge(self.mesh)
            M.splice(e, e.sym)
        else:
            M.split_edge(e)
            e = e.lnext
        e.org.data = data
        e.org.coords = coords
        # A CCW contour adds +1 to the winding number of the region it encloses.
        e.winding = 1
        e.sym.winding = -1
        self.last_edge = e

    def _empty_cache(self) -> None:
        self.mesh = M.Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.empty_cache = False

    def add_vertex(self, coords: list[float], data: Any) -> None:
        self.require(_IN_CONTOUR)
        if self.empty_cache:
            self._empty_cache()
            self.last_edge = None
        clamped = list(coords)
        too_large = False
        for i, x in enumerate(coords):
            if x < -GLU_TESS_MAX_COORD:
                clamped[i], too_large = -GLU_TESS_MAX_COORD, True
            if x > GLU_TESS_MAX_COORD:
                clamped[i], too_large = GLU_TESS_MAX_COORD, True
        if too_large:
            self.error(GLU_TESS_COORD_TOO_LARGE)
        if self.mesh is None:
            if len(self.cache) < _MAX_CACHE:
                self.cache.append((clamped, data))
                return
            self._empty_cache()
        self._add_vertex(clamped, data)

    def end_polygon(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _DORMANT
        if self.mesh is None:
            if not self.flag_boundary and render.render_cache(self):
                self.polygon_data = _NULL
                return
            self._empty_cache()
        render.project_polygon(self)
        mesh = self.mesh
        if any(v.s != v.s or v.t != v.t for v in mesh.vertices()):
            # A NaN coordinate breaks the sweep's invariants (libGLU's sweep can crash on
            # one, a segfault seen): glemu outputs nothing for such a polygon.
            self.polygon_data, self.mesh = _NULL, None
            return
        sweep.Sweep(self).run()
        if not self.fatal_error:
            if self.boundary_only:
                sweep.set_winding_number(mesh, 1, True)
            else:
                sweep.tessellate_interior(mesh)
            if _OUTPUT & self.callbacks.keys():
                if self.boundary_only:
                    render.render_boundary(self, mesh)
                else:
                    render.render_mesh(self, mesh)
        self.polygon_data = _NULL
        self.mesh = None


GLUtesselatorObj = GLUtriangulatorObj = GLUtesselator


def _tess(tess: Any, name: str) -> GLUtesselator:
    if not isinstance(tess, GLUtesselator):
        raise TypeError(f"{name}: expected a tessellator from gluNewTess, got {tess!r}")
    return tess


def _glenum_cast(value: float) -> int:
    """C's (GLenum) of a double as GCC compiles it: truncated to a 64-bit integer (its
    "indefinite" 2**63 for NaN and out of range), of which the low 32 bits are kept."""
    if value != value or abs(value) >= 2.0**63:
        return 0
    return int(value) & 0xFFFFFFFF


# -- the GLU entry points ------------------------------------------------------------------


def gluNewTess() -> GLUtesselator:
    return GLUtesselator()


def gluDeleteTess(tess: GLUtesselator) -> None:
    _tess(tess, "gluDeleteTess").require(_DORMANT)


def gluTessProperty(tess: GLUtesselator, which: int, value: float) -> None:
    """GLU_TESS_TOLERANCE in [0, 1] (kept and read back; libGLU's sweep merges only
    coincident vertices, whatever it is), GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY; a
    bad value or name reported through the error callback."""
    tess = _tess(tess, "gluTessProperty")
    which, value = gl_enum(which), float(value)
    if which == GLU_TESS_TOLERANCE:
        if not (value < 0.0 or value > 1.0):
            tess.tolerance = value
            return
    elif which == GLU_TESS_WINDING_RULE:
        rule = _glenum_cast(value)
        if rule == value:  # an integer: a rule, or (libGLU falls through) BOUNDARY_ONLY's
            if GLU_TESS_WINDING_ODD <= rule <= GLU_TESS_WINDING_ABS_GEQ_TWO:
                tess.winding_rule = rule
            else:
                tess.boundary_only = value != 0
            return
    elif which == GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = value != 0
        return
    else:
        tess.error(GLU_INVALID_ENUM)
        return
    tess.error(GLU_INVALID_VALUE)


def gluGetTessProperty(tess: GLUtesselator, which: int, data: Any = None) -> float | None:
    """The property's value (0.0 and GLU_INVALID_ENUM for another name); with ``data`` (a
    GLdouble or an array), stored there instead, as PyOpenGL passes it to libGLU."""
    tess = _tess(tess, "gluGetTessProperty")
    which = gl_enum(which)
    if which == GLU_TESS_TOLERANCE:
        value = tess.tolerance
    elif which == GLU_TESS_WINDING_RULE:
        value = float(tess.winding_rule)
    elif which == GLU_TESS_BOUNDARY_ONLY:
        value = float(tess.boundary_only)
    else:
        value = 0.0
        tess.error(GLU_INVALID_ENUM)
    if data is None:
        return value
    store(data, value)
    return None


def gluTessNormal(tess: GLUtesselator, valueX: float, valueY: float, valueZ: float) -> None:
    _tess(tess, "gluTessNormal").normal = (float(valueX), float(valueY), float(valueZ))


def gluTessCallback(
    tess: GLUtesselator, which: int, function: Callable[..., Any] | None
) -> Callable[..., Any] | None:
    """Set the callback ``which`` (GLU 1.0's GLU_BEGIN & co. are the same numbers)."""
    tess = _tess(tess, "gluTessCallback")
    if which not in _CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    which = int(which)
    if which in _WRAPPED:
        if function is not None and not callable(function):
            raise TypeError(f"Require a callable callback, got:  {function}")
    elif not callable(function):
        raise TypeError("argument must be callable or integer function address")
    tess.callbacks[which] = function
    if which in (GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA):
        tess.flag_boundary = True  # separate triangles, so that every edge has its flag
    return function


def gluTessBeginPolygon(tess: GLUtesselator, data: Any) -> None:
    _tess(tess, "gluTessBeginPolygon").begin_polygon(data)


def gluTessBeginContour(tess: GLUtesselator) -> None:
    _tess(tess, "gluTessBeginContour").begin_contour()


def gluTessVertex(tess: GLUtesselator, location: Any, data: Any = None) -> None:
    """A vertex at ``location`` (3 doubles) whose callbacks get ``data``."""
    tess = _tess(tess, "gluTessVertex")
    coords = np.asarray(location, np.float64)
    if coords.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {coords}")
    tess.add_vertex([float(x) for x in coords.reshape(3)], data)


def gluTessEndContour(tess: GLUtesselator) -> None:
    _tess(tess, "gluTessEndContour").end_contour()


def gluTessEndPolygon(tess: GLUtesselator) -> None:
    _tess(tess, "gluTessEndPolygon").end_polygon()


def gluBeginPolygon(tess: GLUtesselator) -> None:
    """GLU 1.0: a polygon without polygon data, and its first contour."""
    tess = _tess(tess, "gluBeginPolygon")
    tess.begin_polygon(_NULL)
    tess.begin_contour()


def gluNextContour(tess: GLUtesselator, type: int) -> None:
    """GLU 1.0: the next contour (its type, GLU_CW & co., is ignored as libGLU ignores it)."""
    tess = _tess(tess, "gluNextContour")
    gl_enum(type)
    tess.end_contour()
    tess.begin_contour()


def gluEndPolygon(tess: GLUtesselator) -> None:
    tess = _tess(tess, "gluEndPolygon")
    tess.end_contour()
    tess.end_polygon()

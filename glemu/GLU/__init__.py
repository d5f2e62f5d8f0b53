"""The PyOpenGL-compatible GLU namespace: ``from glemu.GLU import *`` offers what
``from OpenGL.GLU import *`` offers for the matrix helpers, projections, strings and quadrics.

GLU is a client of the GL API, as libGLU is: every function here calls ``glemu.GL`` entry
points (so it works inside display lists) and nothing inside the pipeline. The geometry and
matrices are SGI libGLU 9.0's, value for value (see :mod:`.quadrics` and :mod:`.projection`);
the calling conventions are PyOpenGL's (gluProject returns a tuple and takes the current
matrices by default; gluErrorString returns bytes). The other GLU 1.3 functions
(tessellators, NURBS, mipmaps) are present by name, false, and raise ``NullFunctionError``.
"""

# ruff: noqa: F403, N802, N803 - a GLU namespace: star exports and GLU's names

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .. import GL as _GL
from ..core.errors import Error, GLError, NullFunctionError, Unimplemented  # noqa: F401 - re-exported, as PyOpenGL's
from ..GL import GLboolean, GLdouble, GLenum, GLfloat, GLint, GLsizei, GLubyte, GLvoid  # noqa: F401
from . import projection as _projection
from . import quadrics as _quadrics
from .constants import *
from .constants import GLU_ERROR
from .quadrics import GLUQuadric
from .strings import ERRORS as _ERRORS
from .strings import STRINGS as _STRINGS

GLUquadric = GLUquadricObj = GLUQuadric


# -- matrices ----------------------------------------------------------------------------


def gluOrtho2D(left: float, right: float, bottom: float, top: float) -> None:
    _GL.glOrtho(float(left), float(right), float(bottom), float(top), -1.0, 1.0)


def gluPerspective(fovy: float, aspect: float, zNear: float, zFar: float) -> None:
    _projection.perspective(_GL, float(fovy), float(aspect), float(zNear), float(zFar))


def gluLookAt(
    eyeX: float,
    eyeY: float,
    eyeZ: float,
    centerX: float,
    centerY: float,
    centerZ: float,
    upX: float,
    upY: float,
    upZ: float,
) -> None:
    eye = (float(eyeX), float(eyeY), float(eyeZ))
    center = (float(centerX), float(centerY), float(centerZ))
    _projection.look_at(_GL, eye, center, (float(upX), float(upY), float(upZ)))


def gluPickMatrix(x: float, y: float, delX: float, delY: float, viewport: Any) -> None:
    values = _projection.viewport_values(viewport, "gluPickMatrix")
    _projection.pick_matrix(_GL, float(x), float(y), float(delX), float(delY), values)


# -- projections ---------------------------------------------------------------------------


def _matrices(model: Any, proj: Any, view: Any, name: str) -> tuple[list, list, list[int]]:
    """The matrices and viewport given, or the current ones (PyOpenGL's defaults)."""
    if model is None:
        model = _GL.glGetDoublev(_GL.GL_MODELVIEW_MATRIX)
    if proj is None:
        proj = _GL.glGetDoublev(_GL.GL_PROJECTION_MATRIX)
    if view is None:
        view = _GL.glGetIntegerv(_GL.GL_VIEWPORT)
    return (
        _projection.matrix_values(model, name),
        _projection.matrix_values(proj, name),
        _projection.viewport_values(view, name),
    )


def _succeeded(result: tuple[float, ...] | None) -> tuple[float, ...]:
    if result is None:  # libGLU returned GL_FALSE
        raise ValueError("Projection failed!")
    return result


def gluProject(
    objX: float, objY: float, objZ: float, model: Any = None, proj: Any = None, view: Any = None
) -> tuple[float, float, float]:
    """(winX, winY, winZ); ValueError when w is 0."""
    matrices = _matrices(model, proj, view, "gluProject")
    point = (float(objX), float(objY), float(objZ))
    return _succeeded(_projection.project(point, *matrices))  # type: ignore[return-value]


def gluUnProject(
    winX: float, winY: float, winZ: float, model: Any = None, proj: Any = None, view: Any = None
) -> tuple[float, float, float]:
    """(objX, objY, objZ); ValueError for a singular matrix or w = 0."""
    matrices = _matrices(model, proj, view, "gluUnProject")
    window = (float(winX), float(winY), float(winZ))
    return _succeeded(_projection.unproject(window, *matrices))  # type: ignore[return-value]


def gluUnProject4(
    winX: float,
    winY: float,
    winZ: float,
    clipW: float,
    model: Any = None,
    proj: Any = None,
    view: Any = None,
    near: float = 0.0,
    far: float = 1.0,
) -> tuple[float, float, float, float]:
    """(objX, objY, objZ, objW); ValueError for a singular matrix or w = 0."""
    matrices = _matrices(model, proj, view, "gluUnProject4")
    window = (float(winX), float(winY), float(winZ), float(clipW))
    depth_range = (float(near), float(far))
    result = _projection.unproject(window, *matrices, depth_range=depth_range)
    return _succeeded(result)  # type: ignore[return-value]


# -- strings -------------------------------------------------------------------------------


def gluErrorString(error: int) -> bytes | None:
    """The string for a GL or GLU error code; None (libGLU's NULL) for any other."""
    return _ERRORS.get(_quadrics.gl_enum(error))


def gluGetString(name: int) -> bytes | None:
    """GLU_VERSION or GLU_EXTENSIONS; None (libGLU's NULL) for any other name."""
    return _STRINGS.get(_quadrics.gl_enum(name))


# -- quadrics ------------------------------------------------------------------------------


def gluNewQuadric() -> GLUQuadric:
    return GLUQuadric()


def gluDeleteQuadric(quad: GLUQuadric) -> None:
    _quadrics.quadric(quad, "gluDeleteQuadric").error_callback = None


def gluQuadricCallback(
    quadric: GLUQuadric, which: int = GLU_ERROR, function: Callable[[int], Any] | None = None
) -> Callable[[int], Any] | None:
    """Set (or with None, clear) the function called with a GLU error code."""
    quad = _quadrics.quadric(quadric, "gluQuadricCallback")
    _quadrics.set_callback(quad, _quadrics.gl_enum(which), function)
    return function


def gluQuadricNormals(quad: GLUQuadric, normal: int) -> None:
    quad = _quadrics.quadric(quad, "gluQuadricNormals")
    _quadrics.set_normals(quad, _quadrics.gl_enum(normal))


def gluQuadricOrientation(quad: GLUQuadric, orientation: int) -> None:
    quad = _quadrics.quadric(quad, "gluQuadricOrientation")
    _quadrics.set_orientation(quad, _quadrics.gl_enum(orientation))


def gluQuadricDrawStyle(quad: GLUQuadric, draw: int) -> None:
    quad = _quadrics.quadric(quad, "gluQuadricDrawStyle")
    _quadrics.set_draw_style(quad, _quadrics.gl_enum(draw))


def gluQuadricTexture(quad: GLUQuadric, texture: Any) -> None:
    # A GLboolean byte: only its low 8 bits count, as ctypes passes it.
    _quadrics.quadric(quad, "gluQuadricTexture").texture = int(texture) & 0xFF != 0


def gluSphere(quad: GLUQuadric, radius: float, slices: int, stacks: int) -> None:
    quad = _quadrics.quadric(quad, "gluSphere")
    gl_int = _quadrics.gl_int
    _quadrics.sphere(_GL, quad, float(radius), gl_int(slices), gl_int(stacks))


def gluCylinder(
    quad: GLUQuadric, base: float, top: float, height: float, slices: int, stacks: int
) -> None:
    quad = _quadrics.quadric(quad, "gluCylinder")
    gl_int = _quadrics.gl_int
    _quadrics.cylinder(
        _GL, quad, float(base), float(top), float(height), gl_int(slices), gl_int(stacks)
    )


def gluDisk(quad: GLUQuadric, inner: float, outer: float, slices: int, loops: int) -> None:
    quad = _quadrics.quadric(quad, "gluDisk")
    gl_int = _quadrics.gl_int
    _quadrics.disk(_GL, quad, float(inner), float(outer), gl_int(slices), gl_int(loops))


def gluPartialDisk(
    quad: GLUQuadric,
    inner: float,
    outer: float,
    slices: int,
    loops: int,
    start: float,
    sweep: float,
) -> None:
    quad = _quadrics.quadric(quad, "gluPartialDisk")
    gl_int = _quadrics.gl_int
    _quadrics.partial_disk(
        _GL,
        quad,
        float(inner),
        float(outer),
        gl_int(slices),
        gl_int(loops),
        float(start),
        float(sweep),
    )


# -- the rest of GLU 1.3: present by name, false, and an error when called --------------


class _Unimplemented(Unimplemented):
    """A GLU function glemu does not implement: false, and NullFunctionError when called."""

    kind = "GLU function"


for _name in (
    "gluBeginCurve",
    "gluBeginPolygon",
    "gluBeginSurface",
    "gluBeginTrim",
    "gluBuild1DMipmapLevels",
    "gluBuild1DMipmaps",
    "gluBuild2DMipmapLevels",
    "gluBuild2DMipmaps",
    "gluBuild3DMipmapLevels",
    "gluBuild3DMipmaps",
    "gluCheckExtension",
    "gluDeleteNurbsRenderer",
    "gluDeleteTess",
    "gluEndCurve",
    "gluEndPolygon",
    "gluEndSurface",
    "gluEndTrim",
    "gluGetNurbsProperty",
    "gluGetTessProperty",
    "gluLoadSamplingMatrices",
    "gluNewNurbsRenderer",
    "gluNewTess",
    "gluNextContour",
    "gluNurbsCallback",
    "gluNurbsCallbackData",
    "gluNurbsCallbackDataEXT",
    "gluNurbsCurve",
    "gluNurbsProperty",
    "gluNurbsSurface",
    "gluPwlCurve",
    "gluScaleImage",
    "gluTessBeginContour",
    "gluTessBeginPolygon",
    "gluTessCallback",
    "gluTessEndContour",
    "gluTessEndPolygon",
    "gluTessNormal",
    "gluTessProperty",
    "gluTessVertex",
):
    globals()[_name] = _Unimplemented(_name)

# What ``from OpenGL.GLU import *`` gives, for what glemu has: the GLU names, the GL types
# and errors PyOpenGL's GLU module re-exports, and of the modules and helpers its namespace
# (which has no __all__) also binds, those glemu has (tests/test_pyopengl_modules.py).
import ctypes  # noqa: E402, F401
from ctypes import ArgumentError  # noqa: E402, F401

from ..pyopengl import platform  # noqa: E402, F401
from ..pyopengl.error import GLerror, GLUError, GLUerror  # noqa: E402, F401

LEAKED = ["ArgumentError", "ctypes", "platform", "GLerror", "GLUError", "GLUerror"]
__all__ = [
    *(name for name in globals() if name.startswith(("glu", "GLU"))),
    *("Error", "GLError", "NullFunctionError"),
    *("GLboolean", "GLdouble", "GLenum", "GLfloat", "GLint", "GLsizei", "GLubyte", "GLvoid"),
    *LEAKED,
]

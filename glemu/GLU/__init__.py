"""The PyOpenGL-compatible GLU namespace: ``from glemu.GLU import *`` offers what
``from OpenGL.GLU import *`` offers for the matrix helpers, projections, strings and quadrics.

GLU is a client of the GL API, as libGLU is: every function here calls ``glemu.GL`` entry
points (so it works inside display lists) and nothing inside the pipeline. The geometry and
matrices are SGI libGLU 9.0's, value for value (see :mod:`.quadrics` and :mod:`.projection`);
the calling conventions are PyOpenGL's (gluProject returns a tuple and takes the current
matrices by default; gluErrorString returns bytes). gluScaleImage and the 1D, 2D and 3D
mipmap builds are libGLU's computation byte for byte (see :mod:`.images` and
:mod:`.mipmaps`), called as PyOpenGL 4.0 calls libGLU's: straight through ctypes. The
polygon tessellator is libGLU's ``libtess``, with PyOpenGL's callback conventions (see
:mod:`.tessellator`); the NURBS renderer is libGLU's ``libnurbs`` for curves and surfaces,
trimmed or not (see :mod:`.nurbs`).
"""

# ruff: noqa: F403, N802, N803 - a GLU namespace: star exports and GLU's names

from __future__ import annotations

import functools
from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

from .. import GL as _GL
from ..api import teximage as _teximage
from ..api.arrays import raw_memory as _raw_memory
from ..api.command import library_calls as _library_calls
from ..api.convert import Signature as _Signature
from ..api.image_data import client_bytes as _client_bytes
from ..core.errors import Error, GLError, NullFunctionError  # noqa: F401 - re-exported, as PyOpenGL's
from ..GL import GLboolean, GLdouble, GLenum, GLfloat, GLint, GLsizei, GLubyte, GLvoid  # noqa: F401
from . import mipmaps as _mipmaps
from . import projection as _projection
from . import quadrics as _quadrics
from .constants import *
from .constants import GLU_ERROR
from .nurbs import *
from .quadrics import GLUQuadric
from .strings import ERRORS as _ERRORS
from .strings import STRINGS as _STRINGS
from .tessellator import *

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


def gluCheckExtension(extName: Any, extString: Any) -> int:
    """1 when ``extName`` is one of the words of ``extString`` separated by spaces (libGLU's
    strtok and strcmp, each string ending at its first NUL), else 0. The strings are
    GLubyte arrays as PyOpenGL makes them (``client_bytes``); None is libGLU's NULL (a NULL
    name, which crashes libGLU, matches nothing)."""
    name = _client_bytes(extName, _GL.GL_UNSIGNED_BYTE, argument=1)
    string = _client_bytes(extString, _GL.GL_UNSIGNED_BYTE, argument=2)
    if name is None or string is None:
        return 0
    name, string = (bytes(b).split(b"\0", 1)[0] for b in (name, string))
    return int(bool(name) and name in string.split(b" "))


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


# -- image scaling and mipmaps -------------------------------------------------------------

# The GL entry points libGLU's mipmap code calls, as C calls: the image uploads without the
# pack state glemu.GL's (and PyOpenGL's) wrappers set before them.
_C_GL = SimpleNamespace(
    glGetIntegerv=_GL.glGetIntegerv,
    glGetString=_GL.glGetString,
    glGetTexLevelParameteriv=_GL.glGetTexLevelParameteriv,
    glPixelStorei=_GL.glPixelStorei,
    glTexImage1D=_teximage.glTexImage1D,
    glTexImage2D=_teximage.glTexImage2D,
    glTexImage3D=_teximage.glTexImage3D,
)


def _through_ctypes(params: str) -> Callable[[Callable[..., int]], Callable[..., int]]:
    """A GLU function called as PyOpenGL 4.0 calls libGLU's, a ctypes function of the C
    parameters ``params`` (``api.convert.Signature``'s spec): each argument converted by
    its C type (``void*``: client memory, whatever its type, as its bytes; a list is
    refused), extra ones checked and dropped, too few a TypeError; the GL calls it makes
    are C calls (``library_calls``), and its result is libGLU's GLint."""

    def define(function: Callable[..., int]) -> Callable[..., int]:
        signature = _Signature(function.__name__, params)

        @functools.wraps(function)
        def entry(*args: Any) -> int:
            c_args = signature(args)
            with _library_calls():
                return function(*c_args)

        return entry

    return define


@_through_ctypes("enum sizei sizei enum void* sizei sizei enum void*")
def gluScaleImage(
    format: int,
    widthin: int,
    heightin: int,
    typein: int,
    datain: Any,
    widthout: int,
    heightout: int,
    typeout: int,
    dataout: Any,
) -> int:
    """``datain`` (read under GL_UNPACK_*) scaled into the memory ``dataout`` (a numpy or
    ctypes array, a bytearray: written under GL_PACK_*); 0 or a GLU error code (PyOpenGL
    4.0 returns nothing else: the output is the memory given)."""
    return _mipmaps.scale_image(
        _C_GL,
        format,
        widthin,
        heightin,
        typein,
        _raw_memory(datain),
        widthout,
        heightout,
        typeout,
        _raw_memory(dataout),
    )


@_through_ctypes("enum int sizei enum enum void*")
def gluBuild1DMipmaps(
    target: int, internalFormat: int, width: int, format: int, type: int, data: Any
) -> int:
    """Every level of a 1D texture from an image of any width; 0 or a GLU error code."""
    memory = _raw_memory(data)
    return _mipmaps.build(_C_GL, target, internalFormat, (width,), format, type, memory)


@_through_ctypes("enum int sizei enum enum int int int void*")
def gluBuild1DMipmapLevels(
    target: int,
    internalFormat: int,
    width: int,
    format: int,
    type: int,
    level: int,
    base: int,
    max: int,
    data: Any,
) -> int:
    """Levels ``base`` to ``max`` of a 1D texture whose image (a power of two wide) is
    level ``level``; 0 or a GLU error code."""
    memory = _raw_memory(data)
    levels = (level, base, max)
    return _mipmaps.build(_C_GL, target, internalFormat, (width,), format, type, memory, levels)


@_through_ctypes("enum int sizei sizei enum enum void*")
def gluBuild2DMipmaps(
    target: int, internalFormat: int, width: int, height: int, format: int, type: int, data: Any
) -> int:
    """Every level of a 2D texture from an image of any size; 0 or a GLU error code."""
    memory = _raw_memory(data)
    size = (width, height)
    return _mipmaps.build(_C_GL, target, internalFormat, size, format, type, memory)


@_through_ctypes("enum int sizei sizei enum enum int int int void*")
def gluBuild2DMipmapLevels(
    target: int,
    internalFormat: int,
    width: int,
    height: int,
    format: int,
    type: int,
    level: int,
    base: int,
    max: int,
    data: Any,
) -> int:
    """Levels ``base`` to ``max`` of a 2D texture whose image (a power of two on its
    larger side) is level ``level``; 0 or a GLU error code."""
    memory = _raw_memory(data)
    levels = (level, base, max)
    size = (width, height)
    return _mipmaps.build(_C_GL, target, internalFormat, size, format, type, memory, levels)


@_through_ctypes("enum int sizei sizei sizei enum enum void*")
def gluBuild3DMipmaps(
    target: int,
    internalFormat: int,
    width: int,
    height: int,
    depth: int,
    format: int,
    type: int,
    data: Any,
) -> int:
    """Every level of a 3D texture from an image of any size; 0 or a GLU error code."""
    memory = _raw_memory(data)
    size = (width, height, depth)
    return _mipmaps.build_3d(_C_GL, target, internalFormat, size, format, type, memory)


@_through_ctypes("enum int sizei sizei sizei enum enum int int int void*")
def gluBuild3DMipmapLevels(
    target: int,
    internalFormat: int,
    width: int,
    height: int,
    depth: int,
    format: int,
    type: int,
    level: int,
    base: int,
    max: int,
    data: Any,
) -> int:
    """Levels ``base`` to ``max`` of a 3D texture whose image (a power of two on its
    largest side) is level ``level``; 0 or a GLU error code."""
    memory = _raw_memory(data)
    levels = (level, base, max)
    size = (width, height, depth)
    return _mipmaps.build_3d(_C_GL, target, internalFormat, size, format, type, memory, levels)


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

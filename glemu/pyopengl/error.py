"""``OpenGL.error``: the exceptions PyOpenGL raises and programs catch.

``GLError``, ``NullFunctionError``, ``Error`` and ``GLUTError`` (what glemu's GLUT raises)
are glemu's own (:mod:`glemu.core.errors`); the others are PyOpenGL's names for errors glemu
never raises (it copies every array it is given, and has no GLU or EGL errors of its own),
there so that ``except OpenGL.error.CopyError`` still reads.
"""

from __future__ import annotations

from ctypes import ArgumentError  # noqa: F401 - PyOpenGL's module binds it
from typing import Any  # noqa: F401 - PyOpenGL's module binds it

from ..core.errors import Error, GLError, GLUTError, NullFunctionError


class NoContext(Error):
    """A GL call without a current context, with ``OpenGL.CONTEXT_CHECKING`` on."""


class CopyError(Error):
    """An array would have been copied, with ``OpenGL.ERROR_ON_COPY`` on."""


class GLUError(Error):
    """An error reported by GLU."""


class EGLError(GLError):
    """An error reported by EGL."""


GLerror, GLUerror, GLUTerror = GLError, GLUError, GLUTError


__all__ = [
    "ArgumentError",
    "CopyError",
    "EGLError",
    "Error",
    "GLError",
    "GLUError",
    "GLUTError",
    "GLUTerror",
    "GLUerror",
    "GLerror",
    "NoContext",
    "NullFunctionError",
]

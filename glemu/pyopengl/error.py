"""``OpenGL.error``: the exceptions PyOpenGL raises and programs catch.

``GLError``, ``NullFunctionError`` and ``Error`` are glemu's own (:mod:`glemu.errors`),
``GLUTError`` is what glemu's GLUT raises; the others are PyOpenGL's names for errors glemu
never raises (it copies every array it is given, and has no GLU or EGL errors of its own),
there so that ``except OpenGL.error.CopyError`` still reads.
"""

from __future__ import annotations

from ctypes import ArgumentError  # noqa: F401 - PyOpenGL's module binds it
from typing import Any

from ..errors import Error, GLError, NullFunctionError


class NoContext(Error):
    """A GL call without a current context, with ``OpenGL.CONTEXT_CHECKING`` on."""


class CopyError(Error):
    """An array would have been copied, with ``OpenGL.ERROR_ON_COPY`` on."""


class GLUError(Error):
    """An error reported by GLU."""


class EGLError(GLError):
    """An error reported by EGL."""


GLerror, GLUerror = GLError, GLUError


def __getattr__(name: str) -> Any:
    """GLUT's error, from glemu's GLUT when first asked for (GLUT imports this module's
    neighbours, so it is not imported here)."""
    if name in ("GLUTError", "GLUTerror"):
        from ..GLUT._session import GLUTError

        return GLUTError
    raise AttributeError(f"module 'OpenGL.error' has no attribute {name!r}")


__all__ = [
    "ArgumentError",
    "CopyError",
    "EGLError",
    "Error",
    "GLError",
    "GLUError",
    "GLUTError",  # noqa: F822 - from __getattr__
    "GLUTerror",  # noqa: F822
    "GLUerror",
    "GLerror",
    "NoContext",
    "NullFunctionError",
]

"""``OpenGL.platform``: PyOpenGL's window-system layer, which under glemu has one job: to
say which glemu context is current. ``PLATFORM.GetCurrentContext()`` gives a handle of the
current :class:`glemu.Context` (a nonzero int, the same while that context lives) or None;
``CurrentContextIsValid()`` whether there is one. There are no libraries behind it."""

# ruff: noqa: N802 - PyOpenGL's names

from __future__ import annotations

from typing import Any


class GlemuPlatform:
    """The platform glemu is: its contexts are :class:`glemu.Context` objects."""

    def GetCurrentContext(self) -> int | None:
        from ..core.context import current_context

        try:
            return id(current_context())
        except RuntimeError:
            return None

    def CurrentContextIsValid(self) -> bool:
        return self.GetCurrentContext() is not None

    def getGLUTFontPointer(self, constant: Any) -> Any:
        """A GLUT font handle is the font itself in glemu."""
        return constant


PLATFORM = GlemuPlatform()
GetCurrentContext = PLATFORM.GetCurrentContext
CurrentContextIsValid = PLATFORM.CurrentContextIsValid
getGLUTFontPointer = PLATFORM.getGLUTFontPointer

__all__ = ["CurrentContextIsValid", "GetCurrentContext", "PLATFORM", "getGLUTFontPointer"]

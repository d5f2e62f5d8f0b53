"""GL errors: the error flag's codes and the exception PyOpenGL raises for them."""

from __future__ import annotations

from typing import Any

from . import enums as E

# The strings PyOpenGL takes from gluErrorString for each code.
ERROR_DESCRIPTIONS: dict[int, bytes] = {
    E.GL_INVALID_ENUM: b"invalid enumerant",
    E.GL_INVALID_VALUE: b"invalid value",
    E.GL_INVALID_OPERATION: b"invalid operation",
    E.GL_STACK_OVERFLOW: b"stack overflow",
    E.GL_STACK_UNDERFLOW: b"stack underflow",
    E.GL_OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """Base of glemu's errors, as ``OpenGL.error.Error`` is of PyOpenGL's."""


class NullFunctionError(Error):
    """A GL command that glemu does not implement was called (PyOpenGL's name for it)."""


class GLError(Error):
    """A GL command set the error flag; raised after the command, as PyOpenGL raises it.

    ``err`` is the GL error code, ``baseOperation`` the entry point that was called (its
    ``__name__`` is the GL command's name), ``cArguments`` the arguments it was given.
    """

    def __init__(
        self,
        err: int,
        result: Any = None,
        cArguments: tuple = (),  # noqa: N803 - PyOpenGL's attribute names
        baseOperation: Any = None,  # noqa: N803
        pyArgs: tuple | None = None,  # noqa: N803
        cArgs: tuple | None = None,  # noqa: N803
        description: bytes | None = None,
    ) -> None:
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = description if description is not None else ERROR_DESCRIPTIONS.get(err)
        super().__init__(err)

    def __str__(self) -> str:
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return (
            f"GLError(err={self.err}, description={self.description!r}, "
            f"baseOperation={name}, cArguments={self.cArguments!r})"
        )

    __repr__ = __str__

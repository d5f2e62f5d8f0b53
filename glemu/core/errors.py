"""GL errors: the error flag's codes and the exceptions PyOpenGL raises for them."""

from __future__ import annotations

from typing import Any

from . import enums as E


class Error(Exception):
    """Base of glemu's errors, as ``OpenGL.error.Error`` is of PyOpenGL's."""


class NullFunctionError(Error):
    """A GL command that glemu does not implement was called (PyOpenGL's name for it)."""


class GLError(Error):
    """A GL command set the error flag; raised after the command, as PyOpenGL raises it.

    ``err`` is the GL error code, ``baseOperation`` the entry point that was called (its
    ``__name__`` is the GL command's name), ``result`` what the C function returned. A
    command PyOpenGL calls straight through ctypes has its arguments as given in
    ``cArguments`` (``pyArgs`` and ``cArgs`` None); one PyOpenGL wraps (a command with array
    arguments) has the converted arguments in all three. ``description`` is None until the
    error is formatted, which fills it from the code, as PyOpenGL does.
    """

    # PyOpenGL 4.0's names of the codes (GLError.ERROR_NAMES); 3.1 asks GLU's
    # gluErrorString, which gives the same strings for the codes GL 1.x sets.
    ERROR_NAMES: dict[int, bytes] = {
        E.GL_INVALID_ENUM: b"invalid enumerant",
        E.GL_INVALID_VALUE: b"invalid value",
        E.GL_INVALID_OPERATION: b"invalid operation",
        E.GL_STACK_OVERFLOW: b"stack overflow",
        E.GL_STACK_UNDERFLOW: b"stack underflow",
        E.GL_OUT_OF_MEMORY: b"out of memory",
        0x0506: b"invalid framebuffer operation",
    }
    DISPLAY_ORDER = (
        "err",
        "description",
        "baseOperation",
        "pyArgs",
        "cArgs",
        "cArguments",
        "result",
    )

    def __init__(
        self,
        err: int | None = None,
        result: Any = None,
        cArguments: tuple | None = None,  # noqa: N803 - PyOpenGL's attribute names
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
        self.description = description
        super().__init__(err, result)

    def __str__(self) -> str:
        """PyOpenGL's multi-line form: each field set, in DISPLAY_ORDER, one to a line."""
        lines = []
        for field in self.DISPLAY_ORDER:
            value = getattr(self, field)
            if field == "description":
                line = self._format_description()
            elif field == "baseOperation":
                line = None if value is None else self._format_operation()
            else:
                line = None if value is None else f"{field} = {_short_repr(value)}"
            if line:
                lines.append(line)
        return "{}(\n\t{}\n)".format(type(self).__name__, ",\n\t".join(lines))

    def __repr__(self) -> str:
        parts = [f"err={self.err}", self._format_description(), self._format_operation()]
        return "{}( {} )".format(type(self).__name__, ", ".join(p for p in parts if p))

    def _format_description(self) -> str | None:
        if self.description is None and self.err is not None:
            self.description = self.ERROR_NAMES.get(self.err)
        if self.description is None:
            return None
        return f"description = {_short_repr(self.description)}"

    def _format_operation(self) -> str:
        value = self.baseOperation
        if hasattr(value, "__name__"):
            return f"baseOperation = {value.__name__}"
        return f"baseOperation = {value!r}"


def _short_repr(value: Any) -> str:
    """PyOpenGL's GLError.shortRepr: a long tuple or list one item to a line, any repr cut
    to 120 characters."""
    if isinstance(value, list | tuple) and value and len(repr(value)) >= 40:
        items = ",\n\t\t".join(_short_repr(item) for item in value)
        return f"[\n\t\t{items}\n\t]" if isinstance(value, list) else f"(\n\t\t{items},\n\t)"
    text = repr(value)
    return text if len(text) < 120 else text[:117] + "..."


class GLUTError(RuntimeError):
    """A GLUT call that freeglut rejects with a fatal error (freeglut exits there)."""


class Unimplemented:
    """A command glemu does not implement, present by name: false (so probing programs
    take the other branch), and a NullFunctionError that names it when called."""

    kind = "GL command"  # what its repr calls it

    def __init__(self, name: str) -> None:
        self.__name__ = name

    def __bool__(self) -> bool:
        return False

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        raise NullFunctionError(f"{self.__name__} is not implemented by glemu yet")

    def __repr__(self) -> str:
        return f"<unimplemented {self.kind} {self.__name__}>"

"""``OpenGL.extensions``: is a GL version or extension available? Answered, as PyOpenGL
answers it, from the current context's ``glGetString(GL_VERSION)`` and
``glGetString(GL_EXTENSIONS)``, which for glemu say OpenGL 1.5 and the extensions of
``api.queries.EXTENSIONS`` (GL 1.x's features that began as extensions, GL_WIN_phong_shading).

``hasGLExtension("GL_VERSION_GL_1_2")`` compares with the version (1.0 and 1.1 are
assumed, with or without a context); any other ``GL_`` name is looked up in the extension
string; without a current context the answer is False, as PyOpenGL's is. ``GLU_`` names go
to ``gluGetString`` the same way. ``alternate`` picks the first available of several entry
points, as PyOpenGL's does.
"""

# ruff: noqa: N802 - PyOpenGL's names

from __future__ import annotations

from typing import Any, ClassVar

from ..core.errors import NullFunctionError
from ._bytes import as_8_bit, bytes, unicode  # noqa: F401 - bound by PyOpenGL's module

VERSION_PREFIX = b"GL_VERSION_GL_"
CURRENT_GL_VERSION = None
AVAILABLE_GL_EXTENSIONS: list[bytes] = []
AVAILABLE_GLU_EXTENSIONS: list[bytes] = []


def _has_context() -> bool:
    from ..core.context import current_context

    try:
        current_context()
    except RuntimeError:
        return False
    return True


class ExtensionQuerier:
    """Answers for the names with its prefix: versions from ``version_prefix`` on, the
    rest from the extension list; None for a name of another prefix."""

    prefix = b""
    version_prefix = b""
    assumed_version = (1, 0)
    registered: ClassVar[list[ExtensionQuerier]] = []

    def __init__(self) -> None:
        self.registered.append(self)

    @classmethod
    def hasExtension(cls, specifier: Any) -> Any:
        for querier in cls.registered:
            result = querier(specifier)
            if result:
                return result
        return False

    def __call__(self, specifier: Any) -> bool | None:
        name = as_8_bit(specifier).replace(b".", b"_")
        if not name.startswith(self.prefix):
            return None
        if name.startswith(self.version_prefix):
            wanted = [int(part) for part in name[len(self.version_prefix) :].split(b"_")]
            if tuple(wanted[:2]) <= self.assumed_version:
                return True
            version = self.getVersion()
            return bool(version) and wanted <= version
        return name in self.getExtensions()

    def getVersion(self) -> list[int]:
        """[major, minor], or [] without a current context."""
        text = self._string("version")
        if not text:
            return []
        return [int(part) for part in text.split()[0].split(b".")[:2]]

    def getExtensions(self) -> list[bytes]:
        """The extension names, or [] without a current context."""
        return (self._string("extensions") or b"").split()

    def _string(self, which: str) -> bytes | None:
        raise NotImplementedError


class _GLQuerier(ExtensionQuerier):
    prefix = b"GL_"
    version_prefix = b"GL_VERSION_GL_"
    assumed_version = (1, 1)

    def _string(self, which: str) -> bytes | None:
        if not _has_context():
            return None
        from ..api.queries import get_string  # glGetString (GL's namespace imports this one)
        from ..core import enums as E

        return get_string(E.GL_VERSION if which == "version" else E.GL_EXTENSIONS)


class _GLUQuerier(ExtensionQuerier):
    prefix = b"GLU_"
    version_prefix = b"GLU_VERSION_GL_"

    def _string(self, which: str) -> bytes | None:
        from ..GLU.constants import GLU_EXTENSIONS, GLU_VERSION
        from ..GLU.strings import STRINGS  # gluGetString's (GLU imports GL, which imports this)

        return STRINGS[GLU_VERSION if which == "version" else GLU_EXTENSIONS]


GLQuerier = _GLQuerier()
GLUQuerier = _GLUQuerier()


def hasExtension(specifier: Any) -> Any:
    """Whether the GL (``GL_...``) or GLU (``GLU_...``) version or extension is there."""
    return ExtensionQuerier.hasExtension(specifier)


hasGLExtension = hasGLUExtension = hasExtension


def available(entryPoint: Any) -> bool:  # noqa: N803 - PyOpenGL's name
    """Whether the entry point is provided: ``bool()`` of it."""
    return bool(entryPoint)


class _Alternate:
    """The first available of several entry points: false when none is, and then an
    error naming them all when called."""

    def __init__(self, name: str, *alternatives: Any) -> None:
        self.__name__ = name
        self._alternatives = alternatives

    def _chosen(self) -> Any:
        return next((function for function in self._alternatives if function), None)

    def __bool__(self) -> bool:
        return self._chosen() is not None

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        chosen = self._chosen()
        if chosen is None:
            tried = ", ".join(getattr(f, "__name__", repr(f)) for f in self._alternatives)
            raise NullFunctionError(
                f"Attempt to call an undefined alternate function {self.__name__}: glemu "
                f"implements none of {tried}. Check bool({self.__name__}) before calling."
            )
        return chosen(*args, **kwargs)

    def __repr__(self) -> str:
        return f"<alternate {self.__name__}>"


def alternate(name: Any, *functions: Any) -> Any:
    """An entry point that calls the first available of ``functions``; ``name`` may itself
    be the first of them, whose name the result then takes."""
    if not isinstance(name, str | bytes):
        functions = (name, *functions)
        name = name.__name__
    if isinstance(name, bytes):
        name = name.decode()
    return type(name, (_Alternate,), {})(name, *functions)


__all__ = [
    "AVAILABLE_GLU_EXTENSIONS",
    "AVAILABLE_GL_EXTENSIONS",
    "CURRENT_GL_VERSION",
    "ExtensionQuerier",
    "GLQuerier",
    "GLUQuerier",
    "VERSION_PREFIX",
    "alternate",
    "as_8_bit",
    "available",
    "hasExtension",
    "hasGLExtension",
    "hasGLUExtension",
]

"""Serve glemu under PyOpenGL's module names, so that unchanged programs draw with glemu.

After :func:`install`, ``import OpenGL.GL``, ``from OpenGL.GLUT import *`` and the like give
glemu's modules. A finder on ``sys.meta_path`` answers for ``OpenGL.*``: the modules in
``ALIASES`` resolve to glemu's own module objects (so ``OpenGL.GL is glemu.GL``), imported
when the program first imports them; GL extension modules (``OpenGL.GL.ARB.multitexture``,
``OpenGL.GL.EXT.framebuffer_object``, ...) resolve to stand-ins that report the extension
missing, so programs probing for one take their fallback branch. Any other ``OpenGL.*``
import fails with ``ModuleNotFoundError`` naming what glemu lacks.

The ``OpenGL`` package carries PyOpenGL's switches. ``OpenGL.ERROR_CHECKING`` is read when
``OpenGL.GL`` is first imported, as PyOpenGL reads it: ``False`` then stops glemu raising
``GLError`` after each call (``glGetError`` still reports).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import re
import sys
import types
from typing import Any

from .api.command import Settings

# PyOpenGL's module -> the glemu module that stands in for it.
ALIASES: dict[str, str] = {
    "OpenGL.GL": "glemu.GL",
    "OpenGL.GLU": "glemu.GLU",
    "OpenGL.GLUT": "glemu.GLUT",
    "OpenGL.GLUT.freeglut": "glemu.GLUT",
    "OpenGL.GLUT.special": "glemu.GLUT",
    "OpenGL.GLUT.fonts": "glemu.GLUT",
    "OpenGL.error": "glemu.errors",
    "OpenGL.arrays": "glemu._pyopengl_arrays",
    "OpenGL.arrays.vbo": "glemu._pyopengl_arrays",
}

# PyOpenGL's module-level switches and their defaults (PyOpenGL 3.1).
SWITCHES: dict[str, Any] = {
    "ERROR_CHECKING": True,
    "ERROR_LOGGING": False,
    "ERROR_ON_COPY": False,
    "ARRAY_SIZE_CHECKING": True,
    "STORE_POINTERS": True,
    "WARN_ON_FORMAT_UNAVAILABLE": False,
    "FORWARD_COMPATIBLE_ONLY": False,
    "SIZE_1_ARRAY_UNPACK": True,
    "USE_ACCELERATE": True,
    "CONTEXT_CHECKING": False,
    "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False,
    "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
    "MODULE_ANNOTATIONS": False,
}

# OpenGL.GL.<VENDOR>.<extension>, as PyOpenGL names its extension modules.
_EXTENSION = re.compile(r"OpenGL\.GL\.([A-Z0-9]+)(?:\.(\w+))?$")
PYOPENGL_VERSION = "3.1.10"  # the PyOpenGL whose conventions glemu follows


def _unavailable(name: str, extension: str) -> Any:
    """A command of an extension glemu lacks: false, and an error naming both when called
    (glemu.GL's stand-in for unimplemented commands, with the extension in its message)."""
    from .errors import NullFunctionError
    from .GL import _Unimplemented

    class Unavailable(_Unimplemented):
        def __call__(self, *args: Any, **kwargs: Any) -> Any:
            raise NullFunctionError(
                f"{name} is not implemented by glemu ({extension} is not available)"
            )

    return Unavailable(name)


def _camel(name: str) -> str:
    return "".join(part[:1].upper() + part[1:] for part in name.split("_"))


class _ExtensionModule(types.ModuleType):
    """``OpenGL.GL.ARB.multitexture`` and the like: ``glInitMultitextureARB()`` is False,
    and every ``gl*`` name asked for is an unavailable command. Its ``GL_*`` constants are
    taken from glemu's enums when glemu knows them."""

    def __init__(self, name: str, vendor: str, extension: str) -> None:
        super().__init__(name, f"glemu: the GL extension GL_{vendor}_{extension} is not available")
        self._label = f"GL_{vendor}_{extension}"
        init_name = f"glInit{_camel(extension)}{vendor}"
        setattr(self, init_name, lambda: False)
        self.__all__ = [init_name]

    def __getattr__(self, name: str) -> Any:
        if name.startswith("gl"):
            return _unavailable(name, self._label)
        if name.startswith("GL_"):
            from . import enums

            if hasattr(enums, name):
                return getattr(enums, name)
        raise AttributeError(f"{self._label} has no {name} in glemu (module {self.__name__})")


class _VendorPackage(types.ModuleType):
    """``OpenGL.GL.ARB``: a package whose submodules are extension stand-ins."""

    def __init__(self, name: str) -> None:
        super().__init__(name, "glemu: GL extensions of one vendor, none available")
        self.__path__: list[str] = []


class _OpenGLPackage(types.ModuleType):
    """The ``OpenGL`` package: PyOpenGL's switches live here, and its submodules are
    imported when named (``OpenGL.error`` works after ``import OpenGL``, as in PyOpenGL,
    whose ``OpenGL.GL`` imports it)."""

    __glemu__ = True

    def __getattr__(self, name: str) -> Any:
        if f"OpenGL.{name}" in ALIASES:
            return importlib.import_module(f"OpenGL.{name}")
        raise AttributeError(f"module 'OpenGL' has no attribute {name!r} in glemu")


class _Loader(importlib.abc.Loader):
    def __init__(self, make: Any) -> None:
        self._make = make

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        return self._make()

    def exec_module(self, module: types.ModuleType) -> None:
        """The module is glemu's, already executed (or a stand-in that needs nothing)."""


def _glemu_module(alias: str, target: str) -> types.ModuleType:
    if alias == "OpenGL.GL":
        Settings.error_checking = bool(getattr(sys.modules["OpenGL"], "ERROR_CHECKING", True))
    if importlib.util.find_spec(target) is None:
        raise ModuleNotFoundError(
            f"{alias} is not available: glemu has no {target} yet", name=alias
        )
    return importlib.import_module(target)


class _Finder(importlib.abc.MetaPathFinder):
    """Answers for ``OpenGL.*`` once the hook is installed."""

    def find_spec(
        self, fullname: str, path: Any = None, target: Any = None
    ) -> importlib.machinery.ModuleSpec | None:
        if not fullname.startswith("OpenGL."):
            return None
        if fullname in ALIASES:
            destination = ALIASES[fullname]

            def make() -> types.ModuleType:
                return _glemu_module(fullname, destination)

        elif match := _EXTENSION.match(fullname):
            vendor, extension = match.groups()

            def make() -> types.ModuleType:
                if extension is None:
                    return _VendorPackage(fullname)
                return _ExtensionModule(fullname, vendor, extension)

        else:
            raise ModuleNotFoundError(
                f"{fullname} is not served by glemu (it serves {', '.join(sorted(ALIASES))} "
                "and stand-ins for OpenGL.GL.<VENDOR>.<extension>)",
                name=fullname,
            )
        return importlib.machinery.ModuleSpec(fullname, _Loader(make), is_package=True)


def install() -> None:
    """Make ``OpenGL`` and its submodules resolve to glemu in this process.

    Call it before anything imports PyOpenGL; it refuses (``RuntimeError``) if the real
    PyOpenGL is already loaded, since modules holding it would keep drawing elsewhere.
    Calling it again does nothing.
    """
    existing = sys.modules.get("OpenGL")
    if existing is not None:
        if getattr(existing, "__glemu__", False):
            return
        raise RuntimeError("PyOpenGL is already imported; install glemu's hook before it")
    package = _OpenGLPackage("OpenGL", "glemu, standing in for PyOpenGL (glemu.pyopengl_hook)")
    package.__path__ = []  # a package: its submodules come from the finder
    package.__version__ = PYOPENGL_VERSION  # type: ignore[attr-defined]
    for name, value in SWITCHES.items():
        setattr(package, name, value)
    sys.meta_path.insert(0, _Finder())
    sys.modules["OpenGL"] = package

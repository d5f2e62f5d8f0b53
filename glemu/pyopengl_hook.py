"""Serve glemu under PyOpenGL's module names, so that unchanged programs draw with glemu.

After :func:`install`, ``import OpenGL.GL``, ``from OpenGL.GLUT import *`` and the other
modules of PyOpenGL's tree that programs import give glemu's. A finder on
``sys.meta_path`` answers for ``OpenGL.*``: the modules in ``ALIASES`` resolve to glemu's
own module objects (``OpenGL.GL is glemu.GL``; the rest of the tree is
:mod:`glemu.pyopengl`), imported when the program first imports them; ``PACKAGES`` are
packages with nothing of their own; the version and extension modules
(``OpenGL.GL.VERSION.GL_1_5``, ``OpenGL.GL.ARB.multitexture``, their raw forms) are made
from the GL registry (:mod:`glemu.pyopengl.features`). Any other ``OpenGL.*`` import fails
with ``ModuleNotFoundError`` naming it.

The ``OpenGL`` package carries PyOpenGL's configuration flags, read from the
``PYOPENGL_<NAME>`` environment variables as PyOpenGL 4.0 reads them (all sixteen; 3.1 read
ten, and only 4.0 warns of a late change). They are read once,
when the first module that uses them is imported (``OpenGL.GL`` or any other but
``OpenGL._bytes``, ``version``, ``dispatch`` and ``extensions``), as PyOpenGL does; a flag
changed later has no effect and warns, as in PyOpenGL 4.0. glemu acts on
``ERROR_CHECKING``: ``False`` stops it raising ``GLError`` after each call
(``glGetError`` still reports). The others are carried for programs that set or read them.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import os
import re
import sys
import types
import warnings
from typing import Any

from .api.command import Settings
from .pyopengl.version import __version__ as PYOPENGL_VERSION

# PyOpenGL's module -> the glemu module that stands in for it.
ALIASES: dict[str, str] = {
    "OpenGL.GL": "glemu.GL",
    "OpenGL.GLU": "glemu.GLU",
    "OpenGL.GLUT": "glemu.GLUT",
    "OpenGL.GLUT.freeglut": "glemu.GLUT",
    "OpenGL.GLUT.special": "glemu.GLUT",
    "OpenGL.GLUT.fonts": "glemu.GLUT",
    "OpenGL.GL.shaders": "glemu.pyopengl.shaders",
    "OpenGL.GLE": "glemu.pyopengl.gle",
    "OpenGL.error": "glemu.pyopengl.error",
    "OpenGL.constants": "glemu.pyopengl.constants",
    "OpenGL._bytes": "glemu.pyopengl._bytes",
    "OpenGL.arrays": "glemu.pyopengl.arrays",
    "OpenGL.arrays.vbo": "glemu.pyopengl.vbo",
    "OpenGL.arrays.arraydatatype": "glemu.pyopengl.arrays",
    "OpenGL.arrays.numpymodule": "glemu.pyopengl.arrays",
    "OpenGL.extensions": "glemu.pyopengl.extensions",
    "OpenGL.platform": "glemu.pyopengl.platform",
    "OpenGL.dispatch": "glemu.pyopengl.dispatch",
    "OpenGL.version": "glemu.pyopengl.version",
    "OpenGL.raw.GL._types": "glemu.pyopengl.constants",
    "OpenGL.raw.GLU": "glemu.GLU",
    "OpenGL.raw.GLUT": "glemu.GLUT",
    "OpenGL.raw.GLUT.constants": "glemu.GLUT.constants",
    "OpenGL.raw.GLE": "glemu.pyopengl.gle",
}
# Packages that hold nothing themselves, as PyOpenGL's hold nothing a program uses.
PACKAGES = ("OpenGL.raw", "OpenGL.raw.GL", "OpenGL.GL.VERSION", "OpenGL.raw.GL.VERSION")
# OpenGL[.raw].GL.<VENDOR>[.<module>]: a vendor's extensions, or a version or extension.
_FEATURE = re.compile(r"OpenGL\.(?:raw\.)?GL\.([A-Z0-9]+)(?:\.(\w+))?$")
# Imports that read no flag in PyOpenGL 4.0 (the rest read them all, once).
_BEFORE_FLAGS = ("OpenGL._bytes", "OpenGL.version", "OpenGL.dispatch", "OpenGL.extensions")
# What a bare ``import OpenGL`` of PyOpenGL loads (3.1 and 4.0), and its pure-Python text
# helpers: with only these loaded, install() takes the package over.
_BARE_IMPORT = ("OpenGL.plugins", "OpenGL.version", "OpenGL._rawfinder", "OpenGL._bytes")

# PyOpenGL 4.0's configuration flags and their defaults.
FLAGS: dict[str, bool] = {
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
    "ERROR_DEBUG_OUTPUT": True,
    "FULL_LOGGING": False,
    "ALLOW_NUMPY_SCALARS": False,
    "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
    "MODULE_ANNOTATIONS": False,
    "TYPE_ANNOTATIONS": False,
}


def environ_flag(name: str, default: bool) -> bool:
    """A flag from ``PYOPENGL_<NAME>`` as PyOpenGL 4.0 reads it: set, it is true only for
    ``1`` or ``true`` (any case); unset, the default."""
    value = os.environ.get(f"PYOPENGL_{name.upper()}")
    return default if value is None else value.lower() in ("1", "true")


class ConfigurationHasBeenReadWarning(RuntimeWarning):
    """A configuration flag was set after it was read (PyOpenGL 4.0's warning)."""


class _OpenGLPackage(types.ModuleType):
    """The ``OpenGL`` package: PyOpenGL's flags live here, and its served submodules are
    imported when named (``OpenGL.error`` works after ``import OpenGL``)."""

    __glemu__ = True
    _flags_read: dict[str, Any] | None = None  # the flags as read, once they are

    def __getattr__(self, name: str) -> Any:
        if f"OpenGL.{name}" in ALIASES:
            return importlib.import_module(f"OpenGL.{name}")
        raise AttributeError(f"module 'OpenGL' has no attribute {name!r} in glemu")

    def __setattr__(self, name: str, value: Any) -> None:
        read = self._flags_read
        if read is not None and name in read and read[name] != value:
            warnings.warn(
                f"OpenGL.{name} was set after PyOpenGL had already read its configuration, "
                f"so it has no effect: glemu read {name}={read[name]!r} and keeps it. Set it "
                f"before the first `import OpenGL.GL`, or set PYOPENGL_{name} in the "
                "environment.",
                ConfigurationHasBeenReadWarning,
                stacklevel=2,
            )
        super().__setattr__(name, value)

    def setPlatform(self, key: str) -> None:  # noqa: N802 - PyOpenGL's name
        """PyOpenGL's platform choice; glemu is its own platform, so only recorded."""
        os.environ["PYOPENGL_PLATFORM"] = key


def _read_flags(package: _OpenGLPackage) -> None:
    if package._flags_read is None:
        vars(package)["_flags_read"] = {flag: getattr(package, flag) for flag in FLAGS}
        Settings.error_checking = bool(package.ERROR_CHECKING)


class _Loader(importlib.abc.Loader):
    def __init__(self, make: Any) -> None:
        self._make = make

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        if spec.name not in _BEFORE_FLAGS:
            _read_flags(sys.modules["OpenGL"])
        return self._make()

    def exec_module(self, module: types.ModuleType) -> None:
        """The module is glemu's, already executed (or one made whole)."""


def _glemu_module(alias: str, target: str) -> types.ModuleType:
    if importlib.util.find_spec(target) is None:
        raise ModuleNotFoundError(
            f"{alias} is not available: glemu has no {target} yet", name=alias
        )
    return importlib.import_module(target)


def _package(name: str, about: str) -> types.ModuleType:
    package = types.ModuleType(name, f"glemu: PyOpenGL's {name}, {about}")
    package.__path__ = []
    return package


def _not_served(fullname: str) -> ModuleNotFoundError:
    return ModuleNotFoundError(
        f"{fullname} is not served by glemu: it serves PyOpenGL's OpenGL.GL, GLU, GLUT and "
        "GLE, the modules programs import with them (glemu.pyopengl_hook.ALIASES), and the "
        "GL registry's version and extension modules, OpenGL[.raw].GL.VERSION.GL_<m>_<n> "
        "and OpenGL[.raw].GL.<VENDOR>.<extension>",
        name=fullname,
    )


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

        elif fullname in PACKAGES:

            def make() -> types.ModuleType:
                return _package(fullname, "a package of the modules below it")

        elif match := _FEATURE.match(fullname):
            from .pyopengl import features

            vendor, module = match.groups()
            if vendor not in features.vendors():
                raise _not_served(fullname)
            if module is None:

                def make() -> types.ModuleType:
                    return _package(fullname, f"the {vendor} extensions")

            else:
                made = features.feature_module(fullname)
                if made is None:
                    raise _not_served(fullname)

                def make() -> types.ModuleType:
                    return made

        else:
            raise _not_served(fullname)
        return importlib.machinery.ModuleSpec(fullname, _Loader(make), is_package=True)


def _take_over(package: types.ModuleType) -> None:
    """Make PyOpenGL's own ``OpenGL`` package, imported bare, glemu's: the same object, so
    the flags the program set on it stay set, with PyOpenGL's submodules and finder gone."""
    for name in _BARE_IMPORT:
        sys.modules.pop(name, None)
    for name, value in list(vars(package).items()):
        if isinstance(value, types.ModuleType) and value.__name__.startswith("OpenGL."):
            delattr(package, name)
    sys.meta_path[:] = [f for f in sys.meta_path if type(f).__module__ != "OpenGL._rawfinder"]


def install() -> None:
    """Make ``OpenGL`` and its submodules resolve to glemu in this process.

    Call it before the program imports ``OpenGL.GL`` (or any other module of PyOpenGL
    but the package itself): after a bare ``import OpenGL``, the package is taken over
    with the flags already set on it. It refuses (``RuntimeError``) if more of PyOpenGL
    is loaded, since modules holding it would keep drawing elsewhere. Calling it again
    does nothing.
    """
    existing = sys.modules.get("OpenGL")
    if existing is not None and getattr(existing, "__glemu__", False):
        return
    if existing is not None:
        loaded = sorted(
            name for name in sys.modules if name.startswith("OpenGL.") and name not in _BARE_IMPORT
        )
        if loaded:
            first = "OpenGL.GL" if "OpenGL.GL" in loaded else loaded[0]
            raise RuntimeError(
                f"PyOpenGL's {first} is already imported, and what the program took from it "
                f"would keep drawing with PyOpenGL: call glemu.install() before importing "
                f"{first} (after a bare `import OpenGL` is fine)"
            )
        _take_over(existing)
        package = existing
    else:
        package = types.ModuleType("OpenGL")
    for name, default in FLAGS.items():
        if not hasattr(package, name):  # PyOpenGL 3.1 lacks some
            setattr(package, name, environ_flag(name, default))
    package.__class__ = _OpenGLPackage
    package.__doc__ = "glemu, standing in for PyOpenGL (glemu.pyopengl_hook)"
    package.__path__ = []  # a package: its submodules come from the finder
    package.__version__ = PYOPENGL_VERSION  # type: ignore[attr-defined]
    sys.meta_path.insert(0, _Finder())
    sys.modules["OpenGL"] = package

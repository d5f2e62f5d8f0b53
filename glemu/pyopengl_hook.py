"""Serve glemu under PyOpenGL's module names, so that unchanged programs draw with glemu.

After :func:`install`, ``import OpenGL``, ``import OpenGL.GL`` and ``from OpenGL.GL import *``
give glemu's modules, and ``OpenGL.error.GLError`` is glemu's :class:`~glemu.GLError`.
It works by aliasing entries of ``sys.modules`` (the import system looks there first), so
the aliased modules keep their own names and identity: ``OpenGL.GL is glemu.GL``.

Only the names in ``ALIASES`` exist; any other ``OpenGL.*`` import fails with
``ModuleNotFoundError``, as it would for a missing module. GLU and GLUT join the table when
glemu has them.
"""

from __future__ import annotations

import importlib
import sys
import types

# PyOpenGL's module -> the glemu module that stands in for it.
ALIASES: dict[str, str] = {
    "OpenGL.GL": "glemu.GL",
    "OpenGL.error": "glemu.errors",
}


def install() -> None:
    """Make ``OpenGL`` and its submodules in ``ALIASES`` resolve to glemu in this process.

    Call it before anything imports PyOpenGL; it refuses (``RuntimeError``) if the real
    PyOpenGL is already loaded, since modules holding it would keep drawing elsewhere.
    Calling it again does nothing.
    """
    existing = sys.modules.get("OpenGL")
    if existing is not None:
        if getattr(existing, "__glemu__", False):
            return
        raise RuntimeError("PyOpenGL is already imported; install glemu's hook before it")
    package = types.ModuleType("OpenGL", "glemu, standing in for PyOpenGL (glemu.pyopengl_hook)")
    package.__path__ = []  # a package, so that ``import OpenGL.X`` looks up ``sys.modules``
    package.__glemu__ = True  # type: ignore[attr-defined]
    sys.modules["OpenGL"] = package
    for alias, target in ALIASES.items():
        module = importlib.import_module(target)
        sys.modules[alias] = module
        setattr(package, alias.rpartition(".")[2], module)

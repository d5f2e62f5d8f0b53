"""Conformance scenes: small legacy PyOpenGL programs, one per file.

A scene file lives in a group folder, ``scenes/<group>/<name>.py``. It does
``from OpenGL.GL import *``, defines ``WIDTH`` and ``HEIGHT`` (the window) and ``draw()``,
which issues GL calls into the current context, whose viewport is the whole window. The
context is single-buffered, with 24 depth and 8 stencil bits, and an accumulation buffer
when the scene sets ``ACCUM_BITS = 16`` (:func:`accum_bits`). The same
file runs on Mesa (real PyOpenGL on OSMesa, in :mod:`glemu.reference.mesa`'s worker) and on
glemu (with :mod:`glemu.pyopengl_hook` installed, in :mod:`glemu.reference.conform`'s
workers).

A scene may also do ``from OpenGL.GLUT import *`` to draw GLUT's shapes (and call nothing
else of GLUT): :func:`uses_glut` tells such a file, which both sides draw after ``glutInit``,
Mesa with real freeglut in a double-buffered window of the scene's size, glemu into a
double-buffered context, each read from the back buffer.

Scenes may share helpers kept in the ``scenes/`` folder itself (not in a group): that folder
is on ``sys.path`` while scenes load.
"""

from __future__ import annotations

import ast
import importlib
import importlib.util
import itertools
import os
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

_loaded = itertools.count()


def load_scene(path: str | Path) -> ModuleType:
    """Run the scene file as a fresh module (each call a new one, kept out of
    ``sys.modules``) and check that it defines ``WIDTH``, ``HEIGHT`` and ``draw``."""
    path = Path(path).resolve()
    helpers = str(path.parent.parent)
    if helpers not in sys.path:
        sys.path.insert(0, helpers)
    spec = importlib.util.spec_from_file_location(f"_glemu_scene_{next(_loaded)}", path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load the scene {path}")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    missing = [name for name in ("WIDTH", "HEIGHT", "draw") if not hasattr(module, name)]
    if missing:
        raise AttributeError(f"the scene {path} does not define {', '.join(missing)}")
    return module


def accum_bits(program: ModuleType) -> int:
    """The accumulation buffer's bits the scene asks for: its ``ACCUM_BITS``, else 0."""
    return int(getattr(program, "ACCUM_BITS", 0))


def uses_glut(path: str | os.PathLike[str]) -> bool:
    """Whether the scene file imports ``OpenGL.GLUT`` (read, not run)."""
    tree = ast.parse(Path(path).read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            modules = [node.module]
        elif isinstance(node, ast.Import):
            modules = [alias.name for alias in node.names]
        else:
            continue
        if any(m == "OpenGL.GLUT" or m.startswith("OpenGL.GLUT.") for m in modules):
            return True
    return False


def resolve_scene(name: str) -> Any:
    """The function that ``"package.module:function"`` names."""
    module_name, _, function_name = name.partition(":")
    return getattr(importlib.import_module(module_name), function_name)

"""Conformance scenes: small legacy PyOpenGL programs, one per file.

A scene file lives in a group folder, ``scenes/<group>/<name>.py``. It does
``from OpenGL.GL import *``, defines ``WIDTH`` and ``HEIGHT`` (the window) and ``draw()``,
which issues GL calls into the current context, whose viewport is the whole window. The same
file runs on Mesa (real PyOpenGL on OSMesa, in :mod:`glemu.mesa`'s worker) and on glemu (with
:mod:`glemu.pyopengl_hook` installed, in :mod:`glemu.conform`'s workers).

Scenes may share helpers kept in the ``scenes/`` folder itself (not in a group): that folder
is on ``sys.path`` while scenes load.
"""

from __future__ import annotations

import importlib.util
import itertools
import sys
from pathlib import Path
from types import ModuleType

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

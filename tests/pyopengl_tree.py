"""Describe modules of PyOpenGL's tree as JSON, under real PyOpenGL or under glemu's hook,
so that tests/test_pyopengl_modules.py can compare the two:

    python3 tests/pyopengl_tree.py real|glemu REQUEST.json

The request is a list of ``[kind, module]``: ``star`` describes what ``from MODULE import
*`` binds, ``module`` the module's public attributes, ``features`` (real only, no module)
lists PyOpenGL's version and extension modules; a module that is not found is
``{"!missing": message}``, one that fails to import ``{"!broken": error}``. Values are
described by kind and value: numbers by value, ctypes types by code and size, modules as
``stdlib:<name>`` or ``OpenGL`` (one of PyOpenGL's, or glemu's standing in for one), entry
points only as callable.
"""

from __future__ import annotations

import ctypes
import importlib
import json
import os
import sys
import types
from pathlib import Path
from typing import Any


def describe(value: Any) -> Any:
    if isinstance(value, types.ModuleType):
        name = value.__name__
        return ["module", "OpenGL" if name.startswith(("OpenGL", "glemu")) else f"stdlib:{name}"]
    if value is None or isinstance(value, bool):
        return [type(value).__name__, value]
    if isinstance(value, int):
        return ["int", int(value)]
    if isinstance(value, float):
        return ["float", float(value)]
    if isinstance(value, bytes | str):
        return ["text", value if isinstance(value, str) else value.decode("latin-1")]
    if isinstance(value, list | tuple):
        return ["sequence", [describe(item) for item in value]]
    if isinstance(value, dict):
        items = [[describe(k), describe(v)] for k, v in value.items()]
        return ["dict", sorted(items, key=json.dumps)]
    if isinstance(value, type) and hasattr(value, "typeConstant"):  # an ArrayDatatype
        return ["arraytype", describe(value.typeConstant)]
    if isinstance(value, type) and hasattr(value, "_type_"):  # a ctypes type, not a base
        if issubclass(value, ctypes._SimpleCData):
            return ["ctype", value._type_, ctypes.sizeof(value)]
        if issubclass(value, ctypes.Array):
            return ["carray", value._length_, describe(value._type_)]
        if issubclass(value, ctypes._Pointer):
            return ["cpointer"]
    if (
        isinstance(value, type)
        and issubclass(value, ctypes._CFuncPtr)
        and value is not ctypes._CFuncPtr
    ):
        return ["cfunction", [describe(t) for t in value._argtypes_]]
    if isinstance(value, type):
        return ["class", value.__name__]
    if callable(value):
        return ["callable"]
    return ["object", type(value).__name__]


def public(names: dict[str, Any]) -> dict[str, Any]:
    return {n: describe(v) for n, v in names.items() if not n.startswith("_")}


def features() -> list[str]:
    """PyOpenGL's friendly version and extension modules: OpenGL.GL.<VENDOR>.<module>."""
    import OpenGL.GL

    root = Path(OpenGL.GL.__file__).parent
    return sorted(
        f"OpenGL.GL.{path.parent.name}.{path.stem}"
        for path in root.glob("*/*.py")
        if path.stem != "__init__" and path.parent.name.isupper()
    )


def main() -> None:
    mode, request = sys.argv[1], json.loads(Path(sys.argv[2]).read_text())
    os.environ.pop("PYOPENGL_PLATFORM", None)
    if mode == "glemu":
        import glemu

        glemu.install()
    answers = []
    for kind, module in request:
        if kind == "features":
            answers.append(features())
        elif kind == "star":
            names: dict[str, Any] = {}
            exec(f"from {module} import *", names)  # noqa: S102 - the star import itself
            names.pop("__builtins__")
            answers.append(public(names))
        else:
            try:
                found = importlib.import_module(module)
            except ModuleNotFoundError as exc:
                answers.append({"!missing": str(exc)})
                continue
            except Exception as exc:  # noqa: BLE001 - a PyOpenGL module that fails to import
                answers.append({"!broken": repr(exc)})
                continue
            names = dict(vars(found))  # and what __all__ names, found by __getattr__
            names.update({n: getattr(found, n) for n in getattr(found, "__all__", ())})
            answers.append(public(names))
    json.dump(answers, sys.stdout)


if __name__ == "__main__":
    main()

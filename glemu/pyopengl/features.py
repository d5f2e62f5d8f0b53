"""PyOpenGL's version and extension modules: ``OpenGL.GL.VERSION.GL_1_5``,
``OpenGL.GL.ARB.multitexture``, and their raw forms under ``OpenGL.raw.GL``.

Each holds what the Khronos registry says its feature requires (:mod:`.registry`): the
enums, with their values, and the commands, and like PyOpenGL's the GL types of
:mod:`.constants` (``TYPES``). A command glemu implements is glemu's entry point, the same object
``OpenGL.GL`` has; any other is a stand-in that is false and raises ``NullFunctionError``
naming the command and the feature. The friendly (non-raw) modules have PyOpenGL's
``glInit...()``, which asks :mod:`.extensions` whether the current context has the
feature: true for GL 1.0-1.5 and GL_WIN_phong_shading in a glemu context, false otherwise.
The raw modules' queries write into the array they are given, as the C commands do.
"""

# ruff: noqa: N802 - GL's names

from __future__ import annotations

import keyword
import sys
import types
from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np

from .. import GL
from . import constants, extensions, registry


class Unavailable(GL._Unimplemented):
    """A command of a GL version or extension glemu does not implement: false, and an
    error naming it and the feature when called."""

    def __init__(self, name: str, feature: str) -> None:
        super().__init__(name)
        self.feature = feature

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        raise GL.NullFunctionError(
            f"{self.__name__} is not implemented by glemu ({self.feature} is not available)"
        )


def _module_name(feature: str) -> tuple[str, str]:
    """``GL_ARB_multitexture`` -> ``("ARB", "multitexture")``, as PyOpenGL names its
    modules (``GL_VERSION_1_5`` -> ``("VERSION", "GL_1_5")``)."""
    _, vendor, rest = feature.split("_", 2)
    if vendor == "VERSION":
        return vendor, f"GL_{rest}"
    if rest[0].isdigit():
        rest = f"GL_{rest}"
    elif keyword.iskeyword(rest):
        rest += "_"
    return ("DFX" if vendor == "3DFX" else vendor), rest


@cache
def _features() -> dict[tuple[str, str], str]:
    """(vendor, module) -> the registry's feature name."""
    return {_module_name(feature): feature for feature in registry.FEATURES}


def vendors() -> set[str]:
    return {vendor for vendor, _ in _features()}


def init_name(vendor: str, module: str) -> str:
    """PyOpenGL's ``glInit...`` for a module: ``glInitMultitextureARB``."""
    words = module.strip("_").split("_")
    return "glInit" + "".join(word.capitalize() for word in words if word) + vendor


def _value(name: str) -> int:
    value = registry.ENUMS[name]
    return value - 2 * (sys.maxsize + 1) if value > sys.maxsize else value  # as PyOpenGL


def _filled(name: str, friendly: Callable[..., Any]) -> Callable[..., None]:
    """The raw (C) form of a glemu query: the output array comes last and is written."""

    def query(*args: Any) -> None:
        *given, params = args
        values = np.asarray(friendly(*given)).reshape(-1)
        target = params if isinstance(params, np.ndarray) else np.ctypeslib.as_array(params)
        target.reshape(-1)[: values.size] = values

    query.__name__ = query.__qualname__ = name
    return query


_RAW_QUERIES = (
    "glGetBooleanv",
    "glGetIntegerv",
    "glGetFloatv",
    "glGetDoublev",
    "glGetLightfv",
    "glGetLightiv",
    "glGetMaterialfv",
    "glGetMaterialiv",
    "glGetClipPlane",
)


def feature_module(fullname: str) -> types.ModuleType | None:
    """The module for ``OpenGL[.raw].GL.<VENDOR>.<module>``, or None if PyOpenGL has no
    such module."""
    raw = fullname.startswith("OpenGL.raw.")
    vendor, module = fullname.rsplit(".", 2)[1:]
    feature = _features().get((vendor, module))
    if feature is None:
        return None
    label = f"OpenGL {feature[11:].replace('_', '.')}" if vendor == "VERSION" else feature
    made = types.ModuleType(fullname, f"glemu: PyOpenGL's {fullname}, {label} as glemu has it")
    names = vars(made)
    names.update({name: getattr(constants, name) for name in constants.TYPES})
    command_names, enum_names = registry.FEATURES[feature]
    names.update({name: _value(name) for name in enum_names.split()})
    for name in command_names.split():
        command = getattr(GL, name, None)
        if raw and name in _RAW_QUERIES:
            command = _filled(name, command)
        names[name] = command if command is not None else Unavailable(name, label)
    if not raw:
        # PyOpenGL names a version GL_VERSION_GL_1_5 when it asks for it
        asked = f"GL_VERSION_GL_{feature[11:]}" if vendor == "VERSION" else feature
        names["_EXTENSION_NAME"] = asked
        names[init_name(vendor, module)] = _init(init_name(vendor, module), asked)
    return made


def _init(name: str, feature: str) -> Callable[[], bool]:
    def init() -> bool:
        """Whether the current context has the feature."""
        return bool(extensions.hasGLExtension(feature))

    init.__name__ = init.__qualname__ = name
    return init

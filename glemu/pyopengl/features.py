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
from ..api.queries import EXTENSIONS
from ..core.errors import Unimplemented
from . import constants, extensions, registry


class Unavailable(Unimplemented):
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
    return "glInit" + "".join(word.title() for word in words if word) + vendor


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


# PyOpenGL's GL_1_1 modules (friendly and raw) also hold all of GL 1.0.
_INCLUDED = {"GL_VERSION_1_1": ("GL_VERSION_1_0", "GL_VERSION_1_1")}
# PyOpenGL's friendly version modules also hold the extensions promoted into that version,
# with their glInit... (GL_1_1 GL 1.0's, GL_1_2 the imaging subset).
_ALSO = {
    "GL_VERSION_1_1": ("GL_VERSION_1_0",),
    "GL_VERSION_1_2": ("GL_ARB_imaging",),
    "GL_VERSION_4_1": tuple(
        f"GL_ARB_{name}"
        for name in (
            "ES2_compatibility get_program_binary separate_shader_objects shader_precision "
            "vertex_attrib_64bit viewport_array"
        ).split()
    ),
    "GL_VERSION_4_2": tuple(
        f"GL_ARB_{name}"
        for name in (
            "base_instance shading_language_420pack transform_feedback_instanced "
            "compressed_texture_pixel_storage conservative_depth internalformat_query "
            "map_buffer_alignment shader_atomic_counters shader_image_load_store "
            "shading_language_packing texture_storage"
        ).split()
    ),
    "GL_VERSION_4_3": (
        "GL_KHR_debug",
        *(
            f"GL_ARB_{name}"
            for name in (
                "arrays_of_arrays fragment_layer_viewport shader_image_size ES3_compatibility "
                "clear_buffer_object compute_shader copy_image explicit_uniform_location "
                "framebuffer_no_attachments internalformat_query2 invalidate_subdata "
                "multi_draw_indirect program_interface_query robust_buffer_access_behavior "
                "shader_storage_buffer_object stencil_texturing texture_buffer_range "
                "texture_query_levels texture_storage_multisample texture_view "
                "vertex_attrib_binding"
            ).split()
        ),
    ),
}
# Names PyOpenGL's friendly modules add for others of the registry: name -> the other.
_ALIASED = {
    "GL_VERSION_1_1": {
        "GL_MODELVIEW0_EXT": "GL_MODELVIEW",
        "GL_MODELVIEW0_MATRIX_EXT": "GL_MODELVIEW_MATRIX",
        "GL_MODELVIEW0_STACK_DEPTH_EXT": "GL_MODELVIEW_STACK_DEPTH",
        "GL_TEXTURE_COMPONENTS": "GL_TEXTURE_INTERNAL_FORMAT",
        "GL_DEPTH_BUFFER": "GL_DEPTH",
        "GL_STENCIL_BUFFER": "GL_STENCIL",
    },
    "GL_VERSION_1_2": {
        "GL_POINT_SIZE_GRANULARITY": "GL_SMOOTH_POINT_SIZE_GRANULARITY",
        "GL_POINT_SIZE_RANGE": "GL_SMOOTH_POINT_SIZE_RANGE",
        "GL_LINE_WIDTH_GRANULARITY": "GL_SMOOTH_LINE_WIDTH_GRANULARITY",
        "GL_LINE_WIDTH_RANGE": "GL_SMOOTH_LINE_WIDTH_RANGE",
        **{  # the typed image helpers (glTexImage3Df, ...)
            f"{command}{suffix}": command
            for command in ("glTexImage3D", "glTexSubImage3D")
            for suffix in ("b", "f", "i", "s", "ub", "ui", "us")
        },
    },
    "GL_VERSION_1_3": {
        f"GL_SRC{n}_{kind}": f"GL_SOURCE{n}_{kind}" for n in range(3) for kind in ("ALPHA", "RGB")
    },
    "GL_VERSION_1_4": {
        "GL_CURRENT_FOG_COORD": "GL_CURRENT_FOG_COORDINATE",
        "GL_FOG_COORD": "GL_FOG_COORDINATE",
        "GL_FOG_COORD_ARRAY": "GL_FOG_COORDINATE_ARRAY",
        "GL_FOG_COORD_ARRAY_POINTER": "GL_FOG_COORDINATE_ARRAY_POINTER",
        "GL_FOG_COORD_ARRAY_STRIDE": "GL_FOG_COORDINATE_ARRAY_STRIDE",
        "GL_FOG_COORD_ARRAY_TYPE": "GL_FOG_COORDINATE_ARRAY_TYPE",
        "GL_FOG_COORD_SRC": "GL_FOG_COORDINATE_SOURCE",
    },
    "GL_VERSION_2_0": {
        f"GL_OBJECT_{name}": f"GL_OBJECT_{name}_ARB"
        for name in (
            "COMPILE_STATUS",
            "LINK_STATUS",
            "ACTIVE_UNIFORMS",
            "ACTIVE_UNIFORM_MAX_LENGTH",
        )
    },
    "GL_ARB_framebuffer_object": {
        "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS": "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT",
        "GL_FRAMEBUFFER_INCOMPLETE_FORMATS": "GL_FRAMEBUFFER_INCOMPLETE_FORMATS_EXT",
    },
    "GL_ARB_shader_objects": {"GL_INFO_LOG_LENGTH_ARB": "GL_OBJECT_INFO_LOG_LENGTH_ARB"},
    "GL_ARB_sync": {"glGetSync": "glGetSynciv"},
    "GL_ARB_vertex_shader": {"glGetObjectParameterivARB": "glGetObjectParameterivARB"},
}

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
    parts = [registry.FEATURES[part] for part in _INCLUDED.get(feature, (feature,))]
    names.update({name: _value(name) for _, enums in parts for name in enums.split()})
    for name in (name for commands, _ in parts for name in commands.split()):
        command = _command_or_value(_core_name(name, feature), label)
        names[name] = _filled(name, command) if raw and name in _RAW_QUERIES else command
    if not raw:
        for other in _ALSO.get(feature, ()):
            also = feature_module("OpenGL.GL.{}.{}".format(*_module_name(other)))
            for name, value in vars(also).items():
                names.setdefault(name, value)
        for name, other in _ALIASED.get(feature, {}).items():
            names[name] = names.get(other) or _command_or_value(other, label)
        # PyOpenGL names a version GL_VERSION_GL_1_5 when it asks for it
        asked = f"GL_VERSION_GL_{feature[11:]}" if vendor == "VERSION" else feature
        names["_EXTENSION_NAME"] = asked
        names[init_name(vendor, module)] = _init(init_name(vendor, module), asked)
    return made


def _core_name(name: str, feature: str) -> str:
    """The GL 1.x command an extension glemu has (``queries.EXTENSIONS``) names ``name``:
    the same without the vendor's suffix (``glBindBufferARB`` is glBindBuffer)."""
    vendor = feature.split("_")[1]
    if feature in EXTENSIONS and name.endswith(vendor):
        core = name[: -len(vendor)]
        if not isinstance(getattr(GL, core, None), Unimplemented):
            return core
    return name


def _command_or_value(name: str, label: str) -> Any:
    """glemu's command of that name, a stand-in for one it lacks, or an enum's value."""
    if name in registry.ENUMS:
        return _value(name)
    command = getattr(GL, name, None)
    return command if command is not None else Unavailable(name, label)


def _init(name: str, feature: str) -> Callable[[], bool]:
    def init() -> bool:
        """Whether the current context has the feature."""
        return bool(extensions.hasGLExtension(feature))

    init.__name__ = init.__qualname__ = name
    return init

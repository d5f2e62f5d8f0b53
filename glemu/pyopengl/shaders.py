"""``OpenGL.GL.shaders``: PyOpenGL's shader conveniences, present so that a program that
imports them runs. glemu implements OpenGL 1.5 without shaders: each core shader command
(``glCreateShader``, ...) is, as in PyOpenGL, the alternate of the core command and its
ARB form, and both are unavailable, so it is false and raises ``NullFunctionError``;
``compileShader`` and ``compileProgram`` raise it at their first GL call.
"""

# ruff: noqa: N802 - GL's names

from __future__ import annotations

from typing import Any

from .. import GL
from . import features, registry
from ._bytes import as_8_bit, bytes, unicode  # noqa: F401 - bound by PyOpenGL's module
from .arrays import as_int  # noqa: F401 - bound by PyOpenGL's module
from .extensions import alternate

# The ARB extensions whose names PyOpenGL offers under their core names here.
_ARB = ("shader_objects", "fragment_shader", "vertex_shader", "vertex_program", "geometry_shader4")
_EXCLUDED = {"glGetProgramiv"}  # given below, as PyOpenGL gives it

__all__ = [
    "glAttachShader",
    "glDeleteShader",
    "glGetProgramInfoLog",
    "glGetShaderInfoLog",
    "glGetProgramiv",
    "glGetShaderiv",
    "compileProgram",
    "compileShader",
    "GL_VALIDATE_STATUS",
    "GL_LINK_STATUS",
    "ShaderCompilationError",
    "ShaderValidationError",
    "ShaderLinkError",
]


def _core() -> dict[str, Any]:
    """What PyOpenGL's ``OpenGL.GL`` has of the GL versions, as glemu has it."""
    found: dict[str, Any] = {}
    for feature in registry.FEATURES:
        if feature.startswith("GL_VERSION_"):
            module = features.feature_module(f"OpenGL.GL.VERSION.GL_{feature[11:]}")
            for name, value in vars(module).items():
                found.setdefault(name, value)
    return found


_CORE = _core()
_MODULES = {name: features.feature_module(f"OpenGL.GL.ARB.{name}") for name in _ARB}


def _core_value(name: str) -> Any:
    return getattr(GL, name) if hasattr(GL, name) else _CORE[name]


for _module in _MODULES.values():
    for _name in sorted(vars(_module)):
        for _suffix in ("ObjectARB", "_ARB", "ARB"):
            _base = _name[: -len(_suffix)]
            if not _name.endswith(_suffix) or _base in _EXCLUDED:
                continue
            if _base in _CORE or hasattr(GL, _base):
                _value = _core_value(_base)
                if callable(_value):  # as PyOpenGL: commands (and types) become alternates
                    _value = alternate(_value, getattr(_module, _name))
                globals()[_base] = _value
                __all__.append(_base)
                break

_objects = _MODULES["shader_objects"]
glAttachShader = alternate(_core_value("glAttachShader"), _objects.glAttachObjectARB)
glDetachShader = alternate(_core_value("glDetachShader"), _objects.glDetachObjectARB)
glDeleteShader = alternate(_core_value("glDeleteShader"), _objects.glDeleteObjectARB)
glGetAttachedShaders = alternate(
    _core_value("glGetAttachedShaders"), _objects.glGetAttachedObjectsARB
)
glGetProgramInfoLog = alternate(_core_value("glGetProgramInfoLog"), _objects.glGetInfoLogARB)
glGetShaderInfoLog = alternate(_core_value("glGetShaderInfoLog"), _objects.glGetInfoLogARB)
glGetShaderiv = alternate(_core_value("glGetShaderiv"), _objects.glGetObjectParameterivARB)
glGetProgramiv = alternate(_core_value("glGetProgramiv"), _objects.glGetObjectParameterivARB)
GL_VALIDATE_STATUS = _core_value("GL_VALIDATE_STATUS")
GL_COMPILE_STATUS = _core_value("GL_COMPILE_STATUS")
GL_LINK_STATUS = _core_value("GL_LINK_STATUS")
GL_FALSE, GL_TRUE = GL.GL_FALSE, GL.GL_TRUE


class ShaderCompilationError(RuntimeError):
    """A shader failed to compile."""


class ShaderValidationError(RuntimeError):
    """A program failed to validate."""


class ShaderLinkError(RuntimeError):
    """A program failed to link."""


class ShaderProgram(int):
    """PyOpenGL's program handle, used as a context manager around glUseProgram."""

    validated = False

    def __enter__(self) -> ShaderProgram:
        glUseProgram(self)  # noqa: F821 - bound above, from GL_ARB_shader_objects
        return self

    def __exit__(self, *exc: object) -> None:
        glUseProgram(0)  # noqa: F821


def compileShader(source: Any, shaderType: Any) -> int:  # noqa: N803 - PyOpenGL's names
    """Compile a shader: here, ``glCreateShader`` raises ``NullFunctionError``."""
    shader = glCreateShader(shaderType)  # noqa: F821
    glShaderSource(shader, source)  # noqa: F821
    glCompileShader(shader)  # noqa: F821
    return shader


def compileProgram(*shaders: int, **named: Any) -> ShaderProgram:
    """Link a program: here, ``glCreateProgram`` raises ``NullFunctionError``."""
    program = glCreateProgram()  # noqa: F821
    for shader in shaders:
        glAttachShader(program, shader)
    glLinkProgram(program)  # noqa: F821
    return ShaderProgram(program)

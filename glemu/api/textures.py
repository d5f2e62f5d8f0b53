"""Texture objects, parameters, the environment and texgen (GL 2.1 sections 3.8.4-3.8.13,
2.11.4), as Mesa's ``texobj.c``, ``texparam.c``, ``texenv.c`` and ``texgen.c`` take them,
with their queries. The images are ``api/teximage.py``'s.

The scalar forms of glTexParameter, glTexEnv and glTexGen pass (param, 0, 0, 0) on to the
vector ones, as Mesa's do. glTexParameter takes an enum or a level given as a float rounded
half away from zero, and its integer queries round the float parameters so too.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..core.textures import TextureObject
from ..primitive.clip import row_times_matrix
from ..texture.environment import COMBINE_PNAMES, combine_parameter, combine_value, env_mode
from ..vertex import matrices as M
from .command import gl_command
from .convert import clamped01_each, parameter_floats, read_values
from .lighting import int_query
from .queries import refused_in_begin, round_half_away

# -- units --------------------------------------------------------------------------------


@gl_command("glActiveTexture", "enum", dirties=Dirty.NONE)
def active_texture(ctx: Context, texture: int) -> None:
    """The unit texture commands, texture enables and the texture matrix commands address:
    one of the 192 Mesa's llvmpipe has (the first 8 with fixed-function state)."""
    unit = texture - E.GL_TEXTURE0
    if not 0 <= unit < S.MAX_COMBINED_TEXTURE_IMAGE_UNITS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if unit != ctx.active_texture:
        ctx.select_texture(unit)
        ctx.texture.changes += 1  # Mesa flags the texture group for glPopAttrib


@gl_command("glClientActiveTexture", "enum", compiled=False, dirties=Dirty.NONE)
def client_active_texture(ctx: Context, texture: int) -> None:
    """The unit whose texture coordinate array glTexCoordPointer and the client state
    commands address: one of the 8 with coordinates."""
    unit = texture - E.GL_TEXTURE0
    if not 0 <= unit < S.MAX_TEXTURE_UNITS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.select_client_texture(unit)


# -- objects ------------------------------------------------------------------------------


def bound_texture(ctx: Context, target: int, unit: S.TextureState | None = None) -> TextureObject:
    """The object bound to ``target`` (one of S.TEXTURE_TARGETS) of ``unit``, by default
    the active unit."""
    name = (unit or ctx.texture).bound[target]
    return ctx.textures[name] if name else ctx.default_textures[target]


def target_texture(ctx: Context, target: int) -> TextureObject | None:
    """The object bound to ``target``, or None with GL_INVALID_ENUM for another target."""
    if target not in S.TEXTURE_TARGETS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    return bound_texture(ctx, target)


def _names(count: int, names: Any) -> list[int]:
    return [int(n) for n in read_values(names, count)] if count > 0 else []


@gl_command(
    "glGenTextures", "sizei", convert=lambda count, _output=None: (count,), compiled=False,
    allowed_in_begin=True, dirties=Dirty.NONE,
)  # fmt: skip
def gen_textures(ctx: Context, count: int) -> np.ndarray | None:
    """``count`` unused names, each a new object with no target yet (Mesa makes the objects
    here: glIsTexture is false for them until they are bound); as Mesa's hash table finds
    them, the names above the highest in use. Between glBegin and glEnd, the zeros of
    PyOpenGL's output array (Mesa writes nothing)."""
    if refused_in_begin(ctx):
        return np.zeros(max(count, 0), np.uint32)
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return None
    first = max(ctx.textures, default=0) + 1
    for name in range(first, first + count):
        ctx.textures[name] = TextureObject(name)
    return np.arange(first, first + count, dtype=np.uint32)


@gl_command("glBindTexture", "enum uint", dirties=Dirty.TEXTURE)
def bind_texture(ctx: Context, target: int, name: int) -> None:
    if target not in S.TEXTURE_TARGETS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if name:
        texture = ctx.textures.get(name)
        if texture is None:  # a name never generated is made an object (compatibility)
            texture = ctx.textures[name] = TextureObject(name)
        if texture.target == 0:
            texture.take_target(target)
        elif texture.target != target:
            ctx.set_error(E.GL_INVALID_OPERATION)
            return
    ctx.texture.bound[target] = name
    ctx.texture.changes += 1


@gl_command("glDeleteTextures", "sizei uint[]", compiled=False, dirties=Dirty.TEXTURE)
def delete_textures(ctx: Context, count: int, names: Any) -> None:
    """Deleted objects are unbound from the targets they were bound to (which then bind the
    default texture); names of no object and 0 are ignored."""
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    for name in _names(count, names):
        if name and ctx.textures.pop(name, None) is not None:
            for unit in (*ctx.texture_units, *ctx.image_units.values()):
                for target, bound in unit.bound.items():
                    if bound == name:
                        unit.bound[target] = 0


@gl_command("glIsTexture", "uint", compiled=False, allowed_in_begin=True, dirties=Dirty.NONE)
def is_texture(ctx: Context, name: int) -> int:
    if refused_in_begin(ctx):
        return 0
    texture = ctx.textures.get(name) if name else None
    return int(texture is not None and texture.target != 0)  # PyOpenGL's GLboolean: an int


@gl_command("glPrioritizeTextures", "sizei uint[] float[]", dirties=Dirty.NONE)
def prioritize_textures(ctx: Context, count: int, names: Any, priorities: Any) -> None:
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    for name, priority in zip(_names(count, names), read_values(priorities, count), strict=True):
        texture = ctx.textures.get(name) if name else None
        if texture is not None:
            texture.priority = min(max(float(priority), 0.0), 1.0)


@gl_command(
    "glAreTexturesResident", "sizei uint[]", convert=lambda count, names, _output=None: (
        count, names,
    ), compiled=False, allowed_in_begin=True, dirties=Dirty.NONE,
)  # fmt: skip
def are_textures_resident(ctx: Context, count: int, names: Any) -> bool:
    """Every texture is resident (llvmpipe's memory is the machine's): true, the output
    array left as it is; a name of no object (or 0) is GL_INVALID_VALUE, false."""
    if refused_in_begin(ctx):
        return False
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return False
    for name in _names(count, names):
        if not name or name not in ctx.textures:
            ctx.set_error(E.GL_INVALID_VALUE)
            return False
    return True


# -- parameters ---------------------------------------------------------------------------

MIN_FILTERS = (
    E.GL_NEAREST,
    E.GL_LINEAR,
    E.GL_NEAREST_MIPMAP_NEAREST,
    E.GL_LINEAR_MIPMAP_NEAREST,
    E.GL_NEAREST_MIPMAP_LINEAR,
    E.GL_LINEAR_MIPMAP_LINEAR,
)
MAG_FILTERS = (E.GL_NEAREST, E.GL_LINEAR)
WRAP_MODES = (
    E.GL_CLAMP,
    E.GL_REPEAT,
    E.GL_CLAMP_TO_EDGE,
    E.GL_CLAMP_TO_BORDER,
    E.GL_MIRRORED_REPEAT,
)
COMPARE_FUNCS = tuple(range(E.GL_NEVER, E.GL_ALWAYS + 1))
# pname -> (attribute, the values it accepts) for the enum-valued parameters
_ENUM_PARAMETERS: dict[int, tuple[str, tuple[int, ...]]] = {
    E.GL_TEXTURE_MIN_FILTER: ("min_filter", MIN_FILTERS),
    E.GL_TEXTURE_MAG_FILTER: ("mag_filter", MAG_FILTERS),
    E.GL_TEXTURE_WRAP_S: ("wrap_s", WRAP_MODES),
    E.GL_TEXTURE_WRAP_T: ("wrap_t", WRAP_MODES),
    E.GL_TEXTURE_WRAP_R: ("wrap_r", WRAP_MODES),
    E.GL_DEPTH_TEXTURE_MODE: ("depth_mode", (E.GL_LUMINANCE, E.GL_INTENSITY, E.GL_ALPHA)),
    E.GL_TEXTURE_COMPARE_MODE: ("compare_mode", (E.GL_NONE, E.GL_COMPARE_R_TO_TEXTURE)),
    E.GL_TEXTURE_COMPARE_FUNC: ("compare_func", COMPARE_FUNCS),
}
_FLOAT_PARAMETERS = {
    E.GL_TEXTURE_MIN_LOD: "min_lod",
    E.GL_TEXTURE_MAX_LOD: "max_lod",
    E.GL_TEXTURE_LOD_BIAS: "lod_bias",
}
_LEVEL_PARAMETERS = {E.GL_TEXTURE_BASE_LEVEL: "base_level", E.GL_TEXTURE_MAX_LEVEL: "max_level"}


def _parameter_count(pname: int) -> int:
    return 4 if pname == E.GL_TEXTURE_BORDER_COLOR else 1


def _parameter_convert(vector: bool, integer: bool):
    def convert(target: int, pname: int, params: Any) -> tuple:
        color = pname == E.GL_TEXTURE_BORDER_COLOR
        values = read_values(params, _parameter_count(pname)) if vector else (params, 0, 0, 0)
        if integer and vector and color and current_context().compiling is not None:
            # Mesa's save_TexParameteriv keeps the first value only, as a float by value
            # (measured: (0, 1, 0, 0) compiled sets (0, 0, 0, 0); MESA_DEVIATIONS.md).
            return target, pname, (float(tuple(values)[0]), 0.0, 0.0, 0.0)
        return target, pname, parameter_floats(tuple(values)[: 4 if color else 1], integer, color)

    return convert


def _rounded(value: float) -> int:
    """A float parameter as Mesa's glTexParameterf takes it for an integer one: rounded
    half away from zero, saturated to the int range (NaN: 0)."""
    if value != value:
        return 0
    return int(min(max(round_half_away(value), -(2**31)), 2**31 - 1))


def _tex_parameter(ctx: Context, target: int, pname: int, values: tuple) -> None:
    texture = target_texture(ctx, target)
    if texture is None:
        return
    before = texture.parameters()
    value = values[0]
    if pname in _ENUM_PARAMETERS:
        attribute, accepted = _ENUM_PARAMETERS[pname]
        code = _rounded(value)
        if code not in accepted:
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        setattr(texture, attribute, code)
    elif pname in _FLOAT_PARAMETERS:
        setattr(texture, _FLOAT_PARAMETERS[pname], value)
    elif pname in _LEVEL_PARAMETERS:
        level = _rounded(value)
        if level < 0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        setattr(texture, _LEVEL_PARAMETERS[pname], level)
    elif pname == E.GL_TEXTURE_BORDER_COLOR:
        texture.border_color = clamped01_each(*values)
    elif pname == E.GL_TEXTURE_PRIORITY:
        texture.priority = min(max(value, 0.0), 1.0)
    elif pname == E.GL_GENERATE_MIPMAP:
        texture.generate_mipmap = value != 0.0
    else:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if texture.parameters() != before:  # as Mesa, which sees no change in the same value
        texture.changed()
    ctx.texture.changes += 1


glTexParameterf = gl_command(
    "glTexParameterf", "enum enum float", convert=_parameter_convert(False, False),
    dirties=Dirty.TEXTURE,
)(_tex_parameter)  # fmt: skip
glTexParameteri = gl_command(
    "glTexParameteri", "enum enum int", convert=_parameter_convert(False, True),
    dirties=Dirty.TEXTURE,
)(_tex_parameter)  # fmt: skip
glTexParameterfv = gl_command(
    "glTexParameterfv", "enum enum float[]", convert=_parameter_convert(True, False),
    dirties=Dirty.TEXTURE,
)(_tex_parameter)  # fmt: skip
glTexParameteriv = gl_command(
    "glTexParameteriv", "enum enum int[]", convert=_parameter_convert(True, True),
    dirties=Dirty.TEXTURE,
)(_tex_parameter)  # fmt: skip


def _tex_parameter_values(ctx: Context, target: int, pname: int) -> tuple | None:
    texture = target_texture(ctx, target)
    if texture is None:
        return None
    if pname in _ENUM_PARAMETERS:
        return (getattr(texture, _ENUM_PARAMETERS[pname][0]),)
    if pname in _FLOAT_PARAMETERS:
        return (getattr(texture, _FLOAT_PARAMETERS[pname]),)
    if pname in _LEVEL_PARAMETERS:
        return (getattr(texture, _LEVEL_PARAMETERS[pname]),)
    values = {
        E.GL_TEXTURE_BORDER_COLOR: texture.border_color,
        E.GL_TEXTURE_PRIORITY: (texture.priority,),
        E.GL_GENERATE_MIPMAP: (float(texture.generate_mipmap),),
        E.GL_TEXTURE_RESIDENT: (1.0,),
    }.get(pname)
    if values is None:
        ctx.set_error(E.GL_INVALID_ENUM)
    return values


def _query_pair(target: int, pname: int, _output: Any = None) -> tuple:
    return target, pname


@gl_command(
    "glGetTexParameterfv", "enum enum out", convert=_query_pair, compiled=False,
    output=lambda _, pname, *__: np.zeros(_parameter_count(pname), np.float32),
    dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_parameterfv(ctx: Context, target: int, pname: int) -> np.ndarray | None:
    values = _tex_parameter_values(ctx, target, pname)
    return None if values is None else np.array(values, np.float32)


@gl_command(
    "glGetTexParameteriv", "enum enum out", convert=_query_pair, compiled=False,
    output=lambda _, pname, *__: np.zeros(_parameter_count(pname), np.int32),
    dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_parameteriv(ctx: Context, target: int, pname: int) -> np.ndarray | None:
    color = pname in (E.GL_TEXTURE_BORDER_COLOR, E.GL_TEXTURE_PRIORITY)
    return int_query(_tex_parameter_values(ctx, target, pname), color, rounded=not color)


# -- the environment ----------------------------------------------------------------------


def _env_count(pname: int) -> int:
    return 4 if pname == E.GL_TEXTURE_ENV_COLOR else 1


def _env_convert(vector: bool, integer: bool):
    def convert(target: int, pname: int, params: Any) -> tuple:
        color = pname == E.GL_TEXTURE_ENV_COLOR
        values = read_values(params, _env_count(pname)) if vector else (params, 0, 0, 0)
        return target, pname, parameter_floats(tuple(values)[: 4 if color else 1], integer, color)

    return convert


def _tex_env(ctx: Context, target: int, pname: int, values: tuple) -> None:
    """glTexEnv; of GL_TEXTURE_ENV past the fixed-function units nothing, whatever the
    parameter (Mesa's _mesa_texenvfv_indexed returns there before it checks the pname;
    measured: no error)."""
    if target == E.GL_TEXTURE_ENV and ctx.active_texture >= S.MAX_TEXTURE_UNITS:
        return
    texture = ctx.texture
    if target == E.GL_TEXTURE_ENV and pname == E.GL_TEXTURE_ENV_MODE:
        mode = env_mode(values[0])
        if mode is None:
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        texture.env_mode = mode
    elif target == E.GL_TEXTURE_ENV and pname in COMBINE_PNAMES:
        state, error = combine_parameter(texture.combine, pname, values[0])
        if error != E.GL_NO_ERROR:
            ctx.set_error(error)
            return
        texture.combine = state
    elif target == E.GL_TEXTURE_ENV and pname == E.GL_TEXTURE_ENV_COLOR:
        texture.env_color = clamped01_each(*values)
    elif target == E.GL_TEXTURE_FILTER_CONTROL and pname == E.GL_TEXTURE_LOD_BIAS:
        texture.lod_bias = values[0]
    else:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    texture.changes += 1


glTexEnvf = gl_command(
    "glTexEnvf", "enum enum float", convert=_env_convert(False, False), dirties=Dirty.TEXTURE
)(_tex_env)
glTexEnvi = gl_command(
    "glTexEnvi", "enum enum int", convert=_env_convert(False, True), dirties=Dirty.TEXTURE
)(_tex_env)
glTexEnvfv = gl_command(
    "glTexEnvfv", "enum enum float[]", convert=_env_convert(True, False), dirties=Dirty.TEXTURE
)(_tex_env)
glTexEnviv = gl_command(
    "glTexEnviv", "enum enum int[]", convert=_env_convert(True, True), dirties=Dirty.TEXTURE
)(_tex_env)


def _tex_env_values(ctx: Context, target: int, pname: int) -> tuple | None:
    """The value glGetTexEnv reads; None where it writes none (GL_TEXTURE_ENV past the
    fixed-function units: Mesa's reads nothing and sets no error)."""
    if target == E.GL_TEXTURE_ENV and ctx.active_texture >= S.MAX_TEXTURE_UNITS:
        return None
    texture = ctx.texture
    if target == E.GL_TEXTURE_ENV and pname == E.GL_TEXTURE_ENV_MODE:
        return (texture.env_mode,)
    if target == E.GL_TEXTURE_ENV and pname == E.GL_TEXTURE_ENV_COLOR:
        return texture.env_color
    if target == E.GL_TEXTURE_ENV and pname in COMBINE_PNAMES:
        return (combine_value(texture.combine, pname),)
    if target == E.GL_TEXTURE_FILTER_CONTROL and pname == E.GL_TEXTURE_LOD_BIAS:
        return (texture.lod_bias,)
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


@gl_command(
    "glGetTexEnvfv", "enum enum out", convert=_query_pair, compiled=False,
    output=lambda _, pname, *__: np.zeros(_env_count(pname), np.float32),
    dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_envfv(ctx: Context, target: int, pname: int) -> np.ndarray | None:
    values = _tex_env_values(ctx, target, pname)
    return None if values is None else np.array(values, np.float32)


@gl_command(
    "glGetTexEnviv", "enum enum out", convert=_query_pair, compiled=False,
    output=lambda _, pname, *__: np.zeros(_env_count(pname), np.int32),
    dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_enviv(ctx: Context, target: int, pname: int) -> np.ndarray | None:
    return int_query(_tex_env_values(ctx, target, pname), pname == E.GL_TEXTURE_ENV_COLOR)


# -- texgen -------------------------------------------------------------------------------

GEN_MODES = (
    E.GL_OBJECT_LINEAR,
    E.GL_EYE_LINEAR,
    E.GL_SPHERE_MAP,
    E.GL_NORMAL_MAP,
    E.GL_REFLECTION_MAP,
)
# The modes each coordinate accepts: sphere maps make s and t, the cube-map modes s, t, r.
_COORDINATE_MODES = {
    E.GL_S: GEN_MODES,
    E.GL_T: GEN_MODES,
    E.GL_R: (E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR, E.GL_NORMAL_MAP, E.GL_REFLECTION_MAP),
    E.GL_Q: (E.GL_OBJECT_LINEAR, E.GL_EYE_LINEAR),
}


def _gen_count(pname: int) -> int:
    return 4 if pname in (E.GL_OBJECT_PLANE, E.GL_EYE_PLANE) else 1


def _gen_convert(vector: bool, integer: bool):
    def convert(coord: int, pname: int, params: Any) -> tuple:
        values = read_values(params, _gen_count(pname)) if vector else (params, 0, 0, 0)
        return coord, pname, parameter_floats(tuple(values)[: _gen_count(pname)], integer, False)

    return convert


def _past_coordinate_units(ctx: Context) -> bool:
    """Texgen and the texture coordinates' state exist for the first 8 units: past them
    their commands and queries set GL_INVALID_OPERATION (Mesa's ``texgen.c``, measured)."""
    if ctx.active_texture < S.MAX_TEXTURE_UNITS:
        return False
    ctx.set_error(E.GL_INVALID_OPERATION)
    return True


def _tex_gen(ctx: Context, coord: int, pname: int, values: tuple) -> None:
    if _past_coordinate_units(ctx):
        return
    if coord not in _COORDINATE_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    index = S.TEXTURE_COORDINATES.index(coord)
    texture = ctx.texture
    if pname == E.GL_TEXTURE_GEN_MODE:
        mode = int(values[0]) if np.isfinite(values[0]) else -1
        if mode not in _COORDINATE_MODES[coord]:
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        texture.gen_modes[index] = mode
    elif pname == E.GL_OBJECT_PLANE:
        texture.object_planes[index] = tuple(float(np.float32(v)) for v in values)
    elif pname == E.GL_EYE_PLANE:
        # In eye coordinates, by the modelview's inverse at the call, as glClipPlane.
        with np.errstate(over="ignore"):
            given = np.array(values, np.float32)
        eye = row_times_matrix(given, M.analysed_inverse(ctx.modelview))
        texture.eye_planes[index] = tuple(float(v) for v in eye)
    else:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    texture.changes += 1


glTexGenf = gl_command(
    "glTexGenf", "enum enum float", convert=_gen_convert(False, False), dirties=Dirty.TEXTURE
)(_tex_gen)
glTexGeni = gl_command(
    "glTexGeni", "enum enum int", convert=_gen_convert(False, True), dirties=Dirty.TEXTURE
)(_tex_gen)
glTexGend = gl_command(
    "glTexGend", "enum enum double", convert=_gen_convert(False, False), dirties=Dirty.TEXTURE
)(_tex_gen)
glTexGenfv = gl_command(
    "glTexGenfv", "enum enum float[]", convert=_gen_convert(True, False), dirties=Dirty.TEXTURE
)(_tex_gen)
glTexGeniv = gl_command(
    "glTexGeniv", "enum enum int[]", convert=_gen_convert(True, True), dirties=Dirty.TEXTURE
)(_tex_gen)
glTexGendv = gl_command(
    "glTexGendv", "enum enum double[]", convert=_gen_convert(True, False), dirties=Dirty.TEXTURE
)(_tex_gen)


def _tex_gen_values(ctx: Context, coord: int, pname: int) -> tuple | None:
    if _past_coordinate_units(ctx):
        return None
    if coord in _COORDINATE_MODES:
        index = S.TEXTURE_COORDINATES.index(coord)
        texture = ctx.texture
        if pname == E.GL_TEXTURE_GEN_MODE:
            return (texture.gen_modes[index],)
        if pname == E.GL_OBJECT_PLANE:
            return texture.object_planes[index]
        if pname == E.GL_EYE_PLANE:
            return texture.eye_planes[index]
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


def _gen_output(kind: type) -> Any:
    return lambda _, pname, *__: np.zeros(_gen_count(pname), kind)


@gl_command(
    "glGetTexGenfv", "enum enum out", convert=_query_pair, compiled=False,
    output=_gen_output(np.float32), dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_genfv(ctx: Context, coord: int, pname: int) -> np.ndarray | None:
    values = _tex_gen_values(ctx, coord, pname)
    return None if values is None else np.array(values, np.float32)


@gl_command(
    "glGetTexGendv", "enum enum out", convert=_query_pair, compiled=False,
    output=_gen_output(np.float64), dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_gendv(ctx: Context, coord: int, pname: int) -> np.ndarray | None:
    values = _tex_gen_values(ctx, coord, pname)
    return None if values is None else np.array(values, np.float64)


@gl_command(
    "glGetTexGeniv", "enum enum out", convert=_query_pair, compiled=False,
    output=_gen_output(np.int32), dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_geniv(ctx: Context, coord: int, pname: int) -> np.ndarray | None:
    return int_query(_tex_gen_values(ctx, coord, pname), False)

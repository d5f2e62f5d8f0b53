"""Lighting commands (GL 2.1 section 2.14): glLight, glMaterial, glLightModel,
glColorMaterial and their queries, with the spec's errors and Mesa's conversions."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..vertex import matrices as M
from ..vertex.lighting import (
    FACES,
    MATERIAL_TERMS,
    MATERIAL_WIDTH,
    apply_material_change,
    material_change,
)
from .command import (
    compile_error,
    flush_list_vertices,
    gl_command,
    raise_pending_error,
    run_command,
    run_compiled_primitives,
)
from .convert import Signature, parameter_floats, read_values
from .flush import copy_color_to_material, flush_current, tracked_terms
from .ops import Command
from .queries import round_half_away, scaled_to_int

# glLight parameters: name -> (count, is a color)
_LIGHT_PARAMETERS = {
    E.GL_AMBIENT: (4, True),
    E.GL_DIFFUSE: (4, True),
    E.GL_SPECULAR: (4, True),
    E.GL_POSITION: (4, False),
    E.GL_SPOT_DIRECTION: (3, False),
    E.GL_SPOT_EXPONENT: (1, False),
    E.GL_SPOT_CUTOFF: (1, False),
    E.GL_CONSTANT_ATTENUATION: (1, False),
    E.GL_LINEAR_ATTENUATION: (1, False),
    E.GL_QUADRATIC_ATTENUATION: (1, False),
}
_ATTENUATION = {
    E.GL_CONSTANT_ATTENUATION: 0,
    E.GL_LINEAR_ATTENUATION: 1,
    E.GL_QUADRATIC_ATTENUATION: 2,
}
_MATERIAL_PARAMETERS = {
    E.GL_AMBIENT: 4,
    E.GL_DIFFUSE: 4,
    E.GL_SPECULAR: 4,
    E.GL_EMISSION: 4,
    E.GL_SHININESS: 1,
    E.GL_AMBIENT_AND_DIFFUSE: 4,
    E.GL_COLOR_INDEXES: 3,
}
_COLOR_MATERIAL_MODES = (
    E.GL_EMISSION,
    E.GL_AMBIENT,
    E.GL_DIFFUSE,
    E.GL_SPECULAR,
    E.GL_AMBIENT_AND_DIFFUSE,
)


# -- glLight -----------------------------------------------------------------------------


def _light_convert(vector: bool, integer: bool):
    def convert(light: int, pname: int, params: Any) -> tuple:
        count, color = _LIGHT_PARAMETERS.get(pname, (1, False))
        # A vector parameter through glLightf or glLighti: Mesa passes (param, 0, 0, 0) on to
        # glLightfv or glLightiv (MESA_DEVIATIONS.md: scalar-light-vector-parameter).
        values = read_values(params, count) if vector else (params,) + (0,) * (count - 1)
        return light, pname, parameter_floats(values, integer, color)

    return convert


def _set_light(ctx: Context, light: int, pname: int, values: tuple) -> None:
    index = light - E.GL_LIGHT0
    if not 0 <= index < S.MAX_LIGHTS or pname not in _LIGHT_PARAMETERS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    state = ctx.lighting.lights[index]
    if pname in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR):
        setattr(
            state, {E.GL_AMBIENT: "ambient", E.GL_DIFFUSE: "diffuse"}.get(pname, "specular"), values
        )
    elif pname == E.GL_POSITION:
        # In float32 as Mesa's TRANSFORM_POINT: a double product can round differently
        # (and glGetLightiv truncates: 17.999998 against Mesa's 18.0).
        with np.errstate(over="ignore", invalid="ignore"):  # infinities: undefined, quietly
            state.position = tuple(
                M.transform_points(ctx.modelview, np.array([values]))[0].tolist()
            )
    elif pname == E.GL_SPOT_DIRECTION:
        M.analyse(ctx.modelview)  # as Mesa's _mesa_light does, though it uses the values
        # TRANSFORM_DIRECTION: the upper 3 x 3 only, in float32.
        linear = np.array(ctx.modelview)
        linear[:, 3] = 0.0
        with np.errstate(over="ignore", invalid="ignore"):
            moved = M.transform_points(linear, np.array([[*values, 0.0]]))[0, :3]
        state.spot_direction = tuple(moved.tolist())
    elif pname == E.GL_SPOT_EXPONENT:
        if not 0.0 <= values[0] <= 128.0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        state.spot_exponent = values[0]
    elif pname == E.GL_SPOT_CUTOFF:
        if not (0.0 <= values[0] <= 90.0 or values[0] == 180.0):
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        state.spot_cutoff = values[0]
    else:
        if not values[0] >= 0.0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        attenuation = list(state.attenuation)
        attenuation[_ATTENUATION[pname]] = values[0]
        state.attenuation = tuple(attenuation)


glLightf = gl_command(
    "glLightf", "enum enum float", convert=_light_convert(False, False), dirties=Dirty.LIGHTING
)(_set_light)
glLighti = gl_command(
    "glLighti", "enum enum int", convert=_light_convert(False, True), dirties=Dirty.LIGHTING
)(_set_light)
glLightfv = gl_command(
    "glLightfv", "enum enum float[]", convert=_light_convert(True, False), dirties=Dirty.LIGHTING
)(_set_light)
glLightiv = gl_command(
    "glLightiv", "enum enum int[]", convert=_light_convert(True, True), dirties=Dirty.LIGHTING
)(_set_light)


def _light_value(ctx: Context, light: int, pname: int) -> tuple | None:
    index = light - E.GL_LIGHT0
    if not 0 <= index < S.MAX_LIGHTS or pname not in _LIGHT_PARAMETERS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    state = ctx.lighting.lights[index]
    if pname in _ATTENUATION:
        return (state.attenuation[_ATTENUATION[pname]],)
    return {
        E.GL_AMBIENT: state.ambient,
        E.GL_DIFFUSE: state.diffuse,
        E.GL_SPECULAR: state.specular,
        E.GL_POSITION: state.position,
        E.GL_SPOT_DIRECTION: state.spot_direction,
        E.GL_SPOT_EXPONENT: (state.spot_exponent,),
        E.GL_SPOT_CUTOFF: (state.spot_cutoff,),
    }[pname]


def _float_query(values: tuple | None) -> np.ndarray | None:
    return None if values is None else np.array(values, np.float32)


def int_query(values: tuple | None, color: bool, rounded: bool = False) -> np.ndarray | None:
    """Mesa's glGet*iv: colors by FLOAT_TO_INT, the material's shininess and color indexes
    rounded (lroundf), everything else truncated toward zero."""
    if values is None:
        return None
    with np.errstate(over="ignore"):  # beyond float32: infinity, as Mesa's GLfloat state
        floats = np.array(values, np.float32).astype(np.float64)
    whole = round_half_away if rounded else _truncated
    converted = [scaled_to_int(v) if color else whole(v) for v in floats]
    return np.array(converted, np.int64).astype(np.int32)


def _pair(light: int, pname: int, _output: Any = None) -> tuple:
    """A query's arguments without its output array (which glemu.GL fills)."""
    return light, pname


def _light_count(pname: int) -> int:
    return _LIGHT_PARAMETERS.get(pname, (1,))[0]


def _material_count(pname: int) -> int:
    return _MATERIAL_PARAMETERS.get(pname, 1)


def _truncated(value: float) -> int:
    """C's (GLint) cast as x86 performs it: out of range (and NaN) gives INT_MIN."""
    return int(value) if -2147483648.0 <= value < 2147483648.0 else -2147483648


@gl_command(
    "glGetLightfv",
    "enum enum out",
    convert=_pair,
    compiled=False,
    output=lambda _, pname, *__: np.zeros(_light_count(pname), np.float32),
    dirties=Dirty.NONE,
)
def get_lightfv(ctx: Context, light: int, pname: int) -> np.ndarray | None:
    return _float_query(_light_value(ctx, light, pname))


@gl_command(
    "glGetLightiv",
    "enum enum out",
    convert=_pair,
    compiled=False,
    output=lambda _, pname, *__: np.zeros(_light_count(pname), np.int32),
    dirties=Dirty.NONE,
)
def get_lightiv(ctx: Context, light: int, pname: int) -> np.ndarray | None:
    color = _LIGHT_PARAMETERS.get(pname, (0, False))[1]
    return int_query(_light_value(ctx, light, pname), color)


# -- glMaterial --------------------------------------------------------------------------


def _material(name: str, vector: bool, integer: bool) -> Callable[..., None]:
    """glMaterial{f,i}[v]: allowed between glBegin and glEnd, where it changes the material
    from the next vertex on, so it goes into the vertex sink like glColor."""
    signature = Signature(
        name, f"enum enum {'int' if integer else 'float'}{'[]' if vector else ''}"
    )

    def material(*args: Any) -> None:
        ctx = current_context()
        c_args = signature(args)
        face, pname, params = c_args
        count = _MATERIAL_PARAMETERS.get(pname)
        error = None
        if face not in FACES or count is None or (not vector and count != 1):
            error = E.GL_INVALID_ENUM
        else:
            values = read_values(params, count) if vector else (params,)
            color = pname not in (E.GL_SHININESS, E.GL_COLOR_INDEXES)
            values = parameter_floats(values, integer, color)
            if pname == E.GL_SHININESS and not 0.0 <= values[0] <= 128.0:
                error = E.GL_INVALID_VALUE
        if error is not None:
            if error == E.GL_INVALID_VALUE:
                _end_list_primitives(ctx)  # the shininess is checked after Mesa's flush
            # Through an op, so that lists record it; then raised as PyOpenGL raises it.
            run_command(ctx, _MATERIAL_ERROR, (error,), compiled=False)
            raise_pending_error(ctx, material, signature, args, c_args)
            return
        if pname == E.GL_COLOR_INDEXES:
            _end_list_primitives(ctx)  # (other terms end them as ops of the list)
            if ctx.compiling is not None and not ctx.compile_and_execute:
                return  # GL_COMPILE: not executed (the list does not keep color indexes)
            for f in FACES[face]:
                lighting = ctx.lighting
                lighting.materials[f] = replace(lighting.materials[f], color_indexes=values)
            return
        change = material_change(face, pname, values)
        compiling = ctx.compiling
        if compiling is None:
            _set_material(ctx, change)
        elif compiling.primitive_open:
            # vbo_save keeps a list primitive's glMaterial with its vertices, unmasked:
            # playing the list sets the tracked terms too (measured).
            ctx.vertex_sink.add_event("material", change)  # type: ignore[union-attr]
        else:
            # Outside the list's primitives, an op of the list (Mesa's OPCODE_MATERIAL)
            # that runs glMaterial when the list does: the terms GL_COLOR_MATERIAL tracks
            # are masked out as it is then, not as it is while compiling.
            run_command(ctx, _MATERIAL, (change,))

    material.__name__ = material.__qualname__ = name
    material.signature = signature  # type: ignore[attr-defined]
    return material


def _set_material(ctx: Context, change: tuple) -> None:
    """glMaterial executed: without the terms GL_COLOR_MATERIAL tracks; between glBegin
    and glEnd also an event of the primitive (from its next vertex on), outside them
    waiting until a flush writes it again (api/flush.py)."""
    if ctx.enabled[E.GL_COLOR_MATERIAL]:
        change = _untracked(change, ctx.lighting)
        if change is None:
            return
    apply_material_change(ctx.lighting, change)
    if ctx.batch is not None:
        ctx.batch.add_event("material", change)
    else:
        ctx.waiting.materials.append(change)


_MATERIAL = Command("glMaterial", _set_material, allowed_in_begin=True, dirties=Dirty.NONE)


def _end_list_primitives(ctx: Context) -> None:
    """A glMaterial compiled outside the list's primitives: Mesa's save_Materialfv flushes
    vbo_save's store of them once the face and parameter are known good (measured)."""
    compiling = ctx.compiling
    if compiling is not None and not compiling.primitive_open:
        flush_list_vertices(ctx)
        run_compiled_primitives(ctx)


def _material_error(ctx: Context, error: int) -> None:
    # While compiling, recorded into the list (and set now by GL_COMPILE_AND_EXECUTE, even
    # inside the list's glBegin, as vbo_save's glMaterial does).
    compile_error(ctx, error)


_MATERIAL_ERROR = Command("glMaterial", _material_error, allowed_in_begin=True, dirties=Dirty.NONE)


MATERIAL_VARIANTS = {
    name: _material(name, vector, integer)
    for name, vector, integer in (
        ("glMaterialf", False, False),
        ("glMateriali", False, True),
        ("glMaterialfv", True, False),
        ("glMaterialiv", True, True),
    )
}


def _untracked(change: tuple, lighting: S.LightingState) -> tuple | None:
    """A material change without the terms of the faces GL_COLOR_MATERIAL tracks, which
    Mesa masks out of glMaterial (glMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE) while the front
    diffuse is tracked still sets the back one); None when nothing is left."""
    kept = list(change)
    for f in FACES[lighting.color_material_face]:
        for term in tracked_terms(lighting.color_material_mode):
            start = f * MATERIAL_WIDTH + MATERIAL_TERMS[term]
            for at in (start, 2 * MATERIAL_WIDTH + start):  # the values and their flags
                kept[at : at + 4] = (0.0,) * 4
    return tuple(kept) if any(kept[2 * MATERIAL_WIDTH :]) else None


def _material_value(ctx: Context, face: int, pname: int) -> tuple | None:
    if (
        face not in (E.GL_FRONT, E.GL_BACK)
        or pname not in _MATERIAL_PARAMETERS
        or (pname == E.GL_AMBIENT_AND_DIFFUSE)
    ):
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    flush_current(ctx)
    material = ctx.lighting.materials[0 if face == E.GL_FRONT else 1]
    return {
        E.GL_AMBIENT: material.ambient,
        E.GL_DIFFUSE: material.diffuse,
        E.GL_SPECULAR: material.specular,
        E.GL_EMISSION: material.emission,
        E.GL_SHININESS: (material.shininess,),
        E.GL_COLOR_INDEXES: material.color_indexes,
    }[pname]


@gl_command(
    "glGetMaterialfv",
    "enum enum out",
    convert=_pair,
    compiled=False,
    output=lambda _, pname, *__: np.zeros(_material_count(pname), np.float32),
    dirties=Dirty.NONE,
)
def get_materialfv(ctx: Context, face: int, pname: int) -> np.ndarray | None:
    return _float_query(_material_value(ctx, face, pname))


@gl_command(
    "glGetMaterialiv",
    "enum enum out",
    convert=_pair,
    compiled=False,
    output=lambda _, pname, *__: np.zeros(_material_count(pname), np.int32),
    dirties=Dirty.NONE,
)
def get_materialiv(ctx: Context, face: int, pname: int) -> np.ndarray | None:
    color = pname not in (E.GL_SHININESS, E.GL_COLOR_INDEXES)
    return int_query(_material_value(ctx, face, pname), color, rounded=not color)


# -- glLightModel and glColorMaterial ---------------------------------------------------


def _light_model_convert(vector: bool, integer: bool):
    def convert(pname: int, params: Any) -> tuple:
        if pname == E.GL_LIGHT_MODEL_AMBIENT:  # glLightModelf too, as (param, 0, 0, 0)
            values = read_values(params, 4) if vector else (params, 0, 0, 0)
            return pname, parameter_floats(values, integer, True)
        value = read_values(params, 1)[0] if vector else params
        return pname, (float(value),)

    return convert


def _light_model(ctx: Context, pname: int, values: tuple) -> None:
    lighting = ctx.lighting
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        lighting.model_ambient = values
    elif pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        lighting.local_viewer = values[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_TWO_SIDE:
        lighting.two_side = values[0] != 0.0
    elif pname == E.GL_LIGHT_MODEL_COLOR_CONTROL:
        if values[0] not in (E.GL_SINGLE_COLOR, E.GL_SEPARATE_SPECULAR_COLOR):
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        lighting.color_control = int(values[0])
    else:
        ctx.set_error(E.GL_INVALID_ENUM)


glLightModelf = gl_command(
    "glLightModelf",
    "enum float",
    convert=_light_model_convert(False, False),
    dirties=Dirty.LIGHTING,
)(_light_model)
glLightModeli = gl_command(
    "glLightModeli", "enum int", convert=_light_model_convert(False, True), dirties=Dirty.LIGHTING
)(_light_model)
glLightModelfv = gl_command(
    "glLightModelfv",
    "enum float[]",
    convert=_light_model_convert(True, False),
    dirties=Dirty.LIGHTING,
)(_light_model)
glLightModeliv = gl_command(
    "glLightModeliv", "enum int[]", convert=_light_model_convert(True, True), dirties=Dirty.LIGHTING
)(_light_model)


@gl_command("glColorMaterial", "enum enum", dirties=Dirty.LIGHTING)
def color_material(ctx: Context, face: int, mode: int) -> None:
    if face not in FACES or mode not in _COLOR_MATERIAL_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    lighting = ctx.lighting
    if (face, mode) == (lighting.color_material_face, lighting.color_material_mode):
        return
    lighting.color_material_face = face
    lighting.color_material_mode = mode
    if ctx.enabled[E.GL_COLOR_MATERIAL]:
        # Mesa flushes under the new tracking, then copies the color into it.
        flush_current(ctx)
        copy_color_to_material(ctx, ctx.waiting.flushed_color)

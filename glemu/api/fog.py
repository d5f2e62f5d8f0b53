"""Fog's state: glFog{f,i}[v] (GL 2.1 section 3.11), as Mesa's ``fog.c`` takes it.

The scalar forms pass (param, 0, 0, 0) on to the vector ones, as Mesa does (so
glFogf(GL_FOG_COLOR, r) sets the color (r, 0, 0, 0)); glFogiv maps an integer color onto
[-1, 1] (INT_TO_FLOAT) and takes the other integers as they are. A negative density is
GL_INVALID_VALUE; the color is kept clamped to [0, 1].
"""

from __future__ import annotations

from typing import Any

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from .command import gl_command
from .convert import clamped01_each, parameter_floats, read_values

FOG_MODES = (E.GL_LINEAR, E.GL_EXP, E.GL_EXP2)
FOG_COORD_SOURCES = (E.GL_FOG_COORD, E.GL_FRAGMENT_DEPTH)
_FLOAT_PARAMETERS = {
    E.GL_FOG_DENSITY: "density",
    E.GL_FOG_START: "start",
    E.GL_FOG_END: "end",
    E.GL_FOG_INDEX: "index",
}


def _fog_convert(vector: bool, integer: bool):
    def convert(pname: int, params: Any) -> tuple:
        color = pname == E.GL_FOG_COLOR
        if vector:
            values = read_values(params, 4 if color else 1)
        else:
            values = (params, 0, 0, 0) if color else (params,)
        return pname, parameter_floats(tuple(values), integer, color)

    return convert


def _fog(ctx: Context, pname: int, values: tuple) -> None:
    fog = ctx.fog
    if pname == E.GL_FOG_MODE or pname == E.GL_FOG_COORD_SRC:
        value = int(values[0])
        if value not in (FOG_MODES if pname == E.GL_FOG_MODE else FOG_COORD_SOURCES):
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        if pname == E.GL_FOG_MODE:
            fog.mode = value
        else:
            fog.coord_src = value
    elif pname == E.GL_FOG_COLOR:
        fog.color = clamped01_each(*values)
    elif pname in _FLOAT_PARAMETERS:
        if pname == E.GL_FOG_DENSITY and values[0] < 0.0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        setattr(fog, _FLOAT_PARAMETERS[pname], values[0])
    else:
        ctx.set_error(E.GL_INVALID_ENUM)


glFogf = gl_command("glFogf", "enum float", convert=_fog_convert(False, False), dirties=Dirty.FOG)(
    _fog
)
glFogi = gl_command("glFogi", "enum int", convert=_fog_convert(False, True), dirties=Dirty.FOG)(
    _fog
)
glFogfv = gl_command(
    "glFogfv", "enum float[]", convert=_fog_convert(True, False), dirties=Dirty.FOG
)(_fog)
glFogiv = gl_command("glFogiv", "enum int[]", convert=_fog_convert(True, True), dirties=Dirty.FOG)(
    _fog
)

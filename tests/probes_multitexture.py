"""Probes of multitexture state, run on glemu and on Mesa
(tests/test_multitexture_against_mesa.py): the active and client active units, each unit's
bindings, enables, environment, texgen, texture matrix and coordinates, the units past the
fixed-function ones, glPushAttrib of the units, and glMultiTexCoord in display lists. Each
takes the GL namespace and returns its observations."""

from __future__ import annotations

import numpy as np
from probes_state import _attempt, _each_attempt, _get_all


def _unit_query(gl, unit, pnames):
    """``pnames`` (names of GL enums) read on ``unit`` through the four glGet forms, the
    active unit set back afterwards."""
    active = gl.glGetIntegerv(gl.GL_ACTIVE_TEXTURE)
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    values = [(name, _get_all(gl, getattr(gl, name))) for name in pnames]
    gl.glActiveTexture(active)
    return values


def unit_selection(gl):
    """glActiveTexture and glClientActiveTexture over the units Mesa has and past them,
    inside glBegin/glEnd, and the limits."""
    calls = [(gl.glActiveTexture, gl.GL_TEXTURE0 + k) for k in (1, 7, 8, 31, 32, 191, 192, 400)]
    calls += [(gl.glActiveTexture, 0x1234), (gl.glActiveTexture, gl.GL_TEXTURE0)]
    calls += [(gl.glClientActiveTexture, gl.GL_TEXTURE0 + k) for k in (3, 7, 8, 31)]
    calls += [(gl.glClientActiveTexture, 0), (gl.glClientActiveTexture, gl.GL_TEXTURE0)]

    def state():
        return [
            _attempt(gl, gl.glGetIntegerv, gl.GL_ACTIVE_TEXTURE),
            _attempt(gl, gl.glGetIntegerv, gl.GL_CLIENT_ACTIVE_TEXTURE),
        ]

    observed = _each_attempt(gl, calls, state)
    gl.glBegin(gl.GL_POINTS)
    inside = _attempt(gl, gl.glActiveTexture, gl.GL_TEXTURE2)
    observed.append(("in begin", inside, _attempt(gl, gl.glEnd), state()))
    observed.append(_get_all(gl, gl.GL_MAX_TEXTURE_UNITS))
    return observed


_UNIT_PNAMES = [
    "GL_TEXTURE_BINDING_1D",
    "GL_TEXTURE_BINDING_2D",
    "GL_TEXTURE_1D",
    "GL_TEXTURE_2D",
    "GL_TEXTURE_GEN_S",
    "GL_TEXTURE_GEN_Q",
    "GL_CURRENT_TEXTURE_COORDS",
    "GL_CURRENT_RASTER_TEXTURE_COORDS",
    "GL_TEXTURE_MATRIX",
    "GL_TRANSPOSE_TEXTURE_MATRIX",
    "GL_TEXTURE_STACK_DEPTH",
    "GL_TEXTURE_COORD_ARRAY",
    "GL_TEXTURE_COORD_ARRAY_SIZE",
    "GL_TEXTURE_COORD_ARRAY_STRIDE",
]


def unit_state(gl):
    """Each unit's own state set on it and read on every unit: bindings, enables,
    environment, texgen, texture matrix and stack, coordinates (every glMultiTexCoord
    form), raster position coordinates, coordinate arrays."""
    forms = [
        (gl.glMultiTexCoord1f, 0.5),
        (gl.glMultiTexCoord2d, 0.25, 0.75),
        (gl.glMultiTexCoord3i, 2, 3, 4),
        (gl.glMultiTexCoord4s, 5, 6, 7, 8),
        (gl.glMultiTexCoord2fv, (0.125, 0.5)),
        (gl.glMultiTexCoord4dv, np.array([1.5, 2.5, 3.5, 4.5])),
        (gl.glMultiTexCoord3iv, [9, 10, 11]),
        (gl.glMultiTexCoord1sv, [12]),
    ]
    pointer = np.zeros((4, 3), np.float32)
    for unit in range(8):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_2D if unit % 2 else gl.GL_TEXTURE_1D, 10 + unit)
        (gl.glEnable if unit % 3 else gl.glDisable)(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, [gl.GL_ADD, gl.GL_DECAL][unit % 2])
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (unit / 8, 0.5, 0.25, 1))
        gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (unit, 1, 0, 0))
        if unit in (2, 5):
            gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glScalef(unit + 1, 1, 1)
        for _ in range(unit % 3):
            gl.glPushMatrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        function, *args = forms[unit]
        function(gl.GL_TEXTURE0 + unit, *args)
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
        if unit % 2:
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2 + unit % 3, gl.GL_FLOAT, 4 * unit, pointer)
    gl.glRasterPos3f(0.25, 0.5, 0.125)
    observed = [(unit, _unit_query(gl, unit, _UNIT_PNAMES)) for unit in range(8)]
    for unit in (0, 3, 6):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        observed.append(
            (
                _attempt(gl, gl.glGetTexEnviv, gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE),
                _attempt(gl, gl.glGetTexEnvfv, gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR),
                _attempt(gl, gl.glGetTexGenfv, gl.GL_S, gl.GL_OBJECT_PLANE),
            )
        )
    # glTexCoord is unit 0's, whichever unit is active
    gl.glActiveTexture(gl.GL_TEXTURE3)
    gl.glTexCoord2f(0.875, 0.625)
    observed.append(_unit_query(gl, 0, ["GL_CURRENT_TEXTURE_COORDS"]))
    observed.append(_unit_query(gl, 3, ["GL_CURRENT_TEXTURE_COORDS"]))
    return observed


def units_past_coordinates(gl):
    """Units 8 and past: bindings work; texgen, the texture matrix's and the coordinates'
    queries are GL_INVALID_OPERATION; enables are ignored; glMultiTexCoord's unit is its
    target's low 3 bits."""
    observed = []
    for unit in (8, 20, 100):  # (past 31 Mesa's texture matrix commands write out of bounds)
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        calls = [
            (gl.glBindTexture, gl.GL_TEXTURE_2D, 7),
            (gl.glGetIntegerv, gl.GL_TEXTURE_BINDING_2D),
            (gl.glEnable, gl.GL_TEXTURE_2D),
            (gl.glIsEnabled, gl.GL_TEXTURE_2D),
            (gl.glEnable, gl.GL_TEXTURE_GEN_S),
            (gl.glIsEnabled, gl.GL_TEXTURE_GEN_T),
            (gl.glTexGeni, gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR),
            (gl.glGetTexGeniv, gl.GL_S, gl.GL_TEXTURE_GEN_MODE),
            (gl.glTexEnvi, gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD),
            (gl.glGetIntegerv, gl.GL_TEXTURE_STACK_DEPTH),
            (gl.glGetFloatv, gl.GL_TEXTURE_MATRIX),
            (gl.glGetFloatv, gl.GL_CURRENT_TEXTURE_COORDS),
            (gl.glGetFloatv, gl.GL_CURRENT_RASTER_TEXTURE_COORDS),
            (gl.glGetBooleanv, gl.GL_TEXTURE_GEN_S),
        ]
        if unit < 32:
            calls += [
                (gl.glMatrixMode, gl.GL_TEXTURE),
                (gl.glLoadIdentity,),
                (gl.glMatrixMode, gl.GL_MODELVIEW),
            ]
        observed.append(_each_attempt(gl, calls, lambda: None))
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glMultiTexCoord2f(gl.GL_TEXTURE9, 0.5, 0.25)
    gl.glMultiTexCoord2f(0x1234, 0.75, 0.125)
    gl.glMultiTexCoord1f(gl.GL_TEXTURE0 + 100, 0.375)
    observed.append(("error", gl.glGetError()))
    observed.append([_unit_query(gl, unit, ["GL_CURRENT_TEXTURE_COORDS"]) for unit in range(8)])
    return observed


def attrib_units(gl):
    """GL_TEXTURE_BIT saves every unit and the active one; GL_ENABLE_BIT every unit's
    enables, not the active unit; GL_CLIENT_VERTEX_ARRAY_BIT each unit's coordinate
    array and the client active unit."""
    pnames = ["GL_TEXTURE_2D", "GL_TEXTURE_GEN_T", "GL_TEXTURE_BINDING_2D", "GL_ACTIVE_TEXTURE"]

    def state():
        modes = []
        for unit in range(3):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            modes.append(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE))
        return modes

    for unit in range(3):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 20 + unit)
        gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    for unit in range(3):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glBindTexture(gl.GL_TEXTURE_2D, 30 + unit)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    observed = [_unit_query(gl, 2, pnames)]
    gl.glPopAttrib()
    observed.append([_unit_query(gl, unit, pnames) for unit in range(3)])
    observed.append(state())
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    for unit in range(3):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glEnable(gl.GL_TEXTURE_GEN_T)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_BLEND)
    gl.glActiveTexture(gl.GL_TEXTURE2)
    gl.glPopAttrib()
    observed.append([_unit_query(gl, unit, pnames) for unit in range(3)])
    observed.append(state())
    observed.append(_get_all(gl, gl.GL_ACTIVE_TEXTURE))
    pointer = np.zeros((4, 4), np.float32)
    gl.glClientActiveTexture(gl.GL_TEXTURE1)
    gl.glTexCoordPointer(3, gl.GL_FLOAT, 0, pointer)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glTexCoordPointer(4, gl.GL_FLOAT, 16, pointer)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glClientActiveTexture(gl.GL_TEXTURE2)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glPopClientAttrib()
    arrays = ["GL_TEXTURE_COORD_ARRAY", "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_CLIENT_ACTIVE_TEXTURE"]
    for unit in range(3):
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
        observed.append([(name, _get_all(gl, getattr(gl, name))) for name in arrays])
    return observed


def units_in_lists(gl):
    """glActiveTexture and glMultiTexCoord compiled into a list and run by it;
    glClientActiveTexture executed at once while compiling."""
    pnames = ["GL_ACTIVE_TEXTURE", "GL_CLIENT_ACTIVE_TEXTURE", "GL_CURRENT_TEXTURE_COORDS"]

    def state():
        return [_unit_query(gl, unit, pnames) for unit in (0, 2, 5)]

    calls = [
        (gl.glActiveTexture, gl.GL_TEXTURE2),
        (gl.glClientActiveTexture, gl.GL_TEXTURE5),
        (gl.glMultiTexCoord2f, gl.GL_TEXTURE2, 0.5, 0.25),
        (gl.glMultiTexCoord4f, gl.GL_TEXTURE5, 1, 2, 3, 4),
        (gl.glBindTexture, gl.GL_TEXTURE_2D, 9),
    ]
    first = gl.glGenLists(1)
    gl.glNewList(first, gl.GL_COMPILE)
    for function, *args in calls:
        function(*args)
    gl.glEndList()
    compiled = [state(), _unit_query(gl, 2, ["GL_TEXTURE_BINDING_2D"])]
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glClientActiveTexture(gl.GL_TEXTURE0)
    gl.glCallList(first)
    return [compiled, state(), _unit_query(gl, 2, ["GL_TEXTURE_BINDING_2D"])]


def crossbar_sources(gl):
    """GL_COMBINE sources naming units: the eight Mesa accepts, and past them."""
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    calls = [
        (gl.glTexEnvi, gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE0 + k)
        for k in (0, 3, 7, 8, 31)
    ]
    calls += [(gl.glTexEnvi, gl.GL_TEXTURE_ENV, gl.GL_SOURCE2_ALPHA, gl.GL_TEXTURE6)]

    def state():
        return [
            _attempt(gl, gl.glGetTexEnviv, gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB),
            _attempt(gl, gl.glGetTexEnviv, gl.GL_TEXTURE_ENV, gl.GL_SOURCE2_ALPHA),
        ]

    return _each_attempt(gl, calls, state)


def refused_coordinates(gl):
    """glMultiTexCoord calls PyOpenGL refuses (a wrong type in each position, too few
    arguments): the error's type and text, which number the target as argument 1, and the
    unit's coordinates unchanged."""
    calls = [
        (gl.glMultiTexCoord2f, (gl.GL_TEXTURE1, "x", 1.0)),
        (gl.glMultiTexCoord2i, (gl.GL_TEXTURE1, 1, "y")),
        (gl.glMultiTexCoord3d, ("unit", 1.0, 2.0, 3.0)),
        (gl.glMultiTexCoord1d, (gl.GL_TEXTURE1, None)),
        (gl.glMultiTexCoord2f, (gl.GL_TEXTURE1, 1.0)),
        (gl.glMultiTexCoord4s, ()),
        (gl.glMultiTexCoord2s, (gl.GL_TEXTURE1, 1, 2, 3)),  # (the extra one dropped)
    ]
    observed = []
    for command, args in calls:
        try:
            command(*args)
            observed.append("called")
        except Exception as error:  # noqa: BLE001 - what is raised is the observation
            observed.append(f"{type(error).__name__}: {error}")
    gl.glActiveTexture(gl.GL_TEXTURE1)
    observed.append(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS).tolist())
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return observed

"""Probes of the evaluators, run on glemu and on Mesa (``test_evaluators_against_mesa.py``):
each takes the GL namespace and returns what it observed: errors, the state through every
getter and glGetMap form, and the evaluated vertices through GL_FEEDBACK (their values'
float32 bits, so that the evaluators' arithmetic is compared exactly)."""

from __future__ import annotations

import numpy as np
from probes_state import _attempt, _get_all

EVAL_PNAMES = [
    "GL_MAP1_GRID_DOMAIN",
    "GL_MAP1_GRID_SEGMENTS",
    "GL_MAP2_GRID_DOMAIN",
    "GL_MAP2_GRID_SEGMENTS",
    "GL_MAX_EVAL_ORDER",
    "GL_AUTO_NORMAL",
    *(f"GL_MAP{n}_{t}" for n in "12" for t in (
        "COLOR_4", "INDEX", "NORMAL", "VERTEX_3", "VERTEX_4",
        "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4",
    )),
]  # fmt: skip
TARGETS = [name for name in EVAL_PNAMES if name.startswith("GL_MAP") and "GRID" not in name]
_GETTERS = (("glGetMapdv", np.float64), ("glGetMapfv", np.float32), ("glGetMapiv", np.int32))


def _get_map(gl, target, query):
    """Each glGetMap form into a sentinel-filled array (large enough for any map): what it
    wrote, the error."""
    out = []
    for name, dtype in _GETTERS:
        values = np.full(30 * 30 * 4, 77, dtype)
        status = _attempt(gl, getattr(gl, name), target, query, values)
        written = (
            values[: int(np.flatnonzero(values != 77)[-1]) + 1] if (values != 77).any() else []
        )
        out.append((status, [v.item() for v in written]))
    return out


def _maps(gl, targets=TARGETS):
    queries = ("GL_COEFF", "GL_ORDER", "GL_DOMAIN")
    return [(t, q, _get_map(gl, getattr(gl, t), getattr(gl, q))) for t in targets for q in queries]


def _state(gl):
    return [(name, _get_all(gl, getattr(gl, name))) for name in EVAL_PNAMES]


def initial_state(gl):
    """Every evaluator value as a context begins, through every getter and glGetMap."""
    return [_state(gl), _maps(gl)]


def _curve(order=4, k=3, stride=None):
    stride = stride or k
    return np.arange(order * stride, dtype=np.float32) * 0.375 - 2.0


def map_errors(gl):
    """glMap1, glMap2, glMapGrid, glEvalMesh and glGetMap with bad arguments, one at a time
    (the error Mesa sets in its order of checks, the maps left as they were), and inside
    glBegin/glEnd."""
    out = []
    map1 = gl.glMap1f.baseFunction
    map2 = gl.glMap2f.baseFunction
    vertex3, bad = gl.GL_MAP1_VERTEX_3, 0x1234
    points = _curve(32, 4)
    calls = [
        (map1, vertex3, 0.0, 1.0, 3, 4, points),
        (map1, vertex3, 1.0, 1.0, 3, 4, points),  # u1 == u2
        (map1, vertex3, 0.0, 1.0, 3, 0, points),  # order
        (map1, vertex3, 0.0, 1.0, 3, 31, points),
        (map1, vertex3, 0.0, 1.0, 3, 30, points),
        (map1, bad, 0.0, 1.0, 3, 4, points),  # target
        (map1, bad, 0.0, 1.0, 1, 0, points),  # the order first
        (map1, vertex3, 0.0, 1.0, 3, 4, None),  # NULL points (glMap2 would crash Mesa)
        (map1, bad, 0.0, 1.0, 3, 4, None),  # the points before the target
        (map1, vertex3, 0.0, 1.0, 2, 4, points),  # stride < 3
        (map1, gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 4, points),  # a 2D target
        (map1, gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 2, 4, points),  # the stride before it
        (map1, gl.GL_MAP1_INDEX, -1.0, 3.0, 1, 5, points),
        (map2, gl.GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 2.0, 2.0, 4, 2, points),  # v1 == v2
        (map2, gl.GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 0.0, 2.0, 4, 0, points),  # vorder
        (map2, gl.GL_MAP2_COLOR_4, 0.0, 1.0, 8, 31, 0.0, 2.0, 4, 2, points),  # uorder
        (map2, gl.GL_MAP2_COLOR_4, 0.0, 1.0, 3, 2, 0.0, 2.0, 4, 2, points),  # ustride
        (map2, gl.GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 0.0, 2.0, 3, 2, points),  # vstride
        (map2, gl.GL_MAP1_COLOR_4, 0.0, 1.0, 8, 2, 0.0, 2.0, 4, 2, points),  # a 1D target
        (map2, bad, 0.0, 1.0, 0, 2, 0.0, 2.0, 0, 2, points),
        (map2, gl.GL_MAP2_COLOR_4, 0.5, -1.0, 12, 3, 0.0, 2.0, 4, 2, points),
        (gl.glMapGrid1f, 0, 0.0, 1.0),
        (gl.glMapGrid1d, -3, 0.0, 1.0),
        (gl.glMapGrid1d, 7, 0.1, -0.3),
        (gl.glMapGrid2f, 0, 0.0, 1.0, 4, 0.0, 1.0),
        (gl.glMapGrid2f, 4, 0.0, 1.0, 0, 0.0, 1.0),
        (gl.glMapGrid2d, 3, 0.25, 0.5, 5, -1.0, 1e10),
        (gl.glEvalMesh1, gl.GL_FILL, 0, 2),
        (gl.glEvalMesh1, bad, 0, 2),
        (gl.glEvalMesh2, bad, 0, 2, 0, 2),
        (gl.glEvalMesh2, gl.GL_POINT, 0, 2, 0, 2),
        (gl.glGetMapfv, bad, gl.GL_COEFF, np.zeros(4, np.float32)),
        (gl.glGetMapfv, vertex3, bad, np.zeros(4, np.float32)),
        (gl.glGetMapiv, gl.GL_MAP2_INDEX, gl.GL_COLOR, np.zeros(4, np.int32)),
    ]
    for function, *args in calls:
        out.append((function.__name__, _attempt(gl, function, *args), int(gl.glGetError())))
        out.append(_maps(gl, ["GL_MAP1_VERTEX_3", "GL_MAP1_INDEX", "GL_MAP2_COLOR_4"]))
        out.append(_state(gl)[:4])
    gl.glBegin(gl.GL_POINTS)
    inside = [
        (map1, vertex3, 0.0, 1.0, 3, 2, points),
        (gl.glMapGrid1f, 2, 0.0, 1.0),
        (gl.glEvalMesh1, gl.GL_POINT, 0, 1),
        (gl.glEvalCoord1f, 0.5),
        (gl.glEvalPoint2, 1, 1),
        (gl.glGetMapfv, vertex3, gl.GL_ORDER, np.zeros(2, np.float32)),
    ]
    for function, *args in inside:
        out.append((function.__name__, _attempt(gl, function, *args)))
    out.append(_attempt(gl, gl.glEnd))  # PyOpenGL raises the error set inside
    out.append(int(gl.glGetError()))
    out.append(_maps(gl, ["GL_MAP1_VERTEX_3"]))
    return out


def map_values(gl):
    """Control points as glMap keeps them: strides, glMap1d's doubles made floats, 2D
    layouts, and each glGetMap form's conversion (glGetMapiv rounds halves away from zero,
    and wraps what the int does not hold)."""
    out = []
    numbers = [2.5, -2.5, 0.49999997, 1e10, -3.5, 7.25, 1e-40, -0.0, 3e9, 2.0**31, -1.5, 0.5]
    gl.glMap1d.baseFunction(gl.GL_MAP1_COLOR_4, -2.5, 3.5, 5, 2, np.array(numbers, np.float64))
    gl.glMap1f.baseFunction(
        gl.GL_MAP1_TEXTURE_COORD_2, 1.5, -0.5, 3, 4, np.array(numbers, np.float32)
    )
    gl.glMap1d(gl.GL_MAP1_NORMAL, 0.1, 0.7, [[0.1, 0.2, 0.3], [1 / 3, 2 / 3, 1.0]])
    gl.glMap2f(
        gl.GL_MAP2_VERTEX_4,
        0.5,
        2.5,
        -1.5,
        1.5,
        np.arange(24, dtype=np.float32).reshape(3, 2, 4) / 7,
    )
    gl.glMap2d.baseFunction(
        gl.GL_MAP2_TEXTURE_COORD_1, 0, 1, 2, 3, -1, 1, 6, 2, np.array(numbers, np.float64)
    )
    out.append(_maps(gl))
    gl.glMapGrid1d(3, 1 / 3, 2.5)
    gl.glMapGrid2f(7, -0.5, 0.5, 9, 2.5, -2.5)
    out.append(_state(gl))
    out.append(int(gl.glGetError()))
    return out


def attributes_and_lists(gl):
    """GL_EVAL_BIT and GL_ENABLE_BIT push the grids and the enables, not the maps; glMap
    compiled into a list keeps the points given (the array changed after), is called with
    the map's own stride (no stride error), and finds no points for a glMap1 of a bad
    target (GL_INVALID_VALUE; glMap2's is GL_INVALID_ENUM)."""
    out = []
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, _curve().reshape(4, 3))
    gl.glMapGrid1f(5, 0, 2)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glPushAttrib(gl.GL_EVAL_BIT)
    gl.glMapGrid1f(9, -1, 1)
    gl.glMapGrid2f(2, 0, 1, 3, 0, 1)
    gl.glDisable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 5, 6, _curve(2).reshape(2, 3))
    out.append(_state(gl))
    gl.glPopAttrib()
    out.append([_state(gl), _maps(gl, ["GL_MAP1_VERTEX_3"])])
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_3)
    gl.glPopAttrib()
    out.append(_state(gl))
    points = _curve(3, 4).reshape(3, 4)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0, 1, points)
    gl.glMap1f.baseFunction(gl.GL_MAP1_VERTEX_4, 0, 1, 2, 2, _curve(4, 4))  # stride 2 < 4
    gl.glMap1f.baseFunction(0x1234, 0, 1, 4, 2, _curve(4, 4))
    gl.glMap2f.baseFunction(0x1234, 0, 1, 4, 2, 0, 1, 4, 2, _curve(4, 4))
    gl.glMap2f.baseFunction(gl.GL_MAP2_NORMAL, 0, 1, 1, 2, 0, 1, 1, 2, _curve(4, 4))
    gl.glMapGrid2f(4, 0.5, 1.5, 6, -0.5, 0.5)
    gl.glMapGrid1f(0, 0, 1)
    gl.glEndList()
    points[:] = 9
    out.append([_errors(gl), _maps(gl, ["GL_MAP1_COLOR_4"])])
    out.append(_attempt(gl, gl.glCallList, 1))
    out.append(_errors(gl))
    out.append(
        [_state(gl)[:4], _maps(gl, ["GL_MAP1_COLOR_4", "GL_MAP1_VERTEX_4", "GL_MAP2_NORMAL"])]
    )
    gl.glNewList(2, gl.GL_COMPILE_AND_EXECUTE)
    out.append(_attempt(gl, gl.glMap1f.baseFunction, gl.GL_MAP1_VERTEX_4, 0, 1, 3, 2, _curve(4, 4)))
    gl.glEndList()
    out.append(int(gl.glGetError()))
    out.append(_attempt(gl, gl.glCallList, 2))
    out.append([_errors(gl), _maps(gl, ["GL_MAP1_VERTEX_4"])])
    return out


def _errors(gl):
    """The errors set, in order (Mesa keeps only the first until glGetError)."""
    errors = []
    while (error := int(gl.glGetError())) != 0 and len(errors) < 8:
        errors.append(error)
    return errors


def _bits(values):
    return [int(v) for v in np.asarray(values, np.float32).view(np.uint32)]


def _feedback(gl, draw, size=4000):
    """What GL_FEEDBACK (GL_4D_COLOR_TEXTURE) records for ``draw``, as PyOpenGL parses it:
    each token with its vertices' positions and texture coordinates as float32 bits (the
    evaluators' arithmetic, exactly) and colors as numbers (lit ones round as the lighting
    does); then the errors."""
    gl.glFeedbackBuffer(size, gl.GL_4D_COLOR_TEXTURE)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    out = []
    for record in gl.glRenderMode(gl.GL_RENDER):
        row = [int(record[0])]
        for item in record[1:]:
            if hasattr(item, "vertex"):
                row.append(
                    [_bits(item.vertex), [float(c) for c in item.color], _bits(item.texture)]
                )
            else:
                row.append(float(item))
        out.append(row)
    return [out, _errors(gl)]


def _patch(uorder, vorder, k, seed):
    rng = np.random.default_rng(seed)
    return (rng.random((uorder, vorder, k)) * 1.6 - 0.8).astype(np.float32)


def _current(gl):
    return [
        _bits(gl.glGetFloatv(getattr(gl, name)))
        for name in ("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS")
    ]


def evaluated_curves(gl):
    """1D maps evaluated: glEvalCoord1 of every form inside and outside glBegin/glEnd,
    glEvalPoint1, glEvalMesh1 over grids (the initial grid's step is 0 in Mesa), color and
    texture coordinate maps with their precedence, rational vertices; the current values
    given back after an evaluation (where Mesa's vertex holds them: see
    conformance/MESA_DEVIATIONS.md, evaluated-attribute-changes-current)."""
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    gl.glNormal3f(0, 0, 1)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.25, 1.75, _patch(4, 1, 3, 1)[:, 0])
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, -1, 1, np.abs(_patch(5, 1, 4, 2)[:, 0]) + 0.25)
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0, 1, np.abs(_patch(3, 1, 4, 3)[:, 0]))
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_1, 0, 2, _patch(2, 1, 1, 4)[:, 0])
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_3, 0, 2, _patch(6, 1, 3, 5)[:, 0])

    def draw():
        gl.glEnable(gl.GL_MAP1_VERTEX_3)
        gl.glEvalMesh1(gl.GL_POINT, 0, 3)  # the initial grid: every point at u = 0
        gl.glBegin(gl.GL_LINE_STRIP)
        for u in (0.25, 0.5, 1.0 / 3.0, 1.75, 2.5, -0.5):
            gl.glEvalCoord1f(u)
        gl.glEvalCoord1d(0.7)
        gl.glEvalCoord1fv([0.9])
        gl.glEvalCoord1dv((1.1,))
        gl.glVertex3f(0.1, 0.1, 0.1)  # with the current values
        gl.glEnd()
        gl.glEvalCoord1f(0.5)  # outside: nothing
        gl.glEnable(gl.GL_MAP1_COLOR_4)
        gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_1)
        gl.glMapGrid1f(7, 0.1, 1.9)
        gl.glEvalMesh1(gl.GL_LINE, 0, 7)
        gl.glEvalMesh1(gl.GL_POINT, 5, 2)  # nothing
        gl.glEnable(gl.GL_MAP1_TEXTURE_COORD_3)
        gl.glEnable(gl.GL_MAP1_VERTEX_4)
        gl.glEvalMesh1(gl.GL_LINE, -2, 9)
        gl.glBegin(gl.GL_POINTS)
        for i in (0, 3, 7, 11):
            gl.glEvalPoint1(i)
        gl.glEnd()
        # Given in the primitive, the attributes are in Mesa's vertex: after the
        # evaluation they are given back (a state command then flushes them).
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(0.3, 0.2, 0.1, 0.9)
        gl.glTexCoord3f(0.5, 0.6, 0.7)  # (of the map's size: Mesa shrinks a larger one)
        gl.glEvalCoord1f(0.5)
        gl.glVertex2f(0, 0)
        gl.glEnd()
        gl.glFogf(gl.GL_FOG_DENSITY, 0.5)

    return [_feedback(gl, draw), _current(gl)]


def evaluated_patches(gl):
    """2D maps evaluated: glEvalMesh2 GL_FILL, GL_LINE and GL_POINT over grids and parts of
    them, glEvalCoord2 and glEvalPoint2, orders from 2 to 7 in either direction (Horner's
    larger direction last), color, normal (lit) and texture coordinate maps, GL_AUTO_NORMAL
    over polynomial and rational patches (de Casteljau's branches for each order pair)."""
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
    gl.glNormal3f(0, 0, 1)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    out = []

    def mesh(uorder, vorder, k, seed, modes=("GL_FILL",)):
        target = gl.GL_MAP2_VERTEX_4 if k == 4 else gl.GL_MAP2_VERTEX_3
        points = _patch(uorder, vorder, k, seed)
        if k == 4:
            points[..., 3] = np.abs(points[..., 3]) + 0.5
        gl.glMap2f(target, 0, 1, -1, 1, points)
        gl.glEnable(target)
        for mode in modes:
            gl.glEvalMesh2(getattr(gl, mode), 0, 3, 0, 2)
        gl.glDisable(target)

    def draw():
        gl.glMapGrid2f(3, 0, 1, 2, -1, 1)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        for uorder, vorder in ((2, 2), (2, 5), (5, 2), (3, 3), (4, 4), (3, 6), (7, 4), (2, 3)):
            mesh(uorder, vorder, 3, 10 * uorder + vorder)
            mesh(uorder, vorder, 4, 100 + 10 * uorder + vorder)
        gl.glDisable(gl.GL_AUTO_NORMAL)
        gl.glMap2f(gl.GL_MAP2_NORMAL, 0, 1, -1, 1, _patch(3, 2, 3, 7))
        gl.glMap2f(gl.GL_MAP2_COLOR_4, -1, 2, 0, 1, np.abs(_patch(2, 4, 4, 8)))
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, _patch(3, 3, 2, 9))
        gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_4, 0, 1, 0, 1, _patch(2, 2, 4, 11))
        for cap in ("GL_MAP2_NORMAL", "GL_MAP2_COLOR_4", "GL_MAP2_TEXTURE_COORD_2"):
            gl.glEnable(getattr(gl, cap))
        for uorder, vorder in ((4, 3), (1, 4), (3, 1)):
            mesh(uorder, vorder, 3, 200 + uorder, ("GL_FILL", "GL_LINE", "GL_POINT"))
        gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_4)
        gl.glMapGrid2d(5, 1.2, -0.2, 3, 0.0, 2.0)
        mesh(3, 4, 4, 300, ("GL_FILL", "GL_LINE"))
        gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0, 1, -1, 1, _patch(3, 3, 3, 12))
        gl.glEnable(gl.GL_MAP2_VERTEX_3)
        gl.glEvalMesh2(gl.GL_FILL, 4, 1, 0, 3)  # no column: empty strips
        gl.glEvalMesh2(gl.GL_LINE, 1, 2, 2, 3)
        gl.glEnable(gl.GL_AUTO_NORMAL)  # and GL_MAP2_NORMAL: the auto normal wins
        gl.glBegin(gl.GL_TRIANGLES)
        for u, v in ((0.1, -0.9), (0.9, 0.2), (0.4, 0.95), (1.5, 1.5), (-0.5, 0.0)):
            gl.glEvalCoord2f(u, v)
        gl.glEvalCoord2d(0.3, 0.3)
        gl.glEvalCoord2fv([0.6, -0.2])
        gl.glEvalCoord2dv((0.2, 0.7))
        for i, j in ((0, 0), (5, 3), (2, 1), (7, -1)):
            gl.glEvalPoint2(i, j)
        gl.glEnd()

    out.append(_feedback(gl, draw, 20000))
    return out


def evaluators_in_lists(gl):
    """Evaluation run from display lists: glEvalCoord and glEvalPoint compiled in and out of
    a compiled glBegin/glEnd, glEvalMesh compiled (run when the list is); glEvalMesh in a
    compiled glBegin/glEnd is an error. (Not under GL_COMPILE_AND_EXECUTE, where Mesa
    compiles the evaluated vertices too: conformance/MESA_DEVIATIONS.md,
    evaluation-compiled-and-executed.)"""
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, _patch(4, 1, 3, 20)[:, 0])
    gl.glMap1f(gl.GL_MAP1_COLOR_4, 0, 1, np.abs(_patch(3, 1, 4, 21)[:, 0]))
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_MAP1_COLOR_4)
    gl.glMapGrid1f(4, 0, 1)
    out = []

    def draw():
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_LINE_STRIP)
        gl.glVertex2f(0.5, 0.5)
        gl.glEvalCoord1f(0.2)
        gl.glEvalPoint1(3)
        gl.glEvalMesh1(gl.GL_LINE, 0, 2)  # an error recorded into the list
        gl.glEnd()
        gl.glEvalMesh1(gl.GL_LINE, 1, 3)
        gl.glEndList()
        gl.glNewList(2, gl.GL_COMPILE)
        gl.glEvalCoord1f(0.6)
        gl.glEvalPoint1(1)
        gl.glEndList()
        _attempt(gl, gl.glCallList, 1)  # (PyOpenGL raises the recorded error)
        gl.glBegin(gl.GL_POINTS)
        gl.glCallList(2)
        gl.glEnd()

    out.append(_feedback(gl, draw))
    return out


def attributes_before_a_compiled_evaluation(gl):
    """Attributes given before and after an evaluation in a compiled glBegin/glEnd: the
    evaluated vertex takes those before it (no attribute map), the vertex after it those
    after; the current values after the list."""
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0, 1, _patch(3, 1, 3, 30)[:, 0])
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)

    def draw():
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(1, 0, 0)
        gl.glEvalCoord1f(0.5)
        gl.glColor3f(0, 1, 0)
        gl.glVertex2f(0.25, 0.25)
        gl.glColor3f(0, 0, 1)
        gl.glEvalPoint1(0)
        gl.glColor3f(1, 1, 0)
        gl.glEnd()
        gl.glEndList()
        gl.glCallList(1)

    return [_feedback(gl, draw), _current(gl)]

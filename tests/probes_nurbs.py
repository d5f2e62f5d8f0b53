"""Probes of GLU's NURBS curves, run on glemu.GLU and on libGLU 9.0 through PyOpenGL 4.0
(tests/test_glu_nurbs.py). ``draw`` renders each case's curves under GL_FEEDBACK (GL_3D)
and returns the feedback (every line segment libGLU's glEvalMesh1 calls made, so the grid
counts and the Bezier control points after knot insertion must agree), the GLU errors the
error callback got and glGetError's; ``tessellate`` gives the callbacks of
GLU_NURBS_TESSELLATOR mode; ``properties`` the property getters, setters and errors."""

from __future__ import annotations

import math

import numpy as np

R = math.sqrt(0.5)
# name: (knots, control points, map type name)
CURVES = {
    "bezier": ([0, 0, 0, 0, 1, 1, 1, 1], [(-5, -5, 0), (-2, 6, 0), (2, -6, 0), (5, 5, 0)], "3"),
    "uniform": (
        list(range(10)),
        [(-6, -4, 0), (-4, 5, 0), (-1, -5, 0), (1, 5, 0), (4, -5, 0), (6, 4, 0)],
        "3",
    ),
    "multiple": (
        [0, 0, 0, 0, 1, 2, 2, 3, 4.5, 4.5, 4.5, 4.5],
        [
            (-6, 0, 0),
            (-5, 5, 0),
            (-2, 6, 1),
            (0, -6, 0),
            (2, 1, 0),
            (3, 6, 0),
            (5, -4, 0),
            (6, 3, 0),
        ],  # fmt: skip
        "3",
    ),
    "quadratic": (
        [0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1],
        [(-6, -6, 0), (-6, 6, 0), (-2, 6, 0), (0, -6, 0), (4, -6, 0), (6, 6, 0)],
        "3",
    ),
    "linear": ([0, 0, 1, 2, 3, 3], [(-6, -6, 0), (-2, 6, 0), (2, -6, 0), (6, 6, 0)], "3"),
    "order8": (
        [0] * 8 + [1] * 8,
        [(-6 + 12 * i / 7, 6 * math.sin(i * 1.3), 0) for i in range(8)],
        "3",
    ),
    "circle": (  # a rational circle of four quarter arcs
        [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
        [
            (6, 0, 0, 1),
            (6 * R, 6 * R, 0, R),
            (0, 6, 0, 1),
            (-6 * R, 6 * R, 0, R),
            (-6, 0, 0, 1),
            (-6 * R, -6 * R, 0, R),
            (0, -6, 0, 1),
            (6 * R, -6 * R, 0, R),
            (6, 0, 0, 1),
        ],  # fmt: skip
        "4",
    ),
    "wide": (  # a stride of 5 for 3 coordinates
        [0, 0, 0, 1, 2, 2, 2],
        [(-6, -6, 0, 9, 9), (-3, 6, 0, 9, 9), (3, -6, 0, 9, 9), (6, 6, 0, 9, 9)],
        "3",
    ),
    "tiny": (
        [0, 0, 0, 0, 1e-3, 1e-3, 1e-3, 1e-3],
        [(-6, 0, 0), (-2, 9, 0), (2, -9, 0), (6, 0, 0)],
        "3",
    ),
}


def _glu(gl):
    if gl.__name__.startswith("glemu"):
        import glemu.GLU as glu
    else:
        from OpenGL import GLU as glu
    return glu


def _map_type(gl, glu, name: str) -> int:
    if name in ("3", "4"):
        return getattr(gl, "GL_MAP1_VERTEX_" + name)
    return getattr(gl, name, None) or getattr(glu, name)


def _view(gl, view: str) -> None:
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if view == "perspective":
        gl.glFrustum(-1, 1, -1, 1, 1.5, 40)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(0, 0, -12)
        gl.glRotatef(55, 1, 0.3, 0)
        return
    if view == "corner":
        gl.glOrtho(0, 8, 0, 8, -10, 10)
    else:
        scale = {"ortho": 7.0, "zoomed": 2.0, "far": 40.0}[view]
        gl.glOrtho(-scale, scale, -scale, scale, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _property(glu, name: str, value):
    value = getattr(glu, value) if isinstance(value, str) else value
    return getattr(glu, name), value


def draw(gl, case: dict) -> list:
    """The case's curves under feedback: [errors, glGetError, feedback values]."""
    glu = _glu(gl)
    _view(gl, case.get("view", "ortho"))
    errors: list = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_ERROR, lambda code: errors.append(int(code)))
    for name, value in case.get("properties", ()):
        glu.gluNurbsProperty(nurb, *_property(glu, name, value))
    if "matrices" in case:
        model, projection, viewport = case["matrices"]
        glu.gluLoadSamplingMatrices(nurb, model, projection, viewport)
    buffer = gl.glFeedbackBuffer(200000, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    for step in case["steps"]:
        if step == "begin":
            glu.gluBeginCurve(nurb)
        elif step == "end":
            glu.gluEndCurve(nurb)
        else:
            knots, control, kind = CURVES[step[0]] if isinstance(step, tuple) else CURVES[step]
            kind = step[1] if isinstance(step, tuple) else kind
            glu.gluNurbsCurve(nurb, knots, control, _map_type(gl, glu, kind))
    gl_errors = []  # (read first: PyOpenGL's next GL call would raise them)
    while (error := gl.glGetError()) != gl.GL_NO_ERROR:
        gl_errors.append(int(error))
    gl.glRenderMode(gl.GL_RENDER)
    values = np.asarray(buffer, np.float32)
    values = values[: np.flatnonzero(values).max() + 1] if values.any() else values[:0]
    state = [bool(gl.glIsEnabled(gl.GL_MAP1_VERTEX_3)), bool(gl.glIsEnabled(gl.GL_MAP1_VERTEX_4))]
    glu.gluDeleteNurbsRenderer(nurb)
    return [errors, gl_errors, state, values.tolist()]


def _methods():
    yield []
    for tolerance in (0.5, 5.0, 25.0, 200.0):
        yield [("GLU_SAMPLING_TOLERANCE", tolerance)]
    yield [("GLU_SAMPLING_TOLERANCE", 0.5), ("GLU_U_STEP", 10)]  # subdivided
    yield [("GLU_SAMPLING_TOLERANCE", 0.1), ("GLU_U_STEP", 3)]  # to the depth limit
    for tolerance in (0.5, 4.0):
        yield [
            ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"),
            ("GLU_SAMPLING_TOLERANCE", tolerance),
        ]
    yield [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.05)]
    for step in (3.7, 20, 0.5):
        yield [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", step)]
    for method in ("GLU_OBJECT_PATH_LENGTH", "GLU_OBJECT_PARAMETRIC_ERROR"):
        yield [("GLU_SAMPLING_METHOD", method), ("GLU_U_STEP", 7)]
    yield [("GLU_CULLING", 1)]
    yield [("GLU_NURBS_MODE", "GLU_NURBS_RENDERER"), ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]


def curve_cases() -> list[dict]:
    """Every curve under each sampling setting (and a few views), then the calls' order
    and errors."""
    cases = []
    for i, properties in enumerate(_methods()):
        for j, name in enumerate(n for n in CURVES if n not in ("empty", "multiplicity")):
            view = ("ortho", "perspective", "zoomed", "far")[(i + j) % 4]
            cases.append({"steps": ["begin", name, "end"], "properties": properties, "view": view})
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    ortho = [0.1, 0, 0, 0, 0, 0.2, 0, 0, 0, 0, -0.1, 0, 0.05, 0, 0, 1]
    for loaded in ([identity, ortho, [0, 0, 64, 64]], [ortho, identity, [0, 0, 300, 100]]):
        for auto in (0, 1):
            cases.append({
                "steps": ["begin", "uniform", "end"],
                "properties": [("GLU_AUTO_LOAD_MATRIX", auto)],
                "matrices": loaded,
            })  # fmt: skip
    offscreen = [("GLU_CULLING", 1), ("GLU_SAMPLING_TOLERANCE", 0.5), ("GLU_U_STEP", 10)]
    for view in ("zoomed", "corner"):  # all the circle's arcs culled, and some of them
        cases.append({"steps": ["begin", "circle", "end"], "properties": offscreen, "view": view})
    sequences = [
        ["uniform"],  # outside gluBeginCurve: drawn at once
        ["begin", "bezier", "uniform", "end"],  # two vertex curves, no common range
        ["begin", "bezier", "quadratic", "end"],  # breakpoints one lacks
        ["begin", ("circle", "GL_MAP1_COLOR_4"), "circle", "end"],  # a color map with it
        ["begin", ("bezier", "GL_MAP1_TEXTURE_COORD_3"), "multiple", "end"],
        ["begin", "end"],  # no curve: error 9
        ["end"],  # error 7
        ["begin", "begin", "bezier", "end"],  # error 6
        ["begin", ("bezier", "GL_MAP2_VERTEX_3"), "end"],
        ["begin", ("bezier", "GL_TEXTURE_2D"), "end"],  # not a map: error 35
        ["begin", ("wide", "GLU_MAP1_TRIM_2"), "end"],
        ["begin", "empty", "end"],
        ["begin", "multiplicity", "bezier", "end"],
    ]
    for steps in sequences:
        cases.append({"steps": steps})
    return cases


CURVES["empty"] = ([0] * 8, [(0, 0, 0)] * 4, "3")  # error 3
CURVES["multiplicity"] = ([0] * 4 + [0.5] * 5 + [1] * 4, [(i, i, 0) for i in range(9)], "3")


def tessellate(gl, case: dict) -> list:
    """GLU_NURBS_TESSELLATOR mode: the callbacks and their arguments, and what is left
    enabled."""
    glu = _glu(gl)
    _view(gl, case.get("view", "ortho"))
    log: list = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(nurb, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    for name, value in case.get("properties", ()):
        glu.gluNurbsProperty(nurb, *_property(glu, name, value))

    def vector(kind):
        return lambda v, *data: log.append((kind, [float(x) for x in v], *data))

    texture = case.get("texture", 0)
    if texture:  # PyOpenGL hands the texture coordinate over as a raw float pointer
        which = (
            glu.GLU_NURBS_TEXTURE_COORD_DATA if case.get("data") else glu.GLU_NURBS_TEXTURE_COORD
        )
        glu.gluNurbsCallback(
            nurb, which, lambda p, *data: log.append(("TEX", [p[i] for i in range(texture)], *data))
        )
    if case.get("data"):
        glu.gluNurbsCallbackData(nurb, case["data"])
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_BEGIN_DATA, lambda t, d: log.append(("b", t, d)))
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_END_DATA, lambda d: log.append(("e", d)))
        for kind in ("VERTEX", "NORMAL", "COLOR"):
            glu.gluNurbsCallback(nurb, getattr(glu, f"GLU_NURBS_{kind}_DATA"), vector(kind))
    else:
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_BEGIN, lambda t: log.append(("b", t)))
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_END, lambda: log.append(("e",)))
        for kind in ("VERTEX", "NORMAL", "COLOR"):
            glu.gluNurbsCallback(nurb, getattr(glu, f"GLU_NURBS_{kind}"), vector(kind))
    if case.get("raises"):  # printed and ignored, as ctypes does
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_NORMAL, lambda v: log.append(1 / 0))
    glu.gluBeginCurve(nurb)
    for name, kind in case["curves"]:
        knots, control, _ = CURVES[name]
        glu.gluNurbsCurve(nurb, knots, control, _map_type(gl, glu, kind))
    glu.gluEndCurve(nurb)
    log.append(("enabled", [bool(gl.glIsEnabled(getattr(gl, "GL_MAP1_" + m)))
                            for m in ("VERTEX_3", "VERTEX_4", "COLOR_4", "NORMAL")]))  # fmt: skip
    log.append(("error", int(gl.glGetError())))
    return log


def tessellate_cases() -> list[dict]:
    return [
        {"curves": [("bezier", "3")]},
        {"curves": [("circle", "4")], "properties": [("GLU_SAMPLING_TOLERANCE", 5.0)]},
        {"curves": [("multiple", "3"), ("circle", "GL_MAP1_COLOR_4")], "data": "d"},
        {"curves": [("quadratic", "GL_MAP1_NORMAL"), ("multiple", "3")], "view": "perspective"},
        {"curves": [("bezier", "GL_MAP1_TEXTURE_COORD_2"), ("bezier", "3")], "texture": 2},
        {
            "curves": [("bezier", "GL_MAP1_TEXTURE_COORD_3"), ("circle", "4")],
            "texture": 3,
            "data": ["user", 1],
        },  # fmt: skip
        {"curves": [("bezier", "GL_MAP1_NORMAL"), ("bezier", "3")], "raises": True},
        {
            "curves": [("quadratic", "3")],
            "properties": [("GLU_SAMPLING_TOLERANCE", 0.5), ("GLU_U_STEP", 10)],
        },  # fmt: skip
    ]


def properties(gl) -> list:
    """Each property's default, the values set read back, and the errors of bad ones."""
    glu = _glu(gl)
    log: list = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_ERROR, lambda code: log.append(("error", int(code))))
    names = ["GLU_AUTO_LOAD_MATRIX", "GLU_CULLING", "GLU_SAMPLING_METHOD", "GLU_SAMPLING_TOLERANCE",
             "GLU_PARAMETRIC_TOLERANCE", "GLU_U_STEP", "GLU_V_STEP", "GLU_DISPLAY_MODE",
             "GLU_NURBS_MODE"]  # fmt: skip

    def read():
        log.append([glu.gluGetNurbsProperty(nurb, getattr(glu, n)) for n in names])

    read()
    settings = [
        ("GLU_SAMPLING_TOLERANCE", 12.3), ("GLU_PARAMETRIC_TOLERANCE", -0.7), ("GLU_U_STEP", -4),
        ("GLU_V_STEP", 33.3), ("GLU_CULLING", 0.5), ("GLU_AUTO_LOAD_MATRIX", 0),
        ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_NURBS_MODE", "GLU_NURBS_TESSELLATOR"),
        ("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_AUTO_LOAD_MATRIX", 2),
        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"),
        ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
        ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_SAMPLING_METHOD", "GLU_PATH_LENGTH"),
        ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"), ("GLU_DISPLAY_MODE", "GLU_FILL"),
        ("GLU_NURBS_MODE", "GLU_NURBS_RENDERER"), ("GLU_CULLING", 0), ("GLU_U_STEP", 1e9),
        # bad values, then bad names
        ("GLU_SAMPLING_METHOD", "GLU_FILL"), ("GLU_SAMPLING_METHOD", 100215.5),
        ("GLU_DISPLAY_MODE", "GLU_PATH_LENGTH"), ("GLU_NURBS_MODE", 3),
        ("GLU_MAP1_TRIM_2", 1), (0, 1), (100100, 0), ("GLU_OBJECT_PATH_LENGTH", 1),
    ]  # fmt: skip
    for name, value in settings:
        prop = getattr(glu, name) if isinstance(name, str) else name
        glu.gluNurbsProperty(nurb, prop, getattr(glu, value) if isinstance(value, str) else value)
        log.append((name, value))
        read()
    log.append(glu.gluGetNurbsProperty(nurb, glu.GLU_MAP1_TRIM_3))
    log.append(glu.gluGetNurbsProperty(nurb, 5))
    memory = np.array([7.0], np.float32)
    glu.gluGetNurbsProperty(nurb, glu.GLU_V_STEP, memory)
    glu.gluGetNurbsProperty(nurb, 77, memory)
    log.append(memory.tolist())

    def attempt(function, *args):
        try:
            function(*args)
        except Exception as exc:  # the kind of error, as PyOpenGL raises it
            log.append(("raised", type(exc).__name__))

    for which in (glu.GLU_NURBS_BEGIN, glu.GLU_NURBS_END, glu.GLU_NURBS_ERROR):
        attempt(glu.gluNurbsCallback, nurb, which, None)
    for which in (5, glu.GLU_NURBS_MODE, 100163, 100176):
        attempt(glu.gluNurbsCallback, nurb, which, print)
    # PyOpenGL's own checks of a curve
    for knots, control in (
        ([0, 0, 1, 1], [(0, 0, 0), (1, 1, 0)] * 2),  # order 0
        ([0] * 10 + [1] * 10, [(0, 0, 0)] * 10),  # order 10
        ([0, 0, 0, 1, 1], [(0, 0, 0)] * 2),  # too few knots
        ([0, 0, 1, 0.5], [(0, 0, 0)] * 2),  # decreasing
        ([0, 0, 1, 1], [0, 0, 0, 1]),  # not 2-dimensional
    ):
        attempt(glu.gluNurbsCurve, nurb, knots, control, gl.GL_MAP1_VERTEX_3)
    glu.gluDeleteNurbsRenderer(nurb)
    return log

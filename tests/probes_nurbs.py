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


def _leave_feedback(gl, buffer) -> tuple:
    """The GL errors (read first: PyOpenGL's next GL call would raise them), then the
    feedback up to its last nonzero value."""
    gl_errors = []
    while (error := gl.glGetError()) != gl.GL_NO_ERROR:
        gl_errors.append(int(error))
    gl.glRenderMode(gl.GL_RENDER)
    values = np.asarray(buffer, np.float32)
    return gl_errors, values[: np.flatnonzero(values).max() + 1] if values.any() else values[:0]


def _renderer(gl, glu, case: dict) -> tuple:
    """The case's view and a renderer with its properties, its errors recorded."""
    _view(gl, case.get("view", "ortho"))
    errors: list = []
    nurb = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(nurb, glu.GLU_NURBS_ERROR, lambda code: errors.append(int(code)))
    for name, value in case.get("properties", ()):
        glu.gluNurbsProperty(nurb, *_property(glu, name, value))
    return nurb, errors


def draw(gl, case: dict) -> list:
    """The case's curves under feedback: [errors, glGetError, feedback values]."""
    glu = _glu(gl)
    nurb, errors = _renderer(gl, glu, case)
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
    gl_errors, values = _leave_feedback(gl, buffer)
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
        kinds = ("VERTEX", "NORMAL", "COLOR") if case.get("normals", True) else ("VERTEX",)
        for kind in kinds:
            glu.gluNurbsCallback(nurb, getattr(glu, f"GLU_NURBS_{kind}"), vector(kind))
    if case.get("raises"):  # printed and ignored, as ctypes does
        glu.gluNurbsCallback(nurb, glu.GLU_NURBS_NORMAL, lambda v: log.append(1 / 0))
    if "surfaces" in case:
        glu.gluBeginSurface(nurb)
        for name, kind in case["surfaces"]:
            _nurbs_surface(gl, glu, nurb, name, kind)
        for step in case.get("trims", ()):
            _trim_call(glu, nurb, step)
        glu.gluEndSurface(nurb)
        maps = "GL_MAP2_"
    else:
        glu.gluBeginCurve(nurb)
        for name, kind in case["curves"]:
            knots, control, _ = CURVES[name]
            glu.gluNurbsCurve(nurb, knots, control, _map_type(gl, glu, kind))
        glu.gluEndCurve(nurb)
        maps = "GL_MAP1_"
    log.append(("enabled", [bool(gl.glIsEnabled(getattr(gl, maps + m)))
                            for m in ("VERTEX_3", "VERTEX_4", "COLOR_4", "NORMAL")]))  # fmt: skip
    log.append(("error", int(gl.glGetError())))
    return log


def tessellate_cases() -> list[dict]:
    surfaces = [
        {"surfaces": [("bezier", "GL_MAP2_VERTEX_3")]},
        {
            "surfaces": [("bspline", "GL_MAP2_VERTEX_3")],
            "view": "perspective",
            "properties": [("GLU_SAMPLING_TOLERANCE", 12.0)],
        },  # fmt: skip
        {"surfaces": [("rational", "GL_MAP2_VERTEX_4")], "normals": False},
        {"surfaces": [("normal", "GL_MAP2_NORMAL"), ("bezier", "GL_MAP2_VERTEX_3")], "data": "d"},
        {
            "surfaces": [("bezier", "GL_MAP2_COLOR_4"), ("bspline", "GL_MAP2_VERTEX_3")],
            "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")],
        },  # fmt: skip
        {
            "surfaces": [("linear", "GL_MAP2_TEXTURE_COORD_2"), ("linear", "GL_MAP2_VERTEX_3")],
            "texture": 2,
            "properties": [("GLU_SAMPLING_TOLERANCE", 3.0), ("GLU_U_STEP", 4)],
        },
        {
            "surfaces": [("bspline", "GL_MAP2_VERTEX_3")],
            "properties": [
                ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                ("GLU_U_STEP", 3),
                ("GLU_V_STEP", 7),
            ],
        },  # fmt: skip
        {
            "surfaces": [("rational", "GL_MAP2_VERTEX_4")],
            "properties": [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR")],
        },
    ]
    surfaces += [
        {"surfaces": [("bspline", "GL_MAP2_VERTEX_3")], "trims": ["bgntrim", "rect", "endtrim"]},
        {"surfaces": [("bezier", "GL_MAP2_VERTEX_3")],
         "trims": ["bgntrim", "enclosing", "endtrim", "bgntrim", "circle_hole", "endtrim"],
         "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]},
    ]  # fmt: skip
    return surfaces + [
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


# -- surfaces ------------------------------------------------------------------------------


def _grid(n: int, m: int, height) -> list:
    return [[(-6 + 12 * i / (n - 1), -6 + 12 * j / (m - 1), height(i, j)) for j in range(m)]
            for i in range(n)]  # fmt: skip


SURFACES = {  # name: (s knots, t knots, control points (s, t, coordinates))
    "bezier": (
        [0, 0, 0, 0, 1, 1, 1, 1],
        [0, 0, 0, 0, 1, 1, 1, 1],
        _grid(4, 4, lambda i, j: 4.0 if i in (1, 2) and j in (1, 2) else 0.0),
    ),
    "bspline": (  # two by three patches, a quadratic in t
        [0, 0, 0, 0, 0.4, 1, 1, 1, 1],
        [0, 0, 0, 0.3, 0.6, 1, 1, 1],
        _grid(5, 5, lambda i, j: math.sin(i * 1.1) * math.cos(j * 0.9) * 3),
    ),
    "linear": ([0, 0, 1, 1], [0, 0, 0.5, 1, 1], _grid(2, 3, lambda i, j: i * j * 2.0)),
    "rational": (
        [0, 0, 0, 1, 1, 1],
        [0, 0, 1, 1],
        [
            [(-6, -6, 0, 1), (-6, 6, 0, 1)],
            [(0, -3, 3, 0.5), (0, 3, 3, 0.5)],
            [(6, -6, 0, 1), (6, 6, 0, 1)],
        ],  # fmt: skip
    ),
    "normal": (
        [0, 0, 0, 0, 1, 1, 1, 1],
        [0, 0, 0, 0, 1, 1, 1, 1],
        _grid(4, 4, lambda i, j: 1.0),
    ),
    "offset": (  # other breakpoints than bspline's, over the same range
        [0, 0, 0, 0.5, 1, 1, 1],
        [0, 0, 0.45, 1, 1],
        _grid(4, 3, lambda i, j: 0.5 * i - j),
    ),
    "flat_t": ([0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 0, 0, 0, 1, 1], _grid(4, 4, lambda i, j: 0.0)),
    "many_t": (
        [0, 0, 0, 0, 1, 1, 1, 1],
        [0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1],
        _grid(4, 9, lambda i, j: 0.0),
    ),
}


def _nurbs_surface(gl, glu, nurb, name: str, kind: str) -> None:
    """gluNurbsSurface of SURFACES[name] as a map of ``kind`` (its points widened or cut to
    4 coordinates where the kind has 4)."""
    sknots, tknots, control = SURFACES[name]
    if kind == "GL_MAP2_VERTEX_4" and len(control[0][0]) == 3:
        control = [[(*p, 1.0) for p in row] for row in control]
    if kind in ("GL_MAP2_COLOR_4", "GL_MAP2_TEXTURE_COORD_4"):
        control = [[(*p[:3], 1.0) for p in row] for row in control]
    if kind == "GL_MAP2_TEXTURE_COORD_2":
        control = [[p[:2] for p in row] for row in control]
    glu.gluNurbsSurface(nurb, sknots, tknots, control, _map_type(gl, glu, kind))


RECT = [(0.2, 0.15), (0.85, 0.15), (0.85, 0.7), (0.2, 0.7), (0.2, 0.15)]
TRIM_CALLS = {  # a trim step: the calls it makes
    "bgntrim": [("gluBeginTrim",)],
    "endtrim": [("gluEndTrim",)],
    "rect": [("pwl", RECT)],
    "enclosing": [("pwl", [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)])],
    "repeated": [("pwl", [(0.1, 0.1), (0.1, 0.1), (0.9, 0.1), (0.9, 0.9), (0.1, 0.9), (0.1, 0.1)])],
    "lines": [("nurbs", [0, 0, 1, 2, 3, 4, 4], RECT, "GLU_MAP1_TRIM_2")],
    "rational_lines": [
        ("nurbs", [0, 0, 1, 2, 3, 4, 4], [(2 * s, 2 * t, 2) for s, t in RECT], "GLU_MAP1_TRIM_3")
    ],
    "halves": [  # one loop of two curves: a pwl half and a NURBS half
        ("pwl", RECT[:3]),
        ("nurbs", [0, 0, 1, 2, 2], RECT[2:], "GLU_MAP1_TRIM_2"),
    ],
    "open": [("nurbs", [0, 0, 1, 2, 3, 3], RECT[:4], "GLU_MAP1_TRIM_2")],
    "in_curve": [("gluBeginCurve",), ("pwl", RECT), ("gluEndCurve",)],
    "mixed": [
        ("gluBeginCurve",),
        ("pwl", RECT[:3]),
        ("nurbs", [0, 0, 1, 2, 2], RECT[2:], "GLU_MAP1_TRIM_2"),
        ("gluEndCurve",),
    ],
    "trim3": [("pwl3", [(0, 0, 1), (1, 0, 1)])],
    "hole": [("pwl", [(0.4, 0.4), (0.4, 0.6), (0.6, 0.6), (0.6, 0.4), (0.4, 0.4)])],
    "diamond_hole": [("pwl", [(0.5, 0.2), (0.2, 0.5), (0.5, 0.8), (0.8, 0.5), (0.5, 0.2)])],
    "diagonal": [("pwl", [(0.1, 0.1), (0.9, 0.2), (0.8, 0.9), (0.1, 0.1)])],
    "square_hole": [("pwl", [(0.3, 0.3), (0.3, 0.45), (0.45, 0.45), (0.45, 0.3), (0.3, 0.3)])],
    "circle_hole": [  # clockwise: a hole; a rational circle of four quarter arcs
        (
            "nurbs",
            [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
            [
                (0.65 + 0.15 * x * w, 0.6 + 0.15 * y * w, w)
                for x, y, w in (
                    (1, 0, 1),
                    (R, -R, R),
                    (0, -1, 1),
                    (-R, -R, R),
                    (-1, 0, 1),
                    (-R, R, R),
                    (0, 1, 1),
                    (R, R, R),
                    (1, 0, 1),
                )
            ],
            "GLU_MAP1_TRIM_3",
        ),
    ],
}


def _trim_call(glu, nurb, step: str) -> None:
    for call in TRIM_CALLS[step]:
        if call[0] == "pwl":
            glu.gluPwlCurve(nurb, call[1], glu.GLU_MAP1_TRIM_2)
        elif call[0] == "pwl3":
            try:
                glu.gluPwlCurve(nurb, call[1], glu.GLU_MAP1_TRIM_3)
            except AttributeError as error:  # PyOpenGL 4.0's misspelt name
                glu.gluNurbsCallbackData(nurb, str(error))
        elif call[0] == "nurbs":
            glu.gluNurbsCurve(nurb, call[1], call[2], getattr(glu, call[3]))
        else:
            getattr(glu, call[0])(nurb)


def draw_surface(gl, case: dict) -> list:
    """The case's surfaces under feedback (GL_4D_COLOR_TEXTURE), drawn or compiled and
    called: [errors, GL errors, polygon modes and maps left, feedback values]."""
    glu = _glu(gl)
    nurb, errors = _renderer(gl, glu, case)
    if "matrices" in case:
        glu.gluLoadSamplingMatrices(nurb, *case["matrices"])
    listed = gl.glGenLists(1) if case.get("listed") else 0
    if listed:  # compiled, then replayed under feedback
        gl.glNewList(listed, gl.GL_COMPILE)
    else:
        buffer = gl.glFeedbackBuffer(1200000, gl.GL_4D_COLOR_TEXTURE)
        gl.glRenderMode(gl.GL_FEEDBACK)
    for step in case["steps"]:
        if step == "begin":
            glu.gluBeginSurface(nurb)
        elif step == "end":
            glu.gluEndSurface(nurb)
        elif isinstance(step, str) and step in TRIM_CALLS:
            _trim_call(glu, nurb, step)
        elif step[0] == "inline":  # a surface's data in the case
            glu.gluNurbsSurface(nurb, *step[1:4], _map_type(gl, glu, step[4]))
        elif step[0] == "trim":  # a pwl loop in the case
            glu.gluBeginTrim(nurb)
            glu.gluPwlCurve(nurb, step[1], glu.GLU_MAP1_TRIM_2)
            glu.gluEndTrim(nurb)
        else:
            name, kind = step if isinstance(step, tuple) else (step, "GL_MAP2_VERTEX_3")
            _nurbs_surface(gl, glu, nurb, name, kind)
    if listed:
        gl.glEndList()
        buffer = gl.glFeedbackBuffer(1200000, gl.GL_4D_COLOR_TEXTURE)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glCallList(listed)
    gl_errors, values = _leave_feedback(gl, buffer)
    modes = [int(m) for m in gl.glGetIntegerv(gl.GL_POLYGON_MODE)]
    state = [modes, *(bool(gl.glIsEnabled(m)) for m in (gl.GL_MAP2_VERTEX_3, gl.GL_MAP2_NORMAL))]
    glu.gluDeleteNurbsRenderer(nurb)
    return [errors, gl_errors, state, values.tolist()]


def surface_cases() -> list[dict]:
    """Each surface under each sampling setting and display mode, and the calls' errors."""
    cases = []
    settings = [
        [],
        [("GLU_SAMPLING_TOLERANCE", 10.0)],
        [("GLU_SAMPLING_TOLERANCE", 12.0), ("GLU_U_STEP", 6), ("GLU_V_STEP", 4)],
        [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.3)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 5), ("GLU_V_STEP", 3)],
        [("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"), ("GLU_SAMPLING_TOLERANCE", 2)],
        [("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 0.1)],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_SAMPLING_TOLERANCE", 8)],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"), ("GLU_SAMPLING_TOLERANCE", 8)],
        [("GLU_CULLING", 1)],
    ]
    for i, properties in enumerate(settings):
        for j, name in enumerate(("bezier", "bspline", "linear", "rational")):
            view = ("ortho", "perspective", "zoomed", "far")[(i + j) % 4]
            kind = "GL_MAP2_VERTEX_4" if name == "rational" else "GL_MAP2_VERTEX_3"
            cases.append({"steps": ["begin", (name, kind), "end"], "properties": properties,
                          "view": view})  # fmt: skip
    cases += [
        {"steps": ["begin", ("normal", "GL_MAP2_NORMAL"), "bezier", "end"]},
        {"steps": ["begin", ("bezier", "GL_MAP2_COLOR_4"), "bspline", "end"]},
        {"steps": ["begin", "end"]},
        {"steps": ["end"]},
        {"steps": ["begin", "begin", "bezier", "end"]},
        {"steps": ["bezier"]},
        {"steps": ["begin", ("bezier", "GL_TEXTURE_2D"), "end"]},
        {
            "steps": ["begin", "bezier", "end"],
            "view": "corner",
            "properties": [("GLU_CULLING", 1)],
        },
        {
            "steps": ["begin", "bspline", "end"],
            "view": "corner",
            "properties": [("GLU_CULLING", 1), ("GLU_SAMPLING_TOLERANCE", 5)],
        },  # fmt: skip
        {"steps": ["begin", ("offset", "GL_MAP2_NORMAL"), "bspline", "end"]},  # the slip
        {
            "steps": ["begin", ("offset", "GL_MAP2_COLOR_4"), "bspline", "end"],
            "properties": [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 9)],
        },  # fmt: skip
        {"steps": ["begin", ("bspline", "GL_MAP2_TEXTURE_COORD_1"), "bezier", "end"]},
        {"steps": ["begin", ("linear", "GL_MAP2_TEXTURE_COORD_2"), "linear", "end"]},
        {"steps": ["begin", ("bezier", "GL_MAP2_TEXTURE_COORD_3"), "bezier", "end"]},
        {"steps": ["begin", ("bspline", "GL_MAP2_TEXTURE_COORD_4"), "bspline", "end"]},
        {"steps": ["begin", ("bezier", "GL_MAP2_INDEX"), "bezier", "end"]},
        {
            "steps": ["begin", "bspline", "end"],
            "listed": True,
            "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")],
        },  # fmt: skip
        {
            "steps": ["begin", "bezier", "end"],
            "properties": [("GLU_AUTO_LOAD_MATRIX", 0)],
            "matrices": (
                [0.1, 0, 0, 0, 0, 0.2, 0, 0, 0, 0, -0.1, 0, 0.05, 0, 0, 1],
                [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
                [0, 0, 200, 100],
            ),
        },
        {"steps": ["begin", "flat_t", "end"]},  # error 3, in t
        {"steps": ["begin", "many_t", "bezier", "end"]},  # error 5, in t
        {"steps": ["begin", ("bezier", "GL_MAP1_VERTEX_3"), "end"]},
        {"steps": ["begin", "bezier", "bspline", "end"]},  # two vertex maps
        {
            "steps": ["begin", "bezier", "end"],
            "properties": [
                ("GLU_U_STEP", 2),
                ("GLU_V_STEP", 0),
                ("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"),
                ("GLU_SAMPLING_METHOD", "GLU_PATH_LENGTH"),
            ],
        },  # fmt: skip
        {"steps": ["begin", "bspline", "bgntrim", "rect", "endtrim", "end"]},
        {"steps": ["begin", "bezier", "bgntrim", "enclosing", "endtrim", "end"],
         "properties": [("GLU_SAMPLING_TOLERANCE", 8)], "view": "perspective"},
        {"steps": ["begin", "bspline", "bgntrim", "repeated", "endtrim", "end"],
         "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")]},
        {"steps": ["begin", "bspline", "bgntrim", "lines", "endtrim", "end"]},
        {"steps": ["begin", "bezier", "bgntrim", "rational_lines", "endtrim", "end"],
         "properties": [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 9)]},
        {"steps": ["begin", "bspline", "bgntrim", "halves", "endtrim", "end"],
         "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]},
        {"steps": ["begin", "bezier", "bgntrim", "in_curve", "endtrim", "end"],
         "properties": [("GLU_SAMPLING_TOLERANCE", 4), ("GLU_U_STEP", 5)]},
        {"steps": ["begin", "bezier", "bgntrim", "open", "endtrim", "end"]},  # error 31
        {"steps": ["begin", "bezier", "bgntrim", "mixed", "endtrim", "end"]},  # error 24
        {"steps": ["begin", "bezier", "bgntrim", "endtrim", "end"]},  # error 18
        {"steps": ["begin", "bezier", "endtrim", "rect", "end"]},  # errors 17, 19
        {"steps": ["begin", "bgntrim", "bgntrim", "rect", "endtrim", "bezier", "end"]},  # 16
        {"steps": ["bgntrim", "rect", "endtrim", "bezier"]},  # 15: the surface drawn at once
        {"steps": ["begin", "bezier", "bgntrim", "rect", "end"]},  # 12
        {"steps": ["begin", "bezier", "bgntrim", "trim3", "rect", "endtrim", "end"]},
        {"steps": ["begin", "bspline", "bgntrim", "enclosing", "endtrim", "bgntrim",
                   "square_hole", "endtrim", "bgntrim", "circle_hole", "endtrim", "end"],
         "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]},
        {"steps": ["begin", "bezier", "bgntrim", "enclosing", "endtrim", "bgntrim",
                   "circle_hole", "endtrim", "end"], "view": "perspective",
         "properties": [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH"),
                        ("GLU_SAMPLING_TOLERANCE", 5)]},
    ]  # fmt: skip
    return cases


def random_surface_cases(count: int, seed: int = 24) -> list[dict]:
    """Random B-spline surfaces (orders 2 to 5 in each direction, inner knots repeated
    or not, rational or not), views and sampling; a third trimmed by a random rectangle,
    a third with a random hole outlined: draw_surface cases with their data inline."""
    rng = np.random.default_rng(seed)
    methods = [[], [("GLU_SAMPLING_TOLERANCE", 5.0)], [("GLU_SAMPLING_TOLERANCE", 15.0)],
               [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR")],
               [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 4),
                ("GLU_V_STEP", 6)],
               [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_SAMPLING_TOLERANCE", 9)],
               [("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")],
               [("GLU_CULLING", 1), ("GLU_SAMPLING_TOLERANCE", 8)]]  # fmt: skip
    cases = []
    for k in range(count):
        knots, sizes = [], []
        for _ in range(2):
            order = int(rng.integers(2, 6))
            inner = sorted(rng.choice([0.2, 0.35, 0.5, 0.65, 0.8], int(rng.integers(0, 3))))
            knot = [0.0] * order + [float(x) for x in inner] + [1.0] * order
            knots.append(knot)
            sizes.append(len(knot) - order)
        rational = bool(rng.integers(0, 2))
        points = rng.uniform(-5, 5, (sizes[0], sizes[1], 4))
        points[..., 3] = rng.uniform(0.5, 1.5, sizes) if rational else 1.0
        control = points.tolist() if rational else points[..., :3].tolist()
        kind = "GL_MAP2_VERTEX_4" if rational else "GL_MAP2_VERTEX_3"
        steps = ["begin", ("inline", knots[0], knots[1], control, kind)]
        properties = methods[k % len(methods)]
        if k % 3 == 1:  # a rectangle trim, filled
            s0, s1 = sorted(float(x) for x in rng.uniform(-0.1, 1.1, 2))
            t0, t1 = sorted(float(x) for x in rng.uniform(-0.1, 1.1, 2))
            steps.append(("trim", [(s0, t0), (s1, t0), (s1, t1), (s0, t1), (s0, t0)]))
        elif k % 3 == 2:  # the domain less a random quadrilateral hole, outlined
            c = rng.uniform(0.3, 0.7, 2)
            r = float(rng.uniform(0.05, 0.25))
            hole = [(float(c[0] + r * x), float(c[1] + r * y))
                    for x, y in ((1, 0), (0, -1), (-1, 0), (0, 1), (1, 0))]  # fmt: skip
            steps += [("trim", [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]), ("trim", hole)]
            properties = [*properties[:1], ("GLU_DISPLAY_MODE", "GLU_OUTLINE_PATCH")]
        view = ("ortho", "perspective", "far")[k // 3 % 3]  # (unclipped: glemu clips in double)
        cases.append({"steps": [*steps, "end"], "properties": properties, "view": view})
    return cases


def trimmed_fill_cases() -> list[dict]:
    """Filled (or polygon-outlined) trims whose regions are not rectangles: a square, a
    diamond and a circle cut out, a diagonal trim, under each sampling method and both
    views; coarse enough in one direction, or narrow enough between grid lines, that libGLU
    fans the regions whole (monoTriangulation, triangulateConvexPoly, a cusp's diagonal,
    monoTriangulationRecGenOpt), or fine enough that it samples them on their grids
    (sampleMonoPolyRec's components)."""
    settings = [
        [],
        [("GLU_SAMPLING_TOLERANCE", 200.0)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 1), ("GLU_V_STEP", 1)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 2), ("GLU_V_STEP", 9)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 9), ("GLU_V_STEP", 2)],
        [("GLU_SAMPLING_METHOD", "GLU_PARAMETRIC_ERROR"), ("GLU_PARAMETRIC_TOLERANCE", 5.0)],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_SAMPLING_TOLERANCE", 100)],
        [("GLU_SAMPLING_TOLERANCE", 8.0)],
        [("GLU_SAMPLING_METHOD", "GLU_DOMAIN_DISTANCE"), ("GLU_U_STEP", 14), ("GLU_V_STEP", 11)],
        [("GLU_SAMPLING_METHOD", "GLU_OBJECT_PATH_LENGTH"), ("GLU_SAMPLING_TOLERANCE", 1.0)],
        [
            ("GLU_SAMPLING_METHOD", "GLU_OBJECT_PARAMETRIC_ERROR"),
            ("GLU_PARAMETRIC_TOLERANCE", 0.05),
        ],
        [("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON"), ("GLU_CULLING", 1)],
    ]
    chosen = [  # (setting, surface, holes, view)
        (0, "bezier", ["hole"], "ortho"),
        (0, "bspline", ["circle_hole"], "ortho"),
        (0, "linear", [], "ortho"),
        (1, "bezier", ["circle_hole"], "perspective"),
        (1, "bspline", ["hole"], "perspective"),
        (1, "linear", ["circle_hole"], "perspective"),
        (2, "bspline", ["circle_hole"], "perspective"),
        (2, "linear", ["hole"], "perspective"),
        (3, "bezier", ["hole"], "perspective"),
        (3, "bspline", ["circle_hole"], "ortho"),
        (4, "bspline", ["hole"], "ortho"),
        (4, "linear", ["circle_hole"], "perspective"),
        (4, "bspline", ["diamond_hole"], "ortho"),
        (4, "bspline", ["diamond_hole"], "perspective"),
        (2, "linear", [], "perspective"),
        (5, "bspline", ["circle_hole"], "ortho"),
        (5, "bezier", ["hole"], "ortho"),
        (5, "bezier", ["diamond_hole"], "ortho"),
        (6, "bezier", ["circle_hole"], "ortho"),
        (6, "bspline", ["hole"], "perspective"),
        (6, "linear", [], "perspective"),
        (6, "bspline", ["diamond_hole"], "ortho"),
        (0, "bspline", [], "ortho"),
        (1, "bezier", [], "perspective"),
        (2, "bezier", ["circle_hole"], "perspective"),
        (7, "bezier", ["hole", "circle_hole"], "perspective"),
        (7, "bspline", ["diamond_hole"], "ortho"),
        (7, "linear", [], "perspective"),
        (8, "bspline", ["square_hole", "circle_hole"], "ortho"),
        (8, "bezier", [], "perspective"),
        (9, "bspline", ["hole"], "perspective"),
        (10, "bezier", ["diamond_hole"], "ortho"),
        (11, "bspline", ["circle_hole"], "perspective"),
    ]
    cases = []
    for setting, surface, holes, view in chosen:
        trims = ["bgntrim", "enclosing", "endtrim"] if holes else ["bgntrim", "diagonal", "endtrim"]
        for hole in holes:
            trims += ["bgntrim", hole, "endtrim"]
        cases.append({"steps": ["begin", surface, *trims, "end"], "properties": settings[setting],
                      "view": view})  # fmt: skip
    return cases


def random_trimmed_fill_cases(count: int, seed: int = 5) -> list[dict]:
    """random_surface_cases' surfaces, views and sampling (filled or polygon-outlined)
    trimmed by a random polygonal hole, the circle and square holes, a random convex loop
    or the diagonal trim in turn: draw_surface cases."""
    rng = np.random.default_rng(seed + 1)
    cases = []
    for k, case in enumerate(random_surface_cases(count, seed)):
        steps = [s for s in case["steps"][:-1] if not (isinstance(s, tuple) and s[0] == "trim")]
        properties = [p for p in case["properties"] if p[0] != "GLU_DISPLAY_MODE"]
        if k % 4 == 0:  # a clockwise polygon round a random centre
            c, r = rng.uniform(0.3, 0.7, 2), float(rng.uniform(0.05, 0.25))
            n = int(rng.integers(3, 9))
            angles = [-2 * math.pi * i / n for i in range(n)]
            hole = [(float(c[0] + r * math.cos(a)), float(c[1] + r * math.sin(a))) for a in angles]
            hole.append(hole[0])
            steps += [("trim", [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]), ("trim", hole)]
        elif k % 4 == 1:
            steps += ["bgntrim", "enclosing", "endtrim", "bgntrim", "circle_hole", "endtrim",
                      "bgntrim", "square_hole", "endtrim"]  # fmt: skip
        elif k % 4 == 2:  # a counter-clockwise loop through random points
            points = rng.uniform(0.05, 0.95, (int(rng.integers(3, 7)), 2))
            points = points[np.argsort(np.arctan2(points[:, 1] - 0.5, points[:, 0] - 0.5))]
            loop = [(float(s), float(t)) for s, t in points]
            steps.append(("trim", [*loop, loop[0]]))
        else:
            steps += ["bgntrim", "diagonal", "endtrim"]
            if rng.integers(0, 2):
                properties = [*properties, ("GLU_DISPLAY_MODE", "GLU_OUTLINE_POLYGON")]
        cases.append({"steps": [*steps, "end"], "properties": properties, "view": case["view"]})
    return cases


def trimmed_fill_tessellate_cases() -> list[dict]:
    """A third of trimmed_fill_cases in GLU_NURBS_TESSELLATOR mode."""
    return [
        {"surfaces": [(case["steps"][1], "GL_MAP2_VERTEX_3")], "trims": case["steps"][2:-1],
         "properties": case["properties"], "view": case["view"]}
        for case in trimmed_fill_cases()[::3]
    ]  # fmt: skip

"""Probes of GLU's polygon tessellator, run on glemu.GLU and on libGLU 9.0 through PyOpenGL
4.0 (tests/test_glu_tess.py). ``record`` tessellates each case and returns every callback
the tessellator made, in order, with its arguments as plain data: the vertex data are the
input vertices' indices (and the combine callback's results, numbered), so glemu and
libGLU must agree on the primitives, the vertices and their order, the edge flags, and each
combine call's coordinates, vertices and weights (to the bit)."""

from __future__ import annotations

import random
import sys

import numpy as np

RULES = ["ODD", "NONZERO", "POSITIVE", "NEGATIVE", "ABS_GEQ_TWO"]


def _glu(gl):
    if gl.__name__.startswith("glemu"):
        import glemu.GLU as glu
    else:
        from OpenGL import GLU as glu
    return glu


def _plain(value):
    if isinstance(value, np.ndarray):
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


def _callbacks(glu, tess, log: list, style: str) -> None:
    """The callbacks of ``style``: "plain" (GLU_TESS_BEGIN & co.), "data" (the _DATA
    forms, the polygon data logged too), "edge" (plain with an edge flag callback),
    "nocombine" (no combine callback), "glu10" (GLU 1.0's names; "glu10data" the _DATA
    forms, which GLU 1.0's gluBeginPolygon gives no polygon data)."""
    combined = []

    def combine(coords, data, weights, *polygon):
        combined.append(len(combined))
        log.append(("combine", _plain(coords), _plain(data), _plain(weights), *polygon))
        return ("new", combined[-1])

    if style in ("data", "glu10data"):
        calls = {
            glu.GLU_TESS_BEGIN_DATA: lambda mode, p: log.append(("begin", mode, p)),
            glu.GLU_TESS_VERTEX_DATA: lambda *a: log.append(("vertex", *_plain(a))),
            glu.GLU_TESS_END_DATA: lambda p: log.append(("end", p)),
            glu.GLU_TESS_ERROR_DATA: lambda code, p: log.append(("error", code, p)),
            glu.GLU_TESS_EDGE_FLAG_DATA: lambda flag, p: log.append(("edge", flag, p)),
            glu.GLU_TESS_COMBINE_DATA: combine,
        }
    else:
        begin, vertex, end, error, edge = (
            (glu.GLU_BEGIN, glu.GLU_VERTEX, glu.GLU_END, glu.GLU_ERROR, glu.GLU_EDGE_FLAG)
            if style == "glu10"
            else (
                glu.GLU_TESS_BEGIN,
                glu.GLU_TESS_VERTEX,
                glu.GLU_TESS_END,
                glu.GLU_TESS_ERROR,
                glu.GLU_TESS_EDGE_FLAG,
            )
        )
        calls = {
            begin: lambda mode: log.append(("begin", mode)),
            vertex: lambda data: log.append(("vertex", _plain(data))),
            end: lambda: log.append(("end",)),
            error: lambda code: log.append(("error", code)),
        }
        if style in ("edge", "glu10"):
            calls[edge] = lambda flag: log.append(("edge", flag))
        if style != "nocombine":
            calls[glu.GLU_TESS_COMBINE] = combine
    for which, function in calls.items():
        glu.gluTessCallback(tess, which, function)


def _tessellate(glu, case: dict) -> list:
    log: list = []
    tess = glu.gluNewTess()
    _callbacks(glu, tess, log, case.get("style", "plain"))
    if "rule" in case:
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, case["rule"]))
    for which, value in case.get("properties", []):
        which = getattr(glu, which) if isinstance(which, str) else which
        glu.gluTessProperty(tess, which, value)
        log.append(("property", glu.gluGetTessProperty(tess, which)))
    if case.get("boundary"):
        glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1)
    if "normal" in case:
        glu.gluTessNormal(tess, *case["normal"])
    contours = case["contours"]
    index = 0
    if case.get("style", "").startswith("glu10"):
        glu.gluBeginPolygon(tess)
        for n, contour in enumerate(contours):
            if n:
                glu.gluNextContour(tess, glu.GLU_UNKNOWN)
            for point in contour:
                glu.gluTessVertex(tess, point, index)
                index += 1
        glu.gluEndPolygon(tess)
    else:
        skip = set(case.get("skip", ()))  # calls left out, for the state machine's errors
        if "begin_polygon" not in skip:
            glu.gluTessBeginPolygon(tess, "polygon")
        for contour in contours:
            if "begin_contour" not in skip:
                glu.gluTessBeginContour(tess)
            for point in contour:
                glu.gluTessVertex(tess, point, index)
                index += 1
            if "end_contour" not in skip:
                glu.gluTessEndContour(tess)
        if "end_polygon" not in skip:
            glu.gluTessEndPolygon(tess)
    glu.gluDeleteTess(tess)
    return log


def record(gl, cases: list[dict]) -> list[list]:
    """Each case's callbacks, in order."""
    glu = _glu(gl)
    return [_tessellate(glu, case) for case in cases]


def random_cases(count: int, seed: int) -> list[dict]:
    """Polygons of 1 to 3 random contours of 3 to 9 vertices on a 7 by 7 integer grid (so
    vertices coincide, edges overlap and cross), under each winding rule, sometimes
    boundary only or with edge flags, in a plane at a random tilt now and then."""
    rng = random.Random(seed)
    cases = []
    for n in range(count):
        contours = []
        for _ in range(rng.randint(1, 3)):
            contour = [(rng.randint(0, 6), rng.randint(0, 6), 0) for _ in range(rng.randint(3, 9))]
            contours.append(contour)
        if n % 5 == 4:  # a tilted plane: z from x and y
            a, b = rng.randint(-2, 2), rng.randint(-2, 2)
            contours = [[(x, y, a * x + b * y + 0.5) for x, y, _ in c] for c in contours]
        case = {"contours": contours, "rule": "GLU_TESS_WINDING_" + RULES[n % 5]}
        case["boundary"] = n % 7 == 3
        case["style"] = ["plain", "data", "edge", "plain", "glu10", "nocombine"][n % 6]
        if n % 11 == 5:
            case["normal"] = (0, 0, rng.choice([1, -1]))
        cases.append(case)
    return cases


def _circle(n: int, r: float, cx: float = 0.0, cy: float = 0.0, turns: int = 1) -> list:
    step = 2 * np.pi * turns / n
    return [
        (cx + r * np.cos(i * step).item(), cy + r * np.sin(i * step).item(), 0.0) for i in range(n)
    ]


SQUARE = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
HOLE = [(1, 1, 0), (3, 1, 0), (3, 3, 0), (1, 3, 0)]  # CCW, as the square
STAR = [(0, 3, 0), (2, -3, 0), (-3, 1, 0), (3, 1, 0), (-2, -3, 0)]  # a pentagram
CONCAVE = [(0, 0, 0), (6, 0, 0), (6, 5, 0), (3, 2, 0), (0, 5, 0)]
BOWTIE = [(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]
SHAPES = {
    "triangle": [[(0, 0, 0), (3, 0, 0), (1, 2, 0)]],
    "convex": [[(0, 0, 0), (3, 0, 0), (4, 2, 0), (2, 4, 0), (0, 3, 0)]],
    "convex_cw": [[(0, 3, 0), (2, 4, 0), (4, 2, 0), (3, 0, 0), (0, 0, 0)]],
    "concave": [CONCAVE],
    "star": [STAR],
    "bowtie": [BOWTIE],
    "hole_ccw": [SQUARE, HOLE],
    "hole_cw": [SQUARE, HOLE[::-1]],
    "overlapping": [SQUARE, [(2, 2, 0), (6, 2, 0), (6, 6, 0), (2, 6, 0)]],
    "nested_three": [SQUARE, [(0.5, 0.5, 0), (3.5, 0.5, 0), (3.5, 3.5, 0), (0.5, 3.5, 0)], HOLE],
    "star_and_hole": [STAR, [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]],
    "same_contour_twice": [SQUARE, SQUARE],
    "collinear": [[(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0), (3, 2, 0), (0, 2, 0)]],
    "all_on_a_line": [[(0, 0, 0), (1, 1, 0), (2, 2, 0), (3, 3, 0)]],
    "duplicates": [[(0, 0, 0), (0, 0, 0), (3, 0, 0), (3, 0, 0), (3, 3, 0), (0, 3, 0), (0, 0, 0)]],
    "one_point": [[(1, 1, 0), (1, 1, 0), (1, 1, 0)]],
    "two_vertices": [[(0, 0, 0), (1, 0, 0)]],
    "one_vertex": [[(0, 0, 0)]],
    "empty_contour": [[], SQUARE, []],
    "nothing": [],
    "zero_area_spike": [
        [(0, 0, 0), (4, 0, 0), (4, 4, 0), (2, 4, 0), (2, 7, 0), (2, 4, 0), (0, 4, 0)]
    ],
    "touching_vertex": [[(0, 0, 0), (2, 0, 0), (1, 1, 0)], [(1, 1, 0), (2, 2, 0), (0, 2, 0)]],
    "edge_through_vertex": [[(0, 0, 0), (4, 0, 0), (2, 2, 0)], [(2, 2, 0), (0, 4, 0), (4, 4, 0)]],
    "spiral": [_circle(24, 3.0, turns=3)],
    "circle_of_120": [_circle(120, 5.0)],  # more than libGLU's cache of 100 vertices
    "circle_and_hole_of_60": [_circle(60, 5.0), _circle(60, 2.0, 0.5, 0.25)[::-1]],
    "fractional": [[(0.1, 0.2, 0), (3.3, 0.7, 0), (1.9, 2.9, 0), (2.2, -1.3, 0), (0.4, 2.5, 0)]],
    "xz_plane": [[(0, 0, 0), (3, 0, 1), (1, 0, 4), (2, 0, -2)]],
    "yz_plane": [[(0, 0, 0), (0, 3, 1), (0, 1, 4), (0, 2, -2), (0, -1, 1)]],
    "tilted": [
        [(0, 0, 0), (3, 0, 1), (3, 3, 2), (0, 3, 1)],
        [(1, 1, 0.5), (2, 1, 0.8), (1.5, 2, 1)],
    ],
    "huge": [[(0, 0, 0), (2e151, 0, 0), (1, 1, 0), (0, -3e151, 0)]],
}


def hand_made_cases() -> list[dict]:
    """Every shape under every winding rule with combine callbacks (boundary only too, and
    with edge flags and the _DATA forms); normals given; the properties' bad values and the
    state machine's missing calls."""
    cases = []
    for name, contours in SHAPES.items():
        for rule in RULES:
            for style, boundary in (("plain", False), ("plain", True), ("edge", False)):
                case = {"contours": contours, "rule": "GLU_TESS_WINDING_" + rule}
                cases.append(case | {"name": name, "style": style, "boundary": boundary})
        cases.append({"name": name, "contours": contours, "style": "data"})
        cases.append({"name": name, "contours": contours, "style": "glu10"})
        cases.append({"name": name, "contours": contours, "style": "glu10data"})
        cases.append({"name": name, "contours": contours, "style": "nocombine"})
    for normal in [(0, 0, 1), (0, 0, -1), (1, 0, 0), (0, -1, 0), (1, 1, 1), (0, 0, 1e-300)]:
        for name in ("convex", "concave", "star", "hole_cw", "xz_plane", "tilted"):
            for rule in ("ODD", "POSITIVE", "NEGATIVE"):
                case = {"name": name, "contours": SHAPES[name], "normal": normal}
                cases.append(case | {"rule": "GLU_TESS_WINDING_" + rule})
    for which, value in [
        ("GLU_TESS_TOLERANCE", 0.5),
        ("GLU_TESS_TOLERANCE", 1.0),
        ("GLU_TESS_TOLERANCE", 2.0),
        ("GLU_TESS_TOLERANCE", -0.1),
        ("GLU_TESS_TOLERANCE", float("nan")),
        ("GLU_TESS_WINDING_RULE", 100131.0),
        ("GLU_TESS_WINDING_RULE", 100130.5),
        ("GLU_TESS_WINDING_RULE", 100135),  # not a rule: libGLU sets BOUNDARY_ONLY
        ("GLU_TESS_WINDING_RULE", 0),
        ("GLU_TESS_WINDING_RULE", -1),
        ("GLU_TESS_WINDING_RULE", 2.0**32 + 100130),
        ("GLU_TESS_WINDING_RULE", float("nan")),
        ("GLU_TESS_WINDING_RULE", float("inf")),
        ("GLU_TESS_BOUNDARY_ONLY", 0.25),
        ("GLU_TESS_BOUNDARY_ONLY", 0),
        (100143, 1),
        (5, 0),
    ]:
        for style in ("plain", "data"):
            case = {"name": "property", "contours": SHAPES["hole_cw"], "style": style}
            cases.append(case | {"properties": [(which, value)]})
    for skip in ["begin_polygon", "begin_contour", "end_contour", "end_polygon"]:
        for style in ("plain", "data"):
            for shape in ("convex", "hole_cw"):
                case = {"name": "missing " + skip, "contours": SHAPES[shape], "style": style}
                cases.append(case | {"skip": [skip]})
    return cases


def conventions(gl) -> list:
    """PyOpenGL's conventions around the callbacks: None for each callback, names it has
    no callback type for, a vertex of the wrong size, combine callbacks that return None or
    raise, an error callback that calls sys.exit, the GL entry points as callbacks
    (glBegin, glVertex3dv, glEnd, glEdgeFlag, under GL_FEEDBACK so that the vertices come
    back), gluGetTessProperty's defaults."""
    glu = _glu(gl)
    log: list = []

    def attempt(function, *args):
        try:
            result = function(*args)
        except Exception as exc:  # the kind of error, as PyOpenGL raises it
            log.append(("raised", type(exc).__name__))
            return None
        return result

    tess = glu.gluNewTess()
    log.append([glu.gluGetTessProperty(tess, getattr(glu, "GLU_TESS_" + n)) for n in
                ("WINDING_RULE", "BOUNDARY_ONLY", "TOLERANCE")])  # fmt: skip
    for which in range(100100, 100112):
        attempt(glu.gluTessCallback, tess, which, None)
    for which in (100112, 100099, glu.GLU_CW):
        attempt(glu.gluTessCallback, tess, which, print)
    attempt(glu.gluTessCallback, tess, glu.GLU_TESS_VERTEX, 5)
    attempt(glu.gluTessBeginPolygon, tess, None)
    attempt(glu.gluTessBeginContour, tess)
    attempt(glu.gluTessVertex, tess, (1, 2), 0)
    attempt(glu.gluTessVertex, tess, (1, 2, 3, 4), 0)
    attempt(glu.gluTessEndContour, tess)
    attempt(glu.gluTessEndPolygon, tess)
    glu.gluDeleteTess(tess)

    def run(combine_result, data_form: bool, raises: bool = False) -> None:
        tess = glu.gluNewTess()
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda mode: log.append(("begin", mode)))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: log.append(("vertex", v)))
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda code: log.append(("error", code)))

        def combine(coords, data, weights, *polygon):
            log.append(("combine", _plain(coords), data, _plain(weights), *polygon))
            if raises:
                raise RuntimeError("a failing combine callback")
            return combine_result

        which = glu.GLU_TESS_COMBINE_DATA if data_form else glu.GLU_TESS_COMBINE
        glu.gluTessCallback(tess, which, combine)
        glu.gluTessBeginPolygon(tess, {"polygon": 1})
        glu.gluTessBeginContour(tess)
        for i, point in enumerate(BOWTIE):
            glu.gluTessVertex(tess, np.array(point, np.float32), ("v", i))
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)

    run(None, False)
    run(7, True)
    run("unused", False, raises=True)

    def leave(code):
        log.append(("error", code))
        sys.exit(3)  # under ctypes, printed and ignored: the program goes on

    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, leave)
    glu.gluTessBeginContour(tess)
    glu.gluTessEndPolygon(tess)
    log.append("went on")

    buffer = gl.glFeedbackBuffer(4096, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(tess, glu.GLU_TESS_END, gl.glEnd)
    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda coords, data, weights: coords)
    for edge_flags in (False, True):
        if edge_flags:
            glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)
        glu.gluTessBeginPolygon(tess, None)
        for contour in (STAR, [(x / 4, y / 4, 0) for x, y, _ in HOLE]):
            glu.gluTessBeginContour(tess)
            for point in contour:
                scaled = [c / 4 for c in point]
                glu.gluTessVertex(tess, scaled, scaled)
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
    gl.glRenderMode(gl.GL_RENDER)
    values = np.asarray(buffer)
    log.append(("feedback", _plain(values[: np.flatnonzero(values).max() + 1])))
    return log


def property_memory(gl) -> list:
    """gluGetTessProperty writing into the memory given: a GLdouble, a numpy array."""
    import ctypes

    glu = _glu(gl)
    tess = glu.gluNewTess()
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_NEGATIVE)
    scalar, array = ctypes.c_double(-1.0), np.full(2, -1.0)
    returned = [glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE, scalar)]
    returned.append(glu.gluGetTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, array))
    return [returned, scalar.value, array.tolist()]

"""Probes of GLU's polygon tessellator, run on glemu.GLU and on libGLU 9.0 through PyOpenGL
4.0 (tests/test_glu_tess.py). ``record`` tessellates each case and returns every callback
the tessellator made, in order, with its arguments as plain data: the vertex data are the
input vertices' indices (and the combine callback's results, numbered), so glemu and
libGLU must agree on the primitives, the vertices and their order, the edge flags, and each
combine call's coordinates, vertices and weights (to the bit)."""

from __future__ import annotations

import random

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
    "nocombine" (no combine callback), "glu10" (GLU 1.0's names)."""
    combined = []

    def combine(coords, data, weights, *polygon):
        combined.append(len(combined))
        log.append(("combine", _plain(coords), _plain(data), _plain(weights), *polygon))
        return ("new", combined[-1])

    if style == "data":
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
    if case.get("style") == "glu10":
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

"""glemu.GLU's polygon tessellator against SGI libGLU 9.0's, through PyOpenGL 4.0 on Mesa:
tests/probes_tess.py runs the same tessellations on both and records every callback with
its arguments.

The records must be equal as their reprs are (every float to the bit, NaN equal to NaN):
the primitives, the vertices in order, the edge flags, each combine call's coordinates,
vertex data and weights, the errors and the properties read back. The cases are hand-made
shapes (convex, concave, stars, holes, overlaps, collinear and duplicate vertices, more
vertices than libGLU caches, planes off the axes, coordinates beyond GLU_TESS_MAX_COORD)
under each winding rule, boundary only, with edge flags, the _DATA forms and GLU 1.0's
calls, with normals given, bad property values and missing calls; then random contours on
a small integer grid, where vertices coincide and edges overlap and cross all the time;
then PyOpenGL's conventions (None callbacks, the combine callback's results, GL entry
points as callbacks drawing into feedback).
"""

from __future__ import annotations

import pytest
from differential.generator import SELECTS
from probes_tess import (
    RULES,
    SHAPES,
    conventions,
    hand_made_cases,
    property_memory,
    random_cases,
    record,
)

import glemu
import glemu.GL as gl
import glemu.GLU as glu


def _describe(case: dict) -> str:
    keys = ("name", "rule", "style", "boundary", "normal", "properties", "skip")
    return " ".join(f"{k}={case[k]}" for k in keys if k in case) or repr(case)[:200]


def assert_same_records(mesa, cases: list[dict]) -> None:
    ours = record(gl, cases)
    (theirs,) = mesa.run_each("probes_tess:record", [(cases,)])
    differing = [
        (case, a, b) for case, a, b in zip(cases, ours, theirs, strict=True) if repr(a) != repr(b)
    ]
    details = []
    for case, a, b in differing[:4]:
        pairs = enumerate(zip(a, b, strict=False))
        first = next((i for i, (x, y) in pairs if repr(x) != repr(y)), min(len(a), len(b)))
        details.append(
            f"{_describe(case)}: {len(a)} and {len(b)} calls, from call {first}:\n"
            f"  glemu  {a[first : first + 3]!r:.400}\n  libGLU {b[first : first + 3]!r:.400}"
        )
    assert not differing, f"{len(differing)} of {len(cases)} differ:\n" + "\n".join(details)


def test_hand_made_polygons_are_tessellated_as_libglu_does(mesa):
    cases = hand_made_cases()
    assert len(cases) > 700
    assert_same_records(mesa, cases)


@pytest.mark.parametrize("seed", [1, 2])
def test_random_polygons_are_tessellated_as_libglu_does(mesa, seed):
    assert_same_records(mesa, random_cases(300, seed))


@pytest.mark.skipif(  # (3.1's callback wrappers differ from 4.0's, which glemu follows)
    not SELECTS, reason="PyOpenGL 3.1's tessellator callback conventions differ from 4.0's"
)
def test_pyopengl_s_callback_conventions(mesa):
    glemu.Context(16, 16).make_current()
    ours = conventions(gl)
    theirs = mesa.run("probes_tess:conventions")
    assert repr(ours) == repr(theirs)
    assert property_memory(gl) == mesa.run("probes_tess:property_memory")


def test_the_records_see_what_they_should():
    """The probes can fail: the records hold the primitives, the combine calls (coordinates
    and weights), the edge flags and the errors the cases are made to produce."""
    cases = [
        {"contours": SHAPES["star"], "rule": "GLU_TESS_WINDING_" + rule, "style": "edge"}
        for rule in RULES
    ]
    cases.append({"contours": SHAPES["bowtie"], "style": "nocombine"})
    logs = record(gl, cases)
    odd, nonzero, positive, negative, geq_two, missing = logs
    vertices = lambda log: len([e for e in log if e[0] == "vertex"])  # noqa: E731
    for log in logs[:5]:  # the pentagram's five crossings, each split between two edges
        combines = [e for e in log if e[0] == "combine"]
        assert len(combines) == 5 and all(sum(c[3]) == pytest.approx(1) for c in combines)
    assert [e for e in odd if e[0] == "begin"] == [("begin", gl.GL_TRIANGLES)]
    assert ("edge", 0) not in odd and ("edge", 1) in nonzero and ("edge", 0) in nonzero
    assert (vertices(odd), vertices(nonzero), vertices(geq_two)) == (15, 24, 9)
    assert positive == nonzero != odd  # the star winds +1 and +2: both count as positive
    assert vertices(negative) == 0
    assert missing == [("error", glu.GLU_TESS_NEED_COMBINE_CALLBACK)]


def test_a_tessellator_is_pyopengl_s():
    tess = glu.gluNewTess()
    assert isinstance(tess, glu.GLUtesselator) and glu.GLUtesselatorObj is glu.GLUtesselator
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_ODD
    with pytest.raises(TypeError):
        glu.gluTessBeginPolygon(tess)  # PyOpenGL's takes the polygon data, None or not
    with pytest.raises(TypeError):
        glu.gluTessVertex(None, (0, 0, 0))
    with pytest.raises(TypeError):
        glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE * 1.0, 1)  # a GLenum
    seen = []
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, seen.append)
    tess.gluTessBeginPolygon(None)  # PyOpenGL's GLUtesselator has the two as methods
    glu.gluTessBeginContour(tess)
    for i, point in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        tess.gluTessVertex(point, i)
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    assert seen == [0, 1, 2]
    assert glu.gluDeleteTess(tess) is None


def test_nan_coordinates_draw_nothing_through_the_sweep():
    """libGLU's sweep crashes on some NaN vertices (a segfault, seen with a NaN in a
    second contour): glemu draws nothing for a polygon that reaches the sweep with one,
    whatever the rule, and tessellates the next polygon as usual."""
    nan = float("nan")
    square = [(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0)]
    broken = {"contours": [square, [(nan, 1, 0), (2, 2, 0), (1, 3, nan)]]}
    cases = [broken | {"rule": "GLU_TESS_WINDING_" + rule, "style": "edge"} for rule in RULES]
    cases.append(broken | {"boundary": True})
    cases.append({"contours": [square], "style": "edge"})
    *nothing, square_drawn = record(gl, cases)
    assert nothing == [[]] * 6
    assert [e[0] for e in square_drawn].count("vertex") == 6

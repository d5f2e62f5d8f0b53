"""glemu.GLU's NURBS curves against SGI libGLU 9.0's, through PyOpenGL 4.0 on Mesa:
tests/probes_nurbs.py draws the same curves on both under GL_FEEDBACK and records what
comes back, and the callbacks of GLU_NURBS_TESSELLATOR mode.

The records must be equal as their reprs are (every float to the bit): the feedback holds
every line segment of libGLU's glEvalMesh1 calls, so the number of segments of each span
(from the sampling method, the tolerance and GLU_U_STEP, with the subdivisions) and the
Bezier control points after knot insertion must be libGLU's; then the GLU errors the
error callback got, the GL errors left, the maps left enabled. The cases are every curve
(Bezier, uniform and clamped B-splines with inner multiple knots, orders 2 to 8, a rational
circle, a stride wider than the point) under each sampling method at several tolerances
and views, culling, sampling matrices loaded by hand, and the calls' order and errors.
"""

from __future__ import annotations

import pytest
from differential.generator import SELECTS
from probes_nurbs import (
    curve_cases,
    draw,
    draw_surface,
    properties,
    random_surface_cases,
    random_trimmed_fill_cases,
    surface_cases,
    tessellate,
    tessellate_cases,
    trimmed_fill_cases,
    trimmed_fill_tessellate_cases,
)

import glemu
import glemu.GL as gl


def _compare(mesa, probe, cases: list) -> None:
    theirs = mesa.run_each(f"probes_nurbs:{probe.__name__}", [(c,) for c in cases], 64, 64)
    ours = []
    for case in cases:
        glemu.Context(64, 64).make_current()
        ours.append(probe(gl, case))
    differing = [
        f"{case}:\n  glemu  {a!r:.300}\n  libGLU {b!r:.300}"
        for case, a, b in zip(cases, ours, theirs, strict=True)
        if repr(a) != repr(b)
    ]
    assert not differing, f"{len(differing)} of {len(cases)} differ:\n" + "\n".join(differing[:4])


# Under PyOpenGL 3.1.10 the reference side cannot run these: its glRenderMode fails on
# leaving GL_FEEDBACK (tests/differential/generator.py: SELECTS), and its gluGetNurbsProperty
# and callback wrappers take other arguments than 4.0's, which glemu follows.
_PYOPENGL_31 = pytest.mark.skipif(
    not SELECTS, reason="PyOpenGL 3.1's feedback and NURBS wrappers differ from 4.0's"
)


@_PYOPENGL_31
def test_curves_are_drawn_as_libglu_draws_them(mesa):
    _compare(mesa, draw, curve_cases())


@_PYOPENGL_31
def test_surfaces_are_drawn_as_libglu_draws_them(mesa):
    _compare(mesa, draw_surface, surface_cases())


@_PYOPENGL_31
def test_random_surfaces_are_drawn_as_libglu_draws_them(mesa):
    _compare(mesa, draw_surface, random_surface_cases(30))


@_PYOPENGL_31
def test_tessellator_mode_callbacks_are_libglu_s(mesa):
    _compare(mesa, tessellate, tessellate_cases())


@_PYOPENGL_31
def test_trimmed_regions_are_filled_as_libglu_fills_them(mesa):
    _compare(mesa, draw_surface, trimmed_fill_cases())
    _compare(mesa, draw_surface, random_trimmed_fill_cases(24))
    _compare(mesa, tessellate, trimmed_fill_tessellate_cases())


@_PYOPENGL_31
def test_properties_and_errors_are_libglu_s(mesa):
    glemu.Context(16, 16).make_current()
    ours = properties(gl)
    theirs = mesa.run("probes_nurbs:properties")
    differing = [(a, b) for a, b in zip(ours, theirs, strict=True) if repr(a) != repr(b)]
    assert not differing, differing[:4]


def test_the_records_see_what_they_should():
    """The probes can fail: the feedback holds the segments, more for a smaller tolerance;
    the errors are recorded."""
    glemu.Context(64, 64).make_current()
    coarse = draw(gl, {"steps": ["begin", "circle", "end"]})
    glemu.Context(64, 64).make_current()
    fine_case = {"steps": ["begin", "circle", "end"], "properties": [("GLU_SAMPLING_TOLERANCE", 2)]}
    fine = draw(gl, fine_case)
    assert 0 < len(coarse[3]) < len(fine[3])
    assert coarse[3][0] in (gl.GL_LINE_TOKEN, gl.GL_LINE_RESET_TOKEN)
    glemu.Context(64, 64).make_current()
    assert draw(gl, {"steps": ["begin", "end", "end"]})[0] == [100259, 100257]
    glemu.Context(64, 64).make_current()
    log = tessellate(gl, {"curves": [("bezier", "3")]})
    assert log[0] == ("b", gl.GL_LINE_STRIP) and log[1][0] == "VERTEX" and log[-3] == ("e",)

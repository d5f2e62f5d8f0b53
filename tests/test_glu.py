"""glemu.GLU against SGI libGLU 9.0 (through PyOpenGL on Mesa).

Quadrics vertex by vertex: libGLU's come back through Mesa's feedback mode; glemu.GLU's
calls are recorded by a GL namespace of our own and put through the same steps in the test
(identity matrices, the viewport that maps x and y unchanged, Mesa's split of strips and
fans into triangles and segments, lighting by three axis lights that make a color of the
normal). Then images of lit quadrics and GLU's matrices, projections, errors and strings.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import assert_matches_mesa, assert_same_observations, plain, run_glemu
from scenes_glu import (
    ACCEPTED_QUADRICS,
    FEEDBACK_PASSES,
    INVALID_QUADRICS,
    QUADRIC_CASES,
    SCENES,
    SHAPES,
    STALE_NORMAL,
    STYLES,
    configure_quadric,
)

import glemu
import glemu.GLU as glu
from glemu.core import enums as E
from glemu.GLU import quadrics

_SHAPE_FUNCTIONS = {
    "gluSphere": quadrics.sphere,
    "gluCylinder": quadrics.cylinder,
    "gluDisk": quadrics.disk,
    "gluPartialDisk": quadrics.partial_disk,
}

# Feedback tokens; Mesa marks every segment GL_LINE_TOKEN, never GL_LINE_RESET_TOKEN.
_POINT, _LINE, _POLYGON = E.GL_POINT_TOKEN, E.GL_LINE_TOKEN, E.GL_POLYGON_TOKEN

# libGLU's values are floats, and glemu's should be the same floats: the coordinate a pass
# puts in window x comes back exact. Window y is flipped about the 16-pixel buffer and back
# (a float spacing there is 1.9e-6), window z rounds z / 2 + 1/2, lighting rounds in float.
_TOLERANCE = {"exact": 0.0, "y": 2e-6, "z": 1e-7, "w": 0.0, "color": 0.0, "texcoord": 0.0}
_COLUMNS = {
    "exact": slice(0, 1),
    "y": slice(1, 2),
    "z": slice(2, 3),
    "w": slice(3, 4),
    "color": slice(4, 8),
    "texcoord": slice(8, 12),
}


class Recorder:
    """A GL namespace that records what glemu.GLU's quadrics call: primitives of vertices
    (position, the current normal, the current texture coordinates)."""

    def __init__(self, normal: tuple[float, float, float]) -> None:
        self.normal = normal
        self.texcoord = (0.0, 0.0)
        self.primitives: list[tuple[int, list]] = []
        self.calls = 0
        self._open: list | None = None

    def glBegin(self, mode: int) -> None:  # noqa: N802 - GL's names
        assert self._open is None, "glBegin inside glBegin"
        self.calls += 1
        self._open = []
        self.primitives.append((mode, self._open))

    def glEnd(self) -> None:  # noqa: N802
        assert self._open is not None, "glEnd without glBegin"
        self.calls += 1
        self._open = None

    def glNormal3f(self, x: float, y: float, z: float) -> None:  # noqa: N802
        self.calls += 1
        self.normal = (x, y, z)

    def glTexCoord2f(self, s: float, t: float) -> None:  # noqa: N802
        self.calls += 1
        self.texcoord = (s, t)

    def glVertex3f(self, x: float, y: float, z: float) -> None:  # noqa: N802
        assert self._open is not None, "glVertex3f outside glBegin/glEnd"
        for value in (x, y, z, *self.normal, *self.texcoord):  # the floats C passes
            assert isinstance(value, float) and (np.float32(value) == value or math.isnan(value))
        self.calls += 1
        self._open.append(((x, y, z), self.normal, self.texcoord))


def _record(function: str, args: tuple, quad: quadrics.GLUQuadric) -> Recorder:
    recorder = Recorder(STALE_NORMAL)
    _SHAPE_FUNCTIONS[function](recorder, quad, *args)
    assert recorder._open is None, "a primitive was left open"
    return recorder


def _feedback_vertex(vertex, sign: float, permutation: tuple[int, int, int]) -> tuple:
    """A vertex as Mesa's feedback reports it in a pass: window x, y = the permuted object
    coordinates, window z = the third one / 2 + 1/2; the color lit by the axis lights
    (max(0, sign * n) for each component of the normal); texture coordinates (s, t, 0, 1)."""
    position, normal, (s, t) = vertex
    x, y, z = (position[k] for k in permutation)
    red, green, blue = (min(max(sign * n, 0.0), 1.0) for n in normal)
    return (x, y, z * 0.5 + 0.5, 1.0, red, green, blue, 1.0, s, t, 0.0, 1.0)


def _as_feedback(primitives: list, sign: float, permutation=(0, 1, 2)) -> list:
    """Mesa's points, segments and triangles for glemu's primitives, in Mesa's order and
    vertex order (measured with Mesa 22.3: a quad strip's quad a b d c gives c a d, a b d)."""
    out = []
    for mode, vertices in primitives:
        v = [_feedback_vertex(vertex, sign, permutation) for vertex in vertices]
        if mode == E.GL_POINTS:
            out += [(_POINT, [p]) for p in v]
        elif mode == E.GL_LINE_STRIP:
            out += [(_LINE, [a, b]) for a, b in zip(v, v[1:], strict=False)]
        elif mode == E.GL_TRIANGLE_FAN:
            out += [(_POLYGON, [v[0], b, c]) for b, c in zip(v[1:], v[2:], strict=False)]
        elif mode == E.GL_QUAD_STRIP:
            for k in range(0, len(v) - 3, 2):
                a, b, c, d = v[k : k + 4]
                out += [(_POLYGON, [c, a, d]), (_POLYGON, [a, b, d])]
        else:
            raise AssertionError(f"unexpected primitive mode {mode:#x}")
    return out


def _color_tolerance(function: str, args: tuple, style: str, normals: str, texture: bool):
    """0 (the lit colors are exact: n . (1, 0, 0) = n_x), or what libGLU leaves undefined:
    for flat normals in GLU_POINT and GLU_SILHOUETTE it reads normal caches it never filled
    (quad.c sets needCache2 for GLU_LINE only), so its normals there are whatever its stack
    held (None: colors not compared); a filled sphere without texture coordinates takes
    the -z pole's smooth normal from the slice cache at index stacks, unfilled when stacks >
    slices, times sin(float(pi)) = -8.7e-8."""
    if function in ("gluSphere", "gluCylinder") and normals == "GLU_FLAT":
        if style in ("GLU_POINT", "GLU_SILHOUETTE"):
            return None
    if function == "gluSphere" and style == "GLU_FILL" and normals == "GLU_SMOOTH":
        _, slices, stacks = args
        if stacks > slices and not texture:
            return 1e-6
    return 0.0


def _compare_feedback(ours: list, theirs: list, color_tolerance: float | None, label: str) -> dict:
    """Token by token and vertex by vertex; the largest difference of each attribute."""
    tokens = [_LINE if t == E.GL_LINE_RESET_TOKEN else t for t, _ in theirs]
    assert [t for t, _ in ours] == tokens, (
        f"{label}: the primitives differ ({len(ours)} ours, {len(theirs)} libGLU's)"
    )
    assert [len(v) for _, v in ours] == [len(v) for _, v in theirs], (
        f"{label}: polygon sizes differ"
    )
    worst = dict.fromkeys(_TOLERANCE, 0.0)
    if not ours:
        return worst
    a = np.array([v for _, vs in ours for v in vs], dtype=np.float64)
    b = np.array([v for _, vs in theirs for v in vs], dtype=np.float64)
    tolerances = dict(_TOLERANCE, color=color_tolerance)
    for name, columns in _COLUMNS.items():
        if tolerances[name] is None:
            continue
        difference = np.abs(a[:, columns] - b[:, columns])
        assert not np.isnan(difference).any(), f"{label}: NaN {name}s"
        worst[name] = float(difference.max())
        where = np.unravel_index(difference.argmax(), difference.shape)
        assert worst[name] <= tolerances[name], (
            f"{label}: {name} differs by {worst[name]:.3g} at vertex {where[0]}: "
            f"ours {a[where[0]]}, libGLU's {b[where[0]]}"
        )
    return worst


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def libglu_feedback(mesa):
    return mesa.run("scenes_glu:libglu_feedback")


@pytest.mark.parametrize("style", STYLES)
@pytest.mark.parametrize("shape", sorted(SHAPES))
def test_quadric_vertices_match_libglu(libglu_feedback, shape, style):
    """One shape in one style, with every normals mode, orientation and texture setting."""
    function, args = SHAPES[shape]
    worst = dict.fromkeys(_TOLERANCE, 0.0)
    vertices = 0
    for case in (case for case in QUADRIC_CASES if case[:2] == (shape, style)):
        _, _, normals, orientation, texture = case
        quad = glu.gluNewQuadric()
        configure_quadric(glu, quad, style, normals, orientation, texture)
        color_tolerance = _color_tolerance(function, args, style, normals, texture)
        primitives = _record(function, args, quad).primitives
        for (sign, permutation), theirs in zip(FEEDBACK_PASSES, libglu_feedback[case], strict=True):
            ours = _as_feedback(primitives, sign, permutation)
            label = f"{case} pass {sign, permutation}"
            found = _compare_feedback(ours, theirs, color_tolerance, label)
            worst = {k: max(worst[k], found[k]) for k in worst}
            vertices += sum(len(v) for _, v in ours)
    assert vertices > 0
    print(f"{shape} {style}: {vertices} feedback vertices, largest differences {worst}")


def test_default_quadric_matches_libglu(mesa):
    """gluNewQuadric's state (GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture) is libGLU's."""
    theirs = mesa.run("scenes_glu:quadric_defaults_draw_a_smooth_filled_sphere")
    ours = _as_feedback(_record("gluSphere", (0.5, 3, 2), glu.gluNewQuadric()).primitives, 1.0)
    _compare_feedback(ours, theirs, 0.0, "defaults")


def test_refused_quadrics_draw_nothing(mesa):
    """libGLU draws nothing for the calls it refuses; neither does glemu.GLU (no GL call)."""
    assert set(mesa.run("scenes_glu:libglu_feedback_of_invalid_quadrics").values()) == {0}
    for label, (function, args) in INVALID_QUADRICS.items():
        codes: list[int] = []
        quad = glu.gluNewQuadric()
        glu.gluQuadricCallback(quad, glu.GLU_ERROR, codes.append)
        assert _record(function, args, quad).calls == 0, label
        assert codes == [glu.GLU_INVALID_VALUE], label


@pytest.mark.parametrize("label", sorted(ACCEPTED_QUADRICS))
def test_nan_and_huge_quadrics_are_drawn_without_a_crash(label):
    """NaN passes libGLU's tests (they are comparisons), so NaN vertices are drawn, by
    glemu's pipeline too; so are the 239 slices of counts beyond libGLU's caches."""
    function, args = ACCEPTED_QUADRICS[label]
    assert _record(function, args, glu.gluNewQuadric()).primitives
    glemu.Context(16, 16).make_current()
    getattr(glu, function)(glu.gluNewQuadric(), *args)


@pytest.mark.parametrize("name", sorted(SCENES))
def test_glu_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    assert_matches_mesa(mesa, f"scenes_glu:{name}", width, height)


def test_matrix_helpers_match_libglu(mesa):
    """gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix leave Mesa's matrices, float
    for float."""
    name = "scenes_glu:matrix_helpers"
    assert plain(run_glemu(name)) == plain(mesa.run(name))


def test_projections_match_libglu(mesa):
    """In double, summed in libGLU's order: the same doubles (and the same failures)."""
    name = "scenes_glu:projections"
    assert plain(run_glemu(name)) == plain(mesa.run(name))


@pytest.mark.parametrize("probe", ["quadric_errors", "error_strings", "glu_namespace"])
def test_glu_probe_matches_libglu(mesa, probe):
    name = f"scenes_glu:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


def test_wrong_arguments_raise_instead_of_crashing():
    """libGLU would dereference NULL (PyOpenGL passes None through); glemu raises."""
    with pytest.raises(TypeError):
        glu.gluSphere(None, 1.0, 8, 8)
    with pytest.raises(TypeError):
        glu.gluQuadricNormals(object(), glu.GLU_FLAT)
    with pytest.raises(TypeError):
        glu.gluCylinder(glu.gluNewQuadric(), 1.0, 1.0, 1.0, 8.5, 2)
    with pytest.raises(ValueError):
        glu.gluPickMatrix(1.0, 1.0, 2.0, 2.0, (0, 0, 8))
    with pytest.raises(ValueError):
        glu.gluQuadricCallback(glu.gluNewQuadric(), glu.GLU_BEGIN, print)

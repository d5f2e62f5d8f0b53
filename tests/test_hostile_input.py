"""Hostile input: drawn as Mesa draws it, never a crash, a hang or an out-of-bounds write
(the suite runs once more with NUMBA_BOUNDSCHECK=1 in test_boundscheck.py)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, render_glemu
from scenes_hostile import SCENES

import glemu
import glemu.GL as gl

# Scenes where Mesa's float32 clipping loses the geometry, so glemu is held to the
# mathematically exact image instead (conformance/MESA_DEVIATIONS.md, GL 2.1 section 2.12).
PRECISION_BOUND = {"huge_coordinates", "w_near_and_below_zero"}


@pytest.mark.parametrize("name", sorted(set(SCENES) - PRECISION_BOUND))
def test_hostile_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    assert_matches_mesa(mesa, f"scenes_hostile:{name}", width, height)


def _barycentric_color(corners, point):
    """The color at ``point`` of a triangle colored red, green, blue at ``corners``."""
    matrix = np.array([[x for x, _ in corners], [y for _, y in corners], [1.0, 1.0, 1.0]])
    weights = np.linalg.solve(matrix, np.array([point[0], point[1], 1.0]))
    return np.rint(weights * 255).astype(int).tolist()


def _pixel(image, x, y):
    """RGB at GL window pixel (x, y), counted from the bottom-left."""
    return image[image.shape[0] - 1 - y, x, :3].astype(int).tolist()


def _close(actual, expected):
    return max(abs(a - b) for a, b in zip(actual, expected, strict=True)) <= 2


def test_huge_coordinates_draw_the_exact_geometry():
    """Triangles with vertices at 1e30 and 3e38: the clipped pieces keep their shape.
    Outside the quadrant x, y > -0.9 only the first, window-covering triangle shows, with
    its color at the window (weights 1/4, 1/4, 1/2); inside it, the last triangle, whose
    two far vertices weigh nothing here: blue."""
    image = render_glemu("scenes_hostile:huge_coordinates", 48, 48)
    first = _barycentric_color([(-1e30, -1e30), (1e30, -1e30), (0, 1e30)], (0, 0))
    assert first == [64, 64, 128]
    for x, y in ((0, 0), (47, 0), (0, 47), (1, 30)):
        assert _close(_pixel(image, x, y), first), (x, y)
    for x, y in ((24, 24), (47, 47), (5, 40), (40, 5)):
        assert _close(_pixel(image, x, y), [0, 0, 255]), (x, y)


def test_vertices_at_w_zero_and_tiny_w():
    """A vertex (0, 0, 0, 0) makes its triangle degenerate (nothing drawn); a triangle
    with w = 1e-30 at all three vertices covers the whole window with the color of the
    clip-space origin; triangles with w < 0 everywhere are outside."""
    image = render_glemu("scenes_hostile:w_near_and_below_zero", 48, 48)
    expected = _barycentric_color([(-0.5, -0.5), (0.6, -0.4), (0.1, 0.7)], (0, 0))
    for x, y in ((0, 0), (47, 0), (0, 47), (47, 47), (40, 30), (2, 24)):
        assert _close(_pixel(image, x, y), expected), (x, y)


def test_largest_context_renders():
    """A 16384 x 16384 context (Mesa's largest viewport) takes a clear and a triangle."""
    context = glemu.Context(16384, 16384)
    context.make_current()
    gl.glClearColor(0, 0, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(-0.999, -1)
    gl.glVertex2f(-1, -0.999)
    gl.glEnd()
    color = context.framebuffer.color
    assert color[-1, 0].tolist() == [255, 0, 0, 255]  # bottom-left corner, red
    assert color[0, -1].tolist() == [0, 0, 255, 255]  # top-right corner, the clear color
    assert int((color[-20:, :20, 0] == 255).sum()) > 0
    del context, color


@pytest.mark.parametrize("size", [0, -1, 16385])
def test_context_size_out_of_range_is_refused(size):
    with pytest.raises(ValueError, match="context size"):
        glemu.Context(size, 8)


def test_nothing_outside_the_viewport_is_written():
    context = glemu.Context(32, 32)
    context.make_current()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(8, 4, 10, 12)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 1, 1)
    for x, y in ((-50, -50), (50, -50), (50, 50), (-50, 50)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    written = context.framebuffer.color[:, :, 0] > 0
    rows, cols = np.nonzero(written)
    assert (cols.min(), cols.max(), 31 - rows.max(), 31 - rows.min()) == (8, 17, 4, 15)


def test_non_finite_matrices_raise_no_warnings():
    """Infinite and huge matrix arguments give GL's undefined results, never a numpy warning
    (a program run with warnings as errors would stop). Found by the differential tester."""
    import warnings

    import glemu
    from glemu import GL as gl

    context = glemu.Context(16, 16)
    context.make_current()
    inf = float("inf")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1e38, 1e38, -1, 1, 1e-38, 3e38)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, inf, 0)
        gl.glRotatef(1e38, 1e38, 1e38, 1)
        gl.glScalef(inf, 0, 1)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (inf, 0, 0, 0))
        gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_POSITION)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        context.read_rgba()


def test_waiting_batches_are_bounded():
    """Triangle batches wait to be drawn together (glemu.primitive.deferred), but a program
    that never reads back does not make them pile up: past MAX_DEFERRED_VERTICES they are drawn."""
    import glemu
    from glemu import GL as gl
    from glemu.primitive.deferred import MAX_DEFERRED_VERTICES

    context = glemu.Context(8, 8)
    context.make_current()
    batch = 3000
    for _ in range(2 * MAX_DEFERRED_VERTICES // batch + 1):
        gl.glBegin(gl.GL_TRIANGLES)
        for _ in range(batch // 3):
            gl.glVertex2f(-1, -1)
            gl.glVertex2f(1, -1)
            gl.glVertex2f(-1, 1)
        gl.glEnd()
        assert context.deferred_vertices <= MAX_DEFERRED_VERTICES
    assert context.read_rgb()[7, 0].tolist() == [255, 255, 255]  # drawn, bottom left


def test_lighting_under_a_matrix_with_infinities_ends():
    """glScalef(inf, 0, 1) leaves no inverse to transform normals by; LAPACK's pseudo-
    inverse failed on it, or never returned (found by the 20,000-sequence differential
    run). Run in a child process so that a hang fails the test instead of the suite."""
    import subprocess
    import sys

    program = (
        "import glemu, glemu.GL as gl\n"
        "c = glemu.Context(8, 8)\n"
        "gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)\n"
        "for m in ([float('inf'), 0, 1], [float('nan'), 1, 1]):\n"
        "    gl.glLoadIdentity(); gl.glScalef(*m)\n"
        "    gl.glBegin(gl.GL_TRIANGLES)\n"
        "    gl.glVertex2f(0, 0); gl.glVertex2f(1, 0); gl.glVertex2f(0, 1)\n"
        "    gl.glEnd()\n"
        "    c.read_rgba()\n"
        "print('drawn')\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", program], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0 and "drawn" in done.stdout, done.stderr

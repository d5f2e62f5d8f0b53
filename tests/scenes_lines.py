"""Scenes of points and lines, each drawn by glemu and by Mesa and compared, and probes of
glLineWidth / glPointSize (errors and read-back) run on both.

Most scenes use ``glOrtho`` onto whole pixels of a power-of-two window, so that endpoints
at integer and half-integer positions reach the rasterizer exactly, where the diamond-exit
rule and the edge ties are decided.
"""

from __future__ import annotations

import math
import random

from scenekit import COLORS as _COLORS
from scenekit import clear as _clear
from scenekit import observe as _observe
from scenekit import perspective as _perspective
from scenekit import pixel_projection as _pixels
from scenekit import read_back as _read_back
from scenekit import scene_registry

SCENES, scene = scene_registry(64, 64)

INF = float("inf")
NAN = float("nan")


def _segments(gl, mode, vertices, colors=_COLORS):
    gl.glBegin(mode)
    for i, vertex in enumerate(vertices):
        gl.glColor3f(*colors[i % len(colors)])
        if len(vertex) == 3:
            gl.glVertex3f(*vertex)
        else:
            gl.glVertex2f(*vertex)
    gl.glEnd()


# -- lines: directions, endpoints, widths -------------------------------------------------


@scene(128, 128)
def lines_every_octant(gl):
    """A star of lines from one center in 48 directions: every octant, shallow and steep,
    exact diagonals, horizontal and vertical, with smooth colors from center to tip."""
    _clear(gl)
    _pixels(gl, 128, 128)
    gl.glBegin(gl.GL_LINES)
    for i in range(48):
        angle = i * math.pi / 24
        gl.glColor3f(1, 1, 1)
        gl.glVertex2f(64.3, 63.8)
        gl.glColor3f(*_COLORS[i % 6])
        gl.glVertex2f(64.3 + 60 * math.cos(angle), 63.8 + 60 * math.sin(angle))
    gl.glEnd()


@scene(64, 64)
def lines_half_pixel_and_integer_endpoints(gl):
    """Short lines in eight directions from starts at integers, half-integers and quarters,
    so that endpoints fall on pixel centers, borders and corners (the diamond-exit cases)."""
    _clear(gl)
    _pixels(gl, 64, 64)
    directions = [(5, 2), (2, 5), (-2, 5), (-5, 2), (-5, -2), (-2, -5), (2, -5), (5, -2)]
    offsets = [(0.0, 0.0), (0.5, 0.5), (0.5, 0.0), (0.0, 0.5), (0.25, 0.75), (0.75, 0.25)]
    gl.glBegin(gl.GL_LINES)
    for row, (ox, oy) in enumerate(offsets):
        for column, (dx, dy) in enumerate(directions):
            x, y = 4 + column * 7.5 + ox, 4 + row * 10 + oy
            gl.glColor3f(*_COLORS[(row + column) % 7])
            gl.glVertex2f(x, y)
            gl.glVertex2f(x + dx, y + dy)
    gl.glEnd()


@scene(64, 64)
def lines_axis_aligned_and_diagonal_ties(gl):
    """Horizontal, vertical and 45-degree lines on pixel centers and on pixel borders, in
    both directions: which row or column a border line takes is the tie rule."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glBegin(gl.GL_LINES)
    for i, base in enumerate((2.0, 2.5, 3.0, 3.25)):
        y = 4 + i * 6 + base
        gl.glColor3f(*_COLORS[i])
        gl.glVertex2f(4.0, y)
        gl.glVertex2f(20.0, y)
        gl.glVertex2f(40.0, y + 2)
        gl.glVertex2f(24.0, y + 2)
        x = 44 + i * 5 + base
        gl.glVertex2f(x, 4.0)
        gl.glVertex2f(x, 20.0)
        gl.glVertex2f(x + 2, 30.0)
        gl.glVertex2f(x + 2, 14.0)
        gl.glVertex2f(4 + i * 8 + base, 34.0 + base)
        gl.glVertex2f(14 + i * 8 + base, 44.0 + base)
        gl.glVertex2f(14 + i * 8 + base, 60.0 - base)
        gl.glVertex2f(4 + i * 8 + base, 50.0 - base)
    gl.glEnd()


@scene(128, 128)
def lines_widths_one_to_five(gl):
    """Widths 1 to 5 (and 0.5, 1.5, 2.5, 7 to see the rounding) on horizontal, vertical,
    diagonal, shallow and steep lines at integer and half-integer positions."""
    _clear(gl)
    _pixels(gl, 128, 128)
    widths = [1, 2, 3, 4, 5, 0.5, 1.5, 2.5, 7]
    for i, width in enumerate(widths):
        gl.glLineWidth(width)
        x = 6 + i * 13 + (0.5 if i % 2 else 0.0)
        shapes = [
            ((x, 6), (x + 9, 6)),
            ((x, 14.5), (x, 34)),
            ((x, 40), (x + 9, 49)),
            ((x, 60), (x + 10, 64.5)),
            ((x + 2, 72), (x + 6.5, 92)),
            ((x + 9, 100), (x, 120)),
        ]
        gl.glBegin(gl.GL_LINES)
        for j, (a, b) in enumerate(shapes):
            gl.glColor3f(*_COLORS[(i + j) % 7])
            gl.glVertex2f(*a)
            gl.glColor3f(*_COLORS[(i + j + 3) % 7])
            gl.glVertex2f(*b)
        gl.glEnd()


# -- strips, loops, shading ----------------------------------------------------------------

_ZIGZAG = [(4.5, 6.0), (16.0, 50.5), (27.3, 12.2), (40.0, 58.0), (52.5, 8.5), (60.0, 40.0)]
_RING = [
    (32 + 26 * math.cos(a), 32 + 24 * math.sin(a)) for a in (k * math.pi / 4 for k in range(8))
]


def _strip_scene(gl, mode, points, shade, width=1.0):
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glShadeModel(shade)
    gl.glLineWidth(width)
    _segments(gl, mode, points)


def _shading_scenes():
    shapes = {
        "line_strip": ("GL_LINE_STRIP", _ZIGZAG),
        "line_loop": ("GL_LINE_LOOP", _RING),
        "lines": ("GL_LINES", _ZIGZAG),
    }
    for label, (mode, points) in shapes.items():
        for shade in ("GL_FLAT", "GL_SMOOTH"):
            for width in (1, 3):

                def draw(gl, mode=mode, points=points, shade=shade, width=width):
                    _strip_scene(gl, getattr(gl, mode), points, getattr(gl, shade), width)

                draw.__name__ = f"{label}_{shade[3:].lower()}_width{width}"
                globals()[draw.__name__] = scene(64, 64)(draw)


_shading_scenes()


@scene(32, 32)
def line_loops_of_one_two_and_three_vertices(gl):
    """Degenerate loops: one vertex draws nothing, two draw there and back (the closing
    segment flat shaded from the first vertex), an odd count of GL_LINES drops the last."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glShadeModel(gl.GL_FLAT)
    _segments(gl, gl.GL_LINE_LOOP, [(3.5, 3.5)])
    _segments(gl, gl.GL_LINE_LOOP, [(2.5, 8.5), (28.5, 14.5)])
    _segments(gl, gl.GL_LINE_LOOP, [(4.0, 20.0), (28.0, 20.0), (16.0, 30.0)], _COLORS[3:])
    _segments(gl, gl.GL_LINES, [(2.5, 2.5), (30.5, 4.5), (16.5, 16.5)], _COLORS[5:])
    _segments(gl, gl.GL_LINE_STRIP, [(30.5, 30.5)])


@scene(64, 64)
def lines_in_display_list_with_width(gl):
    """glLineWidth and glPointSize compiled into a list take effect when it is called."""
    _clear(gl)
    _pixels(gl, 64, 64)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glLineWidth(4)
    gl.glPointSize(5)
    _segments(gl, gl.GL_LINE_STRIP, _ZIGZAG[:4])
    _segments(gl, gl.GL_POINTS, [(50.5, 50.5), (56.0, 20.0)])
    gl.glEndList()
    gl.glLineWidth(1)
    gl.glPointSize(1)
    gl.glTranslatef(2, 3, 0)
    gl.glCallList(name)
    gl.glLoadIdentity()
    _segments(gl, gl.GL_LINES, [(2.5, 60.5), (60.5, 60.5)])


# -- clipping and perspective --------------------------------------------------------------


@scene(80, 64)
def lines_clipped_by_near_plane_and_sides(gl):
    """Lines from in front of the eye to far behind the near plane and out through the
    sides, smooth colored and depth tested: clipped ends are interpolated in clip space."""
    _clear(gl)
    _perspective(gl, 60, 80 / 64, 0.5, 20)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glLineWidth(2)
    gl.glBegin(gl.GL_LINES)
    for i in range(12):
        angle = i * math.pi / 6
        gl.glColor3f(*_COLORS[i % 7])
        gl.glVertex3f(3 * math.cos(angle), 2 * math.sin(angle), 2.0)
        gl.glColor3f(*_COLORS[(i + 2) % 7])
        gl.glVertex3f(0.3 * math.cos(angle + 1), 0.3 * math.sin(angle + 1), -12.0)
    gl.glEnd()
    gl.glLineWidth(1)
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(9):
        gl.glColor3f(*_COLORS[i % 7])
        gl.glVertex3f(-6 + 1.5 * i, -1.0 + 0.2 * i, -1.0 - 2.5 * (i % 3))
    gl.glEnd()


@scene(64, 64)
def lines_through_w_zero(gl):
    """Lines whose ends lie on both sides of the eye (w changes sign): only the part in
    front survives, as a line, never as its wrapped-around projection."""
    _clear(gl)
    _perspective(gl, 70, 1.0, 0.2, 30)
    gl.glBegin(gl.GL_LINES)
    for i in range(10):
        gl.glColor3f(*_COLORS[i % 7])
        gl.glVertex3f(-2 + 0.4 * i, -1.0, -4.0)
        gl.glColor3f(*_COLORS[(i + 3) % 7])
        gl.glVertex3f(-1 + 0.31 * i, 1.5, 3.0 + i)
    gl.glEnd()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_LINES)  # homogeneous ends given directly, w of both signs and 0
    gl.glColor3f(1, 1, 1)
    gl.glVertex4f(0.5, 0.5, 0.0, 1.0)
    gl.glVertex4f(0.5, -0.5, 0.0, -1.0)
    gl.glVertex4f(-0.8, 0.2, 0.0, 1.0)
    gl.glVertex4f(0.3, 0.2, 0.0, 0.0)
    gl.glVertex4f(-0.6, -0.8, 0.0, 0.5)
    gl.glVertex4f(0.6, -0.6, 0.0, 2.0)
    gl.glEnd()


@scene(64, 64)
def lines_perspective_correct_colors(gl):
    """Lines receding into the distance with smooth colors: interpolated as c/w and 1/w."""
    _clear(gl)
    _perspective(gl, 60, 1.0, 0.5, 60)
    gl.glBegin(gl.GL_LINES)
    for i in range(9):
        x = -2 + 0.5 * i
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(x, -1.0, -0.8)
        gl.glColor3f(0, 0, 1)
        gl.glVertex3f(x * 0.2, -1.0, -50.0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    for i in range(5):
        gl.glColor3f(i / 4, 1 - i / 4, 0.5)
        gl.glVertex3f(-3 + 1.5 * i, 0.5, -1 - 6 * i)
    gl.glEnd()


@scene(64, 64)
def lines_depth_tested(gl):
    """Lines through a slanted triangle at several depths with GL_LESS, then the same lines
    again with GL_EQUAL in another color (each line's own depths, exactly reproduced)."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glVertex3f(4, 4, -0.5)
    gl.glVertex3f(60, 10, 0.5)
    gl.glVertex3f(30, 60, 0.0)
    gl.glEnd()

    def draw(colors):
        gl.glBegin(gl.GL_LINES)
        for i in range(8):
            gl.glColor3f(*colors[i % len(colors)])
            gl.glVertex3f(2.5, 6.0 + 7 * i, -0.9 + 0.25 * i)
            gl.glVertex3f(61.5, 50.0 - 5 * i, 0.9 - 0.25 * i)
        gl.glEnd()

    gl.glLineWidth(3)
    draw(_COLORS)
    gl.glDepthFunc(gl.GL_EQUAL)
    gl.glLineWidth(1)
    draw([(1, 1, 1)])


@scene(64, 64)
def lines_and_points_with_masks(gl):
    """glColorMask and glDepthMask apply to lines and points as to triangles."""
    _clear(gl, 0.2, 0.4, 0.6)
    _pixels(gl, 64, 64)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glLineWidth(5)
    _segments(gl, gl.GL_LINES, [(4, 10, 0.5), (60, 10, 0.5)])
    gl.glDepthMask(gl.GL_TRUE)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    _segments(gl, gl.GL_LINES, [(32, 2, 0.0), (32, 62, 0.0)], [(1, 1, 0.5)])
    gl.glPointSize(7)
    _segments(gl, gl.GL_POINTS, [(20.5, 40.5, 0.2), (44, 40, -0.2)])
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _segments(gl, gl.GL_LINES, [(2, 40, 0.1), (62, 40, 0.1)], [(0, 1, 0)])


# -- points ----------------------------------------------------------------------------------


@scene(64, 64)
def points_sizes_one_to_seven_at_fractional_positions(gl):
    """Sizes 1 to 7 (and 0.3, 2.5, 3.5, 4.51 to see the rounding) at centers with
    fractions 0, 1/4, 1/2, 3/4 in x and y: odd and even squares are placed differently."""
    _clear(gl)
    _pixels(gl, 64, 64)
    sizes = [1, 2, 3, 4, 5, 6, 7, 0.3, 2.5, 3.5, 4.51]
    fractions = [0.0, 0.25, 0.5, 0.75]
    for i, size in enumerate(sizes):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        for j, fraction in enumerate(fractions):
            gl.glColor3f(*_COLORS[(i + j) % 7])
            x = 3 + (i % 6) * 10 + fraction
            y = 3 + (i // 6) * 32 + j * 8 + fractions[(j + i) % 4]
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(32, 32)
def points_near_window_edges(gl):
    """Wide points centered just inside every edge and corner (and exactly on the far edge,
    which is still inside the view volume): cut by the window, never shifted."""
    _clear(gl)
    _pixels(gl, 32, 32)
    for k, size in enumerate((1, 2, 3, 4, 5, 6, 7)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(*_COLORS[k])
        t = 2 + 4 * k
        for x, y in ((0.2, t), (31.9, t + 1), (t, 0.0), (t + 1, 32.0), (32.0, 32.0), (0.0, 0.5)):
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(32, 32)
def points_outside_the_view_volume(gl):
    """Points whose center is outside the view volume are dropped, however wide: just past
    each edge, beyond the near and far planes, behind the eye, at w = 0."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glPointSize(9)
    _segments(
        gl,
        gl.GL_POINTS,
        [(-0.01, 16), (32.01, 10), (16, -0.01), (10, 32.01), (16, 16, 1.01), (8, 8, -1.01)],
    )
    gl.glPointSize(1)
    _segments(gl, gl.GL_POINTS, [(16.5, 16.5, 0.99), (8.5, 24.5, -0.99)])
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex4f(0.5, 0.5, 0.0, -1.0)  # inside once divided, but behind the eye
    gl.glVertex4f(0.0, 0.0, 0.0, 0.0)
    gl.glVertex4f(-0.5, 0.5, 0.0, 1.0)
    gl.glEnd()


@scene(64, 64)
def points_in_perspective_with_depth(gl):
    """A grid of points receding in perspective, depth tested against a slanted triangle."""
    _clear(gl)
    _perspective(gl, 60, 1.0, 0.5, 40)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 0.3, 0.3)
    gl.glVertex3f(-4, -3, -3)
    gl.glVertex3f(4, -3, -12)
    gl.glVertex3f(0, 4, -6)
    gl.glEnd()
    gl.glPointSize(3)
    gl.glBegin(gl.GL_POINTS)
    for i in range(7):
        for j in range(7):
            gl.glColor3f(i / 6, j / 6, 1 - i / 6)
            gl.glVertex3f(-3 + i, -3 + j, -2 - 1.6 * (i + j))
    gl.glEnd()


# -- viewports -------------------------------------------------------------------------------


@scene(64, 48)
def viewports_small_offset_lines_and_points(gl):
    """Small and offset viewports, one partly outside the window: lines are clipped to the
    viewport, but wide lines and points reach past it, as far as the window."""
    _clear(gl)
    for k, (x, y, w, h) in enumerate(((4, 4, 20, 16), (36, 6, 24, 30), (-10, 28, 30, 30))):
        gl.glViewport(x, y, w, h)
        _pixels(gl, 16, 16)
        gl.glLineWidth(1 + 2 * k)
        _segments(gl, gl.GL_LINE_LOOP, [(0.5, 0.5), (15.5, 1.0), (14.0, 15.9), (1.0, 14.5)])
        _segments(gl, gl.GL_LINES, [(-4.0, 8.0), (20.0, 9.0), (8.0, -3.0), (7.0, 19.0)])
        gl.glPointSize(3 + 2 * k)
        _segments(gl, gl.GL_POINTS, [(0.2, 8.0), (15.9, 15.9), (8.0, 0.0), (16.5, 4.0)])


@scene(32, 32)
def lines_and_points_in_empty_viewports(gl):
    """A zero-size viewport still draws wide points (every vertex lands on its corner) and
    lines across a zero-width one, as Mesa does."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glViewport(16, 16, 0, 0)
    gl.glPointSize(5)
    _segments(gl, gl.GL_POINTS, [(10, 10)])
    gl.glLineWidth(3)
    _segments(gl, gl.GL_LINES, [(1, 1), (30, 20)])
    gl.glViewport(6, 0, 0, 32)
    _segments(gl, gl.GL_LINES, [(1, 2), (30, 29)], [(0, 1, 0), (0, 0, 1)])


# -- many, and hostile ------------------------------------------------------------------------


@scene(128, 128)
def lines_random_overlapping(gl):
    """Two hundred random lines of random widths, smooth and flat, overlapping: each pixel
    must end with the last line that covers it."""
    _clear(gl)
    _pixels(gl, 128, 128)
    rng = random.Random(7)
    for i in range(200):
        gl.glShadeModel(gl.GL_FLAT if i % 3 == 0 else gl.GL_SMOOTH)
        gl.glLineWidth(rng.choice([1, 1, 1, 2, 3, 4, 5]))
        gl.glBegin(gl.GL_LINES)
        for _ in range(2):
            gl.glColor3f(rng.random(), rng.random(), rng.random())
            gl.glVertex2f(rng.uniform(-10, 138), rng.uniform(-10, 138))
        gl.glEnd()


@scene(80, 60)
def lines_and_points_random_in_odd_window(gl):
    """Random short lines and points in a window whose size is no power of two."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    rng = random.Random(11)
    gl.glBegin(gl.GL_LINES)
    for _ in range(120):
        x, y = rng.uniform(-1, 1), rng.uniform(-1, 1)
        gl.glColor3f(rng.random(), rng.random(), rng.random())
        gl.glVertex2f(x, y)
        gl.glColor3f(rng.random(), rng.random(), rng.random())
        gl.glVertex2f(x + rng.uniform(-0.3, 0.3), y + rng.uniform(-0.3, 0.3))
    gl.glEnd()
    gl.glPointSize(2)
    gl.glBegin(gl.GL_POINTS)
    for _ in range(60):
        gl.glColor3f(rng.random(), rng.random(), rng.random())
        gl.glVertex2f(rng.uniform(-1, 1), rng.uniform(-1, 1))
    gl.glEnd()


@scene(32, 32)
def enormous_widths_and_sizes(gl):
    """glLineWidth and glPointSize of 1e6 and infinity draw at the largest size (255)."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glLineWidth(1e6)
    _segments(gl, gl.GL_LINES, [(4.5, 4.0), (12.5, 28.0)])
    gl.glPointSize(INF)
    _segments(gl, gl.GL_POINTS, [(28, 28)], [(0, 1, 0)])
    gl.glLineWidth(INF)
    _segments(gl, gl.GL_LINES, [(2.0, 20.5), (30.0, 22.5)], [(0, 0, 1)])


@scene(32, 32)
def nan_width_and_size_draw_thin(gl):
    """A NaN width or size is accepted and draws like the smallest (Mesa's clamp)."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glLineWidth(NAN)
    gl.glPointSize(NAN)
    _segments(gl, gl.GL_LINES, [(3.5, 3.5), (28.5, 20.5)])
    _segments(gl, gl.GL_POINTS, [(8.5, 24.5), (20, 28)])


@scene(32, 32)
def lines_and_points_outside_or_hostile(gl):
    """Lines wholly outside the window, through w = 0, with non-finite or enormous ends,
    and zero length: nothing wrong is drawn; a plain line is drawn last as a witness."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glLineWidth(3)
    gl.glPointSize(4)
    _segments(gl, gl.GL_LINES, [(-20, -5), (-2, 40), (40, 40), (60, -3), (5, 40), (30, 33)])
    _segments(gl, gl.GL_LINES, [(NAN, 5), (20, 20), (5, INF), (20, 5), (-INF, 3), (INF, 3)])
    _segments(gl, gl.GL_LINES, [(1e30, 1e30), (-1e30, 16), (16.5, 16.5), (16.5, 16.5)])
    _segments(gl, gl.GL_LINE_STRIP, [(2, 2), (NAN, NAN), (30, 30), (30, 2)])
    _segments(gl, gl.GL_POINTS, [(NAN, 8), (8, -INF), (1e30, 8), (-40, 8)])
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex4f(0.2, 0.2, 0.0, 0.0)
    gl.glVertex4f(-0.2, 0.3, 0.0, 0.0)
    gl.glVertex4f(1e-30, 1e-30, 0.0, 1e-30)
    gl.glVertex4f(0.5, 0.5, 0.0, 1.0)
    gl.glEnd()
    _pixels(gl, 32, 32)
    gl.glLineWidth(1)
    _segments(gl, gl.GL_LINES, [(2.5, 30.5), (29.5, 26.5)], [(1, 1, 1)])


@scene(64, 64)
def lines_points_and_triangles_mixed(gl):
    """Triangles, lines and points interleaved under one depth test."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    for k in range(3):
        z = 0.4 - 0.4 * k
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(*_COLORS[k])
        gl.glVertex3f(6 + 14 * k, 6, z)
        gl.glVertex3f(30 + 14 * k, 10, z)
        gl.glVertex3f(16 + 14 * k, 40, z)
        gl.glEnd()
        gl.glLineWidth(1 + k)
        _segments(gl, gl.GL_LINE_STRIP, [(2, 20 + 8 * k, z - 0.1), (62, 30 + 4 * k, z + 0.3)])
        gl.glPointSize(2 + 2 * k)
        _segments(gl, gl.GL_POINTS, [(10 + 20 * k, 50, z - 0.2), (20 + 15 * k, 24, z + 0.2)])


# -- probes: errors and state, run on glemu and on Mesa -------------------------------------


def _width_probe(gl, set_value, pname):
    out = []
    for value in (0.0, -1.0, -INF, NAN, 2.5, 0.25, 1e6, INF, 1e39, 3.0, -0.0):
        out.append((repr(value), _observe(gl, set_value, value), _read_back(gl, pname)))
    return out


def line_width_values(gl):
    """glLineWidth: GL_INVALID_VALUE for <= 0 with the width kept; NaN, infinity and huge
    values are accepted and read back as set, in every glGet form."""
    return _width_probe(gl, gl.glLineWidth, gl.GL_LINE_WIDTH)


def point_size_values(gl):
    """glPointSize: as glLineWidth."""
    return _width_probe(gl, gl.glPointSize, gl.GL_POINT_SIZE)


def line_and_point_limits(gl):
    """The ranges and granularities Mesa's llvmpipe reports, in every glGet form."""
    names = [
        "GL_LINE_WIDTH",
        "GL_POINT_SIZE",
        "GL_LINE_WIDTH_RANGE",
        "GL_ALIASED_LINE_WIDTH_RANGE",
        "GL_LINE_WIDTH_GRANULARITY",
        "GL_POINT_SIZE_RANGE",
        "GL_ALIASED_POINT_SIZE_RANGE",
        "GL_POINT_SIZE_GRANULARITY",
    ]
    return [(name, _read_back(gl, getattr(gl, name))) for name in names]


def width_inside_begin_end_and_lists(gl):
    """Inside glBegin/glEnd the commands are GL_INVALID_OPERATION (raised at glEnd, as
    PyOpenGL checks); compiled into a list they act only when it is called."""
    out = []
    gl.glBegin(gl.GL_LINES)
    gl.glLineWidth(3.0)
    gl.glPointSize(4.0)
    out.append(_observe(gl, gl.glEnd))
    out.append((_read_back(gl, gl.GL_LINE_WIDTH), _read_back(gl, gl.GL_POINT_SIZE)))
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    out.append(_observe(gl, gl.glLineWidth, 6.0))
    out.append(_observe(gl, gl.glPointSize, -2.0))  # the error waits for glCallList
    gl.glEndList()
    out.append((_read_back(gl, gl.GL_LINE_WIDTH), _read_back(gl, gl.GL_POINT_SIZE)))
    out.append(_observe(gl, gl.glCallList, name))
    out.append((_read_back(gl, gl.GL_LINE_WIDTH), _read_back(gl, gl.GL_POINT_SIZE)))
    return out

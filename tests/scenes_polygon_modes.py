"""Scenes of line and polygon stipples, polygon modes with edge flags, polygon offset, user
clip planes and the scissor test, each drawn by glemu and by Mesa and compared; and probes of
their state (errors, initial values, glGet and glPushAttrib) run on both.
"""

from __future__ import annotations

import math

import numpy as np
from scenekit import COLORS as _COLORS
from scenekit import clear as _clear
from scenekit import observe as _observe
from scenekit import perspective as _perspective
from scenekit import pixel_projection as _pixels
from scenekit import plain_float as _plain
from scenekit import read_back as _read_back
from scenekit import scene_registry

SCENES, scene = scene_registry(64, 64)

NAN = float("nan")
INF = float("inf")


def _shape(gl, mode, vertices, colors=_COLORS, edges=None):
    gl.glBegin(mode)
    for i, vertex in enumerate(vertices):
        gl.glColor3f(*colors[i % len(colors)])
        if edges is not None:
            gl.glEdgeFlag(edges[i % len(edges)])
        gl.glVertex3f(*vertex) if len(vertex) == 3 else gl.glVertex2f(*vertex)
    gl.glEnd()


def _ring(cx, cy, rx, ry, count, phase=0.0):
    return [
        (
            cx + rx * math.cos(phase + 2 * math.pi * k / count),
            cy + ry * math.sin(phase + 2 * math.pi * k / count),
        )
        for k in range(count)
    ]


def _sphere(gl, radius, slices, stacks):
    """A UV sphere as quad strips with unit normals, counter-clockwise from outside."""
    for i in range(stacks):
        low, high = (math.pi * (k / stacks - 0.5) for k in (i, i + 1))
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            theta = 2 * math.pi * j / slices
            for phi in (high, low):
                x, y, z = (
                    math.cos(phi) * math.cos(theta),
                    math.cos(phi) * math.sin(theta),
                    math.sin(phi),
                )
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def _cube(gl, size):
    """A cube of quads, counter-clockwise from outside, one color a face."""
    s = size / 2
    faces = [
        ((0, 0, 1), [(-s, -s, s), (s, -s, s), (s, s, s), (-s, s, s)]),
        ((0, 0, -1), [(-s, -s, -s), (-s, s, -s), (s, s, -s), (s, -s, -s)]),
        ((1, 0, 0), [(s, -s, -s), (s, s, -s), (s, s, s), (s, -s, s)]),
        ((-1, 0, 0), [(-s, -s, -s), (-s, -s, s), (-s, s, s), (-s, s, -s)]),
        ((0, 1, 0), [(-s, s, -s), (-s, s, s), (s, s, s), (s, s, -s)]),
        ((0, -1, 0), [(-s, -s, -s), (s, -s, -s), (s, -s, s), (-s, -s, s)]),
    ]
    gl.glBegin(gl.GL_QUADS)
    for k, (normal, corners) in enumerate(faces):
        gl.glColor3f(*_COLORS[k])
        gl.glNormal3f(*normal)
        for corner in corners:
            gl.glVertex3f(*corner)
    gl.glEnd()


def _lit(gl, two_side=False):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.6, 0.2, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))


# -- line stipple ------------------------------------------------------------------------


@scene(96, 96)
def line_stipple_patterns_and_factors(gl):
    """Patterns and repeat factors on lines in several directions: each GL_LINES segment
    starts the pattern again."""
    _clear(gl)
    _pixels(gl, 96, 96)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    patterns = [(1, 0x0F0F), (2, 0x0F0F), (3, 0xAAAA), (1, 0x00FF), (4, 0x1C47), (1, 0x0001)]
    gl.glBegin(gl.GL_LINES)
    for k, (factor, pattern) in enumerate(patterns):
        gl.glEnd()
        gl.glLineStipple(factor, pattern)
        gl.glBegin(gl.GL_LINES)
        y = 4.5 + 15 * k
        gl.glColor3f(*_COLORS[k])
        gl.glVertex2f(3.0, y)
        gl.glVertex2f(45.0, y + 3.3)
        gl.glColor3f(*_COLORS[k + 1])
        gl.glVertex2f(50.0 + 2 * k, 3.5)
        gl.glVertex2f(58.25 + 2 * k, 92.0)
        gl.glVertex2f(92.5, 90.0 - 14 * k)
        gl.glVertex2f(70.0, 80.0 - 14 * k)
    gl.glEnd()


@scene(64, 64)
def line_stipple_continues_along_strips_and_loops(gl):
    """A strip and a loop carry the pattern on from segment to segment; a new glBegin
    starts it again; smooth colors along the dashes; wide stippled lines."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(2, 0x33FF)
    _shape(gl, gl.GL_LINE_STRIP, [(3.5, 3.5), (13.2, 20.7), (20.5, 6.0), (33.0, 28.6), (45.5, 4.5)])
    _shape(gl, gl.GL_LINE_LOOP, _ring(44, 44, 16, 14, 7, 0.3))
    gl.glLineWidth(3)
    gl.glLineStipple(1, 0x3F3F)
    _shape(gl, gl.GL_LINE_STRIP, [(2.0, 56.0), (30.0, 60.0), (30.0, 34.0)])
    gl.glShadeModel(gl.GL_FLAT)
    gl.glLineWidth(1)
    _shape(gl, gl.GL_LINE_STRIP, [(3.0, 30.0), (20.0, 46.0), (24.0, 30.0)])


@scene(64, 64)
def line_stipple_in_perspective_clipped(gl):
    """Stippled lines in perspective, clipped by the near plane and the window's sides: the
    pattern is counted from where the clipped line starts."""
    _clear(gl)
    _perspective(gl, 60, 1.0, 0.5, 30)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x5F5F)
    gl.glBegin(gl.GL_LINES)
    for i in range(10):
        angle = i * math.pi / 5
        gl.glColor3f(*_COLORS[i % 7])
        gl.glVertex3f(3 * math.cos(angle), 2 * math.sin(angle), 1.0)
        gl.glColor3f(*_COLORS[(i + 3) % 7])
        gl.glVertex3f(0.4 * math.cos(angle + 1), 0.4 * math.sin(angle + 1), -14.0)
    gl.glEnd()


@scene(32, 32)
def line_stipple_off_and_all_ones(gl):
    """Pattern 0xFFFF draws solid lines; pattern 0 draws nothing; the enable alone
    decides whether a pattern applies."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glLineStipple(1, 0x0000)
    _shape(gl, gl.GL_LINES, [(2.5, 4.5), (29.5, 8.5)])  # not enabled: solid
    gl.glEnable(gl.GL_LINE_STIPPLE)
    _shape(gl, gl.GL_LINES, [(2.5, 14.5), (29.5, 12.5)])  # pattern 0: nothing
    gl.glLineStipple(300, 0xFFFF)  # factor clamped to 256
    _shape(gl, gl.GL_LINES, [(2.5, 24.5), (29.5, 27.5)])
    gl.glLineStipple(-5, 0x10FF1)  # factor clamped to 1, pattern to 16 bits
    _shape(gl, gl.GL_LINES, [(2.5, 30.5), (29.5, 18.5)])


# -- polygon stipple ------------------------------------------------------------------------


def _checker_stipple():
    rows = []
    for y in range(32):
        bits = 0
        for x in range(32):
            if ((x // 4) + (y // 2)) % 3 == 0 or x == y or x == 1:
                bits |= 1 << (31 - x)
        rows.append(bits)
    return bytes(b for row in rows for b in row.to_bytes(4, "big"))


@scene(80, 44)
def polygon_stipple_window_aligned(gl):
    """An asymmetric pattern over triangles and a quad in a window whose height is no
    multiple of 32: the pattern is anchored at the window's lower-left corner, bit 7 of a
    row's first byte at the left."""
    _clear(gl, 0.1, 0.1, 0.2)
    _pixels(gl, 80, 44)
    gl.glPolygonStipple(_checker_stipple())
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    _shape(gl, gl.GL_QUADS, [(2, 2), (40, 2), (40, 42), (2, 42)])
    _shape(gl, gl.GL_TRIANGLES, [(42, 3), (78, 10), (60, 41.5)])
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    _shape(gl, gl.GL_TRIANGLES, [(50, 1), (60, 1), (55, 8)], [(1, 1, 1)])


@scene(64, 64)
def polygon_stipple_lsb_first_and_lines(gl):
    """GL_UNPACK_LSB_FIRST reverses the bits of each byte; lines and points are not
    stippled by the polygon pattern."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_TRUE)
    gl.glPolygonStipple(bytes((0x0F, 0x33, 0x55, 0x01) * 16 + (0xF0, 0x00, 0xFF, 0x81) * 16))
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, gl.GL_FALSE)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    _shape(gl, gl.GL_POLYGON, _ring(32, 32, 30, 28, 9))
    gl.glLineWidth(2)
    _shape(gl, gl.GL_LINES, [(2, 60), (62, 50)], [(1, 1, 1)])
    gl.glPointSize(6)
    _shape(gl, gl.GL_POINTS, [(10, 10), (54, 12)], [(1, 1, 1)])


# -- polygon modes and edge flags ----------------------------------------------------------


@scene(96, 64)
def polygon_mode_line_every_primitive(gl):
    """GL_LINE for triangles, strips, fans, quads, quad strips and polygons: quad and polygon
    diagonals are not drawn, strip and fan inner edges are; smooth colors along the edges."""
    _clear(gl)
    _pixels(gl, 96, 64)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_TRIANGLES, [(3, 3), (27, 5.5), (14.5, 28)])
    _shape(gl, gl.GL_TRIANGLE_STRIP, [(34, 3), (34, 28), (46, 4), (48, 27), (60, 3.5), (62, 28)])
    _shape(gl, gl.GL_TRIANGLE_FAN, [(80, 15), (93, 4), (94, 20), (84, 29), (70, 25), (68, 6)])
    _shape(
        gl,
        gl.GL_QUADS,
        [(3, 34), (25, 35), (27, 60), (4, 58), (8, 40), (20, 41), (18, 52), (9, 50)],
    )
    _shape(gl, gl.GL_QUAD_STRIP, [(34, 34), (34, 60), (46, 35), (45, 59), (60, 33.5), (61, 61)])
    _shape(gl, gl.GL_POLYGON, _ring(80, 47, 14, 13, 7, 0.2))


@scene(96, 64)
def polygon_mode_point_every_primitive(gl):
    """GL_POINT draws the vertices of boundary edges, at the point size."""
    _clear(gl)
    _pixels(gl, 96, 64)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3)
    _shape(gl, gl.GL_TRIANGLES, [(3, 3), (27, 5.5), (14.5, 28)])
    _shape(gl, gl.GL_TRIANGLE_STRIP, [(34, 3), (34, 28), (46, 4), (48, 27), (60, 3.5), (62, 28)])
    _shape(gl, gl.GL_QUADS, [(3, 34), (25, 35), (27, 60), (4, 58)])
    gl.glPointSize(1)
    _shape(gl, gl.GL_POLYGON, _ring(80, 47, 14, 13, 7, 0.2))
    _shape(gl, gl.GL_QUAD_STRIP, [(34, 34), (34, 60), (46, 35), (45, 59), (60, 33.5), (61, 61)])


def _faces_scene(gl, front, back, cull=None, front_face=None, flat=False):
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glPolygonMode(gl.GL_FRONT, front)
    gl.glPolygonMode(gl.GL_BACK, back)
    gl.glLineWidth(2)
    gl.glPointSize(4)
    if flat:
        gl.glShadeModel(gl.GL_FLAT)
    if cull is not None:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(cull)
    if front_face is not None:
        gl.glFrontFace(front_face)
    # Counter-clockwise (front by default) on the left, clockwise on the right.
    _shape(gl, gl.GL_QUADS, [(4, 4), (28, 6), (27, 28), (5, 26)])
    _shape(gl, gl.GL_QUADS, [(36, 4), (37, 27), (59, 28), (60, 5)])
    _shape(gl, gl.GL_TRIANGLE_STRIP, [(4, 36), (6, 60), (16, 37), (18, 58), (28, 35)])
    _shape(gl, gl.GL_TRIANGLE_FAN, [(48, 48), (60, 36), (61, 60), (36, 61), (35, 37), (60, 36)])
    _shape(gl, gl.GL_LINES, [(2, 32.5), (62, 31.5)], [(1, 1, 1)])  # never culled


def _mode_scenes():
    cases = {
        "front_line_back_fill": ("GL_LINE", "GL_FILL", None, None, False),
        "front_fill_back_point": ("GL_FILL", "GL_POINT", None, None, False),
        "front_point_back_line_cw": ("GL_POINT", "GL_LINE", None, "GL_CW", False),
        "line_both_cull_back": ("GL_LINE", "GL_LINE", "GL_BACK", None, False),
        "line_front_fill_back_cull_front": ("GL_LINE", "GL_FILL", "GL_FRONT", None, False),
        "line_both_flat": ("GL_LINE", "GL_LINE", None, None, True),
        "point_front_line_back_cull_all": ("GL_POINT", "GL_LINE", "GL_FRONT_AND_BACK", None, False),
    }
    for label, (front, back, cull, front_face, flat) in cases.items():

        def draw(gl, front=front, back=back, cull=cull, front_face=front_face, flat=flat):
            _faces_scene(
                gl,
                getattr(gl, front),
                getattr(gl, back),
                None if cull is None else getattr(gl, cull),
                None if front_face is None else getattr(gl, front_face),
                flat,
            )

        draw.__name__ = f"polygon_modes_{label}"
        draw.__doc__ = f"Polygon modes per face: {label.replace('_', ' ')}."
        globals()[draw.__name__] = scene(64, 64)(draw)


_mode_scenes()


@scene(64, 64)
def polygon_mode_two_sided_lighting(gl):
    """A lit open cylinder with two-sided lighting: front faces as lines, back faces filled,
    each with its own material; the face is chosen before the mode."""
    _clear(gl)
    _perspective(gl, 45, 1.0, 1.0, 20.0)
    gl.glTranslatef(0, 0, -6)
    gl.glRotatef(60, 1, 0, 0)
    gl.glRotatef(20, 0, 1, 0)
    _lit(gl, two_side=True)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for j in range(17):
        theta = 2 * math.pi * j / 16
        gl.glNormal3f(math.cos(theta), 0, math.sin(theta))
        gl.glVertex3f(1.2 * math.cos(theta), 1.0, 1.2 * math.sin(theta))
        gl.glVertex3f(1.2 * math.cos(theta), -1.0, 1.2 * math.sin(theta))
    gl.glEnd()


@scene(64, 64)
def edge_flags_on_quads_polygons_and_triangles(gl):
    """glEdgeFlag between vertices hides the edges that start at flagged-off vertices, for
    triangles, quads and polygons, in line and point modes."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_TRIANGLES, [(3, 3), (27, 5.5), (14.5, 28)], edges=[True, False, True])
    _shape(gl, gl.GL_QUADS, [(34, 3), (60, 4), (61, 28), (33, 27)], edges=[False, True, True, True])
    _shape(gl, gl.GL_POLYGON, _ring(16, 46, 13, 14, 8, 0.1), edges=[True, True, False])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3)
    _shape(gl, gl.GL_POLYGON, _ring(47, 46, 13, 14, 8, 0.1), edges=[True, False])
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(64, 64)
def edge_flags_from_arrays(gl):
    """An edge-flag array with glDrawArrays and glDrawElements, in line mode."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    vertices = np.array(
        [[4, 4], [30, 5], [29, 30], [5, 29], [34, 34], [60, 33], [61, 60], [33, 59]], np.float32
    )
    colors = np.array([_COLORS[i % 7] for i in range(8)], np.float32)
    flags = np.array([1, 0, 1, 1, 0, 1, 0, 1], np.uint8)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
    # PyOpenGL's glEdgeFlagPointer converts the flags to GLushort (its own "XXX type is
    # wrong"), so Mesa would read every other byte; the typed form passes bytes.
    gl.glEdgeFlagPointerb(flags)
    gl.glDrawArrays(gl.GL_QUADS, 0, 8)
    gl.glTranslatef(0, 2, 0)
    gl.glDrawElements(
        gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, np.array([0, 2, 4, 1, 6, 7], np.uint32)
    )
    gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)


@scene(64, 64)
def polygon_modes_clipped_by_the_window(gl):
    """Unfilled polygons cut by the view volume: no edge is drawn along the window's sides
    or the near plane."""
    _clear(gl)
    _perspective(gl, 50, 1.0, 1.0, 10.0)
    gl.glTranslatef(0.3, -0.2, -3.0)
    gl.glRotatef(50, 1, 0.2, 0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(2)
    _shape(gl, gl.GL_QUADS, [(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)])
    _shape(gl, gl.GL_POLYGON, [(x * 0.6, y * 0.6, 1.8) for x, y in _ring(0, 0, 2, 2, 6)])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(3)
    _shape(gl, gl.GL_TRIANGLES, [(-2.5, 0.5, 0.4), (2.8, 1.0, 0.4), (0.0, 2.9, 0.4)])


@scene(64, 64)
def polygon_mode_line_with_stipple(gl):
    """Stippled unfilled polygons: the pattern runs on around each quad and polygon outline
    and starts again at every primitive."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x0F3F)
    _shape(
        gl, gl.GL_QUADS, [(3, 3), (30, 4), (29, 30), (4, 29), (34, 3), (60, 4), (61, 28), (33, 27)]
    )
    _shape(gl, gl.GL_POLYGON, _ring(16, 47, 13, 14, 9))
    gl.glLineStipple(2, 0x3333)
    _shape(gl, gl.GL_TRIANGLE_STRIP, [(34, 36), (36, 61), (46, 37), (48, 60), (61, 35)])


# -- polygon offset ------------------------------------------------------------------------


@scene(96, 96)
def wireframe_over_solid_with_offset(gl):
    """A lit sphere and a cube, filled and pushed back by glPolygonOffset(1, 1), with their
    wireframes drawn over them: the lines win the depth test everywhere."""
    _clear(gl)
    _perspective(gl, 40, 1.0, 1.0, 20.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glTranslatef(0, 0, -7)
    gl.glRotatef(25, 1, 0, 0)
    gl.glRotatef(-30, 0, 1, 0)
    for solid in (
        lambda: _sphere(gl, 1.2, 14, 10),
        lambda: (gl.glTranslatef(1.9, 0, 0), _cube(gl, 1.4)),
    ):
        gl.glPushMatrix()
        _lit(gl)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 1.0)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
        solid()
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(1, 1, 1)
        solid()
        gl.glPopMatrix()
        gl.glTranslatef(-1.9, 0, 0)


@scene(64, 64)
def offset_lines_and_points_in_front(gl):
    """GL_POLYGON_OFFSET_LINE and _POINT with negative offsets pull unfilled polygons in
    front of coplanar filled ones, which a depth test with GL_LESS would hide."""
    _clear(gl)
    _perspective(gl, 50, 1.0, 1.0, 10.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glTranslatef(0, 0, -3)
    gl.glRotatef(60, 1, 0, 0)
    quad = [(-1.2, -1.2, 0), (1.2, -1.2, 0), (1.2, 1.2, 0), (-1.2, 1.2, 0)]
    _shape(gl, gl.GL_QUADS, quad, [(0.3, 0.3, 0.3)])
    gl.glPolygonOffset(-1.0, -2.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(2)
    _shape(gl, gl.GL_QUADS, quad)
    _shape(gl, gl.GL_TRIANGLES, [(-1, -1, 0), (1, -1, 0), (0, 1, 0)], [(1, 1, 0)])
    gl.glEnable(gl.GL_POLYGON_OFFSET_POINT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glPointSize(4)
    _shape(gl, gl.GL_TRIANGLES, [(-0.8, 0.2, 0), (0.8, 0.3, 0), (0.1, 1.0, 0)], [(0, 1, 1)])


@scene(64, 64)
def offset_fill_factor_and_units(gl):
    """Coplanar slanted quads where the second wins or loses by its offset: factor only,
    units only, both, negative, and offsets pushing depth past 1 (clamped)."""
    _clear(gl)
    _perspective(gl, 50, 1.0, 1.0, 10.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    offsets = [(0, 0), (1, 0), (0, 1), (-1, -1), (2, 4), (0, -3), (0, 1e7), (-1e3, 0)]
    for k, (factor, units) in enumerate(offsets):
        gl.glLoadIdentity()
        gl.glTranslatef(-1.5 + (k % 4), -0.6 + 1.2 * (k // 4), -4)
        gl.glRotatef(40 + 10 * k, 1, 0.5, 0)
        quad = [(-0.45, -0.45, 0), (0.45, -0.45, 0), (0.45, 0.45, 0), (-0.45, 0.45, 0)]
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        _shape(gl, gl.GL_QUADS, quad, [(0.5, 0.5, 0.5)])
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(factor, units)
        _shape(gl, gl.GL_QUADS, quad)


# -- user clip planes ------------------------------------------------------------------------


@scene(96, 96)
def clip_planes_cut_a_lit_sphere(gl):
    """A lit sphere cut by two user planes set under different modelviews (a plane is fixed
    in eye space when glClipPlane is called), with two-sided lighting showing the inside."""
    _clear(gl)
    _perspective(gl, 40, 1.0, 1.0, 20.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _lit(gl, two_side=True)
    gl.glTranslatef(0, 0, -6)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
    gl.glRotatef(30, 1, 0, 0)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (0.0, -1.0, 0.5, 0.5))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE3)
    gl.glRotatef(-50, 0, 1, 0)
    _sphere(gl, 1.5, 24, 16)


@scene(64, 64)
def clip_planes_on_lines_points_and_wireframes(gl):
    """All eight planes enabled at once (two of them everything-passing), cutting lines,
    points and an unfilled polygon, whose cut edges along a user plane are drawn."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0, 0, -6))  # x >= 6
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (-1, 0, 0, 58))  # x <= 58
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (0.3, 1, 0, -8))
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (0, -1, 0, 60))
    gl.glClipPlane(gl.GL_CLIP_PLANE4, (1, 1, 0, -30))
    gl.glClipPlane(gl.GL_CLIP_PLANE5, (0, 0, 1, 5))
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 6, (0, 0, 0, 1))
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, (-1, 1, 0, 40))
    for i in range(8):
        gl.glEnable(gl.GL_CLIP_PLANE0 + i)
    gl.glLineWidth(2)
    _shape(gl, gl.GL_LINES, [(1, 20), (63, 26), (30, 1), (34, 63), (2, 62), (62, 2)])
    gl.glPointSize(3)
    _shape(gl, gl.GL_POINTS, [(4 + 7 * i, 4 + 6.5 * i) for i in range(9)])
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glLineWidth(1)
    _shape(gl, gl.GL_POLYGON, _ring(36, 38, 24, 20, 7, 0.4))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    _shape(gl, gl.GL_TRIANGLES, [(10, 50), (30, 60), (2, 63)], [(0.5, 0.5, 1)])


@scene(64, 64)
def clip_plane_with_perspective_and_quads(gl):
    """A plane set under a projection other than the one drawn with: it is kept in eye
    space, so it moves with neither; smooth quads cut by it."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-3, 3, -3, 3, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1, -1, 0.2, 0.3))
    gl.glEnable(gl.GL_CLIP_PLANE1)
    _perspective(gl, 60, 1.0, 1.0, 20.0)
    gl.glTranslatef(0, 0, -4)
    gl.glRotatef(30, 0, 1, 0.3)
    _shape(
        gl,
        gl.GL_QUADS,
        [
            (-2, -2, 0),
            (2, -2, 0),
            (2, 2, 0),
            (-2, 2, 0),
            (-1, -1, 1),
            (1, -1, 1),
            (1, 1, 1),
            (-1, 1, 1),
        ],
    )


# -- scissor ----------------------------------------------------------------------------------


@scene(64, 48)
def scissored_clears_and_draws(gl):
    """glClear and every primitive bounded by the scissor box: boxes inside, overlapping
    the window's edges, empty; the color mask still applies to scissored clears."""
    _clear(gl, 0.1, 0.1, 0.1)
    _pixels(gl, 64, 48)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(4, 6, 20, 14)
    gl.glClearColor(0.8, 0.2, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glScissor(-10, 30, 30, 100)
    gl.glClearColor(0.2, 0.8, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glScissor(40, 10, 0, 20)  # empty
    gl.glClearColor(1, 1, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glScissor(30, 4, 30, 36)
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glClearColor(1, 0.5, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _shape(gl, gl.GL_TRIANGLES, [(20, 2), (62, 20), (36, 46)])
    gl.glLineWidth(3)
    _shape(gl, gl.GL_LINES, [(22, 44), (62, 2)], [(1, 1, 1)])
    gl.glPointSize(7)
    _shape(gl, gl.GL_POINTS, [(31, 5), (58, 38), (45, 25)], [(1, 1, 0)])
    gl.glScissor(8, 24, 16, 16)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _shape(gl, gl.GL_QUADS, [(2, 20), (30, 22), (28, 46), (4, 44)])


@scene(64, 64)
def scissored_depth_clear(gl):
    """A scissored depth clear: only the box's depths are reset, which the next draw sees."""
    _clear(gl)
    _pixels(gl, 64, 64)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _shape(
        gl,
        gl.GL_QUADS,
        [(0, 0, -0.5), (64, 0, -0.5), (64, 64, -0.5), (0, 64, -0.5)],
        [(0.3, 0.3, 0.6)],
    )
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(10, 12, 30, 24)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _shape(gl, gl.GL_TRIANGLES, [(2, 2, 0.0), (62, 8, 0.0), (30, 62, 0.0)])


# -- hostile ------------------------------------------------------------------------------------


@scene(32, 32)
def bad_offsets_planes_and_scissors(gl):
    """NaN and infinite offsets, a NaN clip plane, a zero plane, negative scissor sizes
    (rejected) and a scissor box far outside: nothing crashes, nothing wrong is drawn; a
    plain triangle is the witness."""
    _clear(gl)
    _pixels(gl, 32, 32)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    for factor, units in ((NAN, 0.0), (0.0, NAN), (INF, 1.0), (1.0, -INF)):
        gl.glPolygonOffset(factor, units)
        _shape(gl, gl.GL_TRIANGLES, [(2, 2, 0.2), (14, 3, 0.1), (7, 14, -0.3)])
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        _shape(gl, gl.GL_TRIANGLES, [(17, 2, 0.2), (30, 4, 0.1), (24, 14, -0.3)])
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (NAN, 0, 0, 1))
    gl.glEnable(gl.GL_CLIP_PLANE2)
    _shape(gl, gl.GL_TRIANGLES, [(2, 17), (14, 18), (7, 30)])
    _shape(gl, gl.GL_LINES, [(2, 16), (14, 31)])
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (0, 0, 0, 0))  # 0 >= 0: everything inside
    _shape(gl, gl.GL_TRIANGLES, [(17, 17), (30, 18), (24, 30)], [(0, 1, 1)])
    gl.glDisable(gl.GL_CLIP_PLANE2)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    try:
        gl.glScissor(0, 0, -1, 5)
    except gl.GLError:
        pass
    gl.glScissor(100000, -100000, 5, 5)
    _shape(gl, gl.GL_TRIANGLES, [(0, 0), (32, 0), (0, 32)])
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _shape(gl, gl.GL_TRIANGLES, [(12, 12), (20, 12), (16, 20)], [(1, 1, 1)])


# -- probes: errors and state, run on glemu and on Mesa --------------------------------------


_STATE = [
    "GL_POLYGON_MODE",
    "GL_POLYGON_OFFSET_FACTOR",
    "GL_POLYGON_OFFSET_UNITS",
    "GL_LINE_STIPPLE_PATTERN",
    "GL_LINE_STIPPLE_REPEAT",
    "GL_SCISSOR_BOX",
    "GL_MAX_CLIP_PLANES",
]
_ENABLES = [
    "GL_LINE_STIPPLE",
    "GL_POLYGON_STIPPLE",
    "GL_POLYGON_OFFSET_FILL",
    "GL_POLYGON_OFFSET_LINE",
    "GL_POLYGON_OFFSET_POINT",
    "GL_SCISSOR_TEST",
    "GL_CULL_FACE",
]


def _clip_planes(gl):
    return [
        [_plain(v) for v in np.asarray(gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)).reshape(-1)]
        for i in range(8)
    ]


def _stipple(gl):
    """The first 128 bytes glGetPolygonStipple packs. PyOpenGL 3.1's wrapper of it fails
    whatever it is given, so on Mesa the raw entry point is called."""
    if gl.__name__.startswith("OpenGL"):
        from OpenGL.raw.GL.VERSION.GL_1_0 import glGetPolygonStipple

        mask = np.zeros(512, np.uint8)
        glGetPolygonStipple(mask)
        return mask[:128].tolist()
    return gl.glGetPolygonStipple()[:128].tolist()


def _snapshot(gl):
    enables = _ENABLES + [f"GL_CLIP_PLANE{i}" for i in range(6)]
    return (
        [(name, _read_back(gl, getattr(gl, name))) for name in _STATE + enables],
        [gl.glIsEnabled(gl.GL_CLIP_PLANE0 + i) for i in range(8)],
        _clip_planes(gl),
        _stipple(gl),
    )


def initial_state(gl):
    """Every new value's initial state, in every glGet form (the scissor box is the
    window), and the eight clip planes' equations."""
    return _snapshot(gl)


def state_errors(gl):
    """The spec's errors, each leaving the state as it was."""
    out = []
    cases = [
        (gl.glPolygonMode, gl.GL_FRONT, 0x1234),
        (gl.glPolygonMode, gl.GL_LEFT, gl.GL_LINE),
        (gl.glPolygonMode, gl.GL_FRONT_AND_BACK, gl.GL_POINTS),
        (gl.glPolygonMode, gl.GL_BACK, gl.GL_POINT),
        (gl.glScissor, 1, 2, -1, 4),
        (gl.glScissor, 1, 2, 3, -4),
        (gl.glScissor, -5, -6, 7, 8),
        (gl.glClipPlane, gl.GL_CLIP_PLANE0 + 8, (1, 2, 3, 4)),
        (gl.glClipPlane, gl.GL_CLIP_PLANE0 - 1, (1, 2, 3, 4)),
        (gl.glGetClipPlane, gl.GL_CLIP_PLANE0 + 8),
        (gl.glEnable, gl.GL_CLIP_PLANE0 + 8),
        (gl.glEnable, gl.GL_CLIP_PLANE0 + 7),
        (gl.glLineStipple, 0, 0x1234),
        (gl.glLineStipple, 1000, 0x12345),
        (gl.glPolygonOffset, NAN, INF),
    ]
    for function, *args in cases:
        out.append((function.__name__, _observe(gl, function, *args), _snapshot(gl)[0]))
    return out


def state_in_begin_end_and_lists(gl):
    """Inside glBegin/glEnd the commands are GL_INVALID_OPERATION; in a list they act when
    it is called."""
    out = []
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    gl.glLineStipple(3, 0x00FF)
    gl.glPolygonOffset(1, 2)
    gl.glScissor(1, 1, 2, 2)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1, 0, 0, 0))
    out.append(_observe(gl, gl.glEnd))
    out.append(_snapshot(gl))
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
    gl.glLineStipple(2, 0x0F0F)
    gl.glPolygonOffset(-1, 3)
    gl.glScissor(2, 3, 4, 5)
    gl.glTranslatef(1, 2, 3)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (0, 1, 0, 1))
    gl.glPolygonStipple(bytes(range(128)))
    gl.glEndList()
    out.append(_snapshot(gl))
    gl.glCallList(name)
    out.append(_snapshot(gl))
    return out


def clip_plane_transforms(gl):
    """A plane is multiplied by the inverse of the modelview current at glClipPlane, not by
    the projection; a singular modelview."""
    out = []
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1, 2, 3)
    gl.glRotatef(30, 0, 0, 1)
    gl.glScalef(2, 0.5, 4)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 2, 3, 4))
    gl.glClipPlane(gl.GL_CLIP_PLANE5, np.array([0.5, -1, 0.25, -2], np.float32))
    gl.glLoadIdentity()
    gl.glScalef(0, 1, 1)
    gl.glClipPlane(gl.GL_CLIP_PLANE0 + 7, [1, 1, 1, 1])
    out.append(_clip_planes(gl))
    return out


def stipples_and_pixel_store(gl):
    """glPolygonStipple under GL_UNPACK_LSB_FIRST, alignment, row length and skips, read
    back with GL_PACK_* settings."""
    out = []
    data = bytes((7 * i + 3) % 256 for i in range(512))
    for pname, value in (
        (None, None),
        ("GL_UNPACK_LSB_FIRST", 1),
        ("GL_UNPACK_ALIGNMENT", 8),
        ("GL_UNPACK_ROW_LENGTH", 40),
        ("GL_UNPACK_SKIP_ROWS", 2),
        ("GL_UNPACK_SKIP_PIXELS", 11),
    ):
        if pname is not None:
            gl.glPixelStorei(getattr(gl, pname), value)
        gl.glPolygonStipple(data)
        out.append((pname, _stipple(gl)))
    gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 1)
    out.append(_stipple(gl))
    return out


def push_and_pop_attributes(gl):
    """GL_LINE_BIT, GL_POLYGON_BIT, GL_POLYGON_STIPPLE_BIT, GL_SCISSOR_BIT,
    GL_TRANSFORM_BIT and GL_ENABLE_BIT save and restore their parts of the new state."""
    out = []

    def change(k):
        gl.glLineStipple(2 + k, 0x0F0F + k)
        gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
        gl.glPolygonMode(gl.GL_BACK, gl.GL_POINT)
        gl.glPolygonOffset(1.5 + k, -2)
        gl.glPolygonStipple(bytes((k + i) % 256 for i in range(128)))
        gl.glScissor(k, 2, 3, 4)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (k, 1, 0, 2))
        for name in _ENABLES + ["GL_CLIP_PLANE1", "GL_CLIP_PLANE4"]:
            gl.glEnable(getattr(gl, name)) if k % 2 else gl.glDisable(getattr(gl, name))

    change(1)
    start = _snapshot(gl)
    for bit in (
        "GL_LINE_BIT",
        "GL_POLYGON_BIT",
        "GL_POLYGON_STIPPLE_BIT",
        "GL_SCISSOR_BIT",
        "GL_TRANSFORM_BIT",
        "GL_ENABLE_BIT",
    ):
        gl.glPushAttrib(getattr(gl, bit))
        change(2)
        gl.glPopAttrib()
        out.append((bit, _snapshot(gl)))
        change(1)
    out.append(_snapshot(gl) == start)
    return out


def stipple_unpacked_when_compiled(gl):
    """glPolygonStipple in a display list unpacks its bytes under the pixel-store state of
    the compilation, not of the call."""
    name = gl.glGenLists(1)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glPolygonStipple(bytes(range(1, 129)))
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    before = _stipple(gl)
    gl.glCallList(name)
    return [before, _stipple(gl)]


def coplanar_triangles_offset(gl):
    """A red triangle, then a green one in the same plane offset towards the eye (GL_LESS:
    green wins only if it was offset), with each offset enable on alone, then with none:
    the pixel at the middle of each (a 32 x 32 window)."""
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glPolygonOffset(-2, -4)
    enables = (gl.GL_POLYGON_OFFSET_FILL, gl.GL_POLYGON_OFFSET_LINE, gl.GL_POLYGON_OFFSET_POINT)
    pixels = []
    for enable in (*enables, None):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for color, offset in (((1, 0, 0), None), ((0, 1, 0), enable)):
            if offset is not None:
                gl.glEnable(offset)
            gl.glBegin(gl.GL_TRIANGLES)
            gl.glColor3f(*color)
            gl.glVertex3f(-0.9, -0.9, 0.0)
            gl.glVertex3f(0.9, -0.9, 0.5)
            gl.glVertex3f(0.0, 0.9, -0.5)
            gl.glEnd()
        if enable is not None:
            gl.glDisable(enable)
        pixels.append(list(bytes(gl.glReadPixels(16, 16, 1, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE))))
    return pixels


def _edge_flagged_strips_and_fans(gl, flags):
    """Strips and fans in GL_LINE mode with the edge flags ``flags`` cycled over their
    vertices (llvmpipe hides the edges from flagged-off vertices in them too)."""
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    _pixels(gl, 48, 32)
    for mode, points in (
        (gl.GL_TRIANGLE_STRIP, [(2, 2), (3, 29), (12, 3), (14, 28), (22, 2)]),
        (gl.GL_TRIANGLE_FAN, [(36, 16), (46, 3), (46, 29), (30, 30), (26, 4)]),
        (gl.GL_QUAD_STRIP, [(24, 10), (24, 20), (30, 11), (29, 21)]),
    ):
        _shape(gl, mode, points, edges=flags)
    gl.glEdgeFlag(gl.GL_TRUE)


@scene(48, 32)
def edge_flags_alternating_in_strips_and_fans(gl):
    _edge_flagged_strips_and_fans(gl, [False, True, False])


@scene(48, 32)
def edge_flags_one_in_three_in_strips_and_fans(gl):
    _edge_flagged_strips_and_fans(gl, [False, False, True])

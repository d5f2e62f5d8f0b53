"""Scenes of the core pipeline, each drawn by glemu and by Mesa and compared.

A scene is a function of the GL namespace (``OpenGL.GL`` under Mesa, ``glemu.GL`` under
glemu) that draws into a fresh context; ``SCENES`` maps its name to its window size. The
code is legacy PyOpenGL style and runs unchanged on both.
"""

from __future__ import annotations

import math
import random

from scenekit import COLORS as _COLORS
from scenekit import clear as _clear
from scenekit import perspective as _perspective
from scenekit import scene_registry

SCENES, scene = scene_registry(64, 64)


# Six vertices with distinct colors, laid out so that every triangle mode draws something
# non-degenerate: a zig-zag strip across the window.
_STRIP = [(-0.9, -0.8), (-0.7, 0.7), (-0.3, -0.6), (0.0, 0.85), (0.4, -0.7), (0.8, 0.6)]
# A convex octagon-ish ring for fans and polygons, counter-clockwise.
_RING = [(0.0, 0.0)] + [
    (0.85 * math.cos(a), 0.8 * math.sin(a)) for a in [i * 2 * math.pi / 7 for i in range(7)]
]
_QUADS = [
    (-0.9, -0.9),
    (-0.1, -0.8),
    (-0.2, 0.1),
    (-0.85, 0.0),
    (0.1, -0.2),
    (0.9, -0.3),
    (0.8, 0.85),
    (0.2, 0.7),
]
_QUAD_STRIP = [
    (-0.9, -0.6),
    (-0.8, 0.7),
    (-0.3, -0.8),
    (-0.2, 0.8),
    (0.3, -0.5),
    (0.4, 0.6),
    (0.9, -0.7),
    (0.85, 0.9),
]


def _draw(gl, mode, points, shade):
    _clear(gl)
    gl.glShadeModel(shade)
    gl.glBegin(mode)
    for (x, y), color in zip(points, _COLORS * 2, strict=False):
        gl.glColor3f(*color)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _mode_scenes():
    modes = {
        "triangles": ("GL_TRIANGLES", _STRIP),
        "triangle_strip": ("GL_TRIANGLE_STRIP", _STRIP),
        "triangle_fan": ("GL_TRIANGLE_FAN", _RING),
        "quads": ("GL_QUADS", _QUADS),
        "quad_strip": ("GL_QUAD_STRIP", _QUAD_STRIP),
        "polygon": ("GL_POLYGON", _RING[1:]),
    }
    for label, (mode, points) in modes.items():
        for shade in ("GL_FLAT", "GL_SMOOTH"):

            def draw(gl, mode=mode, points=points, shade=shade):
                _draw(gl, getattr(gl, mode), points, getattr(gl, shade))

            draw.__name__ = f"mode_{label}_{shade[3:].lower()}"
            globals()[draw.__name__] = scene(48, 40)(draw)


_mode_scenes()


@scene(128, 128)
def fill_rule_random_subpixel(gl):
    """Many small triangles at random 1/256-pixel positions, sharing edges in fans: any
    pixel claimed by the wrong triangle, or by none, shows."""
    _clear(gl)
    rng = random.Random(1234)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 128, 0, 128, -1, 1)
    for _ in range(40):
        cx, cy = rng.uniform(8, 120), rng.uniform(8, 120)
        ring = [(cx + rng.uniform(-9, 9), cy + rng.uniform(-9, 9)) for _ in range(6)]
        ring.sort(key=lambda p: math.atan2(p[1] - cy, p[0] - cx))
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glColor3f(rng.random(), rng.random(), rng.random())
        gl.glVertex2f(cx, cy)
        for i, (x, y) in enumerate(ring + ring[:1]):
            gl.glColor3f((i * 37 % 255) / 255.0, rng.random(), (i * 91 % 255) / 255.0)
            gl.glVertex2f(x, y)
        gl.glEnd()


@scene(64, 64)
def fill_rule_pixel_centers(gl):
    """Edges through pixel centers and corners, horizontal, vertical and diagonal: the
    ties decide every edge pixel."""
    _clear(gl)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 64, 0, 64, -1, 1)
    colors = iter(_COLORS * 8)
    for offset in (0.0, 0.5):
        base = 32 * offset * 2
        gl.glBegin(gl.GL_TRIANGLES)
        for x0, y0 in ((2, 2), (18, 2), (2, 18), (18, 18)):
            x, y = x0 + offset, y0 + base + offset
            gl.glColor3f(*next(colors))
            gl.glVertex2f(x, y)
            gl.glVertex2f(x + 12, y)
            gl.glVertex2f(x, y + 12)
            gl.glColor3f(*next(colors))
            gl.glVertex2f(x + 12, y)
            gl.glVertex2f(x + 12, y + 12)
            gl.glVertex2f(x, y + 12)
        gl.glEnd()
    # Quads sharing vertical and horizontal edges at half-pixel positions.
    gl.glBegin(gl.GL_QUADS)
    for i in range(4):
        gl.glColor3f(*next(colors))
        x = 36.5 + 6 * i
        gl.glVertex2f(x, 4.5)
        gl.glVertex2f(x + 6, 4.5)
        gl.glVertex2f(x + 6, 30.0)
        gl.glVertex2f(x, 30.0)
    gl.glEnd()


@scene(96, 96)
def fill_rule_thin_slivers(gl):
    """Long thin triangles and slivers thinner than a pixel, in all directions."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 96, 0, 96, -1, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in range(24):
        angle = i * math.pi / 12
        dx, dy = math.cos(angle), math.sin(angle)
        gl.glColor3f(*_COLORS[i % len(_COLORS)])
        gl.glVertex2f(48 + 4 * dx, 48 + 4 * dy)
        gl.glVertex2f(48 + 44 * dx - 0.3 * dy, 48 + 44 * dy + 0.3 * dx)
        gl.glVertex2f(48 + 44 * dx + 0.3 * dy, 48 + 44 * dy - 0.3 * dx)
    gl.glEnd()


def _depth_scene(gl, func_name):
    """A ramp in depth drawn with GL_LESS, then a crossing ramp with the function tested,
    and finally the first ramp again (the EQUAL case meets exactly equal depths)."""
    _clear(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-0.9, -0.9, -0.8)
    gl.glVertex3f(0.9, -0.9, 0.8)
    gl.glVertex3f(0.9, 0.9, 0.8)
    gl.glVertex3f(-0.9, 0.9, -0.8)
    gl.glEnd()
    gl.glDepthFunc(getattr(gl, func_name))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0, 1, 0)
    gl.glVertex3f(-0.8, -0.8, 0.7)
    gl.glVertex3f(0.8, -0.6, -0.7)
    gl.glVertex3f(0.0, 0.9, 0.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(-0.5, -0.5, -0.8 * 0.5)
    gl.glVertex3f(0.5, -0.5, 0.8 * 0.5)
    gl.glVertex3f(0.5, 0.5, 0.8 * 0.5)
    gl.glVertex3f(-0.5, 0.5, -0.8 * 0.5)
    gl.glEnd()


for _func in ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"):

    def _depth(gl, func=f"GL_{_func}"):
        _depth_scene(gl, func)

    _depth.__name__ = f"depth_{_func.lower()}"
    globals()[_depth.__name__] = scene(48, 48)(_depth)


@scene(64, 64)
def depth_mask_and_color_mask(gl):
    """glDepthMask(GL_FALSE) keeps the depth buffer; glColorMask writes chosen channels."""
    _clear(gl, 0.2, 0.4, 0.6)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 1, 0)
    gl.glVertex3f(-0.9, -0.9, -0.5)
    gl.glVertex3f(0.9, -0.9, -0.5)
    gl.glVertex3f(0.0, 0.9, -0.5)
    gl.glEnd()
    gl.glDepthMask(gl.GL_TRUE)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.3, 1.0, 0.9)
    gl.glVertex3f(-0.9, 0.9, 0.5)
    gl.glVertex3f(0.9, 0.9, 0.5)
    gl.glVertex3f(0.0, -0.9, 0.5)
    gl.glEnd()
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glClearColor(0, 0, 0, 1)
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)


def _winding_pair(gl, x):
    # A counter-clockwise triangle (bottom) and a clockwise one (top) in window space.
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex2f(x - 0.2, -0.9)
    gl.glVertex2f(x + 0.2, -0.9)
    gl.glVertex2f(x, -0.1)
    gl.glColor3f(0, 0.5, 1)
    gl.glVertex2f(x - 0.2, 0.1)
    gl.glVertex2f(x, 0.9)
    gl.glVertex2f(x + 0.2, 0.1)
    gl.glEnd()


@scene(96, 48)
def culling_faces_and_windings(gl):
    """Each cull mode with each front face, on one CCW and one CW triangle."""
    _clear(gl)
    gl.glShadeModel(gl.GL_FLAT)
    x = -0.75
    for front in ("GL_CCW", "GL_CW"):
        gl.glFrontFace(getattr(gl, front))
        for cull in (None, "GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"):
            if cull is None:
                gl.glDisable(gl.GL_CULL_FACE)
            else:
                gl.glEnable(gl.GL_CULL_FACE)
                gl.glCullFace(getattr(gl, cull))
            _winding_pair(gl, x)
            x += 0.21
        gl.glDisable(gl.GL_CULL_FACE)


@scene(80, 64)
def clipping_near_plane(gl):
    """Large triangles running from in front of the eye to far behind it, crossing the
    near plane and the sides, with smooth colors."""
    _clear(gl)
    _perspective(gl, 60, 80 / 64, 0.5, 20)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-3, -1, 2)
    gl.glColor3f(0, 1, 0)
    gl.glVertex3f(3, -1, 2)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(0, -1, -15)
    gl.glColor3f(1, 1, 0)
    gl.glVertex3f(-1, 4, -3)
    gl.glColor3f(0, 1, 1)
    gl.glVertex3f(-1, -4, -3)
    gl.glColor3f(1, 0, 1)
    gl.glVertex3f(-0.2, 0, 1)
    gl.glEnd()


@scene(64, 64)
def clipping_sides_large(gl):
    """Triangles hundreds of times larger than the window, in orthographic projection."""
    _clear(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-300, -250)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(280, -200)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0.3, 0.35)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(-0.9, 0.5)
    gl.glColor3f(1, 0, 1)
    gl.glVertex2f(500, 0.9)
    gl.glColor3f(0, 1, 1)
    gl.glVertex2f(-0.2, 400)
    gl.glEnd()


@scene(64, 64)
def perspective_correct_colors(gl):
    """A floor receding into the distance: colors must be interpolated perspective-correctly."""
    _clear(gl)
    _perspective(gl, 70, 1.0, 0.1, 50)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1, 0, 0)
    gl.glVertex3f(-2, -1, -0.5)
    gl.glColor3f(0, 1, 0)
    gl.glVertex3f(2, -1, -0.5)
    gl.glColor3f(0, 0, 1)
    gl.glVertex3f(2, -1, -30)
    gl.glColor3f(1, 1, 1)
    gl.glVertex3f(-2, -1, -30)
    gl.glEnd()


@scene(80, 60)
def viewports_small_offset_and_outside(gl):
    """The same triangle in viewports smaller than the window, offset, and partly outside."""
    _clear(gl)
    for x, y, w, h in ((0, 0, 40, 30), (45, 5, 30, 50), (-20, 35, 50, 40), (60, -10, 40, 30)):
        gl.glViewport(x, y, w, h)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex2f(-1.2, -1)
        gl.glColor3f(0, 1, 0)
        gl.glVertex2f(1, -0.8)
        gl.glColor3f(0, 0, 1)
        gl.glVertex2f(0, 1.3)
        gl.glEnd()


def _grid_of_quads(gl, draw_one):
    """An 8 x 8 grid of colored quads, drawn through ``draw_one(positions, colors)``."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(17, 0, 0, 1)
    gl.glScalef(0.9, 0.9, 1)
    positions, colors = [], []
    for j in range(8):
        for i in range(8):
            x, y = -1 + i * 0.25, -1 + j * 0.25
            for dx, dy in ((0, 0), (0.25, 0), (0.25, 0.25), (0, 0.25)):
                positions.append((x + dx, y + dy, 0.0))
                colors.append(((i + dx * 4) / 8, (j + dy * 4) / 8, 0.5))
    draw_one(positions, colors)


def _immediate(gl):
    def draw(positions, colors):
        gl.glBegin(gl.GL_QUADS)
        for p, c in zip(positions, colors, strict=True):
            gl.glColor3f(*c)
            gl.glVertex3f(*p)
        gl.glEnd()

    return draw


@scene(64, 64)
def grid_immediate(gl):
    """The grid in immediate mode (the other grid scenes must draw the same image)."""
    _grid_of_quads(gl, _immediate(gl))


@scene(64, 64)
def grid_display_list(gl):
    """The grid compiled into a display list (GL_COMPILE), then called twice."""

    def draw(positions, colors):
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        _immediate(gl)(positions, colors)
        gl.glEndList()
        gl.glCallList(name)
        gl.glCallList(name)

    _grid_of_quads(gl, draw)


@scene(64, 64)
def grid_vertex_arrays(gl):
    """The grid through glVertexPointer / glColorPointer and glDrawArrays."""
    import numpy as np

    def draw(positions, colors):
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array(positions, np.float32))
        gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array(colors, np.float32))
        gl.glDrawArrays(gl.GL_QUADS, 0, len(positions))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)

    _grid_of_quads(gl, draw)


@scene(64, 64)
def grid_elements_in_display_list(gl):
    """The grid through glDrawElements compiled into a list: the arrays are read when the
    list is compiled, so clobbering them afterwards changes nothing."""
    import numpy as np

    def draw(positions, colors):
        vertices = np.array(positions, np.float32)
        rgb = np.array(colors, np.float32)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, rgb)
        name = gl.glGenLists(1)
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glDrawElements(
            gl.GL_QUADS,
            len(positions),
            gl.GL_UNSIGNED_INT,
            np.arange(len(positions), dtype=np.uint32),
        )
        gl.glEndList()
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glCallList(name)

    _grid_of_quads(gl, draw)


def _wavy_mesh(n):
    """An n x n grid of vertices on a wavy sheet in [-1, 1]^2 with their normals and
    colors, and the indices of its cells: two triangles (which share vertices) each."""
    import numpy as np

    u = np.linspace(-1.0, 1.0, n)
    x, y = np.meshgrid(u, u)
    z = 0.25 * np.sin(3.0 * x) * np.cos(2.0 * y)
    dzdx = 0.75 * np.cos(3.0 * x) * np.cos(2.0 * y)
    dzdy = -0.5 * np.sin(3.0 * x) * np.sin(2.0 * y)
    normals = np.stack([-dzdx, -dzdy, np.ones_like(z)], -1).reshape(-1, 3)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    positions = np.stack([x, y, z], -1).reshape(-1, 3)
    colors = np.stack([(x + 1) / 2, (y + 1) / 2, 0.5 + 0 * x], -1).reshape(-1, 3)
    a = np.arange(n * n).reshape(n, n)[:-1, :-1].reshape(-1)
    triangles = np.stack([a, a + 1, a + n, a + 1, a + n + 1, a + n], -1).reshape(-1)
    return (
        positions.astype(np.float32),
        normals.astype(np.float32),
        colors.astype(np.float32),
        triangles.astype(np.uint32),
    )


@scene(128, 128)
def elements_sharing_vertices(gl):
    """glDrawElements of meshes whose primitives share vertices (glemu transforms and
    lights each vertex once): lit triangles, smooth and flat, strips, quads of color
    material, partly beyond the near plane and the window, in and out of a display list,
    and two-sided in line mode with an edge-flag array."""
    import numpy as np

    _clear(gl)
    _perspective(gl, 60, 1.0, 1.0, 20.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
    n = 9
    positions, normals, colors, triangles = _wavy_mesh(n)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)

    def placed(x, y, z, angle):
        gl.glLoadIdentity()
        gl.glTranslatef(x, y, z)
        gl.glRotatef(angle, 1.0, 0.3, 0.0)

    # Lit triangles, smooth, out of a list.
    placed(-1.1, 1.1, -3.5, -30.0)
    gl.glDrawElements(gl.GL_TRIANGLES, len(triangles), gl.GL_UNSIGNED_INT, triangles)
    # Flat shaded (each triangle takes its provoking vertex's color): the triangles of the
    # lower rows, then strips along the upper rows (in which no vertex repeats).
    rows = np.arange(n * n).reshape(n, n)
    gl.glShadeModel(gl.GL_FLAT)
    placed(1.1, 1.1, -3.5, 40.0)
    lower = triangles[: len(triangles) // 2]
    gl.glDrawElements(gl.GL_TRIANGLES, len(lower), gl.GL_UNSIGNED_INT, lower)
    strip = np.stack([rows[5], rows[6]], -1).reshape(-1).astype(np.uint16)
    gl.glDrawElements(gl.GL_TRIANGLE_STRIP, len(strip), gl.GL_UNSIGNED_SHORT, strip)
    for row in (6, 7):
        strip = np.stack([rows[row], rows[row + 1]], -1).reshape(-1).astype(np.uint16)
        gl.glDrawElements(gl.GL_QUAD_STRIP, len(strip), gl.GL_UNSIGNED_SHORT, strip)
    gl.glShadeModel(gl.GL_SMOOTH)
    # Quads of color material in a list, the near corner beyond the near plane and the
    # left side beyond the window's.
    a = rows[:-1, :-1].reshape(-1)
    quads = np.stack([a, a + 1, a + n + 1, a + n], -1).reshape(-1).astype(np.uint32)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_QUADS, len(quads), gl.GL_UNSIGNED_INT, quads)
    gl.glEndList()
    placed(-1.6, -0.9, -2.2, -65.0)
    gl.glCallList(name)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    # Two-sided, front faces as lines drawn where the edge flags allow, back faces filled.
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.9, 0.3, 0.2, 1.0))
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_LINE)
    flags = (np.arange(n * n) % 3 != 0).astype(np.uint8)
    gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glEdgeFlagPointerb(flags)  # bytes (see scenes_polygon_modes.edge_flags_from_arrays)
    placed(1.2, -1.1, -3.8, 60.0)
    gl.glDrawElements(gl.GL_TRIANGLES, len(triangles), gl.GL_UNSIGNED_INT, triangles)
    gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(64, 64)
def interleaved_and_array_element(gl):
    """glInterleavedArrays(GL_C3F_V3F) drawn with glArrayElement inside glBegin/glEnd."""
    import numpy as np

    data = []
    for k in range(12):
        angle = k * math.pi / 6
        data += [
            abs(math.cos(angle)),
            abs(math.sin(angle)),
            0.5,
            0.8 * math.cos(angle),
            0.8 * math.sin(angle),
            0.0,
        ]
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, np.array(data, np.float32))
    gl.glBegin(gl.GL_POLYGON)
    for k in range(12):
        gl.glArrayElement(k)
    gl.glEnd()


@scene(64, 64)
def display_list_nested_and_current_color(gl):
    """Nested lists; a list without colors takes the color current when it is called;
    GL_COMPILE_AND_EXECUTE draws while compiling; glCallLists with glListBase."""
    _clear(gl)
    base = gl.glGenLists(3)
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.9, -0.9)
    gl.glVertex2f(-0.1, -0.9)
    gl.glVertex2f(-0.5, -0.1)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glColor3f(0, 1, 0)
    gl.glTranslatef(1.0, 0, 0)
    gl.glCallList(base)
    gl.glEndList()
    gl.glNewList(base + 2, gl.GL_COMPILE)
    gl.glTranslatef(0, 1.0, 0)
    gl.glColor3f(0, 0, 1)
    gl.glCallList(base)
    gl.glEndList()
    gl.glLoadIdentity()
    gl.glColor3f(1, 0, 0)
    gl.glCallList(base)
    gl.glLoadIdentity()
    gl.glListBase(base)
    gl.glCallLists([2, 1])


@scene(64, 64)
def display_list_runs_of_batches(gl):
    """A list of consecutive glBegin/glEnd batches (replayed as one run by glemu): the
    first batch takes the color current at each call, a color given after a batch's last
    vertex colors the next batch, an empty batch and a line batch sit among triangles."""
    _clear(gl)
    gl.glShadeModel(gl.GL_SMOOTH)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.9, -0.9)
    gl.glVertex2f(-0.5, -0.9)
    gl.glVertex2f(-0.7, -0.5)
    gl.glColor3f(0.2, 0.9, 0.9)  # after the last vertex: the next batch's color
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex2f(-0.4, -0.9)
    gl.glVertex2f(0.0, -0.9)
    gl.glColor3f(0.9, 0.2, 0.6)
    gl.glVertex2f(0.0, -0.5)
    gl.glVertex2f(-0.4, -0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glVertex2f(0.1, -0.9)
    gl.glColor3f(1, 1, 0)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.9, -0.9)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glVertex2f(0.1, -0.4)
    gl.glVertex2f(0.5, -0.4)
    gl.glColor3f(0.4, 0.4, 1)
    gl.glVertex2f(0.1, -0.1)
    gl.glVertex2f(0.5, -0.1)
    gl.glEnd()
    gl.glEndList()
    gl.glColor3f(1, 0, 0)
    gl.glCallList(name)
    gl.glTranslatef(0, 0.55, 0)
    gl.glColor3f(0, 1, 0)
    gl.glCallList(name)


@scene(96, 64)
def immediate_runs_under_changing_state(gl):
    """Consecutive glBegin/glEnd primitives of the program (collected as one run by glemu)
    with what may change between them: current color and normal set outside glBegin, an
    empty primitive whose color colors the next one, a translation, a glMaterial, a line
    strip among the triangles, a command refused inside glBegin, a primitive with no
    vertex, and lighting that takes the normals."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))

    def triangle(x, y, normal=None):
        gl.glBegin(gl.GL_TRIANGLES)
        if normal is not None:
            gl.glNormal3f(*normal)
        gl.glVertex2f(x, y)
        gl.glVertex2f(x + 0.3, y)
        gl.glVertex2f(x + 0.15, y + 0.3)
        gl.glEnd()

    gl.glColor3f(1, 0, 0)
    triangle(-0.95, -0.9)
    gl.glColor3f(0, 1, 0)  # between primitives
    gl.glNormal3f(0.6, 0, 0.8)
    triangle(-0.6, -0.9)
    gl.glBegin(gl.GL_QUADS)  # no vertex: its color and normal are the next ones'
    gl.glColor3f(0.2, 0.4, 1)
    gl.glNormal3f(0, 0.6, 0.8)
    gl.glEnd()
    triangle(-0.25, -0.9)
    gl.glTranslatef(0.05, 0.35, 0)
    triangle(-0.95, -0.9, normal=(0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, (0.3, 0.0, 0.3, 1))
    triangle(-0.6, -0.9)
    gl.glBegin(gl.GL_LINE_STRIP)
    gl.glColor3f(1, 1, 0)
    gl.glVertex2f(0.1, -0.9)
    gl.glVertex2f(0.4, -0.6)
    gl.glVertex2f(0.7, -0.9)
    gl.glEnd()
    gl.glColor3f(0, 1, 1)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    gl.glVertex2f(0.1, 0.0)
    gl.glVertex2f(0.5, 0.0)
    gl.glEnable(gl.GL_CULL_FACE)  # not allowed here: an error, nothing changes
    gl.glColor3f(1, 0.5, 0)
    gl.glVertex2f(0.1, 0.4)
    gl.glVertex2f(0.5, 0.4)
    try:
        gl.glEnd()
    except gl.GLError:  # PyOpenGL's check after glEnd reports the glEnable
        pass
    triangle(0.55, 0.0, normal=(-0.6, 0, 0.8))


@scene(96, 64)
def immediate_runs_with_glmaterial_between_and_inside(gl):
    """Material changes between the program's primitives (glemu: spans of one run), then
    a primitive that calls glMaterial between its vertices: its change applies to the
    material it began under, and what follows takes the material it left."""
    _clear(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
    gl.glNormal3f(0, 0, 1)

    def triangle(x, y, inside=None):
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(x, y)
        if inside is not None:
            gl.glMaterialfv(gl.GL_FRONT, *inside)
        gl.glVertex2f(x + 0.3, y)
        gl.glVertex2f(x + 0.15, y + 0.3)
        gl.glEnd()

    for k, diffuse in enumerate(((1, 0, 0, 1), (0, 1, 0, 1), (0.2, 0.3, 1, 1))):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, diffuse)
        triangle(-0.95 + 0.35 * k, -0.9)
    gl.glPushMatrix()
    gl.glTranslatef(0.1, 0.4, 0)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 5.0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.8, 0.8, 0.2, 1))
    triangle(-0.95, -0.9, inside=(gl.GL_EMISSION, (0.4, 0.0, 0.4, 1)))
    triangle(-0.6, -0.9)  # the emission stays
    gl.glPopMatrix()
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, (0, 0, 0, 1))
    triangle(0.1, -0.9, inside=(gl.GL_AMBIENT_AND_DIFFUSE, (1, 1, 0, 1)))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0, 0, 1, 1))  # not the front's
    triangle(0.45, -0.9)
    triangle(0.45, -0.4)


@scene(32, 32)
def draw_without_vertex_array(gl):
    """glDrawArrays and glDrawElements with the vertex array disabled: Mesa draws every
    vertex at the origin (points show, each with its own color; lines and triangles are
    degenerate), compiled into a list nothing (MESA_DEVIATIONS.md)."""
    _clear(gl)
    colors = [c + (1.0,) for c in _COLORS[:3]]
    gl.glColorPointer(4, gl.GL_FLOAT, 0, [v for c in colors for v in c])
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glPointSize(5)
    gl.glDrawArrays(gl.GL_POINTS, 0, 3)
    gl.glTranslatef(-0.5, 0.0, 0.0)
    gl.glDrawElements(gl.GL_POINTS, 2, gl.GL_UNSIGNED_BYTE, bytes([2, 0]))
    gl.glTranslatef(1.0, 0.0, 0.0)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 3)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_POINTS, 0, 3)
    gl.glEndList()
    gl.glCallList(1)

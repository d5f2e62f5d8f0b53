"""The benchmark scenes: the same code draws in glemu and in Mesa.

Each scene is a function ``scene(gl, glu, glut, width, height)`` taking the namespaces
(``glemu.GL``/``OpenGL.GL``, GLU, GLUT or None) and the window size. It sets the state up
once (lights, materials, display lists, geometry precomputed in Python) and returns the
function that draws one frame, clearing first; the caller times that function and the
``glFinish`` after it (:mod:`glemu.reference.bench.session`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

DrawFrame = Callable[[], None]

# The blending scene's translucent layers, back to front, each covering the window (alpha
# 0.2 to 0.4), and the floor's quads along each side.
_LAYERS = (
    (0.9, 0.2, 0.2, 0.25),
    (0.2, 0.8, 0.3, 0.2),
    (0.2, 0.3, 0.9, 0.3),
    (0.9, 0.8, 0.2, 0.2),
    (0.7, 0.2, 0.8, 0.25),
    (0.2, 0.8, 0.8, 0.2),
    (1.0, 0.5, 0.1, 0.3),
    (0.6, 0.6, 0.6, 0.2),
)
BLEND_LAYERS = len(_LAYERS)
FLOOR_CELLS = 24

# The pixel scene's text: lines of one string.
TEXT = b"The quick brown fox jumps over the lazy dog 0123456789"
TEXT_LINES = 16

# The sphere grid of the geometry- and immediate-mode-bound scenes.
GRID = 5  # 5 x 5 spheres
SLICES = STACKS = 48
SPHERE_RADIUS = 1.0
SPACING = 2.2


@dataclass(frozen=True)
class BenchScene:
    """One row of ``glemu bench``."""

    name: str
    function: str  # "package.module:function"
    what: str
    frames: int  # timed frames per repetition, unless --frames says otherwise
    glut: bool = False  # Mesa's side needs real freeglut (a GLX window on Xvfb)
    phong: bool = False  # glemu shades it per pixel, and also per vertex to compare
    calls_per_frame: int = 0  # glVertex3f and glNormal3f calls a frame makes from Python
    height_ratio: float = 1.0  # the window's height over its width (--size is the width)

    def window(self, size: int) -> tuple[int, int]:
        return size, max(1, round(size * self.height_ratio))


def _spheres_vertices() -> int:
    """Vertices a frame of the immediate-mode scene sends: one quad strip per stack."""
    return GRID * GRID * STACKS * (SLICES + 1) * 2


SCENES: tuple[BenchScene, ...] = (
    BenchScene(
        "fill",
        "glemu.reference.bench.scenes:fill",
        "4 layers of 2 lit triangles, each layer the whole window, depth test on",
        frames=10,
    ),
    BenchScene(
        "blend",
        "glemu.reference.bench.scenes:blend",
        f"{BLEND_LAYERS} window-sized translucent layers blended over a fogged lit floor"
        f" ({FLOOR_CELLS}x{FLOOR_CELLS} quads in a display list)",
        frames=10,
    ),
    BenchScene(
        "geometry",
        "glemu.reference.bench.scenes:geometry",
        f"{GRID * GRID} gluSpheres {SLICES}x{STACKS}, 8 lights, specular, one display list",
        frames=5,
    ),
    BenchScene(
        "immediate",
        "glemu.reference.bench.scenes:immediate",
        "the geometry scene's triangles sent each frame with glBegin/glNormal3f/glVertex3f",
        frames=2,
        calls_per_frame=2 * _spheres_vertices(),
    ),
    BenchScene(
        "phong",
        "glemu.reference.bench.scenes:geometry",
        "the geometry scene lit per pixel (glemu's GL_PHONG_WIN; Mesa draws it per vertex)",
        frames=3,
        phong=True,
    ),
    BenchScene(
        "textured",
        "glemu.reference.bench.scenes:textured",
        "the geometry scene with a mipmapped modulated texture, over a window-sized"
        " trilinear-filtered quad",
        frames=5,
    ),
    BenchScene(
        "pixels",
        "glemu.reference.bench.scenes:pixels",
        f"{TEXT_LINES} lines of GLUT bitmap text ({TEXT_LINES * len(TEXT)} glyphs,"
        " glutBitmapString) over a 128x128 glDrawPixels image zoomed to the window",
        frames=5,
        glut=True,
    ),
    BenchScene(
        "teapots",
        "glemu.reference.bench.scenes:teapots",
        "the Red Book's teapots.c: 24 glutSolidTeapots, one material each, in a display list",
        frames=5,
        glut=True,
        height_ratio=6 / 5,  # teapots.c's 500 x 600 window
    ),
)


# -- fill-bound --------------------------------------------------------------------------


def fill(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """Every pixel is drawn four times: the layers go back to front, so each passes the
    depth test and is written. Lit per vertex, so the time is the rasterizer's."""
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)  # eye z = 1 is nearest, z = -1 farthest
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.1, 0.1, 0.15, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    corners = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))
    normals = [(0.5 * x, 0.4 * y, 1.0) for x, y in corners]  # tilted: the colors vary
    layers = (
        (-0.75, (0.8, 0.3, 0.2, 1.0)),
        (-0.25, (0.2, 0.7, 0.3, 1.0)),
        (0.25, (0.3, 0.4, 0.9, 1.0)),
        (0.75, (0.8, 0.8, 0.3, 1.0)),
    )

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for z, color in layers:
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, color)
            gl.glBegin(gl.GL_TRIANGLES)
            for corner in (0, 1, 2, 0, 2, 3):
                gl.glNormal3f(*normals[corner])
                gl.glVertex3f(*corners[corner], z)
            gl.glEnd()

    return draw


# -- blending over a fogged floor: fill-bound, read-modify-write --------------------------


def _floor_list(gl: Any) -> int:
    """The ground (y = -1.5, x in [-30, 30], z from -2 to -50) as FLOOR_CELLS^2 quads with
    normals up, compiled into a display list; returns its name."""
    floor_list = gl.glGenLists(1)
    gl.glNewList(floor_list, gl.GL_COMPILE)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    xs = [-30.0 + 60.0 * i / FLOOR_CELLS for i in range(FLOOR_CELLS + 1)]
    zs = [-2.0 - 48.0 * i / FLOOR_CELLS for i in range(FLOOR_CELLS + 1)]
    for near, far in zip(zs[:-1], zs[1:], strict=True):
        for left, right in zip(xs[:-1], xs[1:], strict=True):
            for x, z in ((left, near), (right, near), (right, far), (left, far)):
                gl.glVertex3f(x, -1.5, z)
    gl.glEnd()
    gl.glEndList()
    return floor_list


def blend(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """A lit floor fading into linear fog (depth test on, one display list), then eight
    window-sized quads blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, unlit, unfogged
    and without the depth test: every pixel is read and written eight times."""
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    half = 0.5
    aspect = width / height
    gl.glFrustum(-half * aspect, half * aspect, -half, half, 1.0, 60.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glRotatef(8.0, 1.0, 0.0, 0.0)  # looking a little down: the horizon above the middle
    fog_color = (0.55, 0.6, 0.7, 1.0)
    gl.glClearColor(*fog_color)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogfv(gl.GL_FOG_COLOR, fog_color)
    gl.glFogf(gl.GL_FOG_START, 4.0)
    gl.glFogf(gl.GL_FOG_END, 45.0)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 3.0, -8.0, 1.0))  # above the floor
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 0.95, 0.85, 1.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.08)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.4, 0.7, 0.35, 1.0))
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    floor_list = _floor_list(gl)
    corners = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_FOG)
        gl.glCallList(floor_list)
        gl.glDisable(gl.GL_DEPTH_TEST)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_FOG)
        gl.glEnable(gl.GL_BLEND)
        gl.glMatrixMode(gl.GL_PROJECTION)  # the layers in normalized device coordinates
        gl.glPushMatrix()
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glPushMatrix()
        gl.glLoadIdentity()
        for color in _LAYERS:
            gl.glColor4f(*color)
            gl.glBegin(gl.GL_QUADS)
            for x, y in corners:
                gl.glVertex2f(x, y)
            gl.glEnd()
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glPopMatrix()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glDisable(gl.GL_BLEND)

    return draw


# -- the sphere grid: geometry-bound, immediate-mode-bound, per-pixel Phong ---------------


def _lit_sphere_grid_state(gl: Any, width: int, height: int) -> list[tuple]:
    """Projection, 8 lights (directional, point with attenuation, spots) and the depth test;
    returns each sphere's (x, y, diffuse, shininess)."""
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    half = 0.42
    aspect = width / height
    gl.glFrustum(-half * aspect, half * aspect, -half, half, 1.0, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()  # the lights are placed in eye space
    gl.glClearColor(0.05, 0.05, 0.08, 1)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    # (position, diffuse, specular, attenuation (constant, linear, quadratic), spot
    # (direction, cutoff, exponent) or None)
    lights = (
        ((1.0, 1.0, 2.0, 0.0), (0.35, 0.35, 0.3), (0.4, 0.4, 0.4), (1, 0, 0), None),
        ((-1.0, 0.3, 0.8, 0.0), (0.1, 0.15, 0.3), (0.2, 0.2, 0.3), (1, 0, 0), None),
        ((4.0, 4.0, -8.0, 1.0), (0.6, 0.5, 0.3), (0.5, 0.5, 0.5), (0.5, 0.05, 0.01), None),
        ((-5.0, -3.0, -6.0, 1.0), (0.3, 0.5, 0.3), (0.3, 0.3, 0.3), (0.2, 0.0, 0.02), None),
        (
            (0.0, 7.0, -7.0, 1.0),
            (0.7, 0.7, 0.7),
            (0.6, 0.6, 0.6),
            (1, 0, 0),
            ((0, -1, -0.4), 30, 8),
        ),
        (
            (-7.0, 0.0, -5.0, 1.0),
            (0.6, 0.2, 0.2),
            (0.4, 0.4, 0.4),
            (1, 0.02, 0),
            ((1, 0, -1), 45, 2),
        ),
        (
            (7.0, -5.0, -4.0, 1.0),
            (0.2, 0.3, 0.7),
            (0.5, 0.5, 0.5),
            (1, 0.05, 0),
            ((-1, 0.6, -1), 25, 16),
        ),
        (
            (0.0, 0.0, -3.0, 1.0),
            (0.3, 0.3, 0.2),
            (0.3, 0.3, 0.3),
            (0.5, 0.1, 0),
            ((0, 0, -1), 60, 1),
        ),
    )
    for index, (position, diffuse, specular, attenuation, spot) in enumerate(lights):
        light = gl.GL_LIGHT0 + index
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, position)
        gl.glLightfv(light, gl.GL_DIFFUSE, (*diffuse, 1.0))
        gl.glLightfv(light, gl.GL_SPECULAR, (*specular, 1.0))
        for name, value in zip(
            (gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION),
            attenuation,
            strict=True,
        ):
            gl.glLightf(light, name, value)
        if spot is not None:
            direction, cutoff, exponent = spot
            gl.glLightfv(light, gl.GL_SPOT_DIRECTION, direction)
            gl.glLightf(light, gl.GL_SPOT_CUTOFF, cutoff)
            gl.glLightf(light, gl.GL_SPOT_EXPONENT, exponent)
    gl.glTranslatef(0.0, 0.0, -14.0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    spheres = []
    for row in range(GRID):
        for column in range(GRID):
            x = (column - (GRID - 1) / 2) * SPACING
            y = (row - (GRID - 1) / 2) * SPACING
            diffuse = (0.3 + 0.15 * column, 0.3 + 0.1 * row, 0.9 - 0.15 * column, 1.0)
            spheres.append((x, y, diffuse, 10.0 + 20.0 * row))
    return spheres


def _sphere_material(gl: Any, diffuse: tuple, shininess: float) -> None:
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, diffuse)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess)


def geometry(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """25 gluSpheres (about 115k triangles) compiled once into a display list."""
    spheres = _lit_sphere_grid_state(gl, width, height)
    quadric = glu.gluNewQuadric()
    scene_list = gl.glGenLists(1)
    gl.glNewList(scene_list, gl.GL_COMPILE)
    for x, y, diffuse, shininess in spheres:
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        _sphere_material(gl, diffuse, shininess)
        glu.gluSphere(quadric, SPHERE_RADIUS, SLICES, STACKS)
        gl.glPopMatrix()
    gl.glEndList()
    glu.gluDeleteQuadric(quadric)

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glCallList(scene_list)

    return draw


TEXTURE_SIZE = 256
BACKDROP_REPEATS = 8  # the backdrop's texture repeats across the window: minified about 4x


def _bench_texture(gl: Any) -> None:
    """A 256 x 256 RGB texture (a checkerboard of 32-texel squares with finer stripes) with
    its mipmaps generated (GL_GENERATE_MIPMAP), repeated, trilinear, modulated."""
    texture = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    texels = bytearray()
    for y in range(TEXTURE_SIZE):
        for x in range(TEXTURE_SIZE):
            square = ((x >> 5) + (y >> 5)) & 1
            stripe = 40 if (x + 2 * y) & 8 else 0
            texels += bytes((200 - stripe, 120 + 100 * square, 60 + 150 * (1 - square)))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGB, TEXTURE_SIZE, TEXTURE_SIZE, 0, gl.GL_RGB,
        gl.GL_UNSIGNED_BYTE, bytes(texels),
    )  # fmt: skip
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def textured(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """The sphere grid textured (gluQuadricTexture), in one display list with a backdrop:
    a window-sized quad at the back, its texture minified and filtered trilinearly."""
    spheres = _lit_sphere_grid_state(gl, width, height)
    _bench_texture(gl)
    quadric = glu.gluNewQuadric()
    glu.gluQuadricTexture(quadric, gl.GL_TRUE)
    scene_list = gl.glGenLists(1)
    gl.glNewList(scene_list, gl.GL_COMPILE)
    gl.glPushMatrix()  # the backdrop: unlit, filling the window just inside the far plane
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 1.0, 1.0)
    repeats = BACKDROP_REPEATS * width / TEXTURE_SIZE * 0.5
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glTexCoord2f((x + 1) * repeats, (y + 1) * repeats * height / width)
        gl.glVertex3f(x, y, 0.999)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPopMatrix()
    for x, y, diffuse, shininess in spheres:
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        _sphere_material(gl, diffuse, shininess)
        glu.gluSphere(quadric, SPHERE_RADIUS, SLICES, STACKS)
        gl.glPopMatrix()
    gl.glEndList()
    glu.gluDeleteQuadric(quadric)

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glCallList(scene_list)

    return draw


def _sphere_strips(radius: float, slices: int, stacks: int) -> list[list[tuple]]:
    """A sphere as quad strips, one per stack from the +z pole down: each vertex is
    (nx, ny, nz, x, y, z) as Python floats, counter-clockwise seen from outside."""
    rings = []
    for stack in range(stacks + 1):
        phi = math.pi * stack / stacks
        ring = []
        for slice_ in range(slices + 1):
            theta = 2.0 * math.pi * (slice_ % slices) / slices
            normal = (math.cos(theta) * math.sin(phi), math.sin(theta) * math.sin(phi))
            normal = (*normal, math.cos(phi))
            ring.append((*normal, *(radius * n for n in normal)))
        rings.append(ring)
    strips = []
    for upper, lower in zip(rings[:-1], rings[1:], strict=True):
        strip = []
        for top, bottom in zip(upper, lower, strict=True):
            strip += [top, bottom]
        strips.append(strip)
    return strips


def immediate(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """The geometry scene's spheres sent every frame from Python: glBegin(GL_QUAD_STRIP),
    then glNormal3f and glVertex3f for each vertex, from lists computed once here."""
    spheres = _lit_sphere_grid_state(gl, width, height)
    strips = _sphere_strips(SPHERE_RADIUS, SLICES, STACKS)
    begin, end, quad_strip = gl.glBegin, gl.glEnd, gl.GL_QUAD_STRIP
    normal3f, vertex3f = gl.glNormal3f, gl.glVertex3f

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for x, y, diffuse, shininess in spheres:
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0.0)
            _sphere_material(gl, diffuse, shininess)
            for strip in strips:
                begin(quad_strip)
                for nx, ny, nz, vx, vy, vz in strip:
                    normal3f(nx, ny, nz)
                    vertex3f(vx, vy, vz)
                end()
            gl.glPopMatrix()

    return draw


# -- the GLUT teapot grid ----------------------------------------------------------------

# teapots.c (OpenGL Programming Guide): renderTeapot's arguments, x, y, then ambient, diffuse
# and specular RGB, and the shininess (times 128), one teapot per material, in the book's order.
_TEAPOTS_C = """
2 17 0.0215 0.1745 0.0215 0.07568 0.61424 0.07568 0.633 0.727811 0.633 0.6
2 14 0.135 0.2225 0.1575 0.54 0.89 0.63 0.316228 0.316228 0.316228 0.1
2 11 0.05375 0.05 0.06625 0.18275 0.17 0.22525 0.332741 0.328634 0.346435 0.3
2 8 0.25 0.20725 0.20725 1 0.829 0.829 0.296648 0.296648 0.296648 0.088
2 5 0.1745 0.01175 0.01175 0.61424 0.04136 0.04136 0.727811 0.626959 0.626959 0.6
2 2 0.1 0.18725 0.1745 0.396 0.74151 0.69102 0.297254 0.30829 0.306678 0.1
6 17 0.329412 0.223529 0.027451 0.780392 0.568627 0.113725 0.992157 0.941176 0.807843 0.21794872
6 14 0.2125 0.1275 0.054 0.714 0.4284 0.18144 0.393548 0.271906 0.166721 0.2
6 11 0.25 0.25 0.25 0.4 0.4 0.4 0.774597 0.774597 0.774597 0.6
6 8 0.19125 0.0735 0.0225 0.7038 0.27048 0.0828 0.256777 0.137622 0.086014 0.1
6 5 0.24725 0.1995 0.0745 0.75164 0.60648 0.22648 0.628281 0.555802 0.366065 0.4
6 2 0.19225 0.19225 0.19225 0.50754 0.50754 0.50754 0.508273 0.508273 0.508273 0.4
10 17 0.0 0.0 0.0 0.01 0.01 0.01 0.5 0.5 0.5 0.25
10 14 0.0 0.1 0.06 0.0 0.50980392 0.50980392 0.50196078 0.50196078 0.50196078 0.25
10 11 0.0 0.0 0.0 0.1 0.35 0.1 0.45 0.55 0.45 0.25
10 8 0.0 0.0 0.0 0.5 0.0 0.0 0.7 0.6 0.6 0.25
10 5 0.0 0.0 0.0 0.55 0.55 0.55 0.7 0.7 0.7 0.25
10 2 0.0 0.0 0.0 0.5 0.5 0.0 0.6 0.6 0.5 0.25
14 17 0.02 0.02 0.02 0.01 0.01 0.01 0.4 0.4 0.4 0.078125
14 14 0.0 0.05 0.05 0.4 0.5 0.5 0.04 0.7 0.7 0.078125
14 11 0.0 0.05 0.0 0.4 0.5 0.4 0.04 0.7 0.04 0.078125
14 8 0.05 0.0 0.0 0.5 0.4 0.4 0.7 0.04 0.04 0.078125
14 5 0.05 0.05 0.05 0.5 0.5 0.5 0.7 0.7 0.7 0.078125
14 2 0.05 0.05 0.0 0.5 0.5 0.4 0.7 0.7 0.04 0.078125
"""
TEAPOTS = tuple(
    (v[0], v[1], tuple(v[2:5]), tuple(v[5:8]), tuple(v[8:11]), v[11])
    for v in ([float(n) for n in line.split()] for line in _TEAPOTS_C.strip().splitlines())
)


def teapots(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """teapots.c's init, reshape and display: one light, the teapot in a display list
    called for each material."""
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 3.0, 3.0, 0.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, (0.0,))
    gl.glFrontFace(gl.GL_CW)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    teapot_list = gl.glGenLists(1)
    gl.glNewList(teapot_list, gl.GL_COMPILE)
    glut.glutSolidTeapot(1.0)
    gl.glEndList()

    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if width <= height:
        gl.glOrtho(0.0, 16.0, 0.0, 16.0 * height / width, -10.0, 10.0)
    else:
        gl.glOrtho(0.0, 16.0 * width / height, 0.0, 16.0, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)

    def draw() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        for x, y, ambient, diffuse, specular, shininess in TEAPOTS:
            gl.glPushMatrix()
            gl.glTranslatef(x, y, 0.0)
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (*ambient, 1.0))
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (*diffuse, 1.0))
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (*specular, 1.0))
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shininess * 128.0)
            gl.glCallList(teapot_list)
            gl.glPopMatrix()

    return draw


# -- pixel rectangles --------------------------------------------------------------------


def pixels(gl: Any, glu: Any, glut: Any, width: int, height: int) -> DrawFrame:
    """A HUD over an image: a 128x128 RGB image zoomed to cover the window, then lines of
    text by glutBitmapString, each line its color (glBitmap a glyph)."""
    import numpy as np

    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.1, 0.1, 0.15, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    y, x = np.mgrid[0:128, 0:128]
    image = np.stack([x * 2, y * 2, (x + y) % 256], axis=-1).astype(np.uint8)
    line_height = max(1, height // (TEXT_LINES + 1))

    def frame() -> None:
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glRasterPos2i(0, 0)
        gl.glPixelZoom(width / 128, height / 128)
        gl.glDrawPixels(128, 128, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
        gl.glPixelZoom(1, 1)
        for line in range(TEXT_LINES):
            gl.glColor3f(1.0, 1.0 - line / TEXT_LINES, 0.3 + line / (2 * TEXT_LINES))
            gl.glRasterPos2i(4, height - (line + 1) * line_height)
            glut.glutBitmapString(glut.GLUT_BITMAP_HELVETICA_12, TEXT)

    return frame

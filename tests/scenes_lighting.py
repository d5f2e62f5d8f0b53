"""Lighting scenes: every light, material and light-model parameter, drawn by glemu and by
Mesa and compared. Geometry is tessellated here (no GLU), the same for both."""

from __future__ import annotations

import math

import numpy as np
from scenekit import scene_registry

SCENES, scene = scene_registry(64, 64)


def sphere(gl, radius=1.0, slices=24, stacks=16):
    """A sphere of quad strips with unit normals, counter-clockwise from outside."""
    for j in range(stacks):
        phi0 = math.pi * j / stacks - math.pi / 2
        phi1 = math.pi * (j + 1) / stacks - math.pi / 2
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(slices + 1):
            theta = 2 * math.pi * i / slices
            for phi in (phi1, phi0):
                x, y, z = (
                    math.cos(phi) * math.cos(theta),
                    math.sin(phi),
                    math.cos(phi) * math.sin(-theta),
                )
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def plane(gl, size=2.0, cells=24, z=0.0):
    """A square facing +z, finely tessellated so per-vertex lighting shows spots."""
    step = size / cells
    gl.glNormal3f(0, 0, 1)
    for j in range(cells):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(cells + 1):
            x = -size / 2 + i * step
            gl.glVertex3f(x, -size / 2 + (j + 1) * step, z)
            gl.glVertex3f(x, -size / 2 + j * step, z)
        gl.glEnd()


def _setup(gl, perspective=True):
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 20)
    else:
        gl.glOrtho(-1.3, 1.3, -1.3, 1.3, -5, 5)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if perspective:
        gl.glTranslatef(0, 0, -4)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)


def _material(
    gl,
    diffuse=(0.8, 0.6, 0.3, 1),
    specular=(0, 0, 0, 1),
    shininess=0.0,
    ambient=(0.2, 0.2, 0.2, 1),
    emission=(0, 0, 0, 1),
    face=None,
):
    face = gl.GL_FRONT_AND_BACK if face is None else face
    gl.glMaterialfv(face, gl.GL_AMBIENT, ambient)
    gl.glMaterialfv(face, gl.GL_DIFFUSE, diffuse)
    gl.glMaterialfv(face, gl.GL_SPECULAR, specular)
    gl.glMaterialfv(face, gl.GL_EMISSION, emission)
    gl.glMaterialf(face, gl.GL_SHININESS, shininess)


@scene()
def directional_diffuse(gl):
    """One directional light, diffuse only, on a sphere (the default light 0)."""
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl)
    sphere(gl)


def _specular(gl, shininess):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1, 1, 2, 0))
    _material(gl, diffuse=(0.3, 0.4, 0.7, 1), specular=(1, 1, 1, 1), shininess=shininess)
    sphere(gl, slices=32, stacks=24)


for _shininess in (0, 1, 10, 128):

    def _spec(gl, s=float(_shininess)):
        _specular(gl, s)

    _spec.__name__ = f"specular_shininess_{_shininess}"
    globals()[_spec.__name__] = scene()(_spec)


def _point_light(gl, attenuation):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.6, 0.8, 1.6, 1))
    for pname, value in zip(
        (gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION),
        attenuation,
        strict=True,
    ):
        gl.glLightf(gl.GL_LIGHT0, pname, value)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.1, 0.1, 1))
    _material(gl, specular=(0.6, 0.6, 0.6, 1), shininess=20)
    sphere(gl)


for _label, _att in (
    ("none", (1, 0, 0)),
    ("constant", (2.5, 0, 0)),
    ("linear", (0.2, 0.6, 0)),
    ("quadratic", (0.1, 0, 0.5)),
    ("zero", (0, 0, 0)),  # GL allows it: an infinite attenuation (a crash in glemu once)
):

    def _point(gl, a=_att):
        _point_light(gl, a)

    _point.__name__ = f"point_light_attenuation_{_label}"
    globals()[_point.__name__] = scene()(_point)


def _spot(gl, cutoff, exponent, direction=(0, 0, -1), position=(0, 0, 2.5, 1)):
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, position)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, direction)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
    _material(gl, diffuse=(0.9, 0.9, 0.9, 1), ambient=(0.1, 0.1, 0.1, 1))
    plane(gl, size=2.4, cells=32)


for _label, _args in (
    ("cutoff_20_exponent_0", (20, 0)),
    ("cutoff_35_exponent_8", (35, 8)),
    ("cutoff_35_exponent_128", (35, 128)),
    ("cutoff_90", (90, 2)),
    ("cutoff_180", (180, 30)),
    ("tilted", (25, 4, (0.3, -0.2, -1))),
):

    def _spot_scene(gl, a=_args):
        _spot(gl, *a)

    _spot_scene.__name__ = f"spot_{_label}"
    globals()[_spot_scene.__name__] = scene()(_spot_scene)


@scene()
def spot_on_directional_light(gl):
    """piglit's infinite-spot-light: a spot cutoff applies to a directional light too."""
    _spot(gl, 30, 2, direction=(0, 0, -1), position=(0, 0, 1, 0))


@scene()
def local_viewer(gl):
    _setup(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(1, 1, 1, 1), shininess=30)
    gl.glTranslatef(0.6, 0, 0)
    sphere(gl, radius=0.8)
    gl.glTranslatef(-1.2, 0, 0)
    sphere(gl, radius=0.8)


@scene()
def infinite_viewer(gl):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(1, 1, 1, 1), shininess=30)
    gl.glTranslatef(0.6, 0, 0)
    sphere(gl, radius=0.8)
    gl.glTranslatef(-1.2, 0, 0)
    sphere(gl, radius=0.8)


@scene()
def separate_specular_color(gl):
    _setup(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1, 1, 1, 0))
    _material(gl, diffuse=(0.7, 0.1, 0.1, 1), specular=(0.9, 0.9, 0.9, 1), shininess=12)
    sphere(gl)


def _two_sided(gl, front_face):
    """An open cylinder seen from outside and inside: back faces lit with the back
    material and the reversed normal."""
    _setup(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glFrontFace(front_face)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.5, 0.3, 1, 0))
    _material(gl, diffuse=(0.2, 0.8, 0.2, 1), face=gl.GL_FRONT)
    _material(gl, diffuse=(0.9, 0.2, 0.7, 1), specular=(1, 1, 1, 1), shininess=8, face=gl.GL_BACK)
    gl.glRotatef(60, 1, 0, 0)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(25):
        theta = math.pi * 1.3 * i / 24
        x, z = math.cos(theta), math.sin(theta)
        gl.glNormal3f(x, 0, z)
        gl.glVertex3f(x, -1, z)
        gl.glVertex3f(x, 1, z)
    gl.glEnd()


@scene()
def two_sided_ccw(gl):
    _two_sided(gl, gl.GL_CCW)


@scene()
def two_sided_cw(gl):
    _two_sided(gl, gl.GL_CW)


def _color_material(gl, mode, face=None):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1.5, 0))
    _material(gl, diffuse=(0.5, 0.5, 0.5, 1), specular=(0.5, 0.5, 0.5, 1), shininess=10)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK if face is None else face, mode)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(8):
        angle0, angle1 = k * math.pi / 4, (k + 1) * math.pi / 4
        gl.glColor3f(k / 7, 1 - k / 7, 0.5)
        gl.glNormal3f(0, 0, 1)
        gl.glVertex3f(0, 0, 0.3)
        gl.glColor3f(0.9, k / 7, 0.2)
        gl.glNormal3f(math.cos(angle0), math.sin(angle0), 0.4)
        gl.glVertex3f(math.cos(angle0), math.sin(angle0), 0)
        gl.glNormal3f(math.cos(angle1), math.sin(angle1), 0.4)
        gl.glVertex3f(math.cos(angle1), math.sin(angle1), 0)
    gl.glEnd()


for _mode in ("AMBIENT", "DIFFUSE", "SPECULAR", "EMISSION", "AMBIENT_AND_DIFFUSE"):

    def _cm(gl, m=f"GL_{_mode}"):
        _color_material(gl, getattr(gl, m))

    _cm.__name__ = f"color_material_{_mode.lower()}"
    globals()[_cm.__name__] = scene()(_cm)


@scene()
def color_material_back_face_only(gl):
    """Tracking the back material leaves the front material alone."""
    _color_material(gl, gl.GL_DIFFUSE, face=gl.GL_BACK)


def _scaled(gl, scale, normalize, rescale):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(0.7, 0.7, 0.7, 1), shininess=16)
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    if rescale:
        gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glScalef(*scale)
    sphere(gl, radius=1.0 / max(scale))


for _label, _args in (
    ("uniform_neither", ((0.5, 0.5, 0.5), False, False)),
    ("uniform_rescale", ((0.5, 0.5, 0.5), False, True)),
    ("uniform_normalize", ((1.6, 1.6, 1.6), True, False)),
    ("nonuniform_normalize", ((1.2, 0.6, 0.9), True, False)),
    ("nonuniform_neither", ((1.2, 0.6, 0.9), False, False)),
    ("nonuniform_rescale", ((1.2, 0.6, 0.9), False, True)),
):

    def _sc(gl, a=_args):
        _scaled(gl, *a)

    _sc.__name__ = f"normals_{_label}"
    globals()[_sc.__name__] = scene()(_sc)


@scene()
def normals_under_a_singular_modelview(gl):
    """A quad lit under a modelview that has no inverse (z flattened): Mesa's analysis
    keeps the identity as the inverse, and normals are transformed by that (a
    pseudo-inverse once gave 61% of the pixels another color)."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(0.5, 0.5, 0.5, 1), shininess=8)
    gl.glScalef(1, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.3, 0.2, 0.9)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()


@scene()
def unnormalized_normals(gl):
    """Normals of length 0.5 and 2 lit as GL lights them when nothing normalizes."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    _material(gl, specular=(0.5, 0.5, 0.5, 1), shininess=4)
    for x0, length in ((-1.2, 0.5), (0.0, 2.0)):
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0, 0, length)
        for x, y in ((x0, -1), (x0 + 1.1, -1), (x0 + 1.1, 1), (x0, 1)):
            gl.glVertex3f(x, y, 0)
        gl.glEnd()


@scene()
def lights_under_different_modelviews(gl):
    """Light positions and spot directions are taken under the modelview of the call."""
    _setup(gl)
    gl.glPushMatrix()
    gl.glRotatef(90, 0, 1, 0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))  # ends up along +x
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0, 2, 0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.2, 0.3, 1, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0, 0, 0, 1))  # a point above the sphere
    gl.glRotatef(-90, 1, 0, 0)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0, 0, 1))  # rotated to point down
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30)
    gl.glPopMatrix()
    gl.glRotatef(30, 1, 1, 0)
    _material(gl)
    sphere(gl)


@scene()
def eight_lights(gl):
    """All eight lights at once: directional, point with attenuation, spots, colors."""
    _setup(gl)
    colors = [
        (1, 0, 0, 1),
        (0, 1, 0, 1),
        (0, 0, 1, 1),
        (1, 1, 0, 1),
        (0, 1, 1, 1),
        (1, 0, 1, 1),
        (0.5, 0.5, 0.5, 1),
        (1, 0.5, 0, 1),
    ]
    for i in range(8):
        light = gl.GL_LIGHT0 + i
        angle = i * math.pi / 4
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_DIFFUSE, colors[i])
        gl.glLightfv(light, gl.GL_SPECULAR, (0.4, 0.4, 0.4, 1))
        gl.glLightfv(light, gl.GL_AMBIENT, (0.02, 0.02, 0.02, 1))
        w = 0.0 if i % 3 == 0 else 1.0
        gl.glLightfv(light, gl.GL_POSITION, (2 * math.cos(angle), 2 * math.sin(angle), 1.5, w))
        if i % 3 == 1:
            gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.3)
        if i % 3 == 2:
            gl.glLightfv(light, gl.GL_SPOT_DIRECTION, (-math.cos(angle), -math.sin(angle), -1))
            gl.glLightf(light, gl.GL_SPOT_CUTOFF, 40)
            gl.glLightf(light, gl.GL_SPOT_EXPONENT, 3)
    _material(gl, diffuse=(0.8, 0.8, 0.8, 1), specular=(0.6, 0.6, 0.6, 1), shininess=25)
    sphere(gl, slices=32, stacks=24)


@scene()
def global_ambient_and_emission(gl):
    _setup(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.1, 0.4, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.3, 0.1, 1))
    _material(gl, ambient=(0.8, 0.8, 0.8, 0.5), emission=(0.1, 0.0, 0.2, 1))
    sphere(gl)


@scene()
def lit_flat_shading(gl):
    """Flat shading takes the provoking vertex's lit color."""
    _setup(gl)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(0.5, 0.5, 0.5, 1), shininess=10)
    sphere(gl, slices=12, stacks=8)


@scene()
def material_changes_inside_begin_end(gl):
    """glMaterial between glBegin and glEnd changes the material from the next vertex on."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glNormal3f(0, 0, 1)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(9):
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (i / 8, 1 - i / 8, 0.4, 1))
        if i == 4:
            gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0, 0, 0.5, 1))
        x = -1.2 + i * 0.3
        gl.glVertex3f(x, -1 if i % 2 else 1, 0)
    gl.glEnd()


@scene()
def materials_in_display_list(gl):
    """piglit's gl-1.0-dlist-materials: glMaterial compiled outside and inside glBegin."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(0, -1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 1, 0, 1))
    gl.glVertex2f(0, 0)
    gl.glVertex2f(-1, 0)
    gl.glEnd()
    gl.glEndList()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 1, 1))  # overridden by the list
    gl.glCallList(name)
    gl.glBegin(gl.GL_QUADS)  # draws with the material the list left: green
    gl.glVertex2f(0.1, 0.1)
    gl.glVertex2f(1, 0.1)
    gl.glVertex2f(1, 1)
    gl.glVertex2f(0.1, 1)
    gl.glEnd()


@scene()
def shade_model_in_display_list(gl):
    """piglit's gl-1.0-dlist-shademodel: glShadeModel compiled into a list."""
    _setup(gl, perspective=False)
    gl.glDisable(gl.GL_LIGHTING)
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glEndList()
    gl.glCallList(name)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1, -1)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(1, -1)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0, 1)
    gl.glEnd()


@scene(96, 32)
def color_material_in_fused_lists(gl):
    """NeHe lesson 44's occluder: a list enables GL_COLOR_MATERIAL, sets a color and draws
    lit primitives, which glemu replays as one run (api/list_batches.py); the color
    reaches the material at the run's first glBegin. Then a list whose color changes
    between its primitives, and one with a color inside each."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glDisable(gl.GL_LIGHTING)

    def triangle(x, color=None):
        gl.glBegin(gl.GL_TRIANGLES)
        if color:
            gl.glColor3f(*color)
        gl.glNormal3f(0, 0, 1)
        gl.glVertex2f(x - 0.4, -0.8)
        gl.glVertex2f(x + 0.4, -0.8)
        gl.glVertex2f(x, 0.8)
        gl.glEnd()

    base = gl.glGenLists(3)
    for k in range(3):
        gl.glNewList(base + k, gl.GL_COMPILE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(0.0, 0.0, 1.0)
        gl.glEnable(gl.GL_LIGHTING)
        for i, x in enumerate((-0.5, 0.5)):
            if k == 1:
                gl.glColor3f(1.0, 0.5 * i, 0.0)
            triangle(x, (0.0, 1.0, 0.5 * i) if k == 2 else None)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glEndList()
    for k in range(3):
        gl.glViewport(32 * k, 0, 32, 32)
        gl.glColor3f(1, 1, 1)
        gl.glCallList(base + k)


@scene()
def color_material_with_color_array(gl):
    """piglit's gl-1.1-color-material-array: per-vertex colors from an array tracked by
    GL_COLOR_MATERIAL."""
    import numpy as np

    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    vertices = np.array([(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)], np.float32)
    colors = np.array([(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)], np.float32)
    gl.glNormal3f(0, 0, 1)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, colors)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


def _list_colors_setup(gl):
    """Light 0 on, lighting and GL_COLOR_MATERIAL off: the lists below turn both on, as
    NeHe lesson 44's does (its glEnable(GL_COLOR_MATERIAL) copies the current white into
    the tracked terms)."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1, 0))
    gl.glDisable(gl.GL_LIGHTING)


def _sphere_lit_with(gl, color, x=0.0, radius=0.45):
    """A glColor outside any primitive, lighting turned on after it, then a sphere at x."""
    gl.glColor3f(*color)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glPushMatrix()
    gl.glTranslatef(x, 0, 0)
    sphere(gl, radius=radius, slices=12, stacks=8)
    gl.glPopMatrix()


@scene(96, 64)
def list_color_before_its_primitives(gl):
    """NeHe lesson 44's cylinder: a list enables GL_COLOR_MATERIAL and gives a glColor
    outside its primitives, a command or two before them. When the list runs, its
    primitives (several: one op, api/list_batches.py) flush the color into the tracked
    terms first, as Mesa's vbo_save does at the playback of its vertices, so they are lit
    with it. Left, in one list; right, the primitives in a list called by the one giving
    the color, under GL_DIFFUSE."""
    _list_colors_setup(gl)
    lists = gl.glGenLists(3)
    gl.glNewList(lists, gl.GL_COMPILE)
    sphere(gl, radius=0.45, slices=12, stacks=8)
    gl.glEndList()
    gl.glNewList(lists + 1, gl.GL_COMPILE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    _sphere_lit_with(gl, (0.1, 0.3, 1.0), x=-0.6)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEndList()
    gl.glNewList(lists + 2, gl.GL_COMPILE)
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 0.5, 0.1)
    gl.glTranslatef(0.6, 0, 0)
    gl.glCallList(lists)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEndList()
    gl.glCallList(lists + 1)
    gl.glCallList(lists + 2)


@scene()
def compile_and_execute_list_color_before_its_primitives(gl):
    """The same list executed as it is compiled: GL_COMPILE_AND_EXECUTE runs its
    primitives through glBegin, which flushes the color into the tracked terms as the
    program's own glBegin does."""
    _list_colors_setup(gl)
    gl.glNewList(gl.glGenLists(1), gl.GL_COMPILE_AND_EXECUTE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    _sphere_lit_with(gl, (0.1, 0.3, 1.0), radius=0.8)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEndList()


@scene(96, 64)
def list_material_masked_when_called(gl):
    """A glMaterial compiled into a list outside its primitives runs as glMaterial when
    the list does (Mesa's OPCODE_MATERIAL), so GL_COLOR_MATERIAL masks out the terms it
    tracks as it is then, not as it was while compiling. Left, the Red Book's glMaterial
    after glEnable(GL_COLOR_MATERIAL), both in the list: its ambient and diffuse are
    masked, its emission is not; right, a list compiled while GL_COLOR_MATERIAL was on
    and called with it off sets the diffuse it gives."""
    _list_colors_setup(gl)
    lists = gl.glGenLists(2)
    gl.glNewList(lists, gl.GL_COMPILE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.9, 0.1, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, (0.3, 0, 0, 1))
    _sphere_lit_with(gl, (0.1, 0.3, 1.0), x=-0.6)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glEndList()
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNewList(lists + 1, gl.GL_COMPILE)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2, 0.9, 0.3, 1))
    gl.glTranslatef(0.6, 0, 0)
    sphere(gl, radius=0.45, slices=12, stacks=8)
    gl.glEndList()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glCallList(lists)
    gl.glCallList(lists + 1)


def _sphere_arrays(radius, slices, stacks):
    """``sphere``'s quad strips as vertex and normal arrays, a strip of 2 * (slices + 1)
    vertices per stack."""
    import numpy as np

    phi = np.pi * np.arange(stacks + 1) / stacks - np.pi / 2
    theta = 2 * np.pi * np.arange(slices + 1) / slices
    rows = []
    for j in range(stacks):
        for i in range(slices + 1):
            for p in (phi[j + 1], phi[j]):
                rows.append(
                    (np.cos(p) * np.cos(theta[i]), np.sin(p), -np.cos(p) * np.sin(theta[i]))
                )
    normals = np.array(rows, np.float32)
    return normals * radius, normals


@scene(96, 64)
def list_color_before_its_draws(gl):
    """glDrawArrays compiled into a list after a glColor: the playback of the draws
    flushes the color into the tracked terms as glDrawArrays does. Left, a list whose
    primitives end with a draw (kept as one store that leaves the current values as they
    were: api/command.py); right, draws followed by a glBegin/glEnd quad."""
    _list_colors_setup(gl)
    slices, stacks = 12, 8
    vertices, normals = _sphere_arrays(0.45, slices, stacks)
    strip = 2 * (slices + 1)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    lists = gl.glGenLists(2)
    for k, (x, color) in enumerate(((-0.6, (0.1, 0.3, 1.0)), (0.6, (1.0, 0.5, 0.1)))):
        gl.glNewList(lists + k, gl.GL_COMPILE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor3f(*color)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLoadIdentity()
        gl.glTranslatef(x, 0, 0)
        for j in range(stacks):
            gl.glDrawArrays(gl.GL_QUAD_STRIP, j * strip, strip)
        if k:
            gl.glBegin(gl.GL_QUADS)
            gl.glNormal3f(0, 0, 1)
            for dx, dy in ((-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)):
                gl.glVertex3f(dx, dy - 0.75, 0.5)
            gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glEndList()
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glCallList(lists)
    gl.glCallList(lists + 1)


@scene()
def rescale_normal_piglit(gl):
    """piglit's gl-1.2-rescale-normal: a uniformly scaled quad with unit normals lights
    as the unscaled one when GL_RESCALE_NORMAL is on."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glScalef(0.4, 0.4, 0.4)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 0, 1)
    for x, y in ((-2.5, -2.5), (2.5, -2.5), (2.5, 2.5), (-2.5, 2.5)):
        gl.glVertex2f(x, y)
    gl.glEnd()


def _highlighted_sphere(gl, slices, stacks):
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1, 1.5, 2, 0))
    _material(gl, diffuse=(0.2, 0.4, 0.8, 1), specular=(1, 1, 1, 1), shininess=40)
    sphere(gl, slices=slices, stacks=stacks)


def sphere_coarse(gl):
    """A coarse sphere with a tight highlight: where per-pixel lighting shows."""
    _highlighted_sphere(gl, 10, 7)


def sphere_fine(gl):
    """The same sphere finely tessellated: Gouraud shading approaches the exact image."""
    _highlighted_sphere(gl, 160, 100)


def flat_plane_one_normal(gl):
    """A plane with one normal under a directional light and an infinite viewer: every
    point has the same N.L and N.H, so per-pixel and per-vertex lighting agree."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1, 0))
    _material(gl, diffuse=(0.7, 0.5, 0.2, 1), specular=(0.8, 0.8, 0.8, 1), shininess=12)
    plane(gl, size=2.2, cells=3)


def _checker_texture(gl):
    """A 16x16 two-color checkerboard, modulated, mapped by object-linear texgen (so that
    any geometry is textured): four squares across a unit of x and y."""
    cells = (np.indices((16, 16)) // 4).sum(axis=0) % 2
    image = np.where(cells[..., None], (255, 230, 120, 255), (90, 160, 255, 255)).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
    )
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    for coordinate, gen, plane_ in (
        (gl.GL_S, gl.GL_TEXTURE_GEN_S, (1, 0, 0, 0)),
        (gl.GL_T, gl.GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
    ):
        gl.glTexGeni(coordinate, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(coordinate, gl.GL_OBJECT_PLANE, plane_)
        gl.glEnable(gen)
    gl.glEnable(gl.GL_TEXTURE_2D)
    # The highlight added after texturing, so that it stays white.
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)


def sphere_coarse_textured(gl):
    """The coarse sphere, checkered by a modulated texture, its highlight added after."""
    _checker_texture(gl)
    _highlighted_sphere(gl, 10, 7)


def sphere_fine_textured(gl):
    """The same textured sphere finely tessellated."""
    _checker_texture(gl)
    _highlighted_sphere(gl, 160, 100)


def flat_plane_textured(gl):
    """The plane with one normal, checkered by a modulated texture: per-pixel and per-vertex
    lighting agree on it, textured too."""
    _checker_texture(gl)
    flat_plane_one_normal(gl)


def phong_shade_model(gl):
    """The same coarse sphere, asking for per-pixel lighting with glShadeModel(GL_PHONG_WIN)."""
    gl.glShadeModel(0x80EA)  # GL_PHONG_WIN (GL_WIN_phong_shading)
    _highlighted_sphere(gl, 10, 7)


@scene()
def push_pop_lighting_state(gl):
    """Lighting state changed between glPushAttrib(GL_LIGHTING_BIT) and glPopAttrib is
    undone: the right sphere is lit as the left one."""
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    _material(gl, specular=(0.5, 0.5, 0.5, 1), shininess=20)
    gl.glTranslatef(-0.6, 0, 0)
    sphere(gl, radius=0.55)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, (0, 0.3, 0, 1))
    gl.glShadeModel(gl.GL_FLAT)
    gl.glTranslatef(0, 0.9, 0)
    sphere(gl, radius=0.3)  # drawn with the changed state
    gl.glPopAttrib()
    gl.glTranslatef(1.2, -0.9, 0)
    sphere(gl, radius=0.55)


@scene(96, 64)
def consecutive_batches_keep_their_own_state(gl):
    """Batches with no command between them are drawn together (glemu.primitive.deferred);
    each keeps what it would have had alone: the quads of the first batch split along the
    1st-3rd diagonal, the third's, partly outside the view volume, along the 2nd-4th; the
    second, triangles, changes the material between its vertices after the first batch
    ended, and the fourth, a fan, is lit with the material the second left."""
    _setup(gl, perspective=False)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.2, 0.3, 1, 0))
    _material(gl, diffuse=(0.9, 0.5, 0.2, 1))

    def quad(x0, y0, size, order=range(4)):
        corners = ((x0, y0), (x0 + size, y0), (x0 + size, y0 + size), (x0, y0 + size))
        for k in order:
            gl.glNormal3f(*((1, 0, 0.3), (0, 0, 1), (-1, 0, 0.3), (0, 0, 1))[k])
            gl.glVertex3f(*corners[k], 0)

    gl.glBegin(gl.GL_QUADS)
    quad(-1.25, 0.05, 0.75)
    quad(-0.4, 0.05, 0.75)
    gl.glEnd()
    # Triangles here: Mesa starts a new draw at a glMaterial between glBegin and glEnd,
    # which changes how the quads after it are split (glemu does not model that yet).
    gl.glBegin(gl.GL_TRIANGLES)
    quad(-1.25, -1.25, 0.75, order=(0, 1, 3, 1, 2, 3))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.6, 0.9, 1))
    quad(-0.4, -1.25, 0.75, order=(0, 1, 2, 0, 2, 3))
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    quad(0.55, -0.6, 1.2)  # reaches beyond x = 1.3: clipped
    gl.glEnd()
    gl.glColor3f(1, 0, 0)  # a current color (not tracked) between batches changes nothing
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex3f(0.75, 0.75, 0.5)
    for k in range(7):
        angle = 2 * math.pi * k / 6
        gl.glNormal3f(math.cos(angle), math.sin(angle), 0.5)
        gl.glVertex3f(0.75 + 0.3 * math.cos(angle), 0.75 + 0.3 * math.sin(angle), 0.5)
    gl.glEnd()


@scene(64, 64)
def batches_keep_their_matrices_and_materials(gl):
    """Matrix commands and glMaterial let batches wait to be drawn together (glemu.
    pipeline), so each batch must keep the modelview, projection and material it was
    given: two spheres under different modelviews and materials, then a third under a new
    projection, which is changed again before anything is read; a user clip plane cuts all
    three, taken to clip space by each batch's own projection."""
    _setup(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 1, 0))
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0.3, 0, 0.45))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    _material(gl, diffuse=(0.9, 0.2, 0.2, 1))
    gl.glPushMatrix()
    gl.glTranslatef(-0.6, 0.5, 0)
    sphere(gl, radius=0.4, slices=12, stacks=8)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0.6, 0.5, 0)
    gl.glRotatef(30, 0, 1, 0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.2, 0.3, 0.9, 1))
    sphere(gl, radius=0.4, slices=12, stacks=8)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.8, 0.8, -0.8, 0.8, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glTranslatef(0, -0.6, 0)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.3, 0.9, 0.3, 1))
    sphere(gl, radius=0.5, slices=12, stacks=8)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)

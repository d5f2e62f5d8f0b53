"""GLU scenes and probes: each is a function of the GL namespace that draws (or asks) with the
GLU of that namespace, glemu.GLU on glemu and SGI libGLU (through PyOpenGL) on Mesa.

The feedback probes capture libGLU's quadrics vertex by vertex with Mesa's feedback mode;
``QUADRIC_CASES`` lists them (shapes from ``SHAPES``, set up by ``configure_quadric``).
"""

from __future__ import annotations

import ctypes
import itertools

from scenekit import scene_registry

SCENES, scene = scene_registry(64, 64)

NAN = float("nan")
INF = float("inf")


def _glu_for(gl):
    """The GLU that goes with a GL namespace."""
    if gl.__name__.startswith("glemu"):
        import glemu.GLU as glu
    else:
        from OpenGL import GLU as glu
    return glu


# -- quadrics vertex by vertex (Mesa's feedback mode) -------------------------------------

# shape -> (GLU function, its arguments after the quadric). Radii keep everything inside
# the clip volume of identity matrices; odd radii are not floats, so libGLU's mix of
# double and float arithmetic shows.
SHAPES = {
    "sphere_8x5": ("gluSphere", (0.8, 8, 5)),
    "sphere_odd_radius_7x7": ("gluSphere", (0.7777777, 7, 7)),
    "sphere_more_stacks_5x9": ("gluSphere", (0.6, 5, 9)),
    "sphere_2x1": ("gluSphere", (0.5, 2, 1)),
    "cylinder_7x3": ("gluCylinder", (0.6, 0.3, 0.8, 7, 3)),
    "cylinder_widening_5x2": ("gluCylinder", (0.2, 0.7, 0.45, 5, 2)),
    "cone_6x2": ("gluCylinder", (0.5, 0.0, 0.7, 6, 2)),
    "flat_ring_cylinder_4x1": ("gluCylinder", (0.3, 0.9, 0.0, 4, 1)),
    "disk_9x3": ("gluDisk", (0.0, 0.8, 9, 3)),
    "annulus_6x2": ("gluDisk", (0.3333333, 0.8, 6, 2)),
    "circle_7x2": ("gluDisk", (0.4321, 0.4321, 7, 2)),
    "partial_disk_7x3": ("gluPartialDisk", (0.2, 0.9, 7, 3, 30.0, 100.0)),
    "partial_disk_negative_sweep": ("gluPartialDisk", (0.0, 0.7, 5, 2, 200.0, -120.0)),
    "partial_disk_full_turn": ("gluPartialDisk", (0.1, 0.6, 6, 2, 45.0, 360.0)),
    "partial_disk_over_sweep": ("gluPartialDisk", (0.25, 0.75, 5, 1, 10.0, 500.0)),
    "partial_disk_under_sweep": ("gluPartialDisk", (0.25, 0.75, 5, 1, 10.0, -400.0)),
    "partial_arc_4x1": ("gluPartialDisk", (0.55, 0.55, 4, 1, -30.0, 75.0)),
}
# Beyond libGLU's caches slices (and a sphere's stacks) become 239: big, so drawn with
# smooth normals, outside, with texture coordinates only.
CLAMPED_SHAPES = {
    "sphere_clamped_slices_300x3": ("gluSphere", (0.5, 300, 3)),
    "sphere_clamped_stacks_3x400": ("gluSphere", (0.5, 3, 400)),
    "cylinder_clamped_slices_1000x2": ("gluCylinder", (0.5, 0.25, 0.5, 1000, 2)),
    "partial_disk_clamped_slices": ("gluPartialDisk", (0.2, 0.6, 2**31 - 1, 1, 5.0, 150.0)),
}
STYLES = ("GLU_FILL", "GLU_LINE", "GLU_SILHOUETTE", "GLU_POINT")
NORMALS = ("GLU_SMOOTH", "GLU_FLAT", "GLU_NONE")
ORIENTATIONS = ("GLU_OUTSIDE", "GLU_INSIDE")
QUADRIC_CASES = [
    *itertools.product(SHAPES, STYLES, NORMALS, ORIENTATIONS, (False, True)),
    *itertools.product(CLAMPED_SHAPES, STYLES, ("GLU_SMOOTH",), ("GLU_OUTSIDE",), (True,)),
]
SHAPES.update(CLAMPED_SHAPES)

# The normal current before a quadric is drawn: libGLU leaves it on some vertices.
STALE_NORMAL = (0.375, -0.5, 0.75)


def lights_along_axes(gl, sign):
    """Lights 0-2 along +x, +y, +z (or -x, -y, -z), red, green and blue, diffuse only, so a
    vertex lit with normal n is colored max(0, sign * n) channel by channel."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    for k in range(3):
        axis = [0.0, 0.0, 0.0]
        axis[k] = 1.0
        light = gl.GL_LIGHT0 + k
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, (*(sign * a for a in axis), 0.0))
        gl.glLightfv(light, gl.GL_DIFFUSE, (*axis, 1.0))
        gl.glLightfv(light, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        gl.glLightfv(light, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))


def configure_quadric(glu, quad, style, normals, orientation, texture):
    glu.gluQuadricDrawStyle(quad, getattr(glu, style))
    glu.gluQuadricNormals(quad, getattr(glu, normals))
    glu.gluQuadricOrientation(quad, getattr(glu, orientation))
    glu.gluQuadricTexture(quad, texture)


def _feedback(gl, draw, size=1 << 20):
    """What ``draw`` sends through Mesa's feedback mode (GL_4D_COLOR_TEXTURE: x, y, z, w,
    r, g, b, a, s, t, r, q per vertex), as (token, vertices). PyOpenGL 3.1.10's own
    glRenderMode wrapper fails in feedback mode (ctypes.voidp), so the raw entry points."""
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw

    buffer = (ctypes.c_float * size)()
    raw.glFeedbackBuffer(size, gl.GL_4D_COLOR_TEXTURE, buffer)
    raw.glRenderMode(gl.GL_FEEDBACK)
    draw()
    count = raw.glRenderMode(gl.GL_RENDER)
    assert 0 <= count < size, "the feedback buffer overflowed"
    values, out, k = buffer[:count], [], 0
    vertex_counts = {gl.GL_POINT_TOKEN: 1, gl.GL_LINE_TOKEN: 2, gl.GL_LINE_RESET_TOKEN: 2}
    while k < count:
        token = int(values[k])
        k += 1
        if token == gl.GL_POLYGON_TOKEN:
            n = int(values[k])
            k += 1
        else:
            n = vertex_counts[token]
        out.append((token, [tuple(values[k + 12 * v : k + 12 * v + 12]) for v in range(n)]))
        k += 12 * n
    return out


# Each case is drawn three times: lit along +axes, along -axes, along +axes again, with a
# projection that permutes the coordinates so that each one in turn reaches window x, which
# identity matrices and the viewport (-1, -1, 2, 2) leave exact (window y is flipped about
# the 16-pixel buffer and back, and window z is z / 2 + 1/2, each rounded in float).
FEEDBACK_PASSES = ((1.0, (0, 1, 2)), (-1.0, (1, 0, 2)), (1.0, (2, 1, 0)))


def _feedback_pass(gl, sign, permutation):
    lights_along_axes(gl, sign)
    projection = [0.0] * 16
    for row, column in enumerate(permutation):
        projection[4 * column + row] = 1.0
    projection[15] = 1.0
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf(projection)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glNormal3f(*STALE_NORMAL)
    gl.glTexCoord4f(0.0, 0.0, 0.0, 1.0)


def libglu_feedback(gl):
    """Every quadric case drawn by libGLU in feedback: {case: (one feedback per pass)}."""
    glu = _glu_for(gl)
    gl.glViewport(-1, -1, 2, 2)
    quad = glu.gluNewQuadric()
    results = {}
    for case in QUADRIC_CASES:
        shape, *settings = case
        configure_quadric(glu, quad, *settings)
        function, args = SHAPES[shape]
        passes = []
        for sign, permutation in FEEDBACK_PASSES:
            _feedback_pass(gl, sign, permutation)
            passes.append(_feedback(gl, lambda f=function, a=args: getattr(glu, f)(quad, *a)))
        results[case] = tuple(passes)
    glu.gluDeleteQuadric(quad)
    return results


# -- images of lit quadrics -----------------------------------------------------------------


def _camera(gl, glu, eye=(2.2, 1.6, 3.0), fovy=40.0, aspect=1.0):
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, aspect, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _lit(gl, diffuse=(0.8, 0.6, 0.3, 1.0), two_side=False):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 2.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, diffuse)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.2, 0.5, 0.9, 1.0))


def _quadrics_scene(gl, style, orientation="GLU_OUTSIDE", normals="GLU_SMOOTH"):
    """A sphere, a cone on a cylinder and a partial disk, lit, in one draw style."""
    glu = _glu_for(gl)
    _camera(gl, glu)
    _lit(gl, two_side=orientation == "GLU_INSIDE")
    if normals == "GLU_FLAT":
        gl.glShadeModel(gl.GL_FLAT)
    quad = glu.gluNewQuadric()
    configure_quadric(glu, quad, style, normals, orientation, False)
    gl.glPushMatrix()
    gl.glTranslatef(-0.6, 0.2, 0.0)
    glu.gluSphere(quad, 0.7, 18, 12)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0.7, -0.6, -0.3)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    glu.gluCylinder(quad, 0.35, 0.2, 0.6, 14, 3)
    gl.glTranslatef(0.0, 0.0, 0.6)
    glu.gluCylinder(quad, 0.2, 0.0, 0.5, 14, 2)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(0.2, -0.2, 0.9)
    glu.gluPartialDisk(quad, 0.15, 0.5, 16, 3, 20.0, 250.0)
    gl.glPopMatrix()
    glu.gluDeleteQuadric(quad)


# Not GLU_FLAT with GLU_POINT or GLU_SILHOUETTE: libGLU's normals are undefined there
# (see test_glu._color_tolerance).
_IMAGE_VARIANTS = [
    (style, orientation, normals)
    for style in STYLES
    for orientation in ORIENTATIONS
    for normals in ("GLU_SMOOTH", "GLU_FLAT")
    if normals == "GLU_SMOOTH" or style in ("GLU_FILL", "GLU_LINE")
]
for _style, _orientation, _normals in _IMAGE_VARIANTS:

    def _scene(gl, s=_style, o=_orientation, n=_normals):
        _quadrics_scene(gl, s, o, n)

    _scene.__name__ = f"quadrics_{_style[4:]}_{_orientation[4:]}_{_normals[4:]}".lower()
    globals()[_scene.__name__] = scene(96, 96)(_scene)


@scene(96, 96)
def quadrics_unlit_without_normals(gl):
    """GLU_NONE: no normals at all, unlit colors."""
    glu = _glu_for(gl)
    _camera(gl, glu, eye=(0.0, 2.5, 3.0))
    quad = glu.gluNewQuadric()
    glu.gluQuadricNormals(quad, glu.GLU_NONE)
    gl.glColor3f(0.9, 0.4, 0.2)
    glu.gluSphere(quad, 0.8, 20, 10)
    gl.glColor3f(0.2, 0.8, 0.4)
    glu.gluDisk(quad, 0.9, 1.3, 24, 2)
    glu.gluDeleteQuadric(quad)


@scene(80, 80)
def sphere_in_a_display_list(gl):
    """A quadric compiled into a display list and called twice."""
    glu = _glu_for(gl)
    _camera(gl, glu, eye=(0.0, 0.0, 4.0))
    _lit(gl)
    quad = glu.gluNewQuadric()
    sphere = gl.glGenLists(1)
    gl.glNewList(sphere, gl.GL_COMPILE)
    glu.gluSphere(quad, 0.6, 16, 10)
    gl.glEndList()
    for x in (-0.7, 0.7):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glCallList(sphere)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(quad)


@scene(64, 64)
def look_at_from_below_tilted(gl):
    """gluLookAt with an up vector that is not perpendicular to the view, not normalized."""
    glu = _glu_for(gl)
    _camera(gl, glu, eye=(-1.3, -2.1, 1.7), fovy=55.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(-1.3, -2.1, 1.7, 0.1, 0.2, -0.3, 0.7, 0.3, 2.0)
    _lit(gl)
    quad = glu.gluNewQuadric()
    glu.gluCylinder(quad, 0.5, 0.5, 1.0, 20, 4)
    glu.gluDeleteQuadric(quad)


@scene(96, 64)
def perspective_wide_aspect(gl):
    """gluPerspective with aspect 1.5 and a narrow field of view, a row of spheres."""
    glu = _glu_for(gl)
    _camera(gl, glu, eye=(0.0, 1.0, 6.0), fovy=22.0, aspect=1.5)
    _lit(gl)
    quad = glu.gluNewQuadric()
    for k in range(-2, 3):
        gl.glPushMatrix()
        gl.glTranslatef(0.8 * k, 0.0, -abs(k) * 0.7)
        glu.gluSphere(quad, 0.35, 12, 8)
        gl.glPopMatrix()
    glu.gluDeleteQuadric(quad)


@scene(64, 64)
def ortho2d_pixel_disks(gl):
    """gluOrtho2D onto pixels: partial disks at pixel positions, unlit, flat colors."""
    glu = _glu_for(gl)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluOrtho2D(0.0, 64.0, 0.0, 64.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    quad = glu.gluNewQuadric()
    for k, (x, y) in enumerate([(16, 16), (48, 16), (16, 48), (48, 48)]):
        gl.glColor3f(0.3 + 0.2 * k, 0.9 - 0.2 * k, 0.5)
        gl.glPushMatrix()
        gl.glTranslatef(x, y, 0.0)
        glu.gluPartialDisk(quad, 4.0 * (k % 2), 13.5, 10 + k, 2, 45.0 * k, 300.0 - 40.0 * k)
        gl.glPopMatrix()
    glu.gluQuadricDrawStyle(quad, glu.GLU_LINE)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glTranslatef(32.0, 32.0, 0.0)
    glu.gluDisk(quad, 2.0, 9.0, 12, 3)
    glu.gluDeleteQuadric(quad)


@scene(64, 64)
def pick_matrix_zoom(gl):
    """gluPickMatrix before gluPerspective: the window shows a 20 x 14 pixel region."""
    glu = _glu_for(gl)
    gl.glClearColor(0.05, 0.05, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPickMatrix(40.5, 27.0, 20.0, 14.0, (0, 0, 64, 64))
    glu.gluPerspective(45.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    _lit(gl)
    quad = glu.gluNewQuadric()
    glu.gluSphere(quad, 1.0, 24, 16)
    glu.gluDeleteQuadric(quad)


@scene(48, 48)
def bad_quadrics_draw_nothing(gl):
    """Invalid sizes (libGLU: GLU_INVALID_VALUE, nothing drawn) and NaN and infinite ones
    (drawn: libGLU's tests are false for NaN), none of which may crash."""
    glu = _glu_for(gl)
    _camera(gl, glu, eye=(0.0, 0.0, 3.0))
    _lit(gl)
    quad = glu.gluNewQuadric()
    glu.gluSphere(quad, -1.0, 10, 10)
    glu.gluSphere(quad, 1.0, 1, 10)
    glu.gluSphere(quad, NAN, 10, 10)
    glu.gluSphere(quad, INF, 6, 4)
    glu.gluCylinder(quad, 1.0, 1.0, -1.0, 10, 1)
    glu.gluCylinder(quad, 0.0, 0.0, 0.0, 10, 1)
    glu.gluCylinder(quad, NAN, 0.5, 1.0, 6, 2)
    glu.gluDisk(quad, 0.5, 0.2, 10, 2)
    glu.gluDisk(quad, 0.0, 0.0, 10, 2)
    glu.gluPartialDisk(quad, 0.1, 0.5, 10, 0, 0.0, 90.0)
    glu.gluPartialDisk(quad, 0.1, 0.5, 10, 2, NAN, 90.0)
    glu.gluPartialDisk(quad, 0.1, 0.5, 10, 2, 0.0, INF)
    glu.gluPartialDisk(quad, 0.1, 0.5, 10, 2, INF, 90.0)
    glu.gluQuadricDrawStyle(quad, 12345)  # ignored: GLU_INVALID_ENUM
    glu.gluQuadricNormals(quad, glu.GLU_FILL)
    glu.gluQuadricOrientation(quad, -1)
    glu.gluPartialDisk(quad, 0.2, 0.9, 12, 2, 0.0, 270.0)
    glu.gluDeleteQuadric(quad)
    glu.gluPerspective(0.0, 1.0, 1.0, 2.0)  # ignored silently
    glu.gluPerspective(45.0, 0.0, 1.0, 2.0)
    glu.gluPerspective(45.0, 1.0, 1.0, 1.0)
    glu.gluPickMatrix(1.0, 1.0, 0.0, 5.0, (0, 0, 48, 48))


# -- probes: state, projections, errors and strings ----------------------------------------


def _matrix(gl, which):
    return [float(v) for v in gl.glGetFloatv(which).reshape(-1)]


def matrix_helpers(gl):
    """The matrices gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix leave, alone
    and multiplied onto others."""
    glu = _glu_for(gl)
    out = []

    def record(label):
        out.append(
            (label, _matrix(gl, gl.GL_PROJECTION_MATRIX), _matrix(gl, gl.GL_MODELVIEW_MATRIX))
        )

    calls = [
        ("perspective", lambda: glu.gluPerspective(45.0, 4.0 / 3.0, 0.1, 100.0)),
        ("perspective_odd", lambda: glu.gluPerspective(73.3, 0.37, 2.5, 7.25)),
        ("perspective_narrow", lambda: glu.gluPerspective(0.5, 2.0, 1.0, 1e6)),
        ("perspective_negative_fov", lambda: glu.gluPerspective(-60.0, 1.0, 1.0, 3.0)),
        ("ortho2d", lambda: glu.gluOrtho2D(0.0, 640.0, 0.0, 480.0)),
        ("ortho2d_flipped", lambda: glu.gluOrtho2D(3.5, -1.25, 7.0, 2.0)),
        ("pick", lambda: glu.gluPickMatrix(100.5, 77.25, 5.0, 3.0, (0, 0, 640, 480))),
        ("pick_offset", lambda: glu.gluPickMatrix(13.0, 9.0, 2.5, 7.0, [10, -4, 33, 21])),
    ]
    for label, call in calls:
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        call()
        record(label)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for label, args in [
        ("look_at", (0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)),
        ("look_at_odd", (1.3, -2.7, 4.1, 0.3, 0.5, -0.9, 0.2, 1.0, 0.35)),
        ("look_at_far", (1e3, 2e3, -3e3, 0.1, 0.1, 0.1, 0.0, 0.0, 1.0)),
        ("look_at_up_along_view", (0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.0)),
        ("look_at_eye_is_center", (1.0, 2.0, 3.0, 1.0, 2.0, 3.0, 0.0, 1.0, 0.0)),
    ]:
        gl.glLoadIdentity()
        glu.gluLookAt(*args)
        record(label)
    gl.glLoadIdentity()
    gl.glRotatef(30.0, 1.0, 2.0, 3.0)
    gl.glScalef(1.5, 0.5, 2.0)
    glu.gluLookAt(0.5, 1.5, -2.5, 0.0, 0.25, 0.0, 0.1, 0.9, 0.1)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 30.0)
    glu.gluPerspective(30.0, 1.25, 0.3, 9.0)
    record("multiplied")
    for label, call in [
        ("perspective_zero_fov", lambda: glu.gluPerspective(0.0, 1.0, 1.0, 2.0)),
        ("perspective_zero_aspect", lambda: glu.gluPerspective(45.0, 0.0, 1.0, 2.0)),
        ("perspective_zero_depth", lambda: glu.gluPerspective(45.0, 1.0, 2.0, 2.0)),
        ("pick_zero_width", lambda: glu.gluPickMatrix(1.0, 1.0, 0.0, 5.0, (0, 0, 8, 8))),
        ("pick_negative_height", lambda: glu.gluPickMatrix(1.0, 1.0, 3.0, -5.0, (0, 0, 8, 8))),
    ]:
        call()
        record(label)
    out.append(("error", gl.glGetError()))
    return out


_MODEL = (0.9, 0.1, -0.3, 0.0, -0.2, 1.1, 0.4, 0.0, 0.25, -0.5, 0.8, 0.0, 0.3, -0.7, -4.0, 1.0)
_PROJECTION = (1.8, 0.0, 0.0, 0.0, 0.0, 2.4, 0.0, 0.0, 0.1, -0.2, -1.2, -1.0, 0.0, 0.0, -2.2, 0.0)
_SINGULAR = (1.0, 2.0, 3.0, 4.0, 2.0, 4.0, 6.0, 8.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0)
_VIEWPORT = (10, 20, 300, 200)


def _is_glemu(glu):
    return glu.__name__.startswith("glemu")


def _unproject4(gl, glu, window, clip_w, model=None, proj=None, view=None, near=0.0, far=1.0):
    """gluUnProject4 as PyOpenGL documents it. PyOpenGL 3.1.10's own wrapper leaves out
    clipW, near and far when it calls libGLU (a TypeError), so libGLU's is called raw."""
    import numpy as np

    if _is_glemu(glu):
        return glu.gluUnProject4(*window, clip_w, model, proj, view, near, far)
    from OpenGL.raw import GLU as raw

    model = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX) if model is None else model
    proj = gl.glGetDoublev(gl.GL_PROJECTION_MATRIX) if proj is None else proj
    view = gl.glGetIntegerv(gl.GL_VIEWPORT) if view is None else view
    out = [np.zeros(1) for _ in range(4)]
    if not raw.gluUnProject4(*window, clip_w, model, proj, view, near, far, *out):
        raise ValueError("Projection failed!")
    return tuple(float(o[0]) for o in out)


def _set_error_callback(glu, quad, function):
    """gluQuadricCallback. PyOpenGL 3.1.10's fails (it calls addCallback on what its
    gluNewQuadric returns, a ctypes pointer that has none), so libGLU's is called raw; what
    this returns must be kept alive as long as the callback is set."""
    if _is_glemu(glu):
        return glu.gluQuadricCallback(quad, glu.GLU_ERROR, function)
    from OpenGL.raw import GLU as raw

    callback = ctypes.CFUNCTYPE(None, ctypes.c_uint)(function) if function else None
    pointer = ctypes.cast(callback, raw._GLUfuncptr) if callback else raw._GLUfuncptr()
    raw.gluQuadricCallback(quad, glu.GLU_ERROR, pointer)
    return callback


def _attempt(call):
    try:
        return ("ok", [float(v) for v in call()])
    except ValueError as exc:
        return ("ValueError", str(exc))


def projections(gl):
    """gluProject, gluUnProject and gluUnProject4 with given and with current matrices,
    and where libGLU fails (w = 0, a singular matrix)."""
    import numpy as np

    glu = _glu_for(gl)
    gl.glViewport(*_VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(50.0, 1.5, 0.5, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(1.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    model, proj = np.array(_MODEL).reshape(4, 4), list(_PROJECTION)
    out = []
    for point in [(0.0, 0.0, 0.0), (0.5, -1.25, 2.0), (3.0, 1.0, -7.5), (-0.1, 0.2, 0.3)]:
        out.append(_attempt(lambda p=point: glu.gluProject(*p)))
        out.append(_attempt(lambda p=point: glu.gluProject(*p, model, proj, _VIEWPORT)))
    for window in [(160.0, 120.0, 0.5), (10.0, 20.0, 0.0), (309.5, 219.5, 1.0), (200.0, 55.5, 0.9)]:
        out.append(_attempt(lambda w=window: glu.gluUnProject(*w)))
        out.append(_attempt(lambda w=window: glu.gluUnProject(*w, model, proj, _VIEWPORT)))
        out.append(_attempt(lambda w=window: _unproject4(gl, glu, w, 1.0)))
        out.append(
            _attempt(
                lambda w=window: _unproject4(gl, glu, w, 0.5, model, proj, _VIEWPORT, 0.2, 0.9)
            )
        )
    # Round trip through the current matrices.
    window = glu.gluProject(0.3, -0.4, 0.5)
    out.append(_attempt(lambda: glu.gluUnProject(*window)))
    # Failures: w = 0 after projection; a singular product.
    out.append(_attempt(lambda: glu.gluProject(0.0, 0.0, 0.0, model, _SINGULAR, _VIEWPORT)))
    out.append(_attempt(lambda: glu.gluProject(0.0, 0.0, 0.0, _MODEL, np.zeros(16), _VIEWPORT)))
    out.append(_attempt(lambda: glu.gluUnProject(1.0, 2.0, 0.5, _SINGULAR, proj, _VIEWPORT)))
    out.append(
        _attempt(lambda: _unproject4(gl, glu, (1.0, 2.0, 0.5), 1.0, _SINGULAR, proj, _VIEWPORT))
    )
    return out


# Calls libGLU refuses (GLU_INVALID_VALUE, nothing drawn), then calls it accepts.
INVALID_QUADRICS = {
    "sphere_negative_radius": ("gluSphere", (-1.0, 8, 8)),
    "sphere_one_slice": ("gluSphere", (1.0, 1, 8)),
    "sphere_no_stacks": ("gluSphere", (1.0, 8, 0)),
    "sphere_negative_slices": ("gluSphere", (1.0, -5, 8)),
    "cylinder_negative_height": ("gluCylinder", (1.0, 1.0, -1.0, 8, 1)),
    "cylinder_negative_top": ("gluCylinder", (1.0, -0.5, 1.0, 8, 1)),
    "cylinder_zero_length": ("gluCylinder", (0.5, 0.5, 0.0, 8, 1)),
    "cylinder_no_stacks": ("gluCylinder", (0.5, 0.5, 1.0, 8, 0)),
    "disk_inner_beyond_outer": ("gluDisk", (0.6, 0.5, 8, 1)),
    "disk_zero_outer": ("gluDisk", (0.0, 0.0, 8, 1)),
    "disk_negative_inner": ("gluDisk", (-0.1, 0.5, 8, 1)),
    "partial_disk_no_loops": ("gluPartialDisk", (0.1, 0.5, 8, 0, 0.0, 9.0)),
    "partial_disk_one_slice": ("gluPartialDisk", (0.1, 0.5, 1, 3, 0.0, 9.0)),
}
ACCEPTED_QUADRICS = {
    "sphere_nan_radius": ("gluSphere", (NAN, 4, 2)),
    "sphere_infinite_radius": ("gluSphere", (INF, 4, 2)),
    "sphere_counts_clamped": ("gluSphere", (0.5, 100000, 9)),
    "cylinder_nan_height": ("gluCylinder", (0.5, 0.5, NAN, 4, 1)),
    "partial_disk_nan_sweep": ("gluPartialDisk", (0.1, 0.5, 8, 1, 0.0, NAN)),
    "partial_disk_infinite_start": ("gluPartialDisk", (0.1, 0.5, 8, 1, INF, 30.0)),
}


def quadric_errors(gl):
    """The codes libGLU passes to a quadric's error callback, call by call, with the GL
    error flag after each (GLU's errors never touch it)."""
    glu = _glu_for(gl)
    quad = glu.gluNewQuadric()
    codes = []
    callback = _set_error_callback(glu, quad, codes.append)
    shapes = {**INVALID_QUADRICS, **ACCEPTED_QUADRICS}
    calls = [
        *((label, lambda f=f, a=a: getattr(glu, f)(quad, *a)) for label, (f, a) in shapes.items()),
        ("normals_bad_enum", lambda: glu.gluQuadricNormals(quad, glu.GLU_FILL)),
        ("draw_style_bad_enum", lambda: glu.gluQuadricDrawStyle(quad, glu.GLU_SMOOTH)),
        ("orientation_bad_enum", lambda: glu.gluQuadricOrientation(quad, 0)),
        ("texture_any_byte", lambda: glu.gluQuadricTexture(quad, 7)),
    ]
    out = []
    for label, call in calls:
        del codes[:]
        call()
        out.append((label, list(codes), gl.glGetError()))
    _set_error_callback(glu, quad, None)
    del callback
    glu.gluSphere(quad, -1.0, 8, 8)  # no callback now: silently nothing
    out.append(("cleared", list(codes)))
    glu.gluDeleteQuadric(quad)
    return out


def libglu_feedback_of_invalid_quadrics(gl):
    """How many primitives libGLU draws for each refused call (none, it should be)."""
    glu = _glu_for(gl)
    quad = glu.gluNewQuadric()
    return {
        label: len(_feedback(gl, lambda f=f, a=a: getattr(glu, f)(quad, *a)))
        for label, (f, a) in INVALID_QUADRICS.items()
    }


ERROR_CODES = [
    *range(0x0500, 0x0508),
    0,
    1,
    0x8031,
    *range(100149, 100160),
    *range(100249, 100290),
    *range(100898, 100906),
    100002,
    -1,
    2**32 + 0x0501,
]


# gluCheckExtension's (name, string) cases: words among spaces (repeated, leading), prefixes,
# tabs (no separator), empty strings, a NUL inside the name, text, bytearrays and byte
# lists, a NULL string (a NULL name crashes libGLU).
EXTENSION_CHECKS = [
    (b"GL_B", b"GL_A GL_B  GL_C"), (b"GL_", b"GL_A GL_B"), ("GL_A", "GL_A"), (b"", b"  "),
    (b"GL_A", b""), (b"x", None), (b"GL_A", b"x\tGL_A"), (b"a\x00b", b"a"),
    (bytearray(b"a"), b" a"), ("\u00e9", "x \u00e9"), ([97], b"a"), (b"GL_C", b"GL_A GL_C "),
]  # fmt: skip


def error_strings(gl):
    """gluErrorString for GL, GLU, tessellator and NURBS codes (and others: None),
    gluGetString and gluCheckExtension."""
    glu = _glu_for(gl)
    strings = [(code, glu.gluErrorString(code)) for code in ERROR_CODES]
    names = [glu.GLU_VERSION, glu.GLU_EXTENSIONS, 0, gl.GL_VERSION, glu.GLU_VERSION + 2]
    checks = [glu.gluCheckExtension(name, string) for name, string in EXTENSION_CHECKS]
    return strings, [(int(name), glu.gluGetString(name)) for name in names], checks


def glu_namespace(gl):
    """What ``from <GLU> import *`` gives: GLU's functions by name, its enums by value."""
    names = {}
    exec(f"from {_glu_for(gl).__name__} import *", names)
    functions = sorted(n for n, v in names.items() if n.startswith("glu") and callable(v))
    enums = sorted((n, int(v)) for n, v in names.items() if n.startswith("GLU_"))
    return functions, enums


def quadric_defaults_draw_a_smooth_filled_sphere(gl):
    """A fresh quadric: GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, no texture coordinates."""
    glu = _glu_for(gl)
    gl.glViewport(-1, -1, 2, 2)
    quad = glu.gluNewQuadric()
    _feedback_pass(gl, *FEEDBACK_PASSES[0])
    return _feedback(gl, lambda: glu.gluSphere(quad, 0.5, 3, 2))

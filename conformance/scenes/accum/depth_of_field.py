"""The Red Book's depth of field: lit spheres at three depths, the eye jittered about a focus."""

from math import tan

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 96, 64
ACCUM_BITS = 16
# accpersp's jitter offsets (jitter.h's j8), in pixels
JITTER = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
          (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
          (0.102254, 0.299133), (0.164216, -0.054399))  # fmt: skip


def jittered_frustum(pixdx, pixdy, eyedx, eyedy, focus):
    """accpersp: gluPerspective(40, aspect, 1, 20) moved by a subpixel and an eye offset
    that keeps the plane at ``focus`` still."""
    near, far = 1.0, 20.0
    top = near * tan(0.349066)
    right = top * WIDTH / HEIGHT
    dx = -(pixdx * 2 * right / WIDTH + eyedx * near / focus)
    dy = -(pixdy * 2 * top / HEIGHT + eyedy * near / focus)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-right + dx, right + dx, -top + dy, top + dy, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0)


def draw():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 3, 3, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    glClearColor(0, 0, 0, 0)
    glClear(GL_ACCUM_BUFFER_BIT)
    for jx, jy in JITTER:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        jittered_frustum(0, 0, 0.33 * jx, 0.33 * jy, 5.0)
        for x, z, color in ((-1.6, -4.0, (0.9, 0.2, 0.2, 1)), (0.0, -5.0, (0.2, 0.9, 0.3, 1)),
                            (1.9, -7.5, (0.3, 0.4, 1.0, 1))):  # fmt: skip
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color)
            glPushMatrix()
            glTranslatef(x, 0, z)
            sphere(0.8, 16, 10)
            glPopMatrix()
        glAccum(GL_ACCUM, 0.125)
    glAccum(GL_RETURN, 1.0)

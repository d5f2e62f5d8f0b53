"""GL_COLOR_SUM: glSecondaryColor added unlit (smooth, flat, arrays, lists), then fog; lit: none."""

import numpy
from OpenGL.GL import *

from shapes import colored_square, sphere

WIDTH, HEIGHT = 128, 64


def secondary_square(secondaries):
    """The square [-1, 1]^2 in one translucent primary color, each corner's secondary color
    (RGB, some beyond [0, 1], which the sum clamps first) from ``secondaries``."""
    glColor4f(0.3, 0.2, 0.1, 0.5)
    glBegin(GL_QUADS)
    for (x, y), secondary in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), secondaries, strict=True):
        glSecondaryColor3f(*secondary)
        glVertex2f(x, y)
    glEnd()


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_COLOR_SUM)
    corners = ((0.0, 0.0, 0.9), (1.2, -0.3, 0.0), (0.2, 0.9, 0.4), (0.6, 0.6, 0.6))
    glViewport(0, 32, 32, 32)
    secondary_square(corners)
    glViewport(32, 32, 32, 32)
    glShadeModel(GL_FLAT)
    secondary_square(corners)
    glShadeModel(GL_SMOOTH)
    glViewport(64, 32, 32, 32)  # ubyte arrays of four components: the fourth unused
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, [-1, -1, 1, -1, 1, 1, -1, 1])
    glColorPointer(3, GL_FLOAT, 0, [0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5, 0.2, 0.2, 0.2])
    secondary = numpy.array([0, 64, 200, 255, 255, 0, 0, 9, 30, 30, 30, 0, 128, 128, 0, 77])
    glSecondaryColorPointer(4, GL_UNSIGNED_BYTE, 0, secondary.astype(numpy.uint8))
    glDrawArrays(GL_QUADS, 0, 4)
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glViewport(96, 32, 32, 32)  # the sum, then the fog
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, -1.0)
    glFogf(GL_FOG_END, 1.0)
    glFogfv(GL_FOG_COLOR, (0.0, 0.3, 0.0, 1.0))
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
    glFogCoordf(0.6)
    secondary_square(corners)
    glDisable(GL_FOG)
    glViewport(0, 0, 32, 32)  # from a display list, the current value set by it
    glNewList(1, GL_COMPILE)
    glSecondaryColor3ub(0, 100, 200)
    glEndList()
    glCallList(1)
    colored_square(((0.4, 0, 0, 1), (0, 0.4, 0, 1), (0, 0, 0.4, 1), (0.4, 0.4, 0, 1)))
    glViewport(32, 0, 32, 32)  # glSecondaryColor3 of other types
    glBegin(GL_TRIANGLES)
    glColor3f(0.1, 0.1, 0.1)
    glSecondaryColor3b(-128, 100, 64)
    glVertex2f(-1, -1)
    glSecondaryColor3us(65535, 0, 20000)
    glVertex2f(1, -1)
    glSecondaryColor3dv((0.2, 0.4, 1.0))
    glVertex2f(0, 1)
    glEnd()
    glViewport(64, 0, 64, 32)  # lit: the secondary color is the lighting's
    glMatrixMode(GL_PROJECTION)
    glOrtho(-2, 2, -1, 1, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    glSecondaryColor3f(0.5, 0, 0)
    glTranslatef(-1, 0, 0)
    sphere(0.9, 16, 8)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glTranslatef(2, 0, 0)
    sphere(0.9, 16, 8)

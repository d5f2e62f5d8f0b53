"""GL_SEPARATE_SPECULAR_COLOR (left) and GL_SINGLE_COLOR (right): sums clamp differently."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 96, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2, 2, -1, 1, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-0.5, 0.5, 1, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1.0, 0.6, 0.2, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 1.0, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 12)
    # A coarse sphere: colors are interpolated between few vertices, where clamping the
    # sum at each vertex (single color) and clamping each part (separate) part ways.
    for x, control in ((-1, GL_SEPARATE_SPECULAR_COLOR), (1, GL_SINGLE_COLOR)):
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
        glPushMatrix()
        glTranslatef(x, 0, 0)
        glRotatef(-80, 1, 0, 0)
        sphere(0.95, 10, 6)
        glPopMatrix()

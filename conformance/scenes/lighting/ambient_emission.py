"""Global ambient, light ambient, material ambient and emission, with an unlit back half."""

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
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.1, 0.2, 0.4, 1))
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 0, 0.3, 0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.3, 0.1, 0.0, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (1, 0.8, 0.6, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    for x, emission in ((-1, (0, 0, 0, 1)), (1, (0.25, 0.05, 0.3, 1))):
        glMaterialfv(GL_FRONT, GL_EMISSION, emission)
        glPushMatrix()
        glTranslatef(x, 0, 0)
        glRotatef(-90, 1, 0, 0)
        sphere(0.95, 24, 14)
        glPopMatrix()

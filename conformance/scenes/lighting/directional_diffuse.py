"""One directional light, diffuse and ambient only, on a smooth-shaded sphere."""

from OpenGL.GL import *

from shapes import perspective, sphere

WIDTH, HEIGHT = 80, 80


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1, 1, 1, 0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 1, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.3, 0.2, 1))
    glTranslatef(0, 0, -5)
    glRotatef(-60, 1, 0, 0)
    sphere(1.5, 24, 16)

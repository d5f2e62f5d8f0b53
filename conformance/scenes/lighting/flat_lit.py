"""GL_FLAT with lighting: each facet of a coarse sphere takes its provoking vertex's lit color."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.1, 1.1, -1.1, 1.1, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1, 0.7, 1, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.7, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    glRotatef(-70, 1, 0, 0)
    glRotatef(15, 0, 0, 1)
    sphere(1, 12, 8)

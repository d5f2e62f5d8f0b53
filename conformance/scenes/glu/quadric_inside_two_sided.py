"""gluQuadricOrientation(GLU_INSIDE) on an open cylinder lit two-sided."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 80, 80


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(3, 4, 5, 0, 0, 0.8, 0, 0, 1)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.6, 0.1, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.5, 0.9, 1))
    quadric = gluNewQuadric()
    gluQuadricOrientation(quadric, GLU_INSIDE)
    gluCylinder(quadric, 1.0, 0.6, 1.8, 24, 2)
    gluDeleteQuadric(quadric)

"""Unlit glutWire* shapes: teapot, torus, sphere, cone, cube and icosahedron as GL lines."""

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 144, 96


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-4.5, 4.5, -3, 3, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    shapes = [
        ((-3, 1.4), (1, 0.8, 0.2), lambda: glutWireTeapot(0.9)),
        ((0, 1.4), (0.3, 1, 0.4), lambda: glutWireTorus(0.25, 0.9, 8, 16)),
        ((3, 1.4), (0.4, 0.6, 1), lambda: glutWireSphere(1.0, 12, 8)),
        ((-3, -1.5), (1, 0.4, 0.4), lambda: glutWireCone(0.9, 1.6, 10, 3)),
        ((0, -1.5), (1, 1, 1), lambda: glutWireCube(1.4)),
        ((3, -1.5), (0.9, 0.5, 1), glutWireIcosahedron),
    ]
    for (x, y), color, shape in shapes:
        glPushMatrix()
        glTranslatef(x, y, 0)
        glRotatef(-60, 1, 0, 0)
        glRotatef(25, 0, 0, 1)
        glColor3f(*color)
        shape()
        glPopMatrix()

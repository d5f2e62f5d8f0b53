"""A window of odd, unequal sides (97 x 31) with triangles touching all four borders."""

from OpenGL.GL import *

WIDTH, HEIGHT = 97, 31


def draw():
    glClearColor(0.2, 0, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_STRIP)
    glColor3f(1, 1, 0)
    glVertex2f(-1, -1)
    glColor3f(0, 1, 1)
    glVertex2f(-1, 1)
    glColor3f(1, 0, 1)
    glVertex2f(0.1, -1)
    glColor3f(1, 1, 1)
    glVertex2f(0.3, 1)
    glColor3f(0, 0, 1)
    glVertex2f(1, -1)
    glColor3f(0, 1, 0)
    glVertex2f(1, 0.2)
    glEnd()

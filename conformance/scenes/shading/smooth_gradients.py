"""GL_SMOOTH: big triangles with primary-colored corners, so every interpolated value shows."""

from OpenGL.GL import *

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glShadeModel(GL_SMOOTH)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glVertex2f(-1, -1)
    glColor3f(0, 1, 0)
    glVertex2f(0.3, -1)
    glColor3f(0, 0, 1)
    glVertex2f(-1, 1)
    glColor3f(1, 1, 1)
    glVertex2f(0.3, -1)
    glColor3f(0.2, 0.1, 0.0)
    glVertex2f(1, 1)
    glColor3f(0.5, 0.0, 0.9)
    glVertex2f(-1, 1)
    glEnd()

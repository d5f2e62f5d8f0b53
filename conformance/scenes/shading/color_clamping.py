"""Vertex colors outside [0, 1] are clamped at each vertex, before they are interpolated."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(3.0, -1.0, 0.5)
    glVertex2f(-0.95, -0.9)
    glColor3f(-2.0, 2.0, 0.0)
    glVertex2f(0.95, -0.9)
    glColor3f(0.5, 0.5, 10.0)
    glVertex2f(-0.95, 0.9)
    glColor4f(0.2, 1.7, -0.4, 2.0)
    glVertex2f(0.95, -0.85)
    glColor4f(1.5, 0.25, 0.75, -1.0)
    glVertex2f(0.95, 0.95)
    glColor4f(-0.5, -0.5, 1.2, 0.5)
    glVertex2f(-0.9, 0.95)
    glEnd()

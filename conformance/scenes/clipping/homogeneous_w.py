"""glVertex4f with w other than 1, negative w included: clipping works in homogeneous space."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    # The same triangle as (x, y, 0, 1) scaled by w = 2 and w = 0.5: same place on screen.
    glColor3f(1, 0, 0)
    glVertex4f(-1.8, -1.8, 0, 2)
    glColor3f(0, 1, 0)
    glVertex4f(-0.1, -0.45, 0, 0.5)
    glColor3f(0, 0, 1)
    glVertex4f(-0.9, -0.1, 0, 1)
    # Every vertex with negative w: all coordinates negated, the point is the same, but
    # -w < x < w cannot hold, so GL clips the whole triangle away.
    glColor3f(1, 1, 1)
    glVertex4f(-0.5, -0.5, 0, -1)
    glVertex4f(-0.9, -0.1, 0, -1)
    glVertex4f(-0.1, -0.9, 0, -1)
    # One vertex with negative w: the visible part reaches out to the window's edge.
    glColor3f(1, 1, 0)
    glVertex4f(0.2, 0.1, 0, 1)
    glColor3f(0, 1, 1)
    glVertex4f(0.8, 0.2, 0, 1)
    glColor3f(1, 0, 1)
    glVertex4f(0.1, 0.2, 0, -0.5)
    glEnd()

"""glEdgeFlag in GL_LINE mode: a polygon and quads drawn without their interior edges."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    # A hexagon drawn as triangles around its center: only the outline has edge flags set.
    glBegin(GL_TRIANGLES)
    for i in range(6):
        for k, flag in ((i, True), (i + 1, False), (None, False)):
            glEdgeFlag(flag)
            if k is None:
                glColor3f(1, 1, 1)
                glVertex2f(22, 24)
            else:
                angle = 2 * pi * k / 6
                glColor3f(0.5 + 0.5 * cos(angle), 0.5 + 0.5 * sin(angle), 0.2)
                glVertex2f(22 + 19 * cos(angle), 24 + 19 * sin(angle))
    glEnd()
    glEdgeFlag(GL_TRUE)
    glBegin(GL_QUADS)
    for x0, flags in ((46, (True, False, True, False)), (62, (False, True, True, True))):
        for (dx, dy), flag in zip(((0, 4), (14, 6), (13, 42), (1, 40)), flags, strict=True):
            glEdgeFlag(flag)
            glColor3f(0.2, 0.6 + dx / 40, 1 - dy / 50)
            glVertex2f(x0 + dx, dy)
    glEnd()
    glEdgeFlag(GL_TRUE)

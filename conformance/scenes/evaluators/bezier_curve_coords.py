"""Bezier curves by every form of glEvalCoord1: a cubic with a color map, then past its domain."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96

CURVE = np.array(
    [[-0.9, -0.8, 0.0], [-0.5, 0.95, 0.0], [0.3, -0.9, 0.0], [0.9, 0.7, 0.0]], np.float32
)
COLORS = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 5.0, CURVE)
    glMap1f(GL_MAP1_COLOR_4, 2.0, 5.0, COLORS)
    glEnable(GL_MAP1_VERTEX_3)
    glEnable(GL_MAP1_COLOR_4)
    glColor3f(1, 1, 1)  # not changed by the evaluated colors
    glBegin(GL_LINE_STRIP)
    for i in range(41):
        u = 2.0 + 3.0 * i / 40
        if i % 4 == 0:
            glEvalCoord1f(u)
        elif i % 4 == 1:
            glEvalCoord1d(u)
        elif i % 4 == 2:
            glEvalCoord1fv([u])
        else:
            glEvalCoord1dv((u,))
    glEnd()
    glDisable(GL_MAP1_COLOR_4)
    # Given again: Mesa leaves stale values current after an evaluated color
    # (conformance/MESA_DEVIATIONS.md, evaluated-attribute-changes-current)
    glColor3f(1, 1, 1)
    glPointSize(3)
    glBegin(GL_POINTS)  # the curve continued past its domain, in the current color
    for i in range(8):
        glEvalCoord1f(5.05 + 0.1 * i)
    glVertex2f(0.0, -0.95)
    glEnd()

"""glEvalMesh2 in GL_FILL, GL_LINE and GL_POINT with a color map, parts of grids, glEvalPoint2."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 120, 120

COLORS = np.array([[[1, 0, 0, 1], [1, 1, 0, 1]], [[0, 0, 1, 1], [0, 1, 1, 1]]], np.float32)


def patch():
    points = np.zeros((3, 4, 3), np.float32)
    for i in range(3):
        for j in range(4):
            points[i, j] = (-0.4 + 0.4 * i, -0.4 + 0.27 * j, 0.0)
    points[1, 1, 0] += 0.3
    points[1, 2, 1] -= 0.25
    return points


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, patch())
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 0, 1, COLORS)
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_MAP2_COLOR_4)
    glMapGrid2f(8, 0.0, 1.0, 6, 0.0, 1.0)
    glPushMatrix()
    glTranslatef(-0.5, 0.5, 0)
    glEvalMesh2(GL_FILL, 0, 8, 0, 6)
    glTranslatef(1.0, 0, 0)
    glEvalMesh2(GL_LINE, 0, 8, 0, 6)
    glTranslatef(-1.0, -1.0, 0)
    glPointSize(2)
    glEvalMesh2(GL_POINT, 0, 8, 0, 6)
    glTranslatef(1.0, 0, 0)
    glMapGrid2d(10, -0.2, 1.2, 5, 1.0, 0.0)
    glEvalMesh2(GL_FILL, 2, 9, 1, 4)
    glDisable(GL_MAP2_COLOR_4)
    glColor3f(1, 1, 1)
    glBegin(GL_LINE_LOOP)
    for i, j in ((0, 0), (10, 0), (10, 5), (0, 5)):
        glEvalPoint2(i, j)
    glEnd()
    glPopMatrix()

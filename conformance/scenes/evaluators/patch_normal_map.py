"""A lit 3 x 5 patch with GL_MAP2_NORMAL's normals, then glEvalCoord2 quads, the current normal."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.4, 1, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.9, 0.4, 1))
    points = np.zeros((3, 5, 3), np.float32)
    for i in range(3):
        for j in range(5):
            points[i, j] = (-0.9 + 0.45 * i, -0.9 + 0.45 * j, 0.1 * i * j)
    normals = np.array(
        [[[-1, 0, 1], [0, 0, 1], [1, 0, 1]], [[0, -1, 1], [0, 0, 1], [0, 1, 0.3]]], np.float32
    )
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, points)
    glMap2d(GL_MAP2_NORMAL, 0, 1, 0, 1, normals.astype(np.float64))
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_MAP2_NORMAL)
    glMapGrid2f(10, 0, 1, 10, 0, 1)
    glEvalMesh2(GL_FILL, 0, 10, 0, 10)
    glDisable(GL_MAP2_NORMAL)
    glNormal3f(0.5, -0.5, 0.7)
    glTranslatef(0.95, 0, 0)
    glBegin(GL_QUADS)
    for a in range(4):
        for b in range(4):
            for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                glEvalCoord2f((a + du) / 4, (b + dv) / 4)
    glEnd()

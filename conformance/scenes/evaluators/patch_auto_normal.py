"""A bicubic patch lit two-sided with GL_AUTO_NORMAL: glEvalMesh2 GL_FILL in perspective."""

import numpy as np
from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 96

HEIGHTS = (
    (0.0, 0.5, 0.2, -0.3),
    (0.4, 1.4, 0.9, 0.1),
    (-0.2, 0.8, 1.2, 0.3),
    (0.1, -0.4, 0.2, 0.6),
)


def patch():
    points = np.zeros((4, 4, 3), np.float32)
    for i in range(4):
        for j in range(4):
            points[i, j] = (-1.5 + i, -1.5 + j, HEIGHTS[i][j])
    return points


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(45, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glRotatef(-55, 1, 0, 0)
    glRotatef(25, 0, 0, 1)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.2, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.5, 0.9, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, patch())
    glEnable(GL_MAP2_VERTEX_3)
    glEnable(GL_AUTO_NORMAL)
    glMapGrid2f(12, 0.0, 1.0, 10, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 12, 0, 10)

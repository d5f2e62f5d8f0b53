"""A rational patch (an eighth of a sphere, GL_MAP2_VERTEX_4) lit with GL_AUTO_NORMAL."""

import math

import numpy as np
from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 96

W = 1 / math.sqrt(2)


def octant():
    """Rows: quarter circles of weights (1, w, 1), made by rotating about z a quarter
    circle in the x-z plane."""
    arc = ((1.0, 0.0, 1.0), (W, W, W), (0.0, 1.0, 1.0))  # (radius, height, weight)
    around = ((1, 0, 1.0), (1, 1, W), (0, 1, 1.0))  # (cos, sin, weight)
    points = np.zeros((3, 3, 4), np.float32)
    for i, (r, z, wi) in enumerate(arc):
        for j, (c, s, wj) in enumerate(around):
            w = wi * wj
            points[i, j] = (r * c * w, r * s * w, z * w, w)
    return points


def draw():
    glClearColor(0.05, 0.05, 0.05, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, -0.2, -4)
    glRotatef(-60, 1, 0, 0)
    glRotatef(-135, 0, 0, 1)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1, 1, 0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.7, 0.3, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 0, 1, octant())
    glEnable(GL_MAP2_VERTEX_4)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMapGrid2f(10, 0, 1, 10, 0, 1)
    glEvalMesh2(GL_FILL, 0, 10, 0, 10)

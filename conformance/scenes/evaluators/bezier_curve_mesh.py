"""A rational quarter circle (GL_MAP1_VERTEX_4) by glEvalMesh1 lines and points, glEvalPoint1."""

import math

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96

W = 1 / math.sqrt(2)
ARC = np.array([[0.9, 0.0, 0.0, 1.0], [0.9 * W, 0.9 * W, 0.0, W], [0.0, 0.9, 0.0, 1.0]], np.float32)


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, ARC)
    glEnable(GL_MAP1_VERTEX_4)
    glTranslatef(-0.45, -0.45, 0)
    glColor3f(1, 0.8, 0.2)
    glMapGrid1f(12, 0.0, 1.0)
    glEvalMesh1(GL_LINE, 0, 12)
    glColor3f(0.2, 0.8, 1)
    glMapGrid1d(10, -0.5, 1.5)  # past the domain on both sides
    glPointSize(2)
    glEvalMesh1(GL_POINT, 2, 9)
    glColor3f(1, 0.3, 0.6)
    glScalef(0.6, 0.6, 1)
    glMapGrid1f(6, 1.0, 0.0)  # backwards
    glEvalMesh1(GL_LINE, 1, 5)
    glBegin(GL_LINE_STRIP)
    for i in (0, 2, 4, 6):
        glEvalPoint1(i)
    glEnd()
    glDisable(GL_MAP1_VERTEX_4)
    glEvalMesh1(GL_LINE, 0, 6)  # no vertex map: nothing

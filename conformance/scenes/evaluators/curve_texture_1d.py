"""A 1D texture along a curve by GL_MAP1_TEXTURE_COORD_1, then _COORD_3 winning over _COORD_1."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    ramp = np.array(
        [[255, 0, 0, 255], [255, 255, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]], np.uint8
    )
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_1D)
    curve = np.array([[-0.9, 0.5, 0], [0.0, 1.2, 0], [0.9, 0.4, 0]], np.float32)
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, curve)
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0, 1, np.array([[0.0], [1.0]], np.float32))
    glMap1f(
        GL_MAP1_TEXTURE_COORD_3, 0, 1, np.array([[1.0, 0, 0], [0.5, 0, 0], [0.0, 0, 0]], np.float32)
    )
    glEnable(GL_MAP1_VERTEX_3)
    glEnable(GL_MAP1_TEXTURE_COORD_1)
    glLineWidth(3)
    glMapGrid1f(16, 0, 1)
    glEvalMesh1(GL_LINE, 0, 16)
    glEnable(GL_MAP1_TEXTURE_COORD_3)
    glTranslatef(0, -0.9, 0)
    glEvalMesh1(GL_LINE, 0, 16)

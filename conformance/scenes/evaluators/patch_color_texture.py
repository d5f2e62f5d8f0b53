"""Patches textured by GL_MAP2_TEXTURE_COORD_2 and _4 (it wins), colored by GL_MAP2_COLOR_4."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def checker():
    texels = np.zeros((8, 8, 4), np.uint8)
    for y in range(8):
        for x in range(8):
            texels[y, x] = (255, 230, 40, 255) if (x + y) % 2 else (40, 90, 255, 255)
    return texels


def draw():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    vertices = np.array(
        [[[-0.9, -0.9, 0], [-0.9, 0.0, 0]], [[0.0, -0.9, 0], [-0.1, 0.1, 0]]], np.float32
    )
    texcoords = np.array([[[0, 0], [0, 2]], [[2, 0], [2, 2]]], np.float32)
    colors = np.array(
        [[[1, 1, 1, 1], [1, 0.3, 0.3, 1]], [[0.3, 1, 0.3, 1], [1, 1, 1, 1]]], np.float32
    )
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, vertices)
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 0, 1, texcoords)
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 0, 1, colors)
    for cap in (GL_MAP2_VERTEX_3, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_COLOR_4):
        glEnable(cap)
    glMapGrid2f(6, 0, 1, 6, 0, 1)
    glEvalMesh2(GL_FILL, 0, 6, 0, 6)
    glDisable(GL_MAP2_COLOR_4)
    glColor3f(1, 1, 1)  # (see bezier_curve_coords.py)
    projective = np.array([[[0, 0, 0, 1], [0, 3, 0, 3]], [[1, 0, 0, 1], [3, 3, 0, 3]]], np.float32)
    glMap2f(GL_MAP2_TEXTURE_COORD_4, 0, 1, 0, 1, projective)
    glEnable(GL_MAP2_TEXTURE_COORD_4)
    glTranslatef(0.95, 0.95, 0)
    glEvalMesh2(GL_FILL, 0, 6, 0, 6)

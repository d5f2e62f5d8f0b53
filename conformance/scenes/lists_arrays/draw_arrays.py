"""glVertexPointer and glColorPointer with strides, drawn by glDrawArrays in several modes."""

from math import cos, pi, sin

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    # Rows of (x, y, z, unused) and (r, g, b, unused): the strides skip the fourth value.
    positions, colors = [], []
    for i in range(10):
        angle = 2 * pi * i / 10
        positions.append((0.45 * cos(angle) - 0.45, 0.8 * sin(angle), 0, 9))
        colors.append((i / 9, 1 - i / 9, 0.5, 9))
    for i in range(8):
        positions.append((0.1 + 0.11 * i, 0.7 * (-1) ** i, 0, 9))
        colors.append((1, i / 7, 0.2, 9))
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 16, np.array(positions, np.float32))
    glColorPointer(3, GL_DOUBLE, 32, np.array(colors, np.float64))
    glDrawArrays(GL_POLYGON, 0, 10)
    glDrawArrays(GL_TRIANGLE_STRIP, 10, 8)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)

"""glDrawElements with unsigned byte, short and int indices over one shared vertex array."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 40

# A 7 x 3 lattice of vertices, each with its color.
POSITIONS = np.array(
    [(-0.95 + 0.3 * i, -0.9 + 0.9 * j) for j in range(3) for i in range(7)], np.float32
)
COLORS = np.array(
    [(255 * (i * 3 % 7) // 6, 127 * j, 255 * (i % 2)) for j in range(3) for i in range(7)], np.uint8
)


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, POSITIONS)
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, COLORS)
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, np.array([0, 1, 7, 1, 8, 7], np.uint8))
    quads = np.array([2, 3, 10, 9, 3, 4, 11, 10], np.uint16)
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, quads)
    strip = np.array([7, 14, 8, 15, 9, 16, 10, 17, 11, 18, 12, 19, 13, 20], np.uint32)
    glDrawElements(GL_TRIANGLE_STRIP, len(strip), GL_UNSIGNED_INT, strip)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)

"""glInterleavedArrays (GL_C3F_V3F and GL_C4UB_V2F) drawn with glArrayElement and glDrawArrays."""

from math import cos, pi, sin

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    floats = []
    for k in range(12):
        angle = k * pi / 6
        floats += [abs(cos(angle)), abs(sin(angle)), 0.5]
        floats += [0.45 * cos(angle) - 0.5, 0.9 * sin(angle), 0.0]
    glInterleavedArrays(GL_C3F_V3F, 0, np.array(floats, np.float32))
    glBegin(GL_POLYGON)
    for k in range(12):
        glArrayElement(k)
    glEnd()
    # GL_C4UB_V2F: four color bytes, then two floats, in 12-byte records.
    records = np.zeros(6, dtype=[("rgba", np.uint8, 4), ("xy", np.float32, 2)])
    records["rgba"] = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255)] * 2
    records["xy"] = [(0.1, -0.9), (0.9, -0.9), (0.5, 0.0), (0.1, 0.1), (0.9, 0.1), (0.5, 0.95)]
    glInterleavedArrays(GL_C4UB_V2F, 0, records)
    glDrawArrays(GL_TRIANGLES, 0, 6)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)

"""glInterleavedArrays with texture coordinates: every T2F and T4F format, lit and colored."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, checkerboard, new_texture

# Each format, and the values of its record between the texture coordinates and the vertex.
FORMATS = [
    (GL_T2F_V3F, []),
    (GL_T2F_C3F_V3F, [0.9, 0.5, 0.3]),
    (GL_T2F_N3F_V3F, [0.0, 0.0, 1.0]),
    (GL_T2F_C4F_N3F_V3F, [0.4, 0.9, 0.6, 1.0, 0.0, 0.6, 0.8]),
    (GL_T4F_V4F, []),
    (GL_T4F_C4F_N3F_V4F, [1.0, 0.8, 0.2, 1.0, 0.6, 0.0, 0.8]),
]
CELL = 40
WIDTH, HEIGHT = CELL * 4, CELL * 2


def square(four, middle, corner_scale):
    """The records of a fan over [-1, 1]^2 (floats), with q = corner_scale at the right."""
    records = []
    for k, (x, y) in enumerate([(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        q = corner_scale if x > 0 else 1.0
        coords = [q * (x + 1) / 2, q * (y + 1) / 2] + ([0.0, q] if four else [])
        shade = [value * (0.6 + 0.1 * k) if len(middle) == 3 else value for value in middle]
        records.append(coords + shade + [0.9 * x, 0.9 * y, 0.0] + ([1.0] if four else []))
    return np.array(records, np.float32)


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_MODULATE)
    new_texture(checkerboard(8, 8, 4, second=(180, 40, 200, 255)), (GL_LINEAR, GL_LINEAR))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 0.5, 1, 0))
    for k, (fmt, middle) in enumerate(FORMATS):
        cell_viewport(k, 4, CELL)
        four = fmt in (GL_T4F_V4F, GL_T4F_C4F_N3F_V4F)
        lit = fmt in (GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F)
        if lit:
            glEnable(GL_LIGHTING)
        else:
            glDisable(GL_LIGHTING)
        glColor3f(1, 1, 1)
        glInterleavedArrays(fmt, 0, square(four, middle, 2.0 if four else 1.0))
        glDrawArrays(GL_QUADS, 0, 4)
    # GL_T2F_C4UB_V3F: four color bytes inside float records.
    records = np.zeros(
        4, dtype=[("st", np.float32, 2), ("rgba", np.uint8, 4), ("xyz", np.float32, 3)]
    )
    records["st"] = [(0, 0), (2, 0), (2, 2), (0, 2)]
    records["rgba"] = [(255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255)]
    records["xyz"] = [(-0.9, -0.9, 0), (0.9, -0.9, 0), (0.9, 0.9, 0), (-0.9, 0.9, 0)]
    glDisable(GL_LIGHTING)
    glViewport(CELL * 2, CELL, CELL * 2, CELL)
    glInterleavedArrays(GL_T2F_C4UB_V3F, 0, records)
    glDrawArrays(GL_QUADS, 0, 4)
    for array in (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY):
        glDisableClientState(array)

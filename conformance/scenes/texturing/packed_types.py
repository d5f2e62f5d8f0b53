"""Packed and reordered client data: 5_6_5, 4_4_4_4, 5_5_5_1, 3_3_2, their REV forms, BGR, BGRA."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, random_image, textured_square

# Each cell: the client format and type, and the numpy type its values are made in.
CELLS = [
    (GL_RGB, GL_UNSIGNED_SHORT_5_6_5, np.uint16),
    (GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, np.uint16),
    (GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, np.uint16),
    (GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, np.uint16),
    (GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, np.uint16),
    (GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, np.uint16),
    (GL_RGB, GL_UNSIGNED_BYTE_3_3_2, np.uint8),
    (GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, np.uint8),
    (GL_BGR, GL_UNSIGNED_BYTE, np.uint8),
    (GL_BGRA, GL_UNSIGNED_BYTE, np.uint8),
    (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, np.uint32),
    (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, np.uint32),
]
COLUMNS, CELL = 4, 32
WIDTH, HEIGHT = CELL * COLUMNS, CELL * len(CELLS) // COLUMNS


def draw():
    begin_frame((0.5, 0.5, 0.5, 1), GL_REPLACE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    for k, (fmt, kind, dtype) in enumerate(CELLS):
        if kind == GL_UNSIGNED_BYTE:
            channels = 3 if fmt == GL_BGR else 4
            data = random_image(4, 4, channels, seed=k)
        else:  # one packed value a texel
            data = random_image(4, 4, np.dtype(dtype).itemsize, seed=k).view(dtype)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, fmt, kind, data)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        cell_viewport(k, COLUMNS, CELL)
        textured_square()

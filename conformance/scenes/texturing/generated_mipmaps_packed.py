"""GL_GENERATE_MIPMAP levels of packed storages (3-3-2, 5-6-5, 5-5-5-1, 4-4-4-4, 10-10-10-2)."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, random_image, textured_square

# Each row: the internal format, the client format and type of the base level, and the
# numpy type of one texel's random value (RGBA bytes for GL_UNSIGNED_BYTE).
ROWS = [
    (GL_R3_G3_B2, GL_RGBA, GL_UNSIGNED_BYTE, np.uint8),
    (GL_RGB, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, np.uint8),
    (GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, np.uint16),
    (GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_BYTE, np.uint8),
    (GL_RGBA4, GL_RGBA, GL_UNSIGNED_BYTE, np.uint8),
    (GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_BYTE, np.uint8),
]
LEVELS = (1, 2, 3)  # of a 16 x 16 base level, each forced by the LOD clamps
CELL = 32
WIDTH, HEIGHT = CELL * len(LEVELS), CELL * len(ROWS)


def draw():
    begin_frame((0.5, 0.5, 0.5, 1), GL_REPLACE)
    for row, (internal, fmt, kind, dtype) in enumerate(ROWS):
        glBindTexture(GL_TEXTURE_2D, row + 1)
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
        channels = 4 if kind == GL_UNSIGNED_BYTE else np.dtype(dtype).itemsize
        data = random_image(16, 16, channels, seed=row).view(dtype)
        glTexImage2D(GL_TEXTURE_2D, 0, internal, 16, 16, 0, fmt, kind, data)
        for column, level in enumerate(LEVELS):
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, level)
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, level)
            cell_viewport(row * len(LEVELS) + column, len(LEVELS), CELL)
            textured_square()

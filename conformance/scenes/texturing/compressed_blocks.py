"""DXT1/DXT1 RGBA/DXT3/DXT5 and ETC2 RGB8/RGBA8/punch-through random blocks, 3 samplers."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, textured_square

WIDTH, HEIGHT = 448, 192
# DXT1, DXT1 RGBA, DXT3, DXT5; ETC2 RGB8, RGBA8, RGB8 with punch-through alpha
FORMATS = ((0x83F0, 8), (0x83F1, 8), (0x83F2, 16), (0x83F3, 16), (0x9274, 8), (0x9278, 16),
           (0x9276, 8))  # fmt: skip


def draw():
    begin_frame((0.2, 0.4, 0.2, 1), GL_REPLACE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    for column, (fmt, block) in enumerate(FORMATS):
        blocks = np.random.default_rng(column).integers(0, 256, 16 * block, np.uint8)
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, fmt, 16, 16, 0, blocks)
        # the 8-bit sampler (nearest, bilinear), then the float one (GL_CLAMP, bilinear)
        for row, (fil, wrap) in enumerate(
            ((GL_NEAREST, GL_REPEAT), (GL_LINEAR, GL_REPEAT), (GL_LINEAR, GL_CLAMP))
        ):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, fil)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, fil)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
            glViewport(64 * column, 64 * row, 64, 64)
            textured_square(-0.1, -0.1, 1.1, 1.1)

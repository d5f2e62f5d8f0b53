"""Images with a one-texel border (border=1, 2D and 1D) under GL_CLAMP, CLAMP_TO_BORDER, REPEAT."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, textured_square

WRAPS = [GL_CLAMP, GL_CLAMP_TO_BORDER, GL_REPEAT]
CELL = 48
WIDTH, HEIGHT = CELL * len(WRAPS), CELL * 2


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE, texture=None)
    image = np.empty((10, 10, 4), np.uint8)
    image[:] = (0, 230, 0, 255)  # the border green
    image[1:-1, 1:-1] = checkerboard(8, 8, 4)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1, 0.3, 0.3, 1))
    line = np.empty((18, 4), np.uint8)
    line[:] = (255, 0, 255, 255)
    line[1:-1] = (np.linspace(0, 255, 16)[:, None] * (1, 1, 0.2, 0) + (0, 0, 0, 255)).astype(
        np.uint8
    )
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 18, 1, GL_RGBA, GL_UNSIGNED_BYTE, line)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, (0.3, 0.3, 1, 1))
    for column, wrap in enumerate(WRAPS):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, wrap)
        for row, target in enumerate([GL_TEXTURE_2D, GL_TEXTURE_1D]):
            glEnable(target)
            glViewport(CELL * column, CELL * row, CELL, CELL)
            textured_square(-0.25, -0.25, 1.25, 1.25)
            glDisable(target)

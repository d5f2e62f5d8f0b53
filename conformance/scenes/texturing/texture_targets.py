"""Which target textures: 2D over 1D; an incomplete 2D texture leaves 1D or the color; disabled."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, textured_square

CELL = 32
WIDTH, HEIGHT = CELL * 5, CELL


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE, texture=None)
    stripes = np.array([(255, 60, 60), (60, 255, 60), (60, 60, 255), (255, 255, 60)], np.uint8)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    complete, incomplete = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, complete)
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checkerboard(8, 8, 2)
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glBindTexture(GL_TEXTURE_2D, incomplete)  # mipmapped filter, one level: incomplete
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checkerboard(8, 8, 4)
    )
    glColor3f(0.9, 0.7, 1)
    cells = [
        ([GL_TEXTURE_1D, GL_TEXTURE_2D], complete),
        ([GL_TEXTURE_1D, GL_TEXTURE_2D], incomplete),
        ([GL_TEXTURE_2D], incomplete),
        ([GL_TEXTURE_1D], complete),
        ([], complete),
    ]
    for k, (targets, name) in enumerate(cells):
        glBindTexture(GL_TEXTURE_2D, name)
        for target in targets:
            glEnable(target)
        glViewport(CELL * k, 0, CELL, CELL)
        textured_square(0, 0, 1, 1)
        glDisable(GL_TEXTURE_1D)
        glDisable(GL_TEXTURE_2D)

"""NEAREST and LINEAR magnification of 2x2, 3x5 and 16x16 random textures at three scales."""

from OpenGL.GL import *

from texture_images import begin_frame, random_image, textured_square

SIZES = [(2, 2), (3, 5), (16, 16)]
SCALES = [1.0, 0.37, 2.6]  # the texture's repetitions across a cell
CELL = 48
WIDTH, HEIGHT = CELL * 2 * len(SCALES), CELL * len(SIZES)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    for row, (width, height) in enumerate(SIZES):
        image = random_image(width, height, 4, seed=20 + row)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        for column, scale in enumerate(SCALES):
            for k, mode in enumerate([GL_NEAREST, GL_LINEAR]):
                glViewport(CELL * (2 * column + k), CELL * row, CELL, CELL)
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode)
                textured_square(0.1, 0.2, 0.1 + scale, 0.2 + scale)

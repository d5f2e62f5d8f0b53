"""NPOT textures (3x5, 7x1, 5x3, 13x7) unpacked with alignments 1 and 4, repeated and mipmapped."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, random_image, set_image, textured_square

CELL = 48
WIDTH, HEIGHT = CELL * 3, CELL * 2


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    cells = []
    for width, height, filters in [
        (3, 5, (GL_NEAREST, GL_NEAREST)),
        (7, 1, (GL_LINEAR, GL_LINEAR)),
    ]:
        name = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, name)
        image = random_image(width, height, 3, seed=width)
        set_image(image, filters, GL_RGB, GL_RGB)
        cells.append((name, (-0.3, -0.2, 2.1, 1.7)))
    # A 5x3 luminance image with rows padded to 4 bytes (the default alignment).
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    padded = np.zeros((3, 8), np.uint8)
    padded[:, :5] = random_image(5, 3, 1, seed=4)[..., 0]
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 5, 3, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, padded)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT)
    cells.append((name, (-1, -1, 2, 2)))
    # A 13x7 mipmap (13x7, 6x3, 3x1, 1x1) minified, repeated.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    width, height, level = 13, 7, 0
    while True:
        image = random_image(width, height, 4, seed=30 + level)
        glTexImage2D(
            GL_TEXTURE_2D, level, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image
        )
        if width == height == 1:
            break
        width, height, level = max(width // 2, 1), max(height // 2, 1), level + 1
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    cells += [(name, (0, 0, 1, 1)), (name, (0, 0, 6.3, 5.1)), (name, (0.2, 0.1, 17, 9))]
    for k, (name, coordinates) in enumerate(cells):
        glBindTexture(GL_TEXTURE_2D, name)
        cell_viewport(k, 3, CELL)
        textured_square(*coordinates)

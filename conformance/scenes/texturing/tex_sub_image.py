"""glTexSubImage2D patches (RGB, LUMINANCE, UNPACK_ROW_LENGTH and SKIP_*) and glTexSubImage1D."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, random_image, set_image, textured_square

WIDTH, HEIGHT = 192, 96


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    base = checkerboard(16, 16, 4)
    set_image(base)
    red = np.full((3, 5, 3), (230, 30, 30), np.uint8)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, red)
    grey = np.arange(7 * 4, dtype=np.uint8).reshape(4, 7) * 9
    glTexSubImage2D(GL_TEXTURE_2D, 0, 9, 11, 7, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, grey)
    # A 4x3 window of a 10-wide random image, from its column 3 and row 2.
    source = random_image(10, 6, 4, seed=5)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 10, 1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, source)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    glViewport(0, 0, 96, 96)
    textured_square()
    # The same texture after a second round: its whole level replaced by a subimage.
    glTexSubImage2D(
        GL_TEXTURE_2D, 0, 0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, random_image(16, 16, 4, 9)
    )
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, base[:8, :8].copy())
    glViewport(96, 48, 96, 48)
    textured_square()
    # A 1D texture with a subimage in its middle.
    glDisable(GL_TEXTURE_2D)
    glEnable(GL_TEXTURE_1D)
    ramp = np.linspace(0, 255, 16).astype(np.uint8)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, ramp)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexSubImage1D(
        GL_TEXTURE_1D, 0, 6, 3, GL_RGB, GL_UNSIGNED_BYTE, np.full((3, 3), 200, np.uint8)
    )
    glViewport(96, 0, 96, 48)
    textured_square()
    glDisable(GL_TEXTURE_1D)

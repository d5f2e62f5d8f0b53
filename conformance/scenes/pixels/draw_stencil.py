"""glDrawPixels of stencil images, then stencil-tested geometry."""

# glDrawPixels of GL_STENCIL_INDEX, then geometry tested against the stencil: an 8x8-pixel
# pattern of values 0 to 3 drawn (GL_UNSIGNED_BYTE) with the stencil test on and set to
# GL_NEVER (in Mesa the user's stencil and depth tests do not apply to a stencil image, which
# writes no color), a second copy zoomed 2 x 1, a third with glStencilMask(0x1) (only the low
# bit written, over a cleared 2), and a fourth of GL_UNSIGNED_SHORT values 4 to 7 masked to 0
# to 3 by the stencil test's mask. Then one full-window quad for each value 0 to 3, in its own
# color, with glStencilFunc(GL_EQUAL, value, 0x3).

import numpy as np
from OpenGL.GL import *

from pixel_images import window_coordinates

WIDTH, HEIGHT = 128, 96
COLORS = [(0.15, 0.15, 0.2), (1, 0.3, 0.3), (0.3, 1, 0.4), (0.3, 0.5, 1)]


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    y, x = np.mgrid[0:24, 0:40]
    pattern = ((x // 8 + y // 8) % 4).astype(np.uint8)
    pattern[(x - 20) ** 2 + (y - 12) ** 2 < 30] = 3
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_NEVER, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glRasterPos2i(6, 64)
    glDrawPixels(40, 24, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pattern)
    glRasterPos2i(50, 64)
    glPixelZoom(2, 1)
    glDrawPixels(40, 24, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pattern)
    glPixelZoom(1, 1)
    glDisable(GL_STENCIL_TEST)
    # A cleared 2 under the third copy, then only bit 0 of the image written.
    glEnable(GL_SCISSOR_TEST)
    glScissor(6, 20, 40, 24)
    glClearStencil(2)
    glClear(GL_STENCIL_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glStencilMask(0x1)
    glRasterPos2i(6, 20)
    glDrawPixels(40, 24, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pattern)
    glStencilMask(0xFF)
    glRasterPos2i(70, 20)
    glDrawPixels(40, 24, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, (pattern + 4).astype(np.uint16))
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for value, color in enumerate(COLORS):
        glStencilFunc(GL_EQUAL, value, 0x3)
        glColor3f(*color)
        glRecti(0, 0, WIDTH, HEIGHT)
    glDisable(GL_STENCIL_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

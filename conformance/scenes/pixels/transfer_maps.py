"""GL_MAP_COLOR with maps of several sizes on glDrawPixels, after scale and bias."""

# GL_MAP_COLOR with glPixelMapfv maps of several sizes on glDrawPixels of one 32x24 image (top
# left, as is). Mesa looks the maps up in an 8-bit 256x256 texture, index floor(min(floor(c *
# 256), 255) * size / 256), not the spec's round(c * (size - 1)). Cells: every map of size 2
# (a threshold: 0.2 and 0.9); R_TO_R of 3, G_TO_G of 5, B_TO_B of 17 and A_TO_A of 1 (constant
# 1); 256-entry inverting maps; a 7-entry staircase in every channel; and GL_RED_SCALE 2 with
# GL_GREEN_BIAS -0.25 before 16-entry gamma maps (scale and bias come first).

import numpy as np
from OpenGL.GL import *

from pixel_images import reset_transfer, test_image, window_coordinates

WIDTH, HEIGHT = 128, 64
MAPS = (GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A)


def set_maps(*tables):
    for name, table in zip(MAPS, tables, strict=True):
        values = np.asarray(table, np.float32)
        glPixelMapfv(name, len(values), values)


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    image = test_image(32, 24)
    ones = [1.0]
    cells = [
        None,
        ([0.2, 0.9],) * 4,
        ([0, 0.5, 1], [0, 0.1, 0.4, 0.7, 1], np.linspace(1, 0, 17) ** 2, ones),
        (np.linspace(1, 0, 256),) * 3 + (ones,),
        (np.repeat(np.linspace(0, 1, 7)[None], 4, 0)),
        (np.linspace(0, 1, 16) ** 0.45,) * 3 + (ones,),
    ]
    for k, maps in enumerate(cells):
        if maps is not None:
            set_maps(*maps)
            glPixelTransferi(GL_MAP_COLOR, GL_TRUE)
        if k == 5:
            glPixelTransferf(GL_RED_SCALE, 2)
            glPixelTransferf(GL_GREEN_BIAS, -0.25)
        glRasterPos2i(4 + 42 * (k % 3), 36 - 32 * (k // 3))
        glDrawPixels(32, 24, GL_RGBA, GL_UNSIGNED_BYTE, image)
        reset_transfer()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

"""Images and bitmaps at valid raster positions running past every edge of the window."""

# Images and bitmaps whose raster position is valid but which run past the window's edges: a
# 40x30 image near the top right corner (cut at both edges), zoom 3 running off the top, zoom
# -2 x 1 running off the left edge, and glWindowPos at negative coordinates (always valid,
# outside the window: only the part inside shows), for glDrawPixels and for a glBitmap block;
# a glRasterPos just outside the window (invalid) draws nothing.

import numpy as np
from OpenGL.GL import *

from pixel_images import bitmap_rows, pack_bitmap, test_image, window_coordinates

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    big = test_image(40, 30)
    small = test_image(12, 10)
    glRasterPos2i(100, 74)
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, big)
    glRasterPos2i(40, 76)
    glPixelZoom(3, 3)
    glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, small)
    glRasterPos2i(10, 40)
    glPixelZoom(-2, 1)
    glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, small)
    glPixelZoom(1, 1)
    glWindowPos2i(-20, -12)
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, big)
    glWindowPos2f(100.5, -5.5)
    glPixelZoom(2, 1)
    glDrawPixels(12, 10, GL_RGBA, GL_UNSIGNED_BYTE, small)
    glPixelZoom(1, 1)
    block = pack_bitmap(
        bitmap_rows(["#" * 20] * 3 + ["###" + "." * 14 + "###"] * 10 + ["#" * 20] * 3)
    )
    glColor3f(1, 0.8, 0.3)
    glWindowPos2i(-10, 60)
    glBitmap(20, 16, 0, 0, 0, 0, block)
    glColor3f(0.4, 1, 0.6)
    glWindowPos2i(118, 30)
    glBitmap(20, 16, 0, 0, 0, 0, block)
    glColor3f(1, 0.3, 0.3)
    glRasterPos2f(-0.5, 30)  # outside the ortho volume: invalid, nothing drawn
    glBitmap(20, 16, 0, 0, 0, 0, block)
    glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, np.zeros((30, 40, 4), np.uint8))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

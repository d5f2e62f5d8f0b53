"""glDrawPixels of one image in each of the twelve packed types, blended over a checker."""

# glDrawPixels of one 24x24 image packed in each packed type, blended with GL_SRC_ALPHA over a
# checker (alpha falls to the right), a cell each, bottom row first: RGB UNSIGNED_BYTE_3_3_2
# and 2_3_3_REV, UNSIGNED_SHORT_5_6_5 and 5_6_5_REV, RGBA UNSIGNED_SHORT_4_4_4_4, BGRA
# 4_4_4_4_REV, RGBA 5_5_5_1, BGRA 1_5_5_5_REV, RGBA UNSIGNED_INT_8_8_8_8, BGRA 8_8_8_8_REV,
# RGBA 10_10_10_2 and 2_10_10_10_REV (the 1- and 2-bit alphas cut the ramp into steps).

import numpy as np
from OpenGL.GL import *

from pixel_images import checker_quads, test_image, window_coordinates

WIDTH, HEIGHT = 128, 96
N = 24

# format, type, bits of each component in the format's order, reversed (first in the
# low bits), the numpy type.
CELLS = [
    (GL_RGB, GL_UNSIGNED_BYTE_3_3_2, (3, 3, 2), False, np.uint8),
    (GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, (3, 3, 2), True, np.uint8),
    (GL_RGB, GL_UNSIGNED_SHORT_5_6_5, (5, 6, 5), False, np.uint16),
    (GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, (5, 6, 5), True, np.uint16),
    (GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, (4, 4, 4, 4), False, np.uint16),
    (GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, (4, 4, 4, 4), True, np.uint16),
    (GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, (5, 5, 5, 1), False, np.uint16),
    (GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, (5, 5, 5, 1), True, np.uint16),
    (GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, (8, 8, 8, 8), False, np.uint32),
    (GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, (8, 8, 8, 8), True, np.uint32),
    (GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, (10, 10, 10, 2), False, np.uint32),
    (GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, (10, 10, 10, 2), True, np.uint32),
]


def pack(rgba, fmt, bits, reverse, dtype):
    """The image's components in ``fmt``'s order, each scaled to its bits, packed."""
    order = {GL_RGB: [0, 1, 2], GL_RGBA: [0, 1, 2, 3], GL_BGRA: [2, 1, 0, 3]}[fmt]
    value = np.zeros(rgba.shape[:2], np.uint64)
    shift = 0 if reverse else sum(bits)
    for channel, size in zip(order, bits, strict=True):
        if not reverse:
            shift -= size
        q = np.round(rgba[..., channel] * ((1 << size) - 1)).astype(np.uint64)
        value |= q << np.uint64(shift)
        if reverse:
            shift += size
    return value.astype(dtype)


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    checker_quads(WIDTH, HEIGHT, 4)
    rgba = test_image(N, N).astype(np.float64) / 255
    rgba[..., 3] = np.linspace(1, 0, N)[None, :]
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for k, (fmt, kind, bits, reverse, dtype) in enumerate(CELLS):
        glRasterPos2i(4 + 31 * (k % 4), 4 + 31 * (k // 4))
        glDrawPixels(N, N, fmt, kind, pack(rgba, fmt, bits, reverse, dtype))
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

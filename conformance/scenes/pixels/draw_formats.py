"""glDrawPixels of every client format with the array types, blended over a checker."""

# glDrawPixels of 16x16 images in the client formats and component types, blended with
# GL_SRC_ALPHA over a checker so that alpha shows, a cell each (bottom row first, left to
# right): RGBA, RGB, BGRA, BGR, LUMINANCE, LUMINANCE_ALPHA of GL_UNSIGNED_BYTE; ALPHA (black,
# translucent), RED, GREEN, BLUE, RGBA of GL_FLOAT with values beyond [0, 1] (clamped),
# LUMINANCE of GL_FLOAT; RGBA of GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_BYTE and GL_SHORT
# (negative values, clamped to 0), GL_INT, and RGB of GL_FLOAT.

import numpy as np
from OpenGL.GL import *

from pixel_images import checker_quads, test_image, window_coordinates

WIDTH, HEIGHT = 192, 96
N = 16


def cells():
    rgba = test_image(N, N).astype(np.float64) / 255
    rgba[..., 3] = np.linspace(1, 0.35, N)[None, :]  # alpha falls to the right
    lum = rgba[..., :3].mean(-1)
    byte = lambda a: np.round(a * 255).astype(np.uint8)  # noqa: E731
    over = rgba * 1.6 - 0.3  # runs past both ends
    yield GL_RGBA, GL_UNSIGNED_BYTE, byte(rgba)
    yield GL_RGB, GL_UNSIGNED_BYTE, byte(rgba[..., :3])
    yield GL_BGRA, GL_UNSIGNED_BYTE, byte(rgba[..., [2, 1, 0, 3]])
    yield GL_BGR, GL_UNSIGNED_BYTE, byte(rgba[..., [2, 1, 0]])
    yield GL_LUMINANCE, GL_UNSIGNED_BYTE, byte(lum)
    yield GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, byte(np.stack([lum, rgba[..., 3]], -1))
    yield GL_ALPHA, GL_UNSIGNED_BYTE, byte(rgba[..., 1])
    yield GL_RED, GL_UNSIGNED_BYTE, byte(rgba[..., 0])
    yield GL_GREEN, GL_UNSIGNED_BYTE, byte(rgba[..., 1])
    yield GL_BLUE, GL_UNSIGNED_BYTE, byte(rgba[..., 2])
    yield GL_RGBA, GL_FLOAT, over.astype(np.float32)
    yield GL_LUMINANCE, GL_FLOAT, (lum * 1.4 - 0.2).astype(np.float32)
    yield GL_RGBA, GL_UNSIGNED_SHORT, np.round(rgba * 65535).astype(np.uint16)
    yield GL_RGBA, GL_UNSIGNED_INT, np.round(rgba * 4294967295.0).astype(np.uint32)
    yield GL_RGBA, GL_BYTE, np.round(np.clip(over, -1, 1) * 127).astype(np.int8)
    yield GL_RGBA, GL_SHORT, np.round(np.clip(over, -1, 1) * 32767).astype(np.int16)
    yield GL_RGBA, GL_INT, np.round(np.clip(rgba, 0, 1) * 2147483647.0).astype(np.int32)
    yield GL_RGB, GL_FLOAT, over[..., :3].astype(np.float32)


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    checker_quads(WIDTH, HEIGHT, 4)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for k, (fmt, kind, data) in enumerate(cells()):
        glRasterPos2i(8 + 32 * (k % 6), 8 + 32 * (k // 6))
        glDrawPixels(N, N, fmt, kind, np.ascontiguousarray(data))
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

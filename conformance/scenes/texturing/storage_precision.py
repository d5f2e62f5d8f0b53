"""16-bit, 10-bit and packed texture storages through llvmpipe's 8-bit and float samplers."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, textured_square

STORAGES = [
    (GL_RGBA16, GL_RGBA),
    (GL_RGB16, GL_RGB),
    (GL_LUMINANCE16, GL_LUMINANCE),
    (GL_ALPHA16, GL_ALPHA),
    (GL_INTENSITY16, GL_LUMINANCE),
    (GL_LUMINANCE16_ALPHA16, GL_LUMINANCE_ALPHA),
    (GL_RGB10_A2, GL_RGBA),
    (GL_RGB10, GL_RGB),
    (GL_RGB5, GL_RGB),
    (GL_RGBA4, GL_RGBA),
    (GL_R3_G3_B2, GL_RGB),
    (GL_LUMINANCE4_ALPHA4, GL_LUMINANCE_ALPHA),
]
COMPONENTS = {GL_RGBA: 4, GL_RGB: 3, GL_LUMINANCE: 1, GL_ALPHA: 1}
COMPONENTS[GL_LUMINANCE_ALPHA] = 2
# (minification, magnification, wrap, texture coordinates' repeats)
SAMPLINGS = [
    (GL_LINEAR, GL_LINEAR, GL_REPEAT, 1.0),
    (GL_NEAREST, GL_NEAREST, GL_REPEAT, 1.0),
    (GL_LINEAR, GL_LINEAR, GL_CLAMP, 1.3),
    (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT, 9.0),
]
CELL = 40
WIDTH, HEIGHT = CELL * len(SAMPLINGS), CELL * len(STORAGES)


def _values(width, height, channels, seed):
    """Seeded 16-bit values, mostly far from multiples of 257 (8-bit values)."""
    return np.random.default_rng(seed).integers(0, 65536, (height, width, channels), np.uint16)


def draw():
    begin_frame((0.2, 0.25, 0.3, 1), GL_MODULATE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(1, 0.95, 0.9, 1)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    for row, (internal, fmt) in enumerate(STORAGES):
        glBindTexture(GL_TEXTURE_2D, row + 1)
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)
        if internal in (GL_RGB10_A2, GL_RGB10):
            words = np.random.default_rng(row).integers(0, 2**32, (8, 8), np.uint32)
            glTexImage2D(
                GL_TEXTURE_2D, 0, internal, 8, 8, 0, GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, words
            )
        else:
            values = _values(8, 8, COMPONENTS[fmt], row)
            glTexImage2D(GL_TEXTURE_2D, 0, internal, 8, 8, 0, fmt, GL_UNSIGNED_SHORT, values)
        for column, (minify, magnify, wrap, repeats) in enumerate(SAMPLINGS):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minify)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magnify)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
            cell_viewport(row * len(SAMPLINGS) + column, len(SAMPLINGS), CELL)
            textured_square(0.05, 0.1, 0.05 + repeats, 0.1 + repeats * 0.8)

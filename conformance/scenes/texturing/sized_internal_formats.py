"""Sized internal formats (RGB5, RGBA4, R3_G3_B2, LUMINANCE8, RGB10_A2, RGBA16...) of a gradient."""

from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, gradient, set_image, textured_square

FORMATS = [
    GL_RGB5,
    GL_RGBA4,
    GL_RGB5_A1,
    GL_R3_G3_B2,
    GL_RGB4,
    GL_RGB8,
    GL_RGBA8,
    GL_RGBA2,
    GL_ALPHA8,
    GL_ALPHA4,
    GL_LUMINANCE8,
    GL_LUMINANCE4,
    GL_LUMINANCE8_ALPHA8,
    GL_LUMINANCE4_ALPHA4,
    GL_INTENSITY8,
    GL_INTENSITY4,
    GL_RGB10_A2,
    GL_RGBA16,
    GL_LUMINANCE16,
    GL_RGB12,
]
COLUMNS, CELL = 5, 32
WIDTH, HEIGHT = CELL * COLUMNS, CELL * len(FORMATS) // COLUMNS


def draw():
    begin_frame((0.2, 0.2, 0.2, 1), GL_MODULATE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(1, 0.9, 0.8, 1)
    image = gradient(16, 16)
    for k, internal in enumerate(FORMATS):
        set_image(image, (GL_NEAREST, GL_LINEAR), internal, GL_RGBA)
        cell_viewport(k, COLUMNS, CELL)
        textured_square()

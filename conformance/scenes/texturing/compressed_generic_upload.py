"""Images uploaded as GL_COMPRESSED_RGB, _RGBA, _LUMINANCE, _LUMINANCE_ALPHA: Mesa encodes them."""

from OpenGL.GL import *

from texture_images import begin_frame, gradient, random_image, textured_square

WIDTH, HEIGHT = 256, 128


def draw():
    begin_frame((0.3, 0.1, 0.1, 1), GL_MODULATE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    image = gradient(32, 32)
    image[8:24, 8:24] = random_image(16, 16, 4, seed=3)
    internals = (GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA, GL_COMPRESSED_LUMINANCE,
                 GL_COMPRESSED_LUMINANCE_ALPHA)  # fmt: skip
    for column, internal in enumerate(internals):
        glTexImage2D(GL_TEXTURE_2D, 0, internal, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
        for row, fil in enumerate((GL_NEAREST, GL_LINEAR)):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, fil)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, fil)
            glViewport(64 * column, 64 * row, 64, 64)
            textured_square()

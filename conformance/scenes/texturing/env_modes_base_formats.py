"""Each texture environment (columns) on each base format (rows), random texture, smooth colors."""

from OpenGL.GL import *

from texture_images import begin_frame, random_image, set_image, textured_square

MODES = [GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD]
# Each base format with the client format and channel count its image is given in.
FORMATS = [
    (GL_ALPHA, GL_ALPHA, 1),
    (GL_LUMINANCE, GL_LUMINANCE, 1),
    (GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 2),
    (GL_INTENSITY, GL_LUMINANCE, 1),
    (GL_RGB, GL_RGB, 3),
    (GL_RGBA, GL_RGBA, 4),
]
CORNERS = [  # the colors of the square's corners
    (1.0, 0.2, 0.1, 0.9),
    (0.1, 0.9, 0.3, 0.2),
    (0.2, 0.3, 1.0, 0.6),
    (0.9, 0.9, 0.8, 1.0),
]
CELL = 32
WIDTH, HEIGHT = CELL * len(MODES), CELL * len(FORMATS)


def draw():
    begin_frame((0.1, 0.1, 0.1, 1))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.6, 0.9, 0.4))
    for row, (internal, fmt, channels) in enumerate(FORMATS):
        image = random_image(4, 4, channels, seed=row)
        set_image(image, (GL_NEAREST, GL_NEAREST), internal, fmt)
        for column, mode in enumerate(MODES):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
            textured_square(colors=CORNERS)

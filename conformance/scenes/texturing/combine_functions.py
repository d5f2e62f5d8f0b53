"""GL_COMBINE: each RGB function (columns) by each alpha function (rows), on texture and colors."""

from OpenGL.GL import *

from texture_images import begin_frame, random_image, set_image, textured_square

RGB_FUNCTIONS = [
    GL_REPLACE,
    GL_MODULATE,
    GL_ADD,
    GL_ADD_SIGNED,
    GL_INTERPOLATE,
    GL_SUBTRACT,
    GL_DOT3_RGB,
    GL_DOT3_RGBA,
]
ALPHA_FUNCTIONS = [GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT]
CORNERS = [  # the colors of the square's corners
    (0.9, 0.1, 0.2, 0.1),
    (0.1, 0.8, 0.4, 0.5),
    (0.6, 0.5, 1.0, 0.9),
    (1.0, 1.0, 0.0, 0.7),
]
CELL = 24
WIDTH, HEIGHT = CELL * len(RGB_FUNCTIONS), CELL * len(ALPHA_FUNCTIONS)


def draw():
    begin_frame((0.3, 0.3, 0.3, 1), GL_COMBINE)
    set_image(random_image(4, 4, 4, 7))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.8, 0.5, 0.2, 0.35))
    for k, (rgb_source, alpha_source) in enumerate(
        [(GL_TEXTURE, GL_TEXTURE), (GL_PRIMARY_COLOR, GL_PRIMARY_COLOR), (GL_CONSTANT, GL_CONSTANT)]
    ):
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, rgb_source)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + k, alpha_source)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
    for row, alpha_function in enumerate(ALPHA_FUNCTIONS):
        for column, rgb_function in enumerate(RGB_FUNCTIONS):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, rgb_function)
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha_function)
            textured_square(colors=CORNERS)

"""GL_COMBINE sources (texture, constant, primary, previous), the four operands, the scales."""

from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, random_image, set_image, textured_square

# Each cell: the RGB function, its sources and operands (arg0, arg1), the scales.
CORNERS = [  # the colors of the square's corners
    (0.2, 0.1, 0.9, 0.3),
    (0.9, 0.6, 0.1, 0.9),
    (0.4, 1.0, 0.5, 0.6),
    (1.0, 0.2, 0.6, 0.1),
]
CELLS = [
    (GL_MODULATE, (GL_TEXTURE, GL_SRC_COLOR), (GL_PRIMARY_COLOR, GL_SRC_COLOR), 1.0, 1.0),
    (GL_MODULATE, (GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR), (GL_PRIMARY_COLOR, GL_SRC_COLOR), 2.0, 1.0),
    (GL_MODULATE, (GL_TEXTURE, GL_SRC_ALPHA), (GL_CONSTANT, GL_SRC_COLOR), 4.0, 2.0),
    (GL_MODULATE, (GL_TEXTURE, GL_ONE_MINUS_SRC_ALPHA), (GL_PREVIOUS, GL_SRC_COLOR), 1.0, 4.0),
    (GL_ADD, (GL_CONSTANT, GL_ONE_MINUS_SRC_COLOR), (GL_TEXTURE, GL_SRC_ALPHA), 1.0, 1.0),
    (GL_ADD, (GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_ALPHA), (GL_TEXTURE, GL_SRC_COLOR), 2.0, 2.0),
    (GL_ADD_SIGNED, (GL_TEXTURE, GL_SRC_COLOR), (GL_PREVIOUS, GL_ONE_MINUS_SRC_COLOR), 2.0, 1.0),
    (GL_ADD_SIGNED, (GL_CONSTANT, GL_SRC_ALPHA), (GL_TEXTURE, GL_SRC_COLOR), 4.0, 1.0),
    (GL_SUBTRACT, (GL_TEXTURE, GL_SRC_COLOR), (GL_CONSTANT, GL_SRC_COLOR), 4.0, 1.0),
    (GL_SUBTRACT, (GL_PRIMARY_COLOR, GL_SRC_COLOR), (GL_TEXTURE, GL_ONE_MINUS_SRC_ALPHA), 1.0, 2.0),
    (GL_DOT3_RGB, (GL_TEXTURE, GL_SRC_COLOR), (GL_PRIMARY_COLOR, GL_SRC_COLOR), 1.0, 1.0),
    (GL_DOT3_RGBA, (GL_TEXTURE, GL_SRC_COLOR), (GL_CONSTANT, GL_SRC_COLOR), 2.0, 1.0),
    (GL_REPLACE, (GL_TEXTURE, GL_SRC_ALPHA), (GL_TEXTURE, GL_SRC_COLOR), 2.0, 4.0),
    (GL_REPLACE, (GL_CONSTANT, GL_ONE_MINUS_SRC_ALPHA), (GL_TEXTURE, GL_SRC_COLOR), 1.0, 1.0),
    (GL_INTERPOLATE, (GL_TEXTURE, GL_SRC_COLOR), (GL_CONSTANT, GL_SRC_COLOR), 1.0, 1.0),
    (
        GL_INTERPOLATE,
        (GL_PRIMARY_COLOR, GL_SRC_COLOR),
        (GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR),
        2.0,
        2.0,
    ),
]
COLUMNS, CELL = 4, 32
WIDTH, HEIGHT = CELL * COLUMNS, CELL * len(CELLS) // COLUMNS


def draw():
    begin_frame((0.2, 0.2, 0.25, 1), GL_COMBINE)
    set_image(random_image(4, 4, 4, 11))
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.3, 0.7, 0.9, 0.6))
    # The alpha combiner: texture alpha times the primary alpha, its operand inverted.
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
    for k, (
        function,
        (source0, operand0),
        (source1, operand1),
        rgb_scale,
        alpha_scale,
    ) in enumerate(CELLS):
        cell_viewport(k, COLUMNS, CELL)
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, function)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, source0)
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, operand0)
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, source1)
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, operand1)
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, rgb_scale)
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, alpha_scale)
        textured_square(colors=CORNERS)

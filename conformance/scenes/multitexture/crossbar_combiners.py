"""GL_COMBINE across units (ARB_texture_env_crossbar): sources naming other units' texels."""

from OpenGL.GL import *

from texture_images import checkerboard, gradient, random_image, unit_texture

CELL = 40
# (unit 1's RGB function, its sources, its operands; unit 0 modulates as usual)
COMBINERS = [
    (
        GL_INTERPOLATE,
        (GL_TEXTURE0, GL_TEXTURE2, GL_TEXTURE1),
        (GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA),
    ),
    (
        GL_MODULATE,
        (GL_TEXTURE2, GL_PRIMARY_COLOR, GL_CONSTANT),
        (GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR),
    ),
    (
        GL_ADD_SIGNED,
        (GL_PREVIOUS, GL_TEXTURE2, GL_CONSTANT),
        (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR),
    ),
    (
        GL_SUBTRACT,
        (GL_TEXTURE0, GL_TEXTURE3, GL_CONSTANT),
        (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_COLOR),
    ),
    (
        GL_ADD,
        (GL_TEXTURE3, GL_TEXTURE1, GL_CONSTANT),
        (GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_COLOR),
    ),
    (
        GL_DOT3_RGBA,
        (GL_TEXTURE2, GL_PREVIOUS, GL_CONSTANT),
        (GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_COLOR),
    ),
]
WIDTH, HEIGHT = CELL * len(COMBINERS), CELL * 2


def draw():
    glClearColor(0.2, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    unit_texture(0, gradient(8, 8), (GL_LINEAR, GL_LINEAR))
    unit_texture(
        1, checkerboard(8, 8, 2, (250, 250, 250, 220), (20, 60, 120, 60)), (GL_LINEAR, GL_LINEAR)
    )
    unit_texture(2, random_image(4, 4, 4, 3), (GL_LINEAR, GL_LINEAR))
    unit_texture(3, random_image(4, 4, 3, 5), (GL_LINEAR, GL_LINEAR))
    glActiveTexture(GL_TEXTURE1)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 0.5))
    for row in range(2):  # unit 0 (unit 1's GL_PREVIOUS) modulates, then adds
        glActiveTexture(GL_TEXTURE0)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GL_MODULATE, GL_ADD)[row])
        for column, (function, sources, operands) in enumerate(COMBINERS):
            glViewport(column * CELL, row * CELL, CELL, CELL)
            glActiveTexture(GL_TEXTURE1)
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, function)
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE)
            for k, (source, operand) in enumerate(zip(sources, operands, strict=True)):
                glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, source)
                glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + k, operand)
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, sources[0])
            glBegin(GL_QUADS)
            for s, t, color in [
                (0, 0, (1, 0.3, 0.3, 1)),
                (1, 0, (0.3, 1, 0.3, 0.8)),
                (1, 1, (0.3, 0.3, 1, 0.6)),
                (0, 1, (1, 1, 1, 0.4)),
            ]:
                glColor4f(*color)
                for unit in range(4):
                    glMultiTexCoord2f(GL_TEXTURE0 + unit, s * (1 + unit * 0.5), t)
                glVertex2f(2 * s - 1, 2 * t - 1)
            glEnd()

"""Four texture units each with its own environment mode, chained on unit 0's result."""

from OpenGL.GL import *

from texture_images import checkerboard, gradient, random_image, unit_texture

CELL = 48
MODES = [GL_MODULATE, GL_ADD, GL_DECAL, GL_BLEND, GL_REPLACE]
WIDTH, HEIGHT = CELL * len(MODES), CELL * 3


def _unit(unit, image, internal):
    """Filtered linearly, magnified by the nearest on odd units, an environment color each."""
    filters = (GL_LINEAR, GL_NEAREST if unit % 2 else GL_LINEAR)
    unit_texture(unit, image, filters, internal=internal)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2 * unit, 0.8, 0.5, 0.6))


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    _unit(0, gradient(16, 16), GL_RGBA)
    _unit(1, checkerboard(8, 8, 4, (255, 255, 255, 200), (30, 90, 200, 90)), GL_RGBA)
    _unit(2, random_image(4, 4, 3, 7), GL_RGB)
    _unit(3, random_image(8, 8, 1, 9), GL_INTENSITY)
    for row in range(3):  # the row's unit (1, 2, 3) takes the column's mode
        for column, mode in enumerate(MODES):
            glViewport(column * CELL, row * CELL, CELL, CELL)
            for unit in (1, 2, 3):
                glActiveTexture(GL_TEXTURE0 + unit)
                glTexEnvi(
                    GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode if unit == row + 1 else GL_MODULATE
                )
            glBegin(GL_TRIANGLES)
            for (x, y), color in zip(
                [(-0.9, -0.9), (0.9, -0.8), (0.0, 0.95)],
                [(1, 0.5, 0.5, 1), (0.5, 1, 0.5, 0.7), (0.6, 0.6, 1, 0.4)],
                strict=True,
            ):
                glColor4f(*color)
                for unit in range(4):
                    glMultiTexCoord2f(GL_TEXTURE0 + unit, (x + 1) * (unit + 1) / 2, (y + 1) / 2)
                glVertex2f(x, y)
            glEnd()

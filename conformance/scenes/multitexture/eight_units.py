"""All eight texture units at once, each a small texture added or modulated in turn."""

import numpy as np
from OpenGL.GL import *

from texture_images import unit_texture

WIDTH, HEIGHT = 96, 96


def _stripes(unit):
    """A 4 x 4 RGBA texture of stripes in a color of the unit's own."""
    image = np.zeros((4, 4, 4), np.uint8)
    color = np.array([(unit * 37) % 256, (unit * 91 + 40) % 256, (255 - unit * 29) % 256, 255])
    image[:, ::2] = color // (2 + unit % 3)
    image[1::2, :, 3] = 160
    return image


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for unit in range(8):
        filters = (GL_NEAREST, GL_LINEAR if unit % 2 else GL_NEAREST)
        unit_texture(unit, _stripes(unit), filters, GL_ADD if unit % 3 == 1 else GL_MODULATE)
    glActiveTexture(GL_TEXTURE6)
    glDisable(GL_TEXTURE_2D)  # a gap among the units
    glBegin(GL_TRIANGLE_FAN)
    for k, (x, y) in enumerate([(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        glColor4f(0.9, 0.8 - 0.1 * k, 0.7 + 0.1 * k, 1)
        for unit in range(8):
            angle = unit * 0.4
            s, t = (x + 1) / 2, (y + 1) / 2
            glMultiTexCoord2f(
                GL_TEXTURE0 + unit,
                (s * np.cos(angle) - t * np.sin(angle)) * (1 + unit % 4),
                (s * np.sin(angle) + t * np.cos(angle)) * (1 + unit // 4),
            )
        glVertex2f(x * 0.9, y * 0.9)
    glEnd()

"""DOT3 bump mapping: a normal map dotted with the light vector, then modulating a base map."""

import numpy as np
from OpenGL.GL import *

from texture_images import checkerboard, unit_texture

WIDTH, HEIGHT = 96, 96


def _normal_map(size):
    """Bumps: the normals of a height field, packed as RGB = (n + 1) / 2."""
    y, x = np.mgrid[0:size, 0:size] * (2 * np.pi / size)
    dx, dy = np.cos(x * 2) * 0.6, np.cos(y * 3) * 0.5
    normals = np.stack([-dx, -dy, np.ones_like(dx)], axis=-1)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    return ((normals + 1) * 127.5).round().astype(np.uint8)


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    unit_texture(0, _normal_map(32), (GL_LINEAR, GL_LINEAR), GL_COMBINE, GL_RGB)
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR)
    unit_texture(1, checkerboard(16, 16, 4, (250, 200, 150, 255), (150, 200, 250, 255)))
    # The light vector per vertex, packed into the primary color as (l + 1) / 2.
    glBegin(GL_QUADS)
    for (x, y), light in zip(
        [(-1, -1), (1, -1), (1, 1), (-1, 1)],
        [(-0.5, -0.5, 0.7), (0.6, -0.4, 0.69), (0.3, 0.5, 0.81), (-0.6, 0.5, 0.62)],
        strict=True,
    ):
        glColor3f(*((np.array(light) + 1) / 2))
        glMultiTexCoord2f(GL_TEXTURE0, (x + 1) / 2, (y + 1) / 2)
        glMultiTexCoord2f(GL_TEXTURE1, x + 1, y + 1)
        glVertex2f(x, y)
    glEnd()

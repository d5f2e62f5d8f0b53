"""A light-mapped room: a checkered base texture modulated by a luminance light map on unit 1."""

import numpy as np
from OpenGL.GL import *

from texture_images import checkerboard, unit_texture

WIDTH, HEIGHT = 160, 120


def _light_map(size):
    """A soft spot of light, brightest off center (luminance bytes)."""
    y, x = np.mgrid[0:size, 0:size] / (size - 1)
    glow = np.exp(-((x - 0.35) ** 2 + (y - 0.6) ** 2) * 6.0)
    return (40 + 215 * glow).round().astype(np.uint8)


def _wall(corners, repeats):
    """A quad: the base texture repeated ``repeats`` times, the light map once across it."""
    glBegin(GL_QUADS)
    for (x, y, z), (s, t) in zip(corners, [(0, 0), (1, 0), (1, 1), (0, 1)], strict=True):
        glMultiTexCoord2f(GL_TEXTURE0, s * repeats, t * repeats)
        glMultiTexCoord2f(GL_TEXTURE1, s, t)
        glVertex3f(x, y, z)
    glEnd()


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.45, 0.45, 0.5, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(20, 0, 1, 0)
    base = checkerboard(32, 32, 8, (230, 210, 170, 255), (120, 80, 60, 255))
    unit_texture(0, base, (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR), internal=GL_RGB, mipmaps=True)
    unit_texture(1, _light_map(16), (GL_LINEAR, GL_LINEAR), internal=GL_LUMINANCE)
    glColor3f(1, 1, 1)
    _wall([(-1, -1, -4), (1, -1, -4), (1, 1, -4), (-1, 1, -4)], 4)  # back
    _wall([(-1, -1, -1), (-1, -1, -4), (-1, 1, -4), (-1, 1, -1)], 3)  # left
    _wall([(1, -1, -4), (1, -1, -1), (1, 1, -1), (1, 1, -4)], 3)  # right
    _wall([(-1, -1, -1), (1, -1, -1), (1, -1, -4), (-1, -1, -4)], 6)  # floor
    glColor3f(0.9, 0.95, 1)
    _wall([(-1, 1, -4), (1, 1, -4), (1, 1, -1), (-1, 1, -1)], 2)  # ceiling

"""3D mipmaps on receding planes: generated levels, texgen r, a turned texture matrix."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame

WIDTH, HEIGHT = 128, 96


def _volume(size, seed):
    """A size^3 RGBA volume of random 2x2x2 blocks."""
    rng = np.random.default_rng(seed)
    blocks = rng.integers(40, 256, (size // 2, size // 2, size // 2, 4), np.uint8)
    return np.ascontiguousarray(blocks.repeat(2, 0).repeat(2, 1).repeat(2, 2))


def _plane(x0, x1):
    """A floor from x0 to x1 (eye space), receding from z = -1 to z = -12."""
    glBegin(GL_QUADS)
    for x, z in ((x0, -1.0), (x1, -1.0), (x1, -12.0), (x0, -12.0)):
        glVertex3f(x, -1.0, z)
    glEnd()


def draw():
    begin_frame((0, 0, 0.2, 1), GL_MODULATE, texture=GL_TEXTURE_3D)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -0.75, 0.75, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glColor3f(1, 1, 1)
    # object-linear s, t, r: the floor's x, z and a slant mixing x and z
    for coord, plane in ((GL_S, (0.25, 0, 0, 0.5)), (GL_T, (0, 0, 0.2, 0)),
                         (GL_R, (0.1, 0.3, 0.15, 0.25))):  # fmt: skip
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glEnable(cap)
    glBindTexture(GL_TEXTURE_3D, 1)
    glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 _volume(16, 1))  # fmt: skip
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT)
    _plane(-6.0, -0.1)
    # a second volume with explicit levels of its own color each, NEAREST between them,
    # r clamped to its edge; the texture matrix turns the coordinates about the r axis
    glBindTexture(GL_TEXTURE_3D, 2)
    size, level = 16, 0
    while size:
        value = (255 - 50 * level, 60 * level % 256, 120, 255)
        glTexImage3D(GL_TEXTURE_3D, level, GL_RGB, size, size, size, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, np.full((size, size, size, 4), value, np.uint8))  # fmt: skip
        size, level = size // 2, level + 1
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE,
                    _volume(8, 2))  # fmt: skip
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)
    glMatrixMode(GL_TEXTURE)
    glRotatef(30, 0, 0, 1)
    glScalef(1.5, 1.5, 2.0)
    glMatrixMode(GL_MODELVIEW)
    _plane(0.1, 6.0)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_3D):
        glDisable(cap)

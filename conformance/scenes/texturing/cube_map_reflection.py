"""A lit sphere and torus-like ring reflecting a cube map through REFLECTION_MAP texgen."""

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import gluNewQuadric, gluPerspective, gluSphere

from texture_images import begin_frame

WIDTH, HEIGHT = 128, 96


def _face(k, size):
    """Face k: a checker of its own two colors with a bright border."""
    colors = [
        (220, 60, 50),
        (60, 200, 80),
        (70, 90, 230),
        (230, 210, 60),
        (200, 80, 210),
        (60, 210, 220),
    ]
    y, x = np.mgrid[:size, :size]
    checker = ((x // 4 + y // 4) % 2)[..., None]
    base = np.array(colors[k], np.float64)
    image = np.where(checker, base, base * 0.4)
    image[(x == 0) | (y == 0) | (x == size - 1) | (y == size - 1)] = 255
    return np.ascontiguousarray(image.astype(np.uint8))


def draw():
    begin_frame((0.05, 0.05, 0.1, 1), GL_MODULATE, depth=True, texture=GL_TEXTURE_CUBE_MAP)
    glBindTexture(GL_TEXTURE_CUBE_MAP, 1)
    for k in range(6):
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL_RGB, 32, 32, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, _face(k, 32))  # fmt: skip
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE)
    for k in range(6):  # the levels made from each face's base level (given again)
        glTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, 0, 0, 32, 32, GL_RGB,
                        GL_UNSIGNED_BYTE, _face(k, 32))  # fmt: skip
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glEnable(cap)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    quadric = gluNewQuadric()
    glPushMatrix()
    glTranslatef(-0.9, 0, 0)
    gluSphere(quadric, 1.1, 32, 24)
    glPopMatrix()
    # the texture matrix turns the reflected directions: the environment turns about y
    glMatrixMode(GL_TEXTURE)
    glRotatef(60, 0, 1, 0)
    glMatrixMode(GL_MODELVIEW)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glPushMatrix()
    glTranslatef(1.3, 0.2, 0)
    glRotatef(35, 1, 0, 0)
    gluSphere(quadric, 0.7, 20, 14)
    glPopMatrix()
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_LIGHTING):
        glDisable(cap)
    glDisable(GL_TEXTURE_CUBE_MAP)

"""A cut-out alpha texture: glAlphaFunc discards, then translucent leaves blended."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, set_image, textured_square

WIDTH, HEIGHT = 160, 80


def leaf(size):
    """RGBA: a green disc with a darker vein, alpha 255 inside, falling to 0 past its rim."""
    y, x = (np.mgrid[0:size, 0:size] + 0.5) / size * 2 - 1
    alpha = np.clip((1 - np.hypot(x * 1.4, y)) * 4, 0, 1) * 255
    image = np.zeros((size, size, 4), np.uint8)
    image[..., 0] = 60 + 80 * (x > 0)
    image[..., 1] = np.where(np.abs(x) < 0.08, 90, 200)
    image[..., 3] = alpha.round()
    return image


def draw():
    begin_frame((0.3, 0.2, 0.1, 1), GL_MODULATE, depth=True)
    set_image(leaf(32), (GL_LINEAR, GL_LINEAR))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    rng = np.random.default_rng(12)
    placements = rng.uniform(-0.6, 0.6, (6, 3))
    placements[:, 2].sort()  # near to far: where the test discards, those behind show
    for column, blended in enumerate([False, True]):
        glViewport(80 * column, 0, 80, 80)
        if blended:
            glEnable(GL_BLEND)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
            glAlphaFunc(GL_GREATER, 0.05)
        else:
            glAlphaFunc(GL_GEQUAL, 0.5)
        glEnable(GL_ALPHA_TEST)
        for k, (x, y, z) in enumerate(placements):
            glPushMatrix()
            glTranslatef(x, y, z)
            glRotatef(40 * k, 0, 0, 1)
            glScalef(0.45, 0.45, 1)
            glColor4f(1, 0.8 + 0.04 * k, 1, 0.9)
            textured_square()
            glPopMatrix()
        glDisable(GL_ALPHA_TEST)
        glDisable(GL_BLEND)

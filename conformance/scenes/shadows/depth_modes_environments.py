"""Depth textures read as GL_LUMINANCE, GL_INTENSITY and GL_ALPHA in six environments."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96

MODES = (GL_LUMINANCE, GL_INTENSITY, GL_ALPHA)
ENVIRONMENTS = (GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE)


def draw():
    glClearColor(0.3, 0.2, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    y, x = np.mgrid[0:16, 0:16] / 15.0
    depths = (0.5 + 0.45 * np.sin(x * 5) * np.cos(y * 4)).astype(np.float32)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.4, 0.7))
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE)
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)  # (the alpha made visible over the clear color)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    size = 2.0 / 6
    for column, env in enumerate(ENVIRONMENTS):
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
        for row in range(6):
            mode, compare = MODES[row % 3], row >= 3
            glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, mode)
            glTexParameteri(
                GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE,
                GL_COMPARE_R_TO_TEXTURE if compare else GL_NONE,
            )  # fmt: skip
            x0, y0 = -1 + column * size, -1 + row * size
            glBegin(GL_QUADS)
            for x, y, color in (
                (0, 0, (0.9, 0.3, 0.2, 0.9)), (1, 0, (0.2, 0.8, 0.9, 0.6)),
                (1, 1, (0.9, 0.9, 0.3, 1.0)), (0, 1, (0.6, 0.2, 0.9, 0.4)),
            ):  # fmt: skip
                glColor4f(*color)
                glTexCoord3f(x, y, 0.5 * (x + y))
                glVertex2f(x0 + x * size, y0 + y * size)
            glEnd()

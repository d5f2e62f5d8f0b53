"""Shadow comparison with borders, GL_CLAMP, mipmapped depth levels, a 1D depth texture and q."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def _quad(x0, y0, size, corners):
    glBegin(GL_QUADS)
    for (x, y), coords in zip(((0, 0), (1, 0), (1, 1), (0, 1)), corners, strict=True):
        glTexCoord4f(*coords)
        glVertex2f(x0 + x * size, y0 + y * size)
    glEnd()


def _compared(target, flt=GL_LINEAR):
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, flt)
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
    glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL)


def draw():
    glClearColor(0.1, 0.2, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor3f(0.9, 1.0, 0.7)
    y, x = np.mgrid[0:8, 0:8] / 7.0
    ramp = (0.2 + 0.6 * x * y).astype(np.float32)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, ramp
    )
    _compared(GL_TEXTURE_2D)
    glEnable(GL_TEXTURE_2D)
    # The border's depth (its red) beside the image, then GL_CLAMP's blend of edge and border.
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0.45, 1.0, 0.0, 1.0))
    size = 2.0 / 3
    for column, wrap in enumerate((GL_CLAMP_TO_BORDER, GL_CLAMP, GL_REPEAT)):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
        _quad(
            -1 + column * size, 1 - size, size,
            [(-0.5, -0.5, 0.4, 1), (1.5, -0.5, 0.4, 1), (1.5, 1.5, 0.5, 1), (-0.5, 1.5, 0.5, 1)],
        )  # fmt: skip
    # Projected: s, t and the reference r all divided by q.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    _quad(-1, -1 / 3, size, [(0, 0, 0, 1), (2, 0, 1.2, 2), (3, 3, 1.5, 3), (0, 1.5, 0.5, 1.5)])
    # Levels of their own (each a constant depth), minified linearly between them.
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    for level in range(6):
        side = 32 >> level
        depths = np.full((side, side), 0.15 * level + 0.1, np.float32)
        depths[::2, ::2] += 0.05
        glTexImage2D(
            GL_TEXTURE_2D, level, GL_DEPTH_COMPONENT24, side, side, 0, GL_DEPTH_COMPONENT,
            GL_FLOAT, depths,
        )  # fmt: skip
    _compared(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR)
    _quad(-1 / 3, -1 / 3, size, [(0, 0, 0.3, 1), (9, 0, 0.5, 1), (9, 9, 0.9, 1), (0, 9, 0.6, 1)])
    # A 1D depth texture: Mesa's fixed-function shader compares t / q, not r / q.
    glDisable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_1D, glGenTextures(1))
    line = np.linspace(0.1, 0.9, 16, dtype=np.float32)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, line)
    _compared(GL_TEXTURE_1D)
    glEnable(GL_TEXTURE_1D)
    _quad(1 / 3, -1 / 3, size, [(0, 0, 1, 1), (1, 0, 0, 1), (1, 1, 0, 1), (0, 1, 1, 1)])
    # Without comparison a 1D depth texture reads its depths.
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_COMPARE_MODE, GL_NONE)
    _quad(-1, -1, size, [(0, 0, 0, 1), (1, 0, 0, 1), (1, 1, 0, 1), (0, 1, 0, 1)])

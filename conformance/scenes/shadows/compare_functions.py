"""Shadow comparison: each GL_TEXTURE_COMPARE_FUNC against a depth texture, nearest and linear."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 128, 64

FUNCS = (GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS)


def _depth_texture():
    """8 x 8 depths: a ramp with some texels exactly 0.5 (what GL_EQUAL can meet)."""
    rng = np.random.default_rng(7)
    depths = np.linspace(0, 1, 64, dtype=np.float32).reshape(8, 8)
    depths[rng.random((8, 8)) < 0.3] = 0.5
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)


def draw():
    glClearColor(0.1, 0.1, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    _depth_texture()
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor3f(1.0, 0.85, 0.5)
    for row, flt in enumerate((GL_NEAREST, GL_LINEAR)):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, flt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, flt)
        for column, func in enumerate(FUNCS):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, func)
            x0, y0 = -1 + column * 0.25, -1 + row
            glBegin(GL_QUADS)
            # r from 0 to 1 across each cell (0.5 along its middle), past 1 at a corner
            for x, y, r in ((0, 0, 0.0), (1, 0, 0.5), (1, 1, 1.2), (0, 1, 0.5)):
                glTexCoord3f(x, y, r)
                glVertex2f(x0 + x * 0.25, y0 + y)
            glEnd()

"""A depth cube map read and compared, its reference q / q as Mesa's fixed-function shader has."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64


def _faces():
    """Each face a ramp of its own, a corner texel at 1.0 (what the reference meets)."""
    glBindTexture(GL_TEXTURE_CUBE_MAP, glGenTextures(1))
    y, x = np.mgrid[0:8, 0:8] / 7.0
    for face in range(6):
        depths = (0.1 * face + 0.4 * x * y).astype(np.float32)
        depths[::3, ::3] = 1.0
        glTexImage2D(
            GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_DEPTH_COMPONENT24, 8, 8, 0,
            GL_DEPTH_COMPONENT, GL_FLOAT, depths,
        )  # fmt: skip


def draw():
    glClearColor(0.2, 0.1, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    _faces()
    glEnable(GL_TEXTURE_CUBE_MAP)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor3f(1.0, 0.8, 0.6)
    cells = ((GL_NEAREST, GL_NONE), (GL_LINEAR, GL_NONE), (GL_NEAREST, GL_COMPARE_R_TO_TEXTURE))
    cells += ((GL_LINEAR, GL_COMPARE_R_TO_TEXTURE),) * 3
    for k, (flt, compare) in enumerate(cells):
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, flt)
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, flt)
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_MODE, compare)
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_COMPARE_FUNC, (GL_LEQUAL, GL_GEQUAL)[k % 2])
        mode = (GL_LUMINANCE, GL_INTENSITY)[k // 3]
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, mode)
        x0, y0 = -1 + (k % 3) * (2 / 3), -1 + (k // 3)
        glBegin(GL_QUADS)
        for x, y, q in ((0, 0, 1.0), (1, 0, 3.0), (1, 1, 0.7), (0, 1, 1.3)):
            # directions sweeping across three faces, each scaled by its q
            glTexCoord4f((x * 2 - 1) * q, (y * 2 - 1) * q, (0.6 - x) * q, q)
            glVertex2f(x0 + x * (2 / 3), y0 + y)
        glEnd()

"""A mipmapped DXT5 texture, each level of its own blocks, minified with each mipmap filter."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame

WIDTH, HEIGHT = 256, 64


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    size, level = 32, 0
    while size >= 1:
        blocks = max(size // 4, 1) ** 2
        data = np.random.default_rng(level).integers(0, 256, blocks * 16, np.uint8)
        glCompressedTexImage2D(GL_TEXTURE_2D, level, 0x83F3, size, size, 0, data)
        size, level = size // 2, level + 1
    filters = (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
               GL_LINEAR_MIPMAP_LINEAR)  # fmt: skip
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    for column, fil in enumerate(filters):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, fil)
        glViewport(64 * column, 0, 64, 64)
        glBegin(GL_QUADS)
        for s, t, x, z in ((0, 0, -1, -1), (8, 0, 1, -1), (8, 8, 1, -19), (0, 8, -1, -19)):
            glTexCoord2f(s, t)
            glVertex3f(x * 3, -1, z)
        glEnd()

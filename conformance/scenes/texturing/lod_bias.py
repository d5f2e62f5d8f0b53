"""LOD bias of the texture (GL_TEXTURE_LOD_BIAS) and of the environment (TEXTURE_FILTER_CONTROL)."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, colored_mipmaps, floor

# Each column: the texture's bias, the environment's.
BIASES = [(0.0, 0.0), (-1.5, 0.0), (0.7, 0.0), (2.0, 0.0), (0.0, -0.5), (0.0, 1.25), (1.0, -2.6)]
FILTERS = [GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR]
CELL = 48
WIDTH, HEIGHT = CELL * len(BIASES), CELL * len(FILTERS)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    colored_mipmaps(32)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(70, 1, 0.2, 80)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 0.3, 1, 0, -1, -6, 0, 1, 0)
    for row, mode in enumerate(FILTERS):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
        for column, (texture_bias, env_bias) in enumerate(BIASES):
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, texture_bias)
            glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, env_bias)
            glViewport(CELL * column, CELL * row, CELL, CELL)
            floor(4, far=-60, half_width=6)

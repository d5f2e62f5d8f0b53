"""TEXTURE_MIN_LOD, MAX_LOD, BASE_LEVEL, MAX_LEVEL on a floor with colored levels, two filters."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, colored_mipmaps, floor

# Each column's texture parameters, set on a new texture object.
PARAMETERS = [
    [(GL_TEXTURE_MIN_LOD, 1.5)],
    [(GL_TEXTURE_MAX_LOD, 2.25)],
    [(GL_TEXTURE_MIN_LOD, 2.0), (GL_TEXTURE_MAX_LOD, 2.0)],
    [(GL_TEXTURE_MIN_LOD, -3.0), (GL_TEXTURE_MAX_LOD, 0.5)],
    [(GL_TEXTURE_BASE_LEVEL, 2)],
    [(GL_TEXTURE_MAX_LEVEL, 2)],
    [(GL_TEXTURE_BASE_LEVEL, 1), (GL_TEXTURE_MAX_LEVEL, 3), (GL_TEXTURE_MIN_LOD, 0.5)],
]
FILTERS = [GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR]
CELL = 48
WIDTH, HEIGHT = CELL * len(PARAMETERS), CELL * len(FILTERS)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(70, 1, 0.2, 80)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 0.3, 1, 0, -1, -6, 0, 1, 0)
    for row, mode in enumerate(FILTERS):
        for column, parameters in enumerate(PARAMETERS):
            glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
            colored_mipmaps(32, checks=False)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
            for pname, value in parameters:
                glTexParameterf(GL_TEXTURE_2D, pname, value)
            glViewport(CELL * column, CELL * row, CELL, CELL)
            floor(4, far=-60, half_width=6)

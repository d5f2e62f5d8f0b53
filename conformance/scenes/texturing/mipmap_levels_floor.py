"""A perspective floor whose mipmap levels, set by hand, have distinct colors: LOD selection."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, colored_mipmaps, floor

FILTERS = [GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR]
WIDTH, HEIGHT = 128 * len(FILTERS), 128


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE)
    colored_mipmaps(64, checks=False)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(70, 1, 0.2, 80)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 0.2, 1, 0.5, -1, -6, 0, 1, 0)
    glColor3f(1, 1, 1)
    for column, mode in enumerate(FILTERS):
        glViewport(128 * column, 0, 128, 128)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
        floor(4, far=-60, half_width=6)

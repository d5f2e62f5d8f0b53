"""Mipmapped floors under GL_CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT (llvmpipe's float path)."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, colored_mipmaps, floor

WRAPS = [GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_REPEAT]
FILTERS = [GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST]
CELL = 48
WIDTH, HEIGHT = CELL * len(WRAPS), CELL * len(FILTERS)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    colored_mipmaps(32)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (0.9, 0.9, 0.2, 1))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(70, 1, 0.2, 80)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 0.4, 1, 0, -1, -6, 0, 1, 0)
    glMatrixMode(GL_TEXTURE)  # the texture once across the middle of the floor, and beyond
    glTranslatef(0.5, 0, 0)
    glScalef(0.5, 0.25, 1)
    glTranslatef(-0.5, 0, 0)
    glMatrixMode(GL_MODELVIEW)
    for row, mode in enumerate(FILTERS):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
        for column, wrap in enumerate(WRAPS):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap)
            glViewport(CELL * column, CELL * row, CELL, CELL)
            floor(4, far=-60, half_width=6)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)

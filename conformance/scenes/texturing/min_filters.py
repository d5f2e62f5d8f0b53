"""The six minification filters on a perspective checkerboard floor with a box-filtered mipmap."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, box_filtered_mipmaps, cell_viewport, checkerboard, floor

FILTERS = [
    GL_NEAREST,
    GL_LINEAR,
    GL_NEAREST_MIPMAP_NEAREST,
    GL_LINEAR_MIPMAP_NEAREST,
    GL_NEAREST_MIPMAP_LINEAR,
    GL_LINEAR_MIPMAP_LINEAR,
]
COLUMNS, CELL = 3, 64
WIDTH, HEIGHT = CELL * COLUMNS, CELL * 2


def draw():
    begin_frame((0.4, 0.6, 0.9, 1), GL_REPLACE)
    box_filtered_mipmaps(checkerboard(32, 32, 8, (255, 255, 255, 255), (200, 30, 30, 255)))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(60, 1, 0.5, 60)
    glMatrixMode(GL_MODELVIEW)
    glRotatef(8, 0, 0, 1)
    for k, mode in enumerate(FILTERS):
        cell_viewport(k, COLUMNS, CELL)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
        floor(6)

"""glCopyTexImage2D of a gradient into packed storages (3-3-2, 5-5-5-1, 4-4-4-4, 10-10-10-2)."""

from OpenGL.GL import *

from shapes import colored_square
from texture_images import begin_frame, cell_viewport, textured_square

INTERNALS = [GL_R3_G3_B2, GL_RGB5, GL_RGB5_A1, GL_RGBA4, GL_RGB10_A2, GL_RGBA2]
COLUMNS, CELL = 3, 42
WIDTH, HEIGHT = CELL * COLUMNS, CELL * (1 + len(INTERNALS) // COLUMNS)


def draw():
    begin_frame((0.1, 0.1, 0.3, 1), GL_REPLACE, texture=None)
    # The gradient to copy, in the top row's first cell.
    cell_viewport(len(INTERNALS), COLUMNS, CELL)
    colored_square([(1, 0, 0.2, 1), (0, 1, 0.4, 0.6), (0.1, 0.3, 1, 1), (1, 1, 1, 0.2)])
    glEnable(GL_TEXTURE_2D)
    for k, internal in enumerate(INTERNALS):
        glBindTexture(GL_TEXTURE_2D, k + 1)
        glCopyTexImage2D(GL_TEXTURE_2D, 0, internal, 0, CELL * 2, 32, 32, 0)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        cell_viewport(k, COLUMNS, CELL)
        textured_square()

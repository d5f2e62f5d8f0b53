"""The glyph tables of conformance/scenes/glut_fonts: every glyph of a GLUT bitmap font."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def draw_glyph_table(font, cell_w: int, cell_h: int, baseline: int) -> None:
    """Characters 1-255 of ``font``, 16 to a row from the top, by glutBitmapCharacter at
    integer raster positions, the color changing row by row; then A to P again by
    glutBitmapString at a fractional raster position in the bottom row."""
    width, height = 16 * cell_w, 17 * cell_h
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, width, 0, height, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    for c in range(1, 256):
        row, column = divmod(c, 16)
        glColor3f(1.0 - row / 20, 0.5 + row / 40, 0.3 + (row % 4) / 5)
        glRasterPos2i(column * cell_w + 1, height - (row + 1) * cell_h + baseline)
        glutBitmapCharacter(font, c)
    glColor3f(1, 1, 0.6)
    glRasterPos2f(1.4, baseline + 0.6)
    glutBitmapString(font, bytes(range(65, 81)))

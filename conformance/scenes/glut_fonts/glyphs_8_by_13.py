"""Every glyph of GLUT_BITMAP_8_BY_13, and a string of it at a fractional raster position."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from glyph_tables import draw_glyph_table

WIDTH, HEIGHT = 16 * 9, 17 * 14


def draw():
    draw_glyph_table(GLUT_BITMAP_8_BY_13, 9, 14, 3)

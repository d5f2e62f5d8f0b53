"""Every glyph of GLUT_BITMAP_TIMES_ROMAN_10, and a string of it at a fractional raster position."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from glyph_tables import draw_glyph_table

WIDTH, HEIGHT = 16 * 11, 17 * 14


def draw():
    draw_glyph_table(GLUT_BITMAP_TIMES_ROMAN_10, 11, 14, 4)

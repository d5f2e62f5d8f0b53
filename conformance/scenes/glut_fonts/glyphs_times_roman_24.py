"""Every glyph of GLUT_BITMAP_TIMES_ROMAN_24, and a string of it at a fractional raster position."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from glyph_tables import draw_glyph_table

WIDTH, HEIGHT = 16 * 25, 17 * 28


def draw():
    draw_glyph_table(GLUT_BITMAP_TIMES_ROMAN_24, 25, 28, 7)

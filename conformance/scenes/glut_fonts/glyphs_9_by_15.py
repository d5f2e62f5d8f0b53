"""Every glyph of GLUT_BITMAP_9_BY_15, and a string of it at a fractional raster position."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from glyph_tables import draw_glyph_table

WIDTH, HEIGHT = 16 * 10, 17 * 16


def draw():
    draw_glyph_table(GLUT_BITMAP_9_BY_15, 10, 16, 4)

"""Every glyph of GLUT_BITMAP_HELVETICA_18, and a string of it at a fractional raster position."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from glyph_tables import draw_glyph_table

WIDTH, HEIGHT = 16 * 20, 17 * 23


def draw():
    draw_glyph_table(GLUT_BITMAP_HELVETICA_18, 20, 23, 5)

"""GLUT_BITMAP_8_BY_13 and 9_BY_15 text over a lit scene at integer and fractional positions."""

# GLUT's fixed-width bitmap fonts, GLUT_BITMAP_8_BY_13 and GLUT_BITMAP_9_BY_15, over a lit
# sphere and floor: glutBitmapString at integer raster positions and at x.25, x.5, x.75 and
# fractional y (Mesa places a bitmap at floor(x + 1e-4 - xorig), so x 4.9999 draws as 5), one
# color a line, and a glutBitmapCharacter chain (each glyph's move carries to the next).

from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop

WIDTH, HEIGHT = 192, 96

LINES = [
    (GLUT_BITMAP_8_BY_13, (4, 82), (1, 1, 1), b"8x13 at (4, 82)"),
    (GLUT_BITMAP_8_BY_13, (4.5, 69.25), (1, 0.9, 0.2), b"x 4.5 y 69.25 #@%&"),
    (GLUT_BITMAP_8_BY_13, (3.75, 56.75), (0.3, 0.9, 1), b"x 3.75 y 56.75 {}"),
    (GLUT_BITMAP_9_BY_15, (4, 40), (1, 0.5, 0.8), b"9x15 [fixed]"),
    (GLUT_BITMAP_9_BY_15, (4.9999, 24.5), (0.6, 1, 0.4), b"x 4.9999 gjpqy"),
    (GLUT_BITMAP_9_BY_15, (6.25, 8.0001), (1, 1, 1), b"MWmw 0O1lI|"),
]


def draw():
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16))
    for font, (x, y), color, text in LINES:
        glColor3f(*color)
        glRasterPos2f(x, y)
        glutBitmapString(font, text)
    glColor3f(1, 0.6, 0.2)
    glRasterPos2f(140.5, 84.5)
    for c in b"chain":
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, c)
    glColor3f(0.5, 0.7, 1)
    glRasterPos2f(150, 40.25)
    for c in b"9x15":
        glutBitmapCharacter(GLUT_BITMAP_9_BY_15, c)

"""GLUT's Times Roman and Helvetica bitmap fonts over a lit scene, one color a glyph."""

# GLUT's proportional bitmap fonts over a lit sphere and floor: GLUT_BITMAP_TIMES_ROMAN_24,
# HELVETICA_18, HELVETICA_12, HELVETICA_10 and TIMES_ROMAN_10, with glutBitmapString at
# integer and fractional raster positions (one color a line), and glutBitmapCharacter glyph by
# glyph, each in a color of its own (a new raster color starts a new batch in Mesa's bitmap
# cache).

from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop

WIDTH, HEIGHT = 256, 128

LINES = [
    (GLUT_BITMAP_TIMES_ROMAN_24, (6, 102), (1, 1, 1), b"Times Roman 24 Qgj"),
    (GLUT_BITMAP_HELVETICA_18, (6.5, 80.5), (1, 0.85, 0.3), b"Helvetica 18: AVWaw%"),
    (GLUT_BITMAP_HELVETICA_12, (5.25, 62.75), (0.4, 0.9, 1), b"Helvetica 12, the quick brown fox"),
    (GLUT_BITMAP_HELVETICA_10, (6, 48), (0.7, 1, 0.5), b"Helvetica 10 jumps over the lazy dog"),
    (GLUT_BITMAP_TIMES_ROMAN_10, (6.75, 36.4), (1, 0.6, 0.8), b"Times Roman 10 (0123456789)"),
]


def draw():
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16))
    for font, (x, y), color, text in LINES:
        glColor3f(*color)
        glRasterPos2f(x, y)
        glutBitmapString(font, text)
    glRasterPos2f(8, 12)
    for k, c in enumerate(b"Rainbow glyphs!"):
        glColor3f(
            *[(1, 0.3, 0.3), (1, 0.8, 0.2), (0.3, 1, 0.4), (0.3, 0.7, 1), (0.9, 0.4, 1)][k % 5]
        )
        glRasterPos2f(8 + 11 * k, 12)
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, c)
    glColor3f(1, 1, 1)
    glRasterPos2f(180.5, 14.5)
    for c in b"T24":
        glutBitmapCharacter(GLUT_BITMAP_TIMES_ROMAN_24, c)

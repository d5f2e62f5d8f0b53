"""glutBitmapString with newlines, control characters and characters outside the font."""

# glutBitmapString with newlines (freeglut's zero-size glBitmap moves back to the line's start
# and down one font height, from integer and fractional starts, blank lines too),
# GLUT_BITMAP_8_BY_13's glyphs for the control characters 1 to 31, Latin-1 letters in
# HELVETICA_18 (the line runs past the window's right edge), and characters outside the font:
# glutBitmapCharacter of 0, 256, 300 and -5 draws nothing and does not move, so the letters
# around them touch.

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 192, 128


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1, 1, 0.6)
    glRasterPos2f(4, 116)
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, b"first line\nsecond, longer line\n\nfourth")
    glColor3f(0.5, 1, 0.7)
    glRasterPos2f(150.5, 116.5)
    glutBitmapString(GLUT_BITMAP_8_BY_13, b"ab\ncde\nf\n.")
    # Control characters: glyphs of their own in the fixed font (10 is the newline).
    glColor3f(0.7, 0.8, 1)
    glRasterPos2i(4, 50)
    glutBitmapString(GLUT_BITMAP_8_BY_13, bytes(range(1, 10)) + bytes(range(11, 19)))
    glRasterPos2i(4, 36)
    glutBitmapString(GLUT_BITMAP_8_BY_13, bytes(range(19, 32)) + b"\x7f\xa9\xb1\xbd\xd7\xdf\xe6")
    # Latin-1 in a proportional font.
    glColor3f(1, 0.7, 0.5)
    glRasterPos2f(4, 18)
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, b"caf\xe9 \xfcber \xc5ngstr\xf6m \xbf\xf1?")
    # Characters outside the font: no glyph and no move.
    glColor3f(1, 1, 1)
    glRasterPos2f(150, 56)
    for c in (ord("A"), 0, ord("B"), 256, 300, ord("C"), -5, ord("D")):
        glutBitmapCharacter(GLUT_BITMAP_9_BY_15, c)

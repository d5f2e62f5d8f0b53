"""Text at glWindowPos2i, 2f and 3f: no lighting or matrices, clamped color, tested depth."""

# Text at glWindowPos2i, glWindowPos2f (fractional) and glWindowPos3f over a lit sphere:
# glWindowPos ignores lighting (on here) and the matrices, and clamps the current color
# (glColor3f(1.5, 0.6, -0.5) draws as (1, 0.6, 0)); glWindowPos3f's z is the text's depth,
# tested against a depth-tested quad at window z 0.5 (z 0.25 in front, 0.75 behind), and a
# glWindowPos outside the window is still valid: a string starting left of it shows its tail.

from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop

WIDTH, HEIGHT = 192, 96
FONT = GLUT_BITMAP_9_BY_15


def draw():
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16))
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(30, 7, 0)  # ignored by glWindowPos
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColor3f(1.5, 0.6, -0.5)
    glWindowPos2i(4, 80)
    glutBitmapString(FONT, b"WindowPos2i clamp")
    glColor3f(0.5, 0.8, 1)
    glWindowPos2f(4.5, 64.75)
    glutBitmapString(FONT, b"WindowPos2f .5 .75")
    glDisable(GL_LIGHTING)
    # A quad at window depth 0.5 (the ortho's z 0) and text in front of it and behind it.
    glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glColor3f(0.25, 0.25, 0.3)
    glRectf(20, 10, 172, 52)
    glColor3f(1, 1, 0.4)
    glWindowPos3f(8, 36, 0.25)
    glutBitmapString(FONT, b"z 0.25 in front")
    glColor3f(1, 0.4, 0.4)
    glWindowPos3f(8, 18, 0.75)
    glutBitmapString(FONT, b"z 0.75 hidden!")
    glFlush()  # draw the cached glyphs while the depth test is on
    glDisable(GL_DEPTH_TEST)
    glColor3f(0.6, 1, 0.6)
    glWindowPos2i(-40, 2)
    glutBitmapString(FONT, b"left of window")

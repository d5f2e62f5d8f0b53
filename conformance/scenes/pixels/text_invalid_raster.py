"""An invalid raster position draws nothing and does not move; the clip bounds' validity."""

# An invalid raster position draws nothing and Mesa does not move it. Top: a string, a zero-
# size glBitmap that moves 24 pixels, another string (with a gap). Middle: a string, then a
# glRasterPos clipped away (left of the window), a string that does not draw, the same moving
# glBitmap (not made: the position is invalid), then glWindowPos at the position glGet reads
# back, which is still where the first string ended, so "kept" touches it. Below it the same
# with the glRasterPos valid, for comparison (an 8-pixel move). Bottom rows: a square a
# glRasterPos, green where GL_CURRENT_RASTER_POSITION_VALID is then true, red where not: the
# window's two corners (on the clip bounds, which are inclusive), just right of the window, on
# the far plane, beyond it, before the near plane, (0, 0, 0, 0) (every test passes), w = -1;
# then x = 40, 64 and 90 with a user clip plane keeping x >= 64 (on the plane is kept).

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 128, 96
FONT = GLUT_BITMAP_8_BY_13


def continue_at_readback(text):
    x, y = glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2]
    glWindowPos2f(x, y)
    glutBitmapString(FONT, text)


def draw():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1, 1, 1)
    glRasterPos2i(2, 82)
    glutBitmapString(FONT, b"move")
    glBitmap(0, 0, 0, 0, 24, 0, None)
    glutBitmapString(FONT, b"gap")
    glColor3f(1, 0.8, 0.3)
    glRasterPos2i(2, 66)
    glutBitmapString(FONT, b"then")
    glRasterPos2f(-10, 66)  # outside the ortho volume: invalid
    glutBitmapString(FONT, b"HIDDEN")
    glBitmap(0, 0, 0, 0, 24, 0, None)
    continue_at_readback(b"kept")
    glColor3f(0.5, 1, 0.6)
    glRasterPos2i(2, 50)
    glutBitmapString(FONT, b"then")
    glRasterPos2f(34, 50)  # valid, where the string ended
    glutBitmapString(FONT, b"ok")
    glBitmap(0, 0, 0, 0, 8, 0, None)
    continue_at_readback(b"on")
    # Validity markers: each test a glRasterPos, then a square colored by the flag.
    tests = [
        (0, 0, 0, 1),  # the window's corner: on the clip bounds, valid
        (WIDTH, HEIGHT, 0, 1),  # the opposite corner, valid
        (WIDTH + 0.01, 10, 0, 1),  # just outside
        (10, 10, -1, 1),  # on the far plane (ortho z -1 is far), valid
        (10, 10, -1.001, 1),  # beyond it
        (10, 10, 1.001, 1),  # before the near plane
        (0, 0, 0, 0),  # w 0: every test passes
        (5, 5, 0, -1),  # w negative
    ]
    for k, position in enumerate(tests):
        glRasterPos4f(*position)
        valid = glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)
        glColor3f(*((0.2, 0.9, 0.2) if valid else (0.9, 0.2, 0.2)))
        glRecti(4 + 12 * k, 24, 14 + 12 * k, 34)
    glClipPlane(GL_CLIP_PLANE0, (1, 0, 0, -64))  # keeps x >= 64
    glEnable(GL_CLIP_PLANE0)
    for k, x in enumerate((40, 64, 90)):
        glRasterPos2f(x, 10)
        valid = glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)
        glDisable(GL_CLIP_PLANE0)
        glColor3f(*((0.2, 0.9, 0.2) if valid else (0.9, 0.2, 0.2)))
        glRecti(4 + 12 * k, 6, 14 + 12 * k, 16)
        glEnable(GL_CLIP_PLANE0)
    glDisable(GL_CLIP_PLANE0)

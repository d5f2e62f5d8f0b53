"""glCopyPixels of color: overlapping, zoomed, mirrored, blended and scaled copies."""

# glCopyPixels of color, every source inside the window: a lit sphere and an image are drawn,
# then copied: onto itself shifted (6, 4) (source and destination overlap: the copy reads the
# source first), zoomed 2 and -1 x 1, blended at alpha 0.5 (the current color has no part: the
# copied alpha is 1, so GL_CONSTANT_ALPHA 0.5 blends it), with GL_RED_SCALE 0.3 and
# GL_BLUE_BIAS 0.4, and with glColorMask(1, 0, 0, 1) over a gray quad: at zoom 1 with no
# fragment operation on, Mesa copies with a blit that ignores the color mask (the image comes
# out in full color), while the second copy, flipped (zoom 1 x -1), takes Mesa's textured path
# and writes red only.

from OpenGL.GL import *
from OpenGL.GLU import *

from pixel_images import lit_backdrop, reset_transfer, test_image

WIDTH, HEIGHT = 192, 128


def sphere():
    quadric = gluNewQuadric()
    gluSphere(quadric, 1.0, 24, 16)
    gluDeleteQuadric(quadric)


def draw():
    glViewport(0, 64, 96, 64)
    lit_backdrop(sphere)
    glViewport(0, 0, WIDTH, HEIGHT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRasterPos2i(100, 70)
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, test_image(24, 24))
    # Overlapping: the image copied onto itself, 6 right and 4 up.
    glRasterPos2i(106, 74)
    glCopyPixels(100, 70, 24, 24, GL_COLOR)
    # The sphere's middle, zoomed 2 and mirrored.
    glRasterPos2i(134, 70)
    glPixelZoom(2, 2)
    glCopyPixels(36, 84, 24, 24, GL_COLOR)
    glRasterPos2i(60, 4)
    glPixelZoom(-1, 1)
    glCopyPixels(30, 76, 40, 40, GL_COLOR)
    glPixelZoom(1, 1)
    # Blended at a constant alpha over a stripe.
    glColor3f(0.2, 0.8, 0.3)
    glRecti(64, 20, 120, 30)
    glEnable(GL_BLEND)
    glBlendColor(0, 0, 0, 0.5)
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA)
    glRasterPos2i(66, 4)
    glCopyPixels(100, 70, 24, 24, GL_COLOR)
    glDisable(GL_BLEND)
    # Pixel transfer on the copy.
    glPixelTransferf(GL_RED_SCALE, 0.3)
    glPixelTransferf(GL_BLUE_BIAS, 0.4)
    glRasterPos2i(96, 4)
    glCopyPixels(100, 70, 24, 24, GL_COLOR)
    reset_transfer()
    # Red and alpha only, over gray.
    glColor3f(0.5, 0.5, 0.5)
    glRecti(130, 4, 190, 34)
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE)
    glRasterPos2i(134, 8)
    glCopyPixels(100, 70, 24, 24, GL_COLOR)
    glRasterPos2i(162, 32)
    glPixelZoom(1, -1)
    glCopyPixels(30, 80, 24, 24, GL_COLOR)
    glPixelZoom(1, 1)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)

"""glPixelZoom: integer, fractional and negative zooms, raster positions on .5 and .4999."""

# glPixelZoom on a 16x12 image (white bottom row and left column, so flips show): zoom 1, 2,
# 0.5, 2.5 x 1.5, 0.3 x 0.7, then negative zooms, which draw left of and below the raster
# position (gray points mark it): -1 x 1, 1 x -1, -2 x -0.5; and zoom 1 and 1.5 at raster
# positions from glWindowPos2f on .5 (Mesa rounds the raster position half away from zero:
# 60.5 draws from 61) and at .4999, one of them with zoom -1 x -1 running off the window's
# bottom edge.

from OpenGL.GL import *

from pixel_images import test_image, window_coordinates

WIDTH, HEIGHT = 192, 128


def image(x, y, zoom, window=False):
    glColor3f(0.6, 0.6, 0.6)
    glBegin(GL_POINTS)
    glVertex2f(int(x) - 0.5, int(y) - 0.5)
    glEnd()
    if window:
        glWindowPos2f(x, y)
    else:
        glRasterPos2f(x, y)
    glPixelZoom(*zoom)
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, IMAGE)
    glPixelZoom(1, 1)


def draw():
    global IMAGE
    IMAGE = test_image(16, 12)
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    image(4, 96, (1, 1))
    image(26, 92, (2, 2))
    image(64, 100, (0.5, 0.5))
    image(80, 94, (2.5, 1.5))
    image(128, 100, (0.3, 0.7))
    image(172, 96, (0.9, 2.2))
    image(24, 54, (-1, 1))
    image(32, 78, (1, -1))
    image(90, 76, (-2, -0.5))
    image(110, 54, (-1.5, -2))
    image(140, 56, (1.25, -1.25))
    image(4.5, 8.5, (1, 1), window=True)
    image(24.4999, 8.4999, (1, 1), window=True)
    image(60.5, 8.5, (1.5, 1.5), window=True)
    image(100.5, 10.5, (-1, -1), window=True)
    image(120.5, 20.5, (2, -1), window=True)
    image(160.4999, 8.5, (1.5, 1.5), window=True)

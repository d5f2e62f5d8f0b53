"""glDrawPixels of depth images under the depth test, then geometry tested against them."""

# glDrawPixels of GL_DEPTH_COMPONENT with the depth test on (GL_LESS): the fragments take the
# raster color and the image's depth. Left: a float depth ramp (0 at the left to 1 at the
# right) drawn in blue, then a red quad at depth 0.5 across it, which shows only where the
# ramp is deeper. Right: the same ramp as GL_UNSIGNED_SHORT with GL_DEPTH_SCALE 0.5 and
# GL_DEPTH_BIAS 0.25 (depths 0.25 to 0.75), zoomed 1 x 2, and the quad. Bottom: a
# GL_UNSIGNED_INT ramp with glDepthMask off (color only, the quad covers all of it), and a
# ramp tested GL_GREATER against a quad drawn first.

import numpy as np
from OpenGL.GL import *

from pixel_images import reset_transfer, window_coordinates

WIDTH, HEIGHT = 128, 96
W, H = 56, 20


def quad(x, y, w, h, z, color):
    glColor3f(*color)
    glBegin(GL_QUADS)
    glVertex3f(x, y, z)
    glVertex3f(x + w, y, z)
    glVertex3f(x + w, y + h, z)
    glVertex3f(x, y + h, z)
    glEnd()


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClearDepth(1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    ramp = np.linspace(0, 1, W, dtype=np.float32)[None, :].repeat(H, 0)
    # Ortho z 0 is window depth 0.5.
    glColor3f(0.3, 0.5, 1)
    glRasterPos2i(4, 60)
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, ramp)
    quad(10, 54, 44, 32, 0.0, (1, 0.3, 0.3))
    glPixelTransferf(GL_DEPTH_SCALE, 0.5)
    glPixelTransferf(GL_DEPTH_BIAS, 0.25)
    glColor3f(0.3, 1, 0.5)
    glRasterPos2i(68, 50)
    glPixelZoom(1, 2)
    glDrawPixels(
        W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, np.round(ramp * 65535).astype(np.uint16)
    )
    reset_transfer()
    quad(74, 44, 44, 36, 0.0, (1, 0.3, 0.3))
    glDepthMask(GL_FALSE)
    glColor3f(1, 0.9, 0.3)
    glRasterPos2i(4, 20)
    glDrawPixels(
        W,
        H,
        GL_DEPTH_COMPONENT,
        GL_UNSIGNED_INT,
        np.round(ramp.astype(np.float64) * 4294967295.0).astype(np.uint32),
    )
    glDepthMask(GL_TRUE)
    quad(10, 24, 44, 12, 0.0, (1, 0.3, 0.3))
    quad(68, 14, W, H, 0.0, (0.4, 0.4, 0.45))
    glDepthFunc(GL_GREATER)
    glColor3f(1, 0.5, 1)
    glRasterPos2i(68, 14)
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, ramp)
    glDepthFunc(GL_LESS)
    glDisable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

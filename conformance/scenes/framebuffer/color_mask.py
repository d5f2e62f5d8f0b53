"""glColorMask on drawing and on glClear: masked channels keep what was there."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def band(y0, y1, r, g, b, a):
    glColor4f(r, g, b, a)
    glBegin(GL_QUADS)
    glVertex2f(-0.9, y0)
    glVertex2f(0.9, y0)
    glVertex2f(0.9, y1)
    glVertex2f(-0.9, y1)
    glEnd()


def draw():
    glClearColor(0.2, 0.4, 0.6, 0.8)
    glClear(GL_COLOR_BUFFER_BIT)
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
    band(-0.9, -0.3, 1, 1, 0, 0.25)
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)
    band(-0.2, 0.3, 1, 0.1, 1, 0.5)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    band(0.4, 0.9, 1, 1, 1, 1)
    # A clear through a mask keeps the bands' other channels.
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE)
    glClearColor(0.9, 0.9, 0.1, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)

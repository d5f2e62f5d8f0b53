"""GL_LINE_SMOOTH of widths 1 to 8 blended, every direction, short, strips; GL_POLYGON_SMOOTH."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glEnable(GL_LINE_SMOOTH)
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST)  # llvmpipe ignores the hint
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    for i in range(8):  # a fan of widths 1 to 8 around a center, colors along each
        angle = 2 * pi * i / 8 + 0.3
        glLineWidth(1 + i)
        glBegin(GL_LINES)
        glColor4f(1, 1, 1, 1)
        glVertex2f(32 + 6 * cos(angle), 48 + 6 * sin(angle))
        glColor4f(1, 0.3 + 0.08 * i, 0.1, 0.8)
        glVertex2f(32 + 28 * cos(angle), 48 + 28 * sin(angle))
        glEnd()
    glLineWidth(1.5)
    glBegin(GL_LINE_STRIP)  # a wavy strip, and lines shorter than a pixel
    for i in range(12):
        glColor4f(0.3, 1, 0.5, 1)
        glVertex2f(70 + 5 * i, 70 + 8 * sin(i))
    glEnd()
    glBegin(GL_LINES)
    for i in range(8):
        glColor4f(0.5, 0.7, 1, 1)
        glVertex2f(70.3 + 6 * i, 40.2)
        glVertex2f(70.3 + 6 * i + 0.15 * i, 40.2 + 0.1 * i)
    glEnd()
    glLineWidth(3.0)  # horizontal, vertical and exactly diagonal, at pixel centers and edges
    glBegin(GL_LINES)
    glColor4f(1, 1, 0, 0.6)
    for x0, y0, x1, y1 in ((68, 10.5, 124, 10.5), (68, 20, 124, 20), (70.5, 24, 70.5, 34)):
        glVertex2f(x0, y0)
        glVertex2f(x1, y1)
    glVertex2f(80, 24)
    glVertex2f(90, 34)
    glEnd()
    glEnable(GL_POLYGON_SMOOTH)  # which llvmpipe ignores: an aliased triangle
    glColor4f(0.8, 0.8, 1, 0.5)
    glBegin(GL_TRIANGLES)
    for x, y in ((4.3, 4.6), (20.7, 9.2), (9.1, 19.9)):
        glVertex2f(x, y)
    glEnd()
    glDisable(GL_POLYGON_SMOOTH)
    glDisable(GL_BLEND)
    glLineWidth(1.0)  # not blended: only the alpha written changes
    glBegin(GL_LINES)
    glColor4f(1, 0, 1, 1)
    glVertex2f(100, 24)
    glVertex2f(122, 34)
    glEnd()

"""glAccum's five ops over a gradient in scissor boxes: wrap-around, the color mask, GL_NONE."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64
ACCUM_BITS = 16


def gradient(alpha):
    """Every red-green pair of a 16 x 16 grid of cells at once: red along x, green along y,
    blue the other way, over the whole window."""
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glColor4f((x + 1) / 2, (y + 1) / 2, (1 - x) / 2, alpha)
        glVertex2f(x, y)
    glEnd()


def box(x, y):
    glScissor(x, y, 32, 32)


def draw():
    glClearColor(0.1, 0.2, 0.3, 0.4)
    glClear(GL_COLOR_BUFFER_BIT)
    glClearAccum(0.25, -0.5, 2.0, 0.75)  # clamped to [-1, 1]
    glClear(GL_ACCUM_BUFFER_BIT)
    gradient(0.6)
    glEnable(GL_SCISSOR_TEST)
    box(0, 32)  # LOAD then RETURN
    glAccum(GL_LOAD, 0.3)
    glAccum(GL_RETURN, 1.7)
    box(32, 32)  # ACCUM onto the clear value, MULT, ADD, RETURN
    glAccum(GL_ACCUM, 0.45)
    glAccum(GL_MULT, 0.9)
    glAccum(GL_ADD, 0.01)
    glAccum(GL_RETURN, 1.0)
    box(64, 32)  # sums beyond the 16 bits wrap around
    glAccum(GL_LOAD, 1.0)
    glAccum(GL_ACCUM, 0.8)
    glAccum(GL_ADD, 0.3)
    glAccum(GL_RETURN, 0.5)
    box(0, 0)  # a negative value, a negative return
    glAccum(GL_LOAD, -0.5)
    glAccum(GL_ADD, 0.6)
    glAccum(GL_RETURN, 1.5)
    box(32, 0)  # RETURN under the color mask; a second image accumulated
    glAccum(GL_LOAD, 0.5)
    glColor3f(0.9, 0.1, 0.5)
    glRectf(-1, -1, 1, 1)
    glAccum(GL_ACCUM, 0.5)
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
    glAccum(GL_RETURN, 1.0)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    box(64, 0)  # nothing to read with GL_NONE: LOAD keeps the buffer; MULT by a large value
    glAccum(GL_LOAD, 0.25)
    glReadBuffer(GL_NONE)
    glAccum(GL_LOAD, 1.0)
    glReadBuffer(GL_FRONT)
    glAccum(GL_MULT, 3.5)
    glAccum(GL_RETURN, 1.0)
    glDisable(GL_SCISSOR_TEST)

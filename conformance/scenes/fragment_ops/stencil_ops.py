"""Every glStencilOp op as the fail, depth-fail and pass op, twice, under a write mask."""

from OpenGL.GL import *

from shapes import show_stencil

OPS = [GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP]
VALUES = [0, 1, 127, 128, 254, 255]
CELL_W, CELL_H = 24, 16
WIDTH, HEIGHT = CELL_W * len(OPS), CELL_H * 3


def draw():
    glClearColor(0, 0, 0, 1)
    glClearStencil(0)
    glClearDepth(0.5)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_ALWAYS)
    glDepthMask(GL_FALSE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    for bar, value in enumerate(VALUES):
        glStencilFunc(GL_ALWAYS, value, 0xFF)
        glViewport(bar * 4, 0, 4, HEIGHT)  # the same bars in every cell
        for column in range(len(OPS)):
            glViewport(column * CELL_W + bar * 4, 0, 4, HEIGHT)
            glRectf(-1, -1, 1, 1)
    glDepthFunc(GL_LESS)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilMask(0xF7)  # bit 3 kept
    for row in range(3):
        for column, op in enumerate(OPS):
            glViewport(CELL_W * column, CELL_H * row, CELL_W, CELL_H)
            if row == 0:  # the stencil test fails
                glStencilFunc(GL_NEVER, 77, 0xFF)
                glStencilOp(op, GL_KEEP, GL_KEEP)
                z = -1.0
            elif row == 1:  # passes; the depth test fails (z 0.75 behind the clear's 0.5)
                glStencilFunc(GL_ALWAYS, 77, 0xFF)
                glStencilOp(GL_KEEP, op, GL_KEEP)
                z = 0.5
            else:  # both pass
                glStencilFunc(GL_ALWAYS, 77, 0xFF)
                glStencilOp(GL_KEEP, GL_KEEP, op)
                z = -1.0
            glColor3f(0.2, 0.3 * row, 0.6)
            for _ in range(2):
                glBegin(GL_QUADS)
                glVertex3f(-1, -1, z)
                glVertex3f(1, -1, z)
                glVertex3f(1, 1, z)
                glVertex3f(-1, 1, z)
                glEnd()
    glStencilMask(0xFF)
    show_stencil()

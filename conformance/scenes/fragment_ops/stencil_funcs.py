"""Every glStencilFunc function, two references and masks, over stencil bars 0..255."""

from OpenGL.GL import *

from shapes import show_stencil

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]
TESTS = [(136, 0xFF), (300, 0x3C)]  # a reference beyond the buffer's range, clamped
CELL_W, CELL_H = 32, 16
WIDTH, HEIGHT = CELL_W * len(FUNCS), CELL_H * len(TESTS)


def draw():
    glClearColor(0, 0, 0, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    for bar in range(16):  # stencil values 0, 17, ..., 255 across each cell
        glStencilFunc(GL_ALWAYS, bar * 17, 0xFF)
        for column in range(len(FUNCS)):
            x = column * CELL_W + bar * 2
            glViewport(x, 0, 2, HEIGHT)
            glRectf(-1, -1, 1, 1)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for row, (reference, mask) in enumerate(TESTS):
        for column, func in enumerate(FUNCS):
            glViewport(CELL_W * column, CELL_H * row, CELL_W, CELL_H)
            glStencilFunc(func, reference, mask)
            glColor3f(0, 0.8, 0.4)
            glRectf(-1, -1, 1, 1)
    show_stencil()

"""All sixteen glLogicOp operations; the logic op replaces blending, left enabled."""

from OpenGL.GL import *

from shapes import colored_square

CELL = 16
WIDTH, HEIGHT = CELL * 4, CELL * 4

BACKGROUND = [
    (0.1, 0.9, 0.4, 0.2),
    (0.8, 0.3, 0.6, 1.0),
    (0.5, 0.5, 0.9, 0.5),
    (1.0, 0.0, 0.2, 0.7),
]
SOURCE = [(0.9, 0.6, 0.1, 0.6), (0.3, 0.9, 0.8, 0.1), (0.0, 0.2, 0.5, 0.9), (0.6, 0.4, 1.0, 0.4)]


def draw():
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glBlendFunc(GL_ONE, GL_ONE)
    for op in range(16):
        glViewport(CELL * (op % 4), CELL * (op // 4), CELL, CELL)
        glDisable(GL_COLOR_LOGIC_OP)
        glDisable(GL_BLEND)
        colored_square(BACKGROUND)
        glEnable(GL_BLEND)
        glEnable(GL_COLOR_LOGIC_OP)
        glLogicOp(GL_CLEAR + op)
        colored_square(SOURCE)

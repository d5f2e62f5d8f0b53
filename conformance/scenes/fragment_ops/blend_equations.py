"""glBlendEquation's five equations under four glBlendFuncSeparate factor sets."""

from OpenGL.GL import *

from shapes import colored_square

EQUATIONS = [GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX]
SEPARATE = [
    (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO),
    (GL_ONE, GL_ONE, GL_ONE, GL_ONE),
    (GL_DST_COLOR, GL_SRC_COLOR, GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
    (GL_CONSTANT_COLOR, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE),
]
CELL = 16
WIDTH, HEIGHT = CELL * len(EQUATIONS), CELL * len(SEPARATE)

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
    glBlendColor(0.8, 0.1, 0.5, 0.7)
    for row, factors in enumerate(SEPARATE):
        for column, equation in enumerate(EQUATIONS):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glDisable(GL_BLEND)
            colored_square(BACKGROUND)
            glEnable(GL_BLEND)
            glBlendEquation(equation)
            glBlendFuncSeparate(*factors)
            colored_square(SOURCE)

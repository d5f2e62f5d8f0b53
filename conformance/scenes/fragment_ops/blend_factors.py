"""Every glBlendFunc source factor against every destination factor, with a blend color."""

from OpenGL.GL import *

from shapes import colored_square

FACTORS = [
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
    GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
    GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE,
]  # fmt: skip
CELL = 8
WIDTH = CELL * len(FACTORS)
HEIGHT = WIDTH

BACKGROUND = [
    (0.9, 0.2, 0.5, 0.1),
    (0.1, 0.8, 0.3, 0.9),
    (0.6, 0.6, 0.1, 0.6),
    (0.2, 0.4, 1.0, 0.3),
]
SOURCE = [(1.0, 0.5, 0.0, 0.8), (0.2, 0.2, 0.9, 0.2), (0.7, 1.0, 0.4, 0.5), (0.0, 0.3, 0.6, 1.0)]


def draw():
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glBlendColor(0.3, 0.6, 0.9, 0.4)
    for row, destination in enumerate(FACTORS):
        for column, source in enumerate(FACTORS):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glDisable(GL_BLEND)
            colored_square(BACKGROUND)
            glEnable(GL_BLEND)
            glBlendFunc(source, destination)
            colored_square(SOURCE)

"""GL_QUAD_STRIP: a bending strip of quads, smooth colors."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 48

PAIRS = [
    ((-0.9, -0.6), (-0.8, 0.7)),
    ((-0.45, -0.8), (-0.3, 0.8)),
    ((0.0, -0.5), (0.1, 0.6)),
    ((0.45, -0.7), (0.4, 0.9)),
    ((0.9, -0.3), (0.85, 0.95)),
]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUAD_STRIP)
    for i, (bottom, top) in enumerate(PAIRS):
        glColor3f(i / 4, 0.2, 1 - i / 4)
        glVertex2f(*bottom)
        glColor3f(1 - i / 4, 1, i / 4)
        glVertex2f(*top)
    glEnd()

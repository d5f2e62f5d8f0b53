"""GL_QUADS: convex quads of irregular shape, smooth colors across the split diagonal."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64

QUADS = [
    ((-0.9, -0.9), (-0.1, -0.8), (-0.2, 0.1), (-0.85, 0.0)),
    ((0.1, -0.2), (0.9, -0.3), (0.8, 0.85), (0.2, 0.7)),
    ((-0.8, 0.3), (-0.3, 0.2), (-0.1, 0.9), (-0.9, 0.95)),
    ((0.2, -0.95), (0.95, -0.9), (0.6, -0.45), (0.3, -0.5)),
]
COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    for q, quad in enumerate(QUADS):
        for v, (x, y) in enumerate(quad):
            glColor3f(*COLORS[(q + v) % 4])
            glVertex2f(x, y)
    glEnd()

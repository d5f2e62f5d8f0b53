"""Smoothly shaded quads from a display list, split along vbo_save's diagonal, beside immediate."""

from OpenGL.GL import *

WIDTH, HEIGHT = 128, 64
CORNERS = [(-0.9, -0.9), (0.9, -0.8), (0.8, 0.9), (-0.7, 0.8)]
COLORS = [(1, 0.2, 0.2), (0.1, 0.1, 0.1), (0.2, 0.9, 0.3), (0.1, 0.1, 0.1)]


def _quads():
    """Two quads whose colors are not affine across them: the diagonal shows."""
    glBegin(GL_QUADS)
    for scale in (1.0, 0.45):
        for (x, y), color in zip(CORNERS, COLORS, strict=True):
            glColor3f(*color)
            glVertex2f(x * scale, y * scale)
    glEnd()


def draw():
    glClearColor(0, 0, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glViewport(0, 0, 64, 64)
    _quads()
    glNewList(1, GL_COMPILE)
    _quads()
    glEndList()
    glViewport(64, 0, 64, 64)
    glCallList(1)

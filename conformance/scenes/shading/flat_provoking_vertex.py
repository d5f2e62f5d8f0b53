"""GL_FLAT in every primitive mode: each primitive takes the color of GL's provoking vertex."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64

COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1), (1, 0.5, 0)]
# Per mode, vertices in a unit cell (0..1 x 0..1): strips zig-zag, the fan and the polygon
# go round, the quads are side by side.
SECOND_QUAD = [(0.55, 0.2), (0.95, 0.1), (0.9, 0.9), (0.5, 0.8)]
CELLS = [
    (GL_TRIANGLES, [(0.1, 0.1), (0.9, 0.2), (0.2, 0.9), (0.5, 0.95), (0.95, 0.45), (0.9, 0.95)]),
    (GL_TRIANGLE_STRIP, [(0.05, 0.1), (0.1, 0.9), (0.4, 0.1), (0.5, 0.9), (0.8, 0.1), (0.95, 0.9)]),
    (GL_TRIANGLE_FAN, [(0.5, 0.5), (0.95, 0.5), (0.8, 0.95), (0.2, 0.9), (0.05, 0.4), (0.4, 0.05)]),
    (GL_QUADS, [(0.05, 0.1), (0.45, 0.1), (0.45, 0.9), (0.05, 0.9), *SECOND_QUAD]),
    (GL_QUAD_STRIP, [(0.05, 0.1), (0.05, 0.9), (0.5, 0.2), (0.5, 0.8), (0.95, 0.1), (0.95, 0.9)]),
    (GL_POLYGON, [(0.5, 0.05), (0.95, 0.4), (0.8, 0.95), (0.2, 0.95), (0.05, 0.4)]),
]


def draw():
    glClearColor(0.15, 0.15, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glShadeModel(GL_FLAT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 3, 0, 2, -1, 1)
    for index, (mode, points) in enumerate(CELLS):
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(index % 3, index // 3, 0)
        glBegin(mode)
        for i, (x, y) in enumerate(points):
            glColor3f(*COLORS[i % len(COLORS)])
            glVertex2f(x, y)
        glEnd()

"""GL_TRIANGLES: independent triangles of every orientation and size, smooth colors."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48

TRIANGLES = [
    ((-0.95, -0.9), (-0.35, -0.85), (-0.7, 0.2)),  # counter-clockwise
    ((-0.3, 0.9), (0.2, -0.2), (-0.5, -0.4)),  # clockwise
    ((0.1, 0.85), (0.95, 0.6), (0.5, 0.05)),
    ((0.3, -0.95), (0.9, -0.1), (0.35, -0.3)),
]
COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    for t, triangle in enumerate(TRIANGLES):
        for v, (x, y) in enumerate(triangle):
            glColor3f(*COLORS[(t + v) % len(COLORS)])
            glVertex2f(x, y)
    glEnd()

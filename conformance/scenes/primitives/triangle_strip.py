"""GL_TRIANGLE_STRIP: a zig-zag strip whose triangles alternate winding, smooth colors."""

from OpenGL.GL import *

WIDTH, HEIGHT = 72, 40

POINTS = [(-0.9, -0.8), (-0.75, 0.7), (-0.35, -0.6), (-0.05, 0.85), (0.3, -0.7), (0.55, 0.6)]
POINTS += [(0.8, -0.9), (0.95, 0.3)]


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_STRIP)
    for i, (x, y) in enumerate(POINTS):
        glColor3f(i % 2, (i // 2) % 2, i / len(POINTS))
        glVertex2f(x, y)
    glEnd()

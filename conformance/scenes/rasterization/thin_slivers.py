"""Long triangles thinner than a pixel, at 24 angles round a point."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glBegin(GL_TRIANGLES)
    for i in range(24):
        angle = i * pi / 12 + 0.05
        dx, dy = cos(angle), sin(angle)
        width = 0.15 + 0.05 * (i % 4)
        glColor3f(1, (i % 3) / 2, (i % 5) / 4)
        glVertex2f(48 + 3 * dx, 48 + 3 * dy)
        glColor3f(0, 0.5, 1)
        glVertex2f(48 + 45 * dx - width * dy, 48 + 45 * dy + width * dx)
        glVertex2f(48 + 45 * dx + width * dy, 48 + 45 * dy - width * dx)
    glEnd()

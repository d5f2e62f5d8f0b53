"""Triangles smaller than a pixel at many subpixel offsets: each covers one centre or none."""

from OpenGL.GL import *

WIDTH, HEIGHT = 48, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glBegin(GL_TRIANGLES)
    for j in range(22):
        for i in range(22):
            x, y = 2 + 2 * i + i / 22, 2 + 2 * j + j / 22
            size = 0.3 + 0.6 * ((i + j) % 4) / 3
            glColor3f(i / 21, j / 21, 1 - (i + j) / 42)
            glVertex2f(x, y)
            glVertex2f(x + size, y + 0.1)
            glVertex2f(x + 0.2, y + size)
    glEnd()

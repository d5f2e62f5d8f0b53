"""Edges through pixel centres and corners, axis-aligned and diagonal: the fill rule decides."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glShadeModel(GL_FLAT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    shade = 0
    glBegin(GL_TRIANGLES)
    for offset, y0 in ((0.0, 2), (0.5, 34)):
        for x0 in (2, 17, 32, 47):
            x, y = x0 + offset, y0 + offset
            shade += 1
            glColor3f(shade / 8, 1 - shade / 8, 0.5)
            glVertex2f(x, y)
            glVertex2f(x + 12, y)
            glVertex2f(x, y + 12)
            glColor3f(1 - shade / 8, 0.3, shade / 8)
            glVertex2f(x + 12, y)
            glVertex2f(x + 12, y + 12)
            glVertex2f(x, y + 12)
            # A diagonal through pixel centres, sharing its edge with the pair above.
            glColor3f(1, 1, 1)
            glVertex2f(x, y + 12)
            glVertex2f(x + 12, y + 12)
            glVertex2f(x + 6.5, y + 18.5)
    glEnd()

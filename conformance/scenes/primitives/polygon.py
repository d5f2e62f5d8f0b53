"""GL_POLYGON: a convex 11-gon with a color per vertex."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 56


def draw():
    glClearColor(0, 0, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_POLYGON)
    for i in range(11):
        angle = 2 * pi * i / 11 + 0.3
        glColor3f((i * 5 % 11) / 10, (i * 3 % 11) / 10, (i * 7 % 11) / 10)
        glVertex2f(0.9 * cos(angle), 0.85 * sin(angle))
    glEnd()

"""GL_TRIANGLE_FAN: a closed fan of uneven sectors around an off-centre hub."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64

ANGLES = [0, 0.4, 1.1, 1.5, 2.6, 3.3, 4.0, 5.1, 5.7]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1, 1, 1)
    glVertex2f(0.15, -0.1)
    for i, angle in enumerate(ANGLES + [2 * pi]):
        glColor3f(0.5 + 0.5 * cos(angle), 0.5 + 0.5 * sin(angle), (i % 3) / 2)
        glVertex2f(0.15 + 0.8 * cos(angle), -0.1 + 0.85 * sin(angle))
    glEnd()

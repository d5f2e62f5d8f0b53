"""A wide viewport with a matching glOrtho, and a tall one without: a circle and an ellipse."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64


def disc():
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1, 1, 1)
    glVertex2f(0, 0)
    for i in range(33):
        angle = 2 * pi * i / 32
        glColor3f(0.5 + 0.5 * cos(angle), 0.5 + 0.5 * sin(angle), 0.2)
        glVertex2f(0.9 * cos(angle), 0.9 * sin(angle))
    glEnd()


def draw():
    glClearColor(0, 0, 0.25, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glViewport(2, 4, 60, 40)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.5, 1.5, -1, 1, -1, 1)
    disc()
    glViewport(66, 2, 28, 60)
    glLoadIdentity()
    disc()

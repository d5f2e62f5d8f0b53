"""A rotated, tilted polygon larger than the view volume, cut by all six planes at once."""

from math import cos, pi, sin

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 72


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(40, WIDTH / HEIGHT, 2, 9)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glRotatef(70, 1, 0.3, 0)
    glBegin(GL_POLYGON)
    for i in range(9):
        angle = 2 * pi * i / 9
        glColor3f(0.5 + 0.5 * cos(angle), 0.5 + 0.5 * sin(angle), i / 8)
        glVertex3f(6 * cos(angle), 6 * sin(angle), 0)
    glEnd()

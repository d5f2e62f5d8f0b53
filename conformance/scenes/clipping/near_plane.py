"""Triangles reaching from in front of the eye to far behind it, cut by the near plane."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(60, WIDTH / HEIGHT, 0.5, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glVertex3f(-3, -1, 2)
    glColor3f(0, 1, 0)
    glVertex3f(3, -1, 2)
    glColor3f(0, 0, 1)
    glVertex3f(0, -1, -15)
    glColor3f(1, 1, 0)
    glVertex3f(-1, 4, -3)
    glColor3f(0, 1, 1)
    glVertex3f(-1, -4, -3)
    glColor3f(1, 0, 1)
    glVertex3f(-0.2, 0, 1)
    glEnd()

"""A floor and a wall running past the far plane: the far plane cuts them, smooth colors."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, WIDTH / HEIGHT, 1, 12)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(-25, 0, 1, 0)
    glBegin(GL_QUADS)
    glColor3f(1, 0, 0)
    glVertex3f(-4, -1, -2)
    glColor3f(1, 1, 0)
    glVertex3f(4, -1, -2)
    glColor3f(0, 0, 1)
    glVertex3f(4, -1, -30)
    glColor3f(0, 1, 0)
    glVertex3f(-4, -1, -30)
    glColor3f(1, 1, 1)
    glVertex3f(1.5, -1, -3)
    glColor3f(0.5, 0, 1)
    glVertex3f(1.5, -1, -25)
    glColor3f(0, 1, 1)
    glVertex3f(1.5, 2, -25)
    glColor3f(1, 0, 1)
    glVertex3f(1.5, 2, -3)
    glEnd()

"""Nested display lists; a list without colors takes the color current when it is called."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    base = glGenLists(3)
    glNewList(base, GL_COMPILE)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.9, -0.9)
    glVertex2f(-0.1, -0.9)
    glVertex2f(-0.5, -0.1)
    glEnd()
    glEndList()
    glNewList(base + 1, GL_COMPILE)
    glColor3f(0, 1, 0)
    glTranslatef(1.0, 0, 0)
    glCallList(base)
    glEndList()
    glNewList(base + 2, GL_COMPILE)
    glTranslatef(0, 1.0, 0)
    glCallList(base + 1)
    glColor3f(0, 0, 1)
    glTranslatef(-1.0, 0, 0)
    glCallList(base)
    glEndList()
    glColor3f(1, 0, 0)
    glCallList(base)
    glLoadIdentity()
    glCallList(base + 1)
    glLoadIdentity()
    glColor3f(1, 1, 0)  # overridden inside the lists
    glCallList(base + 2)

"""Triangles hundreds of times larger than the window, cut by all four side planes."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glVertex2f(-300, -250)
    glColor3f(0, 1, 0)
    glVertex2f(280, -200)
    glColor3f(0, 0, 1)
    glVertex2f(0.3, 0.35)
    glColor3f(1, 1, 1)
    glVertex2f(-0.9, 0.5)
    glColor3f(1, 0, 1)
    glVertex2f(500, 0.9)
    glColor3f(0, 1, 1)
    glVertex2f(-0.2, 400)
    glColor3f(1, 1, 0)
    glVertex2f(-1000, 900)
    glColor3f(0.5, 0.5, 0.5)
    glVertex2f(-1000, -700)
    glColor3f(0, 0, 0.5)
    glVertex2f(-0.7, 0.0)
    glEnd()

"""glClear of color only, depth only and both, between draws, with an out-of-range clear color."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48


def quad(x0, x1, z, r, g, b):
    glColor3f(r, g, b)
    glBegin(GL_QUADS)
    glVertex3f(x0, -0.8, z)
    glVertex3f(x1, -0.8, z)
    glVertex3f(x1, 0.8, z)
    glVertex3f(x0, 0.8, z)
    glEnd()


def draw():
    glEnable(GL_DEPTH_TEST)
    glClearColor(1.5, -0.5, 0.25, 2.0)  # clamped to [0, 1] by the clear
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    quad(-0.9, 0.2, -0.5, 0, 1, 0)
    glClear(GL_DEPTH_BUFFER_BIT)  # the green stays, its depth goes
    quad(-0.3, 0.5, 0.5, 0, 0, 1)
    quad(0.1, 0.9, 0.0, 1, 1, 0)  # nearer than blue: covers it
    glClear(GL_COLOR_BUFFER_BIT)  # the colors go, the depths stay
    quad(-0.95, 0.95, 0.25, 1, 0, 1)  # shows only where nothing nearer was drawn

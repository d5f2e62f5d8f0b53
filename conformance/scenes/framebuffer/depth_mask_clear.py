"""With glDepthMask(GL_FALSE), glClear leaves the depth buffer: old depths still hide."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48


def quad(x0, x1, z, r, g, b):
    glColor3f(r, g, b)
    glBegin(GL_QUADS)
    glVertex3f(x0, -0.7, z)
    glVertex3f(x1, -0.7, z)
    glVertex3f(x1, 0.7, z)
    glVertex3f(x0, 0.7, z)
    glEnd()


def draw():
    glEnable(GL_DEPTH_TEST)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    quad(-0.6, 0.6, -0.2, 1, 0, 0)
    glDepthMask(GL_FALSE)
    glClearColor(0.1, 0.2, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glDepthMask(GL_TRUE)
    quad(-0.9, 0.9, 0.3, 0, 0.7, 1)

"""glDepthMask(GL_FALSE): a triangle drawn without writing depth does not hide later ones."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glDepthMask(GL_FALSE)
    glColor3f(1, 1, 0)
    glBegin(GL_TRIANGLES)
    glVertex3f(-0.9, -0.9, -0.5)
    glVertex3f(0.9, -0.9, -0.5)
    glVertex3f(0.0, 0.9, -0.5)
    glEnd()
    glDepthMask(GL_TRUE)
    glColor3f(0, 0.6, 1)
    glBegin(GL_TRIANGLES)
    glVertex3f(-0.9, 0.9, 0.3)
    glVertex3f(0.9, 0.9, 0.3)
    glVertex3f(0.0, -0.9, 0.3)
    glEnd()
    # Behind the blue triangle, in front of the yellow one's unwritten depth.
    glColor3f(1, 0, 0.5)
    glBegin(GL_QUADS)
    glVertex3f(-0.5, -0.5, 0.6)
    glVertex3f(0.5, -0.5, 0.6)
    glVertex3f(0.5, 0.5, 0.6)
    glVertex3f(-0.5, 0.5, 0.6)
    glEnd()

"""glClearDepth(0.5): only fragments nearer than half-way pass GL_LESS after the clear."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48


def draw():
    glClearColor(0.1, 0.1, 0.3, 1)
    glClearDepth(0.5)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 1, 1)
    glVertex3f(-0.95, -0.9, -1.0)
    glColor3f(1, 0, 0)
    glVertex3f(0.95, -0.9, 1.0)
    glColor3f(0, 1, 0)
    glVertex3f(0.0, 0.95, 0.2)
    glEnd()

"""glLoadMatrixf and glMultMatrixd with shear and projective matrices, column-major."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 64


def quad():
    glBegin(GL_QUADS)
    glColor3f(1, 0, 0)
    glVertex2f(-0.5, -0.5)
    glColor3f(0, 1, 0)
    glVertex2f(0.5, -0.5)
    glColor3f(0, 0, 1)
    glVertex2f(0.5, 0.5)
    glColor3f(1, 1, 1)
    glVertex2f(-0.5, 0.5)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    # Column-major: the fourth column (translation) is the last four numbers.
    glLoadMatrixf([0.6, 0.0, 0, 0, 0.35, 0.6, 0, 0, 0, 0, 1, 0, -0.45, 0.3, 0, 1])
    quad()
    glLoadIdentity()
    glTranslatef(0.45, -0.3, 0)
    # A projective matrix: w grows with x, so the quad is a trapezoid.
    glMultMatrixd([0.7, 0.0, 0, 0.8, 0.0, 0.7, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
    quad()

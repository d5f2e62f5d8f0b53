"""Convention: the module tree. Programs call entry points through ``OpenGL.raw.GL`` (the
unwrapped functions, one module per GL version) next to the wrapped ones."""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.raw.GL.VERSION.GL_1_0 import glColor3f as rawColor3f
from OpenGL.raw.GL.VERSION.GL_1_0 import glVertex2f as rawVertex2f


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    rawColor3f(1.0, 0.2, 0.2)
    rawVertex2f(-0.8, -0.8)
    rawColor3f(0.2, 1.0, 0.2)
    rawVertex2f(0.8, -0.8)
    rawColor3f(0.2, 0.2, 1.0)
    rawVertex2f(0.0, 0.8)
    glEnd()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"OpenGL.raw.GL")
glutDisplayFunc(display)
glutMainLoop()

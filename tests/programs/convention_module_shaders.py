"""Convention: the module tree. Programs import ``OpenGL.GL.shaders`` and fall back to the
fixed-function path when the GL has no shader objects (``if not glUseProgram``)."""

import sys

from OpenGL.GL import *
from OpenGL.GL.shaders import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"OpenGL.GL.shaders")
glutDisplayFunc(display)
glutMainLoop()

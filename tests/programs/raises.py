"""A GLUT program whose display callback raises: glemu run shows its traceback, status 1."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    raise ValueError("boom from display")


glutInit()
glutCreateWindow(b"raises")
glutDisplayFunc(display)
glutMainLoop()

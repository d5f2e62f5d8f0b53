"""A GLUT program calling a GL command glemu does not implement (glAccum)."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glAccum(GL_LOAD, 1.0)
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM)
glutCreateWindow(b"unimplemented")
glutDisplayFunc(display)
glutMainLoop()

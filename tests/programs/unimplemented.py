"""A GLUT program calling a GL command glemu does not implement (glActiveTexture)."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glActiveTexture(GL_TEXTURE0)
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutCreateWindow(b"unimplemented")
glutDisplayFunc(display)
glutMainLoop()

"""PyOpenGL's ERROR_CHECKING switch, set before OpenGL.GL is imported: a bad call raises
nothing, and glGetError still reports it, which this program draws."""

import OpenGL

OpenGL.ERROR_CHECKING = False

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glEnable(0x1234)  # an invalid enum: no GLError with checking off
    error = glGetError()
    if error == GL_INVALID_ENUM:
        glClearColor(0.0, 0.5, 0.2, 1.0)
    else:
        glClearColor(0.6, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 1.0, 1.0)
    glVertex2f(-0.5, -0.5)
    glVertex2f(0.5, -0.5)
    glVertex2f(0.0, 0.6)
    glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"error checking off")
glutDisplayFunc(display)
glutMainLoop()

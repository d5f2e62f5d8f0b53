"""Convention: ``glColor3f(r, g, b, a)``: course programs pass an alpha to the 3-component
call, and PyOpenGL (3.1 and 4.0) hands the extra trailing argument to ctypes, which passes
an int on and the C function ignores it. (A float there fails under PyOpenGL: ctypes
cannot convert it, "Don't know how to convert parameter 4".)"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    glColor3f(1.0, 0.0, 0.0, 1)
    glVertex2f(-0.8, -0.8)
    glColor3f(0.0, 1.0, 0.0, 0)
    glVertex2f(0.8, -0.8)
    glColor3f(0.0, 0.0, 1.0, 1)
    glVertex2f(0.8, 0.8)
    glColor3f(1.0, 1.0, 0.0, 0)
    glVertex2f(-0.8, 0.8)
    glEnd()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"extra arguments")
glutDisplayFunc(display)
glutMainLoop()

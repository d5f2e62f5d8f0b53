"""Convention: the module tree. Programs import ``OpenGL.GLE`` (the GLE tubing library)
along with the rest and never call it."""

import sys

from OpenGL.GL import *
from OpenGL.GLE import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.2, 0.8, 1.0)
    glutWireCube(1.0)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"OpenGL.GLE")
glMatrixMode(GL_PROJECTION)
gluPerspective(40.0, 1.0, 1.0, 10.0)
glMatrixMode(GL_MODELVIEW)
gluLookAt(2.0, 1.5, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
glutDisplayFunc(display)
glutMainLoop()

"""Convention: the module tree. Programs import ctypes types and constants from
``OpenGL.constants`` (GLfloat, GL_TRUE) to build the arrays they pass."""

import sys

from OpenGL.constants import GL_TRUE, GLfloat
from OpenGL.GL import *
from OpenGL.GLUT import *

vec4 = GLfloat * 4


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidTorus(0.2, 0.6, 12, 24)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(80, 60)
glutCreateWindow(b"OpenGL.constants")
glLightfv(GL_LIGHT0, GL_POSITION, vec4(1.0, 1.0, 1.0, 0.0))
glLightfv(GL_LIGHT0, GL_DIFFUSE, vec4(0.3, 1.0, 0.6, 1.0))
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_DEPTH_TEST)
glDepthMask(GL_TRUE)
glutDisplayFunc(display)
glutMainLoop()

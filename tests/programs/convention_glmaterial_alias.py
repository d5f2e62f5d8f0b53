"""Convention: PyOpenGL's suffix-less ``glMaterial`` (the alias of glMaterialfv, and of
glMaterialf for a single value), as lighting course programs call it."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMaterial(GL_FRONT, GL_AMBIENT, (0.1, 0.1, 0.3, 1.0))
    glMaterial(GL_FRONT, GL_DIFFUSE, (0.2, 0.4, 1.0, 1.0))
    glMaterial(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterial(GL_FRONT, GL_SHININESS, 40)
    glutSolidTeapot(0.5)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(96, 72)
glutCreateWindow(b"glMaterial")
init()
glutDisplayFunc(display)
glutMainLoop()

"""Convention: ``glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1))`` with three values: PyOpenGL
passes the three and the GL reads four; on Mesa the programs draw as if the missing values
were 0 (a directional light here)."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.9, 0.4))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.1, 0.1, 0.1))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidSphere(0.7, 20, 16)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(80, 80)
glutCreateWindow(b"short arrays")
init()
glutDisplayFunc(display)
glutMainLoop()

"""A program with seeded randomness: glemu must not draw from the global generators."""

import random

import numpy
from OpenGL.GL import *
from OpenGL.GLUT import *

random.seed(5)
numpy.random.seed(5)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glutSolidTeapot(0.5)
    glutWireSphere(0.7, 8, 6)
    glutSolidTorus(0.1, 0.8, 6, 12)
    print("draws", random.random(), numpy.random.random())
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(32, 32)
glutCreateWindow(b"seeded")
glutDisplayFunc(display)
glutMainLoop()

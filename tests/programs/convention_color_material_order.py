"""Convention (Mesa's pixels): the Red Book's colormat pattern sets the material's diffuse
colour, then glColorMaterial and glEnable(GL_COLOR_MATERIAL), and draws without a glColor
call. Mesa draws with the material's diffuse until the next glColor; the program's author
saw that image."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glShadeModel(GL_SMOOTH)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 1.0, 0.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glutSolidSphere(0.8, 20, 16)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(80, 80)
glutCreateWindow(b"colormat")
init()
glutDisplayFunc(display)
glutMainLoop()

"""A lit sphere set up through OpenGL.constants (GLfloat_4, GL_TRUE) and a keyboard
callback comparing keys with OpenGL._bytes.as_8_bit, as older PyOpenGL programs do."""

import sys

from OpenGL._bytes import as_8_bit
from OpenGL.constants import GL_TRUE, GLfloat, GLfloat_4
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

vec4 = GLfloat_4


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLightfv(GL_LIGHT0, GL_POSITION, vec4(1.0, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, vec4(0.2, 0.6, 0.9, 1.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, vec4(1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, GLfloat(40.0).value)
    glutSolidSphere(1.0, 24, 16)
    glutSwapBuffers()


def keyboard(key, x, y):
    if key == as_8_bit("q"):
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(100, 100)
glutCreateWindow(as_8_bit("constants and bytes"))
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_DEPTH_TEST)
glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
glMatrixMode(GL_PROJECTION)
gluPerspective(40.0, 1.0, 1.0, 10.0)
glMatrixMode(GL_MODELVIEW)
gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()

"""A course-style GLUT program that never imports sys, os or ctypes: it relies on
`from OpenGL.GLUT import *` binding them, as PyOpenGL's does (glutInit(sys.argv))."""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SIDES = ctypes.sizeof(GLfloat) + 2  # a hexagon


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1.0, 0.6, 0.1)
    glVertex2f(0.0, 0.0)
    for i in range(SIDES + 1):
        glColor3f(0.2, 0.4 + 0.5 * (i % 2), 0.9)
        angle = 6.283185307179586 * i / SIDES
        glVertex2f(0.8 * math.cos(angle), 0.8 * math.sin(angle))
    glEnd()
    glutSwapBuffers()


import math  # after the GL imports, as such programs often do

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(120, 90)
glutCreateWindow(os.path.basename(sys.argv[0]).encode())
glClearColor(0.1, 0.1, 0.2, 1.0)
glMatrixMode(GL_PROJECTION)
gluOrtho2D(-1.2, 1.2, -0.9, 0.9)
glMatrixMode(GL_MODELVIEW)
glutDisplayFunc(display)
glutMainLoop()

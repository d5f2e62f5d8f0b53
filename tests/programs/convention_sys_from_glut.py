"""Convention: ``from OpenGL.GLUT import *`` binds ``sys`` in the program (PyOpenGL's GLUT
module imports it at its top), and many course programs then call ``glutInit(sys.argv)``
without importing sys themselves."""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 0.5, 0.0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.8, -0.8)
    glVertex2f(0.8, -0.6)
    glVertex2f(0.0, 0.8)
    glEnd()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(80, 60)
glutCreateWindow(b"sys from GLUT")
glutDisplayFunc(display)
glutMainLoop()

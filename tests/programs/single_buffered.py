"""A single-buffered GLUT program: its frame ends at glFlush."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClearColor(0.0, 0.5, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 1, 0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.8, -0.8)
    glVertex2f(0.8, -0.8)
    glVertex2f(0.0, 0.8)
    glEnd()
    glFlush()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(50, 40)
glutCreateWindow(b"single")
glutDisplayFunc(display)
glutMainLoop()

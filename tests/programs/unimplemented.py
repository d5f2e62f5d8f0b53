"""A GLUT program calling a GL command glemu does not implement (glGenProgramsARB)."""

from OpenGL.GL import *
from OpenGL.GL.ARB.vertex_program import glGenProgramsARB
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glGenProgramsARB(1)
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutCreateWindow(b"unimplemented")
glutDisplayFunc(display)
glutMainLoop()

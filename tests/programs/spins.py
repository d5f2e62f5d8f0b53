"""A GLUT program that redraws for ever without swapping: stopped by the frame limit."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)  # and no glutSwapBuffers


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(16, 16)
glutCreateWindow(b"spins")
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()

"""Drawing through PyOpenGL's raw entry points (OpenGL.raw.GL.VERSION.GL_1_0,
OpenGL.raw.GLU, OpenGL.raw.GLUT.constants), in a program that also imports OpenGL.GLE
and OpenGL.GL.shaders without using them, as programs copied from larger ones do.
glBegin and glEnd are OpenGL.GL's: PyOpenGL 3.1 checks errors after each raw call, and
its raw glBegin/glEnd do not stop that between them (the raw glEnd then raises 1282)."""

import sys

import OpenGL.GLE  # noqa: F401 - imported, never used
from OpenGL.GL import glBegin, glEnd, shaders  # noqa: F401 - shaders: never used
from OpenGL.GLUT import *
from OpenGL.raw.GL.VERSION.GL_1_0 import (
    GL_COLOR_BUFFER_BIT,
    GL_QUADS,
    GL_TRIANGLES,
    glClear,
    glClearColor,
    glColor3f,
    glVertex2f,
)
from OpenGL.raw.GLU import gluOrtho2D
from OpenGL.raw.GLUT.constants import GLUT_DOUBLE, GLUT_RGB


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.9, 0.2, 0.3)
    glBegin(GL_QUADS)
    for x, y in ((1, 1), (6, 1), (6, 5), (1, 5)):
        glVertex2f(x, y)
    glEnd()
    glColor3f(0.2, 0.8, 0.4)
    glBegin(GL_TRIANGLES)
    for x, y in ((4, 2), (9, 3), (5, 7)):
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(100, 80)
glutCreateWindow(b"raw, GLE and shaders")
glClearColor(1.0, 1.0, 0.9, 1.0)
gluOrtho2D(0.0, 10.0, 0.0, 8.0)
glutDisplayFunc(display)
glutMainLoop()

"""A GLUT program passing a string where GLUT wants a number."""

from OpenGL.GLUT import *

glutInit()
glutInitWindowSize("wide", 100)

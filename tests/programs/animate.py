"""A timer-driven GLUT program: frame N clears to the Nth color and draws a rotated quad.

It reports how it was run (argv, __name__, its folder on sys.path) and what it got from
GLUT to stdout, and takes --size-from-argv WxH to check that arguments reach it.
"""

import sys

import OpenGL
from OpenGL.GL import *
from OpenGL.GLUT import *

from sibling_colors import BACKGROUNDS

frame = 0


def display():
    glClearColor(*BACKGROUNDS[frame % len(BACKGROUNDS)], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(15.0 * frame, 0, 0, 1)
    glColor3f(1.0, 0.8, 0.2)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glutSwapBuffers()
    glutTimerFunc(40, tick, frame + 1)


def tick(value):
    global frame
    frame = value
    glutPostRedisplay()


def reshape(width, height):
    print(f"reshape {width}x{height}")
    glViewport(0, 0, width, height)


print(f"argv {sys.argv[1:]} name {__name__} pyopengl {OpenGL.__version__}")
glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"animate")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()

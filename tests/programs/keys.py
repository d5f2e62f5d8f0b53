"""An interactive GLUT program: keys change the color, arrows move the square, q quits."""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

color = [1.0, 1.0, 1.0]
offset = [0.0, 0.0]


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(*color)
    x, y = offset
    glRectf(x - 0.25, y - 0.25, x + 0.25, y + 0.25)
    glutSwapBuffers()


def keyboard(key, x, y):
    print(f"key {key!r}")
    if key == b"q":
        sys.exit(0)
    color[:] = {b"r": [1, 0, 0], b"g": [0, 1, 0], b"b": [0, 0, 1]}.get(key, color)
    glutPostRedisplay()


def special(key, x, y):
    print(f"special {key}")
    if key == GLUT_KEY_LEFT:
        offset[0] -= 0.5
    elif key == GLUT_KEY_UP:
        offset[1] += 0.5
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(40, 40)
glutCreateWindow(b"keys")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutMainLoop()

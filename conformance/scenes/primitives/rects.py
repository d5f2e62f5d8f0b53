"""glRect in its float, integer and vector forms, in pixel coordinates, with both corner orders."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glColor3f(1, 0, 0)
    glRectf(2.5, 2.5, 20.25, 14.75)
    glColor3f(0, 1, 0)
    glRecti(60, 4, 30, 20)  # corners given right to left: still filled
    glColor3f(0, 0, 1)
    glRectfv([10.0, 44.0], [40.5, 24.5])
    glColor3ub(255, 200, 40)
    glRectd(44.0, 30.0, 62.0, 46.0)

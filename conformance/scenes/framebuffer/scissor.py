"""glScissor with GL_SCISSOR_TEST: scissored clears of color and depth, then scissored draws."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 60


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_DEPTH_TEST)
    glBegin(GL_QUADS)
    glColor3f(0.3, 0.3, 0.3)
    for x, y in ((0, 0), (WIDTH, 0), (WIDTH, HEIGHT), (0, HEIGHT)):
        glVertex3f(x, y, -0.5)
    glEnd()
    glEnable(GL_SCISSOR_TEST)
    glScissor(6, 8, 30, 20)
    glClearColor(0.8, 0.3, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glScissor(44, -10, 50, 40)
    glClearColor(0.2, 0.7, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glScissor(20, 14, 44, 40)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0)
    glVertex3f(2, 2, 0)
    glColor3f(0, 1, 0)
    glVertex3f(78, 12, 0)
    glColor3f(0, 0, 1)
    glVertex3f(30, 58, 0)
    glEnd()
    glLineWidth(3)
    glBegin(GL_LINES)
    glColor3f(1, 1, 1)
    glVertex2f(2, 58)
    glVertex2f(78, 2)
    glEnd()

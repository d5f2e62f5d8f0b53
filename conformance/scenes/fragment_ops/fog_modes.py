"""The three fog modes on a perspective ground; flat triangles, lines and points fogged too."""

from OpenGL.GL import *
from OpenGL.GLU import *

MODES = [(GL_LINEAR, 0.0), (GL_EXP, 0.12), (GL_EXP2, 0.15)]
CELL = 64
WIDTH, HEIGHT = CELL * len(MODES), CELL


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, (0.6, 0.65, 0.7, 1.0))
    glFogf(GL_FOG_START, 2.0)
    glFogf(GL_FOG_END, 14.0)
    for column, (mode, density) in enumerate(MODES):
        glViewport(CELL * column, 0, CELL, CELL)
        glFogi(GL_FOG_MODE, mode)
        glFogf(GL_FOG_DENSITY, density)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(50, 1, 0.5, 30)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        gluLookAt(0, 1.5, 3, 0, 0, -4, 0, 1, 0)
        glShadeModel(GL_SMOOTH)
        glBegin(GL_QUADS)  # the ground, 1 to 18 units away
        glColor3f(0.9, 0.3, 0.2)
        glVertex3f(-4, -1, 2)
        glColor3f(0.2, 0.9, 0.3)
        glVertex3f(4, -1, 2)
        glColor3f(0.2, 0.3, 0.9)
        glVertex3f(4, -1, -15)
        glColor3f(0.9, 0.9, 0.2)
        glVertex3f(-4, -1, -15)
        glEnd()
        glShadeModel(GL_FLAT)
        glBegin(GL_TRIANGLES)  # flat, but fogged per fragment
        glColor3f(1, 1, 1)
        glVertex3f(-2, -0.5, 1)
        glVertex3f(-1, -0.5, -12)
        glVertex3f(-1.5, 1.5, -6)
        glEnd()
        glLineWidth(2)
        glBegin(GL_LINES)
        glColor3f(1, 0.5, 0)
        glVertex3f(1, 0, 1)
        glColor3f(0, 0.5, 1)
        glVertex3f(2, 0.5, -14)
        glEnd()
        glPointSize(4)
        glBegin(GL_POINTS)
        for i in range(6):
            glColor3f(1, 1, 0)
            glVertex3f(0.5, 1.0, 1 - 3 * i)
        glEnd()

"""Off-centre glOrtho and glFrustum projections of the same colored quad grid."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 48


def grid():
    glBegin(GL_QUADS)
    for j in range(4):
        for i in range(4):
            x, y = -1 + 0.5 * i, -1 + 0.5 * j
            glColor3f(i / 3, j / 3, 0.5)
            glVertex3f(x, y, -2)
            glVertex3f(x + 0.5, y, -2)
            glColor3f(1 - i / 3, 0.5, j / 3)
            glVertex3f(x + 0.5, y + 0.5, -2)
            glVertex3f(x, y + 0.5, -2)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glViewport(0, 0, 48, 48)
    glLoadIdentity()
    glOrtho(-0.8, 1.3, -1.2, 0.9, 0.5, 5)
    grid()
    glViewport(48, 0, 48, 48)
    glLoadIdentity()
    glFrustum(-0.6, 0.9, -0.8, 0.7, 1, 5)
    glMatrixMode(GL_MODELVIEW)
    glRotatef(20, 0, 1, 0)
    grid()

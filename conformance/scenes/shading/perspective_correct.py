"""Colors across a floor receding into the distance are interpolated perspective-correctly."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 72


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(70, WIDTH / HEIGHT, 0.1, 60)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(8, 0, 1, 0)
    glBegin(GL_QUADS)
    for i in range(4):
        x = -3 + 1.5 * i
        glColor3f(1, 0, 0)
        glVertex3f(x, -1, -0.5)
        glColor3f(0, 1, 0)
        glVertex3f(x + 1.5, -1, -0.5)
        glColor3f(0, 0, 1)
        glVertex3f(x + 1.5, -1, -40)
        glColor3f(1, 1, 1)
        glVertex3f(x, -1, -40)
    glEnd()

"""The same triangle in viewports smaller than the window, offset, and partly outside it."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 60


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for x, y, w, h in ((0, 0, 40, 30), (45, 5, 30, 50), (-20, 35, 50, 40), (60, -10, 40, 30)):
        glViewport(x, y, w, h)
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0, 0)
        glVertex2f(-1.2, -1)
        glColor3f(0, 1, 0)
        glVertex2f(1, -0.8)
        glColor3f(0, 0, 1)
        glVertex2f(0, 1.3)
        glEnd()

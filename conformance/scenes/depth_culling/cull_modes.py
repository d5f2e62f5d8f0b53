"""glCullFace (none, back, front, both) with glFrontFace CCW and CW, on CCW and CW triangles."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 48


def winding_pair(x):
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0.5, 0)  # counter-clockwise on screen
    glVertex2f(x - 0.09, -0.9)
    glVertex2f(x + 0.09, -0.9)
    glVertex2f(x, -0.1)
    glColor3f(0, 0.5, 1)  # clockwise
    glVertex2f(x - 0.09, 0.1)
    glVertex2f(x, 0.9)
    glVertex2f(x + 0.09, 0.1)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    x = -0.85
    for front in (GL_CCW, GL_CW):
        glFrontFace(front)
        for cull in (None, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK):
            if cull is None:
                glDisable(GL_CULL_FACE)
            else:
                glEnable(GL_CULL_FACE)
                glCullFace(cull)
            winding_pair(x)
            x += 0.24

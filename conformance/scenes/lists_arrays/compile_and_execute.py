"""GL_COMPILE_AND_EXECUTE draws while compiling; glCallLists replays by glListBase offsets."""

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-0.8, 0, 0)
    base = glGenLists(2)
    glNewList(base, GL_COMPILE_AND_EXECUTE)  # drawn once now, at x = -0.8
    glBegin(GL_QUADS)
    glColor3f(1, 0.5, 0)
    glVertex2f(-0.15, -0.6)
    glVertex2f(0.15, -0.6)
    glColor3f(0.2, 0.2, 1)
    glVertex2f(0.15, 0.6)
    glVertex2f(-0.15, 0.6)
    glEnd()
    glTranslatef(0.4, 0, 0)  # recorded too: each call moves on
    glEndList()
    glNewList(base + 1, GL_COMPILE)
    glColor3f(1, 1, 1)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.15, 0.7)
    glVertex2f(0.15, 0.7)
    glVertex2f(0, 0.95)
    glEnd()
    glEndList()
    glListBase(base)
    glCallLists([0, 1, 0, 0, 1])

"""glPushMatrix/glPopMatrix nesting rotations, translations and scales: a little orrery."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def square(r, g, b):
    glBegin(GL_QUADS)
    glColor3f(r, g, b)
    glVertex2f(-1, -1)
    glVertex2f(1, -1)
    glColor3f(r * 0.4, g * 0.4, b * 0.4)
    glVertex2f(1, 1)
    glVertex2f(-1, 1)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glScalef(0.1, 0.1, 1)
    glPushMatrix()
    glRotatef(20, 0, 0, 1)
    glScalef(1.5, 1.5, 1)
    square(1, 0.8, 0)
    glPopMatrix()
    for k in range(5):
        glPushMatrix()
        glRotatef(72 * k + 10, 0, 0, 1)
        glTranslatef(5.5, 0, 0)
        glPushMatrix()
        glRotatef(-30 * k, 0, 0, 1)
        glScalef(0.8, 0.5, 1)
        square(0.2, 0.5 + 0.1 * k, 1)
        glPopMatrix()
        glRotatef(45 * k, 0, 0, 1)
        glTranslatef(2.2, 0, 0)
        glScalef(0.35, 0.35, 1)
        square(1, 0.3, 0.3)
        glPopMatrix()

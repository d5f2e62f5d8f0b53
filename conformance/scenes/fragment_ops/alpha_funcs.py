"""Every glAlphaFunc function at four references on an alpha ramp; failures write no depth."""

from OpenGL.GL import *

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]
REFERENCES = [0.0, 0.3, 100.5 / 255, 0.75]
CELL_W, CELL_H = 32, 16
WIDTH, HEIGHT = CELL_W * len(FUNCS), CELL_H * len(REFERENCES)


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for row, reference in enumerate(REFERENCES):
        for column, func in enumerate(FUNCS):
            glViewport(CELL_W * column, CELL_H * row, CELL_W, CELL_H)
            glEnable(GL_ALPHA_TEST)
            glAlphaFunc(func, reference)
            glBegin(GL_QUADS)  # alpha 0 at the left to 1 at the right, near
            glColor4f(1, 0.5, 0, 0)
            glVertex3f(-1, -1, -0.5)
            glColor4f(0, 0.5, 1, 1)
            glVertex3f(1, -1, -0.5)
            glColor4f(0, 0.5, 1, 1)
            glVertex3f(1, 1, -0.5)
            glColor4f(1, 0.5, 0, 0)
            glVertex3f(-1, 1, -0.5)
            glEnd()
            glDisable(GL_ALPHA_TEST)
            glColor3f(0.2, 0.9, 0.2)  # farther: shows where the test wrote no depth
            glBegin(GL_TRIANGLES)
            glVertex3f(-1, -1, 0.5)
            glVertex3f(1, -1, 0.5)
            glVertex3f(0, 1, 0.5)
            glEnd()

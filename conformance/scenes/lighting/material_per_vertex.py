"""glMaterialfv between glBegin and glEnd: diffuse and specular change from vertex to vertex."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0, 0.5, 1, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 8)
    glTranslatef(0, 0, -4)
    glRotatef(-30, 1, 0, 0)
    glBegin(GL_TRIANGLE_STRIP)
    for i in range(9):
        x = -2 + 0.5 * i
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (i / 8, 0.3, 1 - i / 8, 1))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5 * (i % 2), 0.5 * (i % 2), 0.5 * (i % 2), 1))
        glNormal3f(0.3 * (i % 3 - 1), 0, 1)
        glVertex3f(x, -1, 0)
        glNormal3f(0, 0.4, 1)
        glVertex3f(x, 1, 0)
    glEnd()

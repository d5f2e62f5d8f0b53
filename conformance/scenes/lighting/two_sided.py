"""GL_LIGHT_MODEL_TWO_SIDE: an open tube seen inside and out, front and back materials differ."""

from math import cos, pi, sin

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.5, 1, 0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.1, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.5, 1.0, 1))
    glTranslatef(0, 0, -6)
    glRotatef(25, 1, 0, 0)
    glRotatef(-110, 0, 1, 0)
    # Three quarters of a cylinder round the y axis, counter-clockwise from outside; the gap
    # shows its inside, whose back faces are lit with the normals reversed.
    glBegin(GL_QUAD_STRIP)
    for i in range(19):
        angle = 1.5 * pi * i / 18
        glNormal3f(cos(angle), 0, sin(angle))
        glVertex3f(1.3 * cos(angle), -1.6, 1.3 * sin(angle))
        glVertex3f(1.3 * cos(angle), 1.6, 1.3 * sin(angle))
    glEnd()

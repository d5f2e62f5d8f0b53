"""Lit gluSphere, gluCylinder, gluDisk, gluPartialDisk under gluPerspective, gluLookAt."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 2, 9, 0, 0, 0, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)
    shapes = [
        ((-2.4, 1.1, 0), (0.9, 0.3, 0.2, 1), lambda: gluSphere(quadric, 1.0, 24, 16)),
        ((0, 1.1, 0), (0.2, 0.7, 0.3, 1), lambda: gluCylinder(quadric, 0.9, 0.0, 1.8, 20, 4)),
        ((2.4, 1.1, 0), (0.3, 0.4, 0.9, 1), lambda: gluCylinder(quadric, 0.7, 0.7, 1.5, 16, 3)),
        ((-1.3, -1.4, 0), (0.9, 0.8, 0.2, 1), lambda: gluDisk(quadric, 0.3, 1.0, 20, 3)),
        (
            (1.3, -1.4, 0),
            (0.8, 0.3, 0.8, 1),
            lambda: gluPartialDisk(quadric, 0.2, 1.1, 18, 2, 30, 250),
        ),
    ]
    for position, color, shape in shapes:
        glPushMatrix()
        glTranslatef(*position)
        glRotatef(-60, 1, 0, 0)
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color)
        shape()
        glPopMatrix()
    gluDeleteQuadric(quadric)

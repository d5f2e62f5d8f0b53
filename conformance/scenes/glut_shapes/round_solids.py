"""Lit glutSolidTorus, glutSolidSphere, glutSolidCone and glutSolidCylinder in perspective."""

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -8)
    glRotatef(15, 1, 0, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 25)
    shapes = [
        ((-1.7, 1.1, 0), (0.9, 0.3, 0.2, 1), lambda: glutSolidTorus(0.3, 0.8, 12, 24)),
        ((1.7, 1.1, 0), (0.2, 0.7, 0.3, 1), lambda: glutSolidSphere(0.9, 20, 14)),
        ((-1.7, -1.6, 0), (0.3, 0.4, 0.9, 1), lambda: glutSolidCone(0.8, 1.6, 16, 4)),
        ((1.7, -1.6, 0), (0.9, 0.8, 0.2, 1), lambda: glutSolidCylinder(0.6, 1.4, 14, 3)),
    ]
    for position, color, shape in shapes:
        glPushMatrix()
        glTranslatef(*position)
        glRotatef(-70, 1, 0, 0)
        glRotatef(20, 0, 1, 0)
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color)
        shape()
        glPopMatrix()

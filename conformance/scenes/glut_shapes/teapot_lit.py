"""Lit glutSolidTeapot (two lights, specular) under glFrustum, smooth-shaded and depth-tested."""

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, -0.15, -4)
    glRotatef(25, 1, 0, 0)
    glRotatef(-35, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (3, 4, 5, 0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-4, 1, 2, 1))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.3, 0.6, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.5, 0.2, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    glutSolidTeapot(1.0)

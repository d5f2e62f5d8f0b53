"""Specular highlights (Blinn's N.H) for shininess 0, 5, 30 and 128 on four spheres."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 128, 40


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-4, 4, -1.25, 1.25, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.1, 0.3, 0.7, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    for i, shininess in enumerate((0, 5, 30, 128)):
        glMaterialf(GL_FRONT, GL_SHININESS, shininess)
        glPushMatrix()
        glTranslatef(-3 + 2 * i, 0, 0)
        glRotatef(-90, 1, 0, 0)
        sphere(0.95, 32, 20)
        glPopMatrix()

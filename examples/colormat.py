"""Color material: glColor drives one material property per row, across a grid of spheres.

Row by row (top to bottom) glColorMaterial tracks GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE,
GL_SPECULAR and GL_EMISSION; along each row the color goes round the hue circle. The
properties not tracked keep the material set before.
"""

import colorsys
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

MODES = [GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION]
COLUMNS = 6


def init():
    glClearColor(0.05, 0.05, 0.05, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for row, mode in enumerate(MODES):
        glDisable(GL_COLOR_MATERIAL)
        glMaterialfv(GL_FRONT, GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
        glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
        glMaterialfv(GL_FRONT, GL_EMISSION, (0.0, 0.0, 0.0, 1.0))
        glMaterialf(GL_FRONT, GL_SHININESS, 25.0)
        glColorMaterial(GL_FRONT, mode)
        glEnable(GL_COLOR_MATERIAL)
        for column in range(COLUMNS):
            red, green, blue = colorsys.hsv_to_rgb(column / COLUMNS, 0.8, 0.9)
            glColor3f(red, green, blue)
            glPushMatrix()
            glTranslatef(1.0 + 2.0 * column, 7.0 - 2.0 * row, 0.0)
            glutSolidSphere(0.8, 24, 16)
            glPopMatrix()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 2.0 * COLUMNS, 0.0, 2.0 * len(MODES), -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(360, 240)
glutCreateWindow(b"colormat")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

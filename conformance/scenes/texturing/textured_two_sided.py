"""Textured open cylinders with two-sided lighting, seen inside and out, smooth and flat shaded."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, checkerboard, new_texture

CELL = 64
WIDTH, HEIGHT = CELL * 2, CELL


def draw():
    begin_frame((0.1, 0.1, 0.15, 1), GL_MODULATE, depth=True)
    new_texture(checkerboard(16, 16, 4, second=(40, 150, 90, 255)), (GL_LINEAR, GL_LINEAR))
    glMatrixMode(GL_PROJECTION)
    gluPerspective(45, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 2.5, 4, 0, 0, 0, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1.0, 0.8, 0.6, 1))
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, (0.5, 0.6, 1.0, 1))
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    for column, shading in enumerate([GL_SMOOTH, GL_FLAT]):
        glViewport(CELL * column, 0, CELL, CELL)
        glShadeModel(shading)
        glPushMatrix()
        glRotatef(-90, 1, 0, 0)
        glTranslatef(0, 0, -0.8)
        gluCylinder(quadric, 1.0, 0.7, 1.6, 16, 3)
        glPopMatrix()
    gluDeleteQuadric(quadric)

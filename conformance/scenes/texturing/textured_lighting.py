"""Lit textured spheres: GL_MODULATE, single and separate specular color, DECAL and REPLACE."""

from OpenGL.GL import *

from shapes import perspective, sphere
from texture_images import begin_frame, checkerboard, new_texture

CELL = 64
WIDTH, HEIGHT = CELL * 4, CELL
# Each sphere: the environment, the light model's color control.
CELLS = [
    (GL_MODULATE, GL_SINGLE_COLOR),
    (GL_MODULATE, GL_SEPARATE_SPECULAR_COLOR),
    (GL_DECAL, GL_SEPARATE_SPECULAR_COLOR),
    (GL_REPLACE, GL_SINGLE_COLOR),
]


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), depth=True)
    image = checkerboard(16, 16, 4, (255, 255, 255, 255), (40, 160, 60, 120))
    new_texture(image, (GL_LINEAR, GL_LINEAR))
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.5, 0, 0, 0.5))
    glTexGenfv(GL_T, GL_OBJECT_PLANE, (0, 0.5, 0.3, 0.5))
    glMatrixMode(GL_PROJECTION)
    perspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -4)
    glRotatef(-20, 1, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 0.8, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.6, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    for column, (mode, control) in enumerate(CELLS):
        glViewport(CELL * column, 0, CELL, CELL)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
        sphere(1.1, 20, 14)

"""OBJECT_LINEAR and EYE_LINEAR texgen on s, t and q, eye planes set under different modelviews."""

from OpenGL.GL import *

from shapes import perspective, sphere
from texture_images import begin_frame, cell_viewport, checkerboard, new_texture

CELL = 64
WIDTH, HEIGHT = CELL * 3, CELL * 2
S_PLANE, T_PLANE = (1.5, 0.0, 0.5, 0.5), (0.0, 1.5, 0.3, 0.5)


def generate(mode, coordinates):
    for coordinate, capability in coordinates:
        glTexGeni(coordinate, GL_TEXTURE_GEN_MODE, mode)
        glEnable(capability)


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_REPLACE, depth=True)
    new_texture(checkerboard(16, 16, 4, (250, 250, 250, 255), (220, 60, 30, 255)))
    glMatrixMode(GL_PROJECTION)
    perspective(45, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    st = [(GL_S, GL_TEXTURE_GEN_S), (GL_T, GL_TEXTURE_GEN_T)]
    q = [(GL_Q, GL_TEXTURE_GEN_Q)]
    for k in range(6):
        cell_viewport(k, 3, CELL)
        glLoadIdentity()
        if k == 2:
            glRotatef(40, 0, 0, 1)  # the eye planes are taken through this modelview
        glTexGenfv(GL_S, GL_OBJECT_PLANE, S_PLANE)
        glTexGenfv(GL_T, GL_OBJECT_PLANE, T_PLANE)
        glTexGenfv(GL_S, GL_EYE_PLANE, S_PLANE)
        glTexGenfv(GL_T, GL_EYE_PLANE, T_PLANE)
        glTexGenfv(GL_Q, GL_OBJECT_PLANE, (0, 0, 0.4, 1))
        glTexGenfv(GL_Q, GL_EYE_PLANE, (0, 0.3, 0.2, 2))
        glLoadIdentity()
        glTranslatef(0, 0, -4)
        glRotatef(30 + 20 * k, 1, 1, 0)
        if k in (0, 3):
            generate(GL_OBJECT_LINEAR, st + q * (k == 3))
        elif k in (1, 2, 5):
            generate(GL_EYE_LINEAR, st + q * (k == 5))
        else:  # s generated, t given
            generate(GL_OBJECT_LINEAR, st[:1])
            glTexCoord2f(0, 0.3)
        sphere(1.2, 16, 12)
        for capability in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_Q):
            glDisable(capability)

"""SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP texgen on s and t of a 2D texture: spheres and tori."""

from math import cos, pi, sin

from OpenGL.GL import *

from shapes import perspective, sphere
from texture_images import begin_frame, gradient, new_texture

MODES = [GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP]
CELL = 64
WIDTH, HEIGHT = CELL * len(MODES), CELL * 2


def torus(inner, outer, sides, rings):
    for i in range(rings):
        glBegin(GL_QUAD_STRIP)
        for j in range(sides + 1):
            for ring in (i + 1, i):
                theta, phi = 2 * pi * ring / rings, 2 * pi * j / sides
                nx, ny, nz = cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi)
                glNormal3f(nx, ny, nz)
                radius = outer + inner * cos(phi)
                glVertex3f(radius * cos(theta), radius * sin(theta), inner * nz)
        glEnd()


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_REPLACE, depth=True)
    image = gradient(16, 16)
    image[::4, :] = (255, 255, 255, 255)  # grid lines
    image[:, ::4] = (255, 255, 255, 255)
    new_texture(image, (GL_LINEAR, GL_LINEAR))
    glMatrixMode(GL_PROJECTION)
    perspective(45, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    for column, mode in enumerate(MODES):
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode)
        for row in range(2):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glLoadIdentity()
            glTranslatef(0.3 * row, 0, -4)
            glRotatef(50, 1, 0.5, 0)
            if row:
                sphere(1.2, 20, 14)
            else:
                torus(0.45, 0.9, 12, 20)

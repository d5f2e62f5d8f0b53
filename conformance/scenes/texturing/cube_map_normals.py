"""Cube faces textured by NORMAL_MAP texgen, and directions given across face edges."""

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import gluPerspective
from OpenGL.GLUT import glutSolidCube, glutSolidTeapot

from texture_images import begin_frame

WIDTH, HEIGHT = 128, 96


def draw():
    begin_frame((0.2, 0.2, 0.2, 1), GL_REPLACE, depth=True, texture=GL_TEXTURE_CUBE_MAP)
    rng = np.random.default_rng(9)
    glBindTexture(GL_TEXTURE_CUBE_MAP, 1)
    for k in range(6):
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, GL_RGBA, 8, 8, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, rng.integers(0, 256, (8, 8, 4), np.uint8))  # fmt: skip
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_REPEAT)  # (llvmpipe: edge)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glEnable(cap)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glPushMatrix()
    glTranslatef(-1.2, 0.3, 0)
    glRotatef(30, 1, 1, 0)
    glutSolidCube(1.4)
    glPopMatrix()
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glPushMatrix()
    glTranslatef(1.1, 0.2, 0)
    glRotatef(-20, 0, 1, 0)
    glutSolidTeapot(0.8)
    glPopMatrix()
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glDisable(cap)
    # directions given: a strip across the -Z, +X and +Z faces, magnified, linear
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBegin(GL_QUAD_STRIP)
    for k in range(7):
        angle = -1.2 + 0.4 * k
        glTexCoord3f(np.sin(angle), -0.4, -np.cos(angle))
        glVertex2f(-0.9 + 0.3 * k, -0.95)
        glTexCoord3f(np.sin(angle), 0.4, -np.cos(angle))
        glVertex2f(-0.9 + 0.3 * k, -0.6)
    glEnd()
    glDisable(GL_TEXTURE_CUBE_MAP)

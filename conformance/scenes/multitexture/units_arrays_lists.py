"""Per-unit texture coordinate arrays (glClientActiveTexture) and multitexture display lists."""

import numpy as np
from OpenGL.GL import *

from texture_images import checkerboard, gradient, unit_texture

WIDTH, HEIGHT = 128, 64

POSITIONS = np.array([(-0.9, -0.9), (0.9, -0.9), (0.9, 0.9), (-0.9, 0.9)], np.float32)
UNIT0 = np.array([(0, 0), (3, 0), (3, 3), (0, 3)], np.float32)
UNIT1 = np.array([(0, 0, 0, 1), (0.5, 0, 0, 0.5), (1, 1, 0, 1), (0, 0.5, 0, 0.5)], np.float32)


def draw():
    glClearColor(0.1, 0.2, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    unit_texture(0, checkerboard(8, 8, 4), (GL_LINEAR, GL_LINEAR))
    unit_texture(1, gradient(8, 8), (GL_LINEAR, GL_LINEAR))
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
    # Left: arrays, one per unit, the client active unit switched between the pointers.
    glViewport(0, 0, 64, 64)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, POSITIONS)
    glClientActiveTexture(GL_TEXTURE0)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glTexCoordPointer(2, GL_FLOAT, 0, UNIT0)
    glClientActiveTexture(GL_TEXTURE1)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glTexCoordPointer(4, GL_FLOAT, 0, UNIT1)
    glColor3f(0.6, 0.6, 0.9)
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, np.array([0, 1, 2, 0, 2, 3], np.uint32))
    glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glClientActiveTexture(GL_TEXTURE0)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    # Right: the same quad from a display list, which also switches the active unit.
    glNewList(1, GL_COMPILE)
    glActiveTexture(GL_TEXTURE1)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glBegin(GL_QUADS)
    for position, first, second in zip(POSITIONS, UNIT0, UNIT1, strict=True):
        glMultiTexCoord2fv(GL_TEXTURE0, first)
        glMultiTexCoord4fv(GL_TEXTURE1, second)
        glVertex2fv(position)
    glEnd()
    glEndList()
    glActiveTexture(GL_TEXTURE0)
    glViewport(64, 0, 64, 64)
    glCallList(1)

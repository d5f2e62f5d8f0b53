"""glPushAttrib and glPopAttrib of texture and enable state across units, drawn after each."""

from OpenGL.GL import *

from texture_images import checkerboard, gradient, unit_texture

CELL = 40
WIDTH, HEIGHT = CELL * 4, CELL


def _quad(column):
    glViewport(column * CELL, 0, CELL, CELL)
    glBegin(GL_QUADS)
    for s, t in [(0, 0), (1, 0), (1, 1), (0, 1)]:
        glMultiTexCoord2f(GL_TEXTURE0, s * 2, t * 2)
        glMultiTexCoord2f(GL_TEXTURE1, s, t)
        glVertex2f(2 * s - 1, 2 * t - 1)
    glEnd()


def draw():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    unit_texture(0, checkerboard(8, 8, 4))
    unit_texture(1, gradient(8, 8))
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)
    _quad(0)
    glPushAttrib(GL_TEXTURE_BIT)
    glActiveTexture(GL_TEXTURE0)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glActiveTexture(GL_TEXTURE1)
    glDisable(GL_TEXTURE_2D)
    _quad(1)  # unit 0 replacing, unit 1 off
    glPopAttrib()  # back to unit 1 active, both on, unit 0 modulating
    glPushAttrib(GL_ENABLE_BIT)
    glActiveTexture(GL_TEXTURE0)
    glDisable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)  # not in the enable group
    _quad(2)  # unit 1 alone
    glPopAttrib()
    _quad(3)  # both again, unit 0 decaling

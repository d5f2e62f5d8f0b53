"""glPushAttrib and glPopAttrib of GL_TEXTURE_BIT and GL_ENABLE_BIT around texture changes."""

from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, new_texture, random_image, textured_square

CELL = 32
WIDTH, HEIGHT = CELL * 5, CELL


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_MODULATE)
    first = new_texture(checkerboard(8, 8, 4, second=(40, 90, 220, 255)))
    second = new_texture(random_image(4, 4, 4, seed=3), (GL_LINEAR, GL_LINEAR))
    glBindTexture(GL_TEXTURE_2D, first)
    glColor3f(1, 0.7, 0.7)
    glViewport(0, 0, CELL, CELL)
    textured_square()
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT)
    glBindTexture(GL_TEXTURE_2D, second)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glViewport(CELL, 0, CELL, CELL)
    textured_square(-0.5, 0, 1.5, 1)
    glDisable(GL_TEXTURE_2D)
    glViewport(2 * CELL, 0, CELL, CELL)
    textured_square()
    glPopAttrib()  # the first texture, MODULATE, texturing enabled again
    glViewport(3 * CELL, 0, CELL, CELL)
    textured_square()
    glBindTexture(GL_TEXTURE_2D, second)  # its wrap mode as it was before the push
    glViewport(4 * CELL, 0, CELL, CELL)
    textured_square(-0.5, 0, 1.5, 1)

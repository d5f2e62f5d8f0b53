"""glCopyTexImage2D and glCopyTexSubImage2D of what the scene drew first, then drawn with them."""

from OpenGL.GL import *

from shapes import colored_square
from texture_images import begin_frame, textured_square

WIDTH, HEIGHT = 128, 128


def draw():
    begin_frame((0.1, 0.1, 0.3, 1), texture=None)
    # A picture in the lower left 32x32 pixels, to be copied.
    glViewport(0, 0, 32, 32)
    colored_square([(1, 0, 0, 1), (0, 1, 0, 0.5), (0, 0, 1, 1), (1, 1, 1, 0)])
    glColor3f(1, 1, 0)
    glBegin(GL_TRIANGLES)
    glVertex2f(-0.8, 0.8)
    glVertex2f(0.2, 0.8)
    glVertex2f(-0.8, -0.4)
    glEnd()
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 32, 32, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glViewport(32, 0, 96, 64)
    textured_square(0, 0, 2, 1)
    # A luminance copy of part of it, and an RGB one of a 16x8 window.
    name = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, name)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 16, 16, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glViewport(0, 64, 64, 64)
    textured_square()
    # Copy over a subrectangle of the first texture what is now drawn at the top left.
    glBindTexture(GL_TEXTURE_2D, 0)
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 0, 96, 16, 16)
    glViewport(64, 64, 64, 64)
    textured_square()
    glDisable(GL_TEXTURE_2D)

"""Display lists with glBindTexture, glTexParameter, glTexEnv and glTexCoord compiled and called."""

from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, new_texture, random_image, textured_square

WIDTH, HEIGHT = 128, 64


def draw():
    begin_frame((0, 0, 0, 1), texture=None)
    first = new_texture(checkerboard(8, 8, 4, second=(30, 160, 60, 255)))
    second = new_texture(random_image(4, 4, 4, seed=8), (GL_LINEAR, GL_LINEAR))
    base = glGenLists(3)
    glNewList(base, GL_COMPILE)  # a textured square with its own texture
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, first)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    textured_square(0, 0, 2, 2)
    glEndList()
    glNewList(base + 1, GL_COMPILE)  # a fan whose texture coordinates are in the list
    glBindTexture(GL_TEXTURE_2D, second)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glBegin(GL_TRIANGLE_FAN)
    for s, t in [(0.5, 0.5), (0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]:
        glTexCoord2f(s, t)
        glVertex2f(1.8 * s - 0.9, 1.8 * t - 0.9)
    glEnd()
    glEndList()
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE)  # both, the second under a texture matrix
    glViewport(0, 0, 64, 64)
    glCallList(base)
    glMatrixMode(GL_TEXTURE)
    glRotatef(20, 0, 0, 1)
    glMatrixMode(GL_MODELVIEW)
    glCallList(base + 1)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glEndList()
    glColor3f(1, 0.6, 0.6)
    glViewport(64, 32, 32, 32)
    glCallList(base)
    glViewport(96, 32, 32, 32)
    glBindTexture(GL_TEXTURE_2D, first)  # the list binds its own
    glCallList(base + 1)
    glViewport(64, 0, 64, 32)
    glCallList(base)  # its current texture coordinate then left at the last glTexCoord
    glBegin(GL_TRIANGLES)
    glVertex2f(-1, -1)
    glVertex2f(0, -1)
    glVertex2f(-0.5, 1)
    glEnd()
    glDeleteLists(base, 3)
    glDisable(GL_TEXTURE_2D)

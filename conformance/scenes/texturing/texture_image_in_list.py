"""GL 1.0 style: glTexImage2D compiled into display lists from one reused buffer, then called."""

from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, gradient, textured_square

CELL = 48
WIDTH, HEIGHT = CELL * 3, CELL


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    scratch = checkerboard(8, 8, 4, second=(220, 40, 40, 255))
    base = glGenLists(3)
    for k in range(3):  # each list takes the image as it is when compiled
        glNewList(base + k, GL_COMPILE)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, scratch)
        glEndList()
        if k == 0:
            scratch[:] = gradient(8, 8)
        else:
            scratch[::2] = (40, 200, 80, 255)
    glColor3f(1, 1, 0.8)
    for k in range(3):
        glViewport(CELL * k, 0, CELL, CELL)
        glCallList(base + k)
        textured_square()
    glDeleteLists(base, 3)

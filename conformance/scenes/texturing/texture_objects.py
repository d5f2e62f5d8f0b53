"""Texture objects: glBindTexture switches in a frame, glDeleteTextures, names reused, texture 0."""

from OpenGL.GL import *

from texture_images import (
    begin_frame,
    cell_viewport,
    checkerboard,
    gradient,
    new_texture,
    random_image,
    textured_square,
)

CELL = 32
WIDTH, HEIGHT = CELL * 4, CELL * 3


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    glBindTexture(GL_TEXTURE_2D, 0)  # the default texture, red and white
    glTexImage2D(
        GL_TEXTURE_2D,
        0,
        GL_RGBA,
        2,
        2,
        0,
        GL_RGBA,
        GL_UNSIGNED_BYTE,
        checkerboard(2, 2, 2, second=(255, 0, 0, 255)),
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    names = [
        new_texture(checkerboard(8, 8, 4)),
        new_texture(gradient(8, 8), (GL_LINEAR, GL_LINEAR), GL_CLAMP_TO_EDGE),
        new_texture(random_image(4, 4, 4, seed=1)),
    ]
    order = [0, 1, 2, 1, 0, None, 2, 2]  # None: texture 0
    for k, index in enumerate(order):
        glBindTexture(GL_TEXTURE_2D, 0 if index is None else names[index])
        cell_viewport(k, 4, CELL)
        textured_square()
    # Deleting a bound texture binds 0; the freed name is reused by glGenTextures.
    glDeleteTextures([names[1]])
    glViewport(0, 2 * CELL, CELL, CELL)
    textured_square()
    reused = new_texture(random_image(2, 2, 4, seed=2))
    glViewport(CELL, 2 * CELL, CELL, CELL)
    textured_square()
    # A name bound without glGenTextures becomes a texture; one without an image draws untextured.
    glBindTexture(GL_TEXTURE_2D, 77)
    glViewport(2 * CELL, 2 * CELL, CELL, CELL)
    glColor3f(0.2, 0.8, 0.3)
    textured_square()
    glBindTexture(GL_TEXTURE_2D, reused if glIsTexture(names[1]) else names[2])
    glViewport(3 * CELL, 2 * CELL, CELL, CELL)
    textured_square()
    glDeleteTextures(names + [reused, 77])

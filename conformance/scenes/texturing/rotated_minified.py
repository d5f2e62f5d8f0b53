"""A box-filtered random mipmap on squares rotated and stretched: LOD and trilinear at any angle."""

from OpenGL.GL import *

from texture_images import begin_frame, box_filtered_mipmaps, random_image, textured_square

ANGLES = [0, 17, 45, 71]
STRETCHES = [(1.0, 1.0), (3.0, 0.7), (0.4, 5.0)]  # texture repeats along x and y
CELL = 40
WIDTH, HEIGHT = CELL * len(ANGLES), CELL * len(STRETCHES)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    box_filtered_mipmaps(random_image(64, 64, 4, seed=40))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for row, (sx, sy) in enumerate(STRETCHES):
        for column, angle in enumerate(ANGLES):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glLoadIdentity()
            glRotatef(angle, 0, 0, 1)
            glScalef(0.8, 0.8, 1)
            textured_square(0.1, 0.3, 0.1 + sx, 0.3 + sy)

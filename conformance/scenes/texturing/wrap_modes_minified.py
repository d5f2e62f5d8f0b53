"""Each wrap on s (columns) by each on t (rows): a 64x64 checkerboard minified, s and t in -2..3."""

from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, textured_square, wrap_cells

WRAPS = [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT]
CELL = 40
WIDTH, HEIGHT = CELL * len(WRAPS), CELL * len(WRAPS)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    image = checkerboard(64, 64, 8, (250, 240, 60, 255), (30, 90, 200, 255))
    image[:4, :] = (230, 30, 30, 255)  # a red edge at t = 0 and a green one at s = 1
    image[:, -4:] = (30, 200, 30, 255)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1.0, 1.0, 1.0, 1.0))
    for column, row in wrap_cells(WRAPS, CELL):
        # LINEAR in the lower half of the cell, NEAREST in the upper.
        for half, mode in enumerate([GL_LINEAR, GL_NEAREST]):
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode)
            glViewport(CELL * column, CELL * row + half * CELL // 2, CELL, CELL // 2)
            textured_square(-2, -2 + 2.5 * half, 3, 0.5 + 2.5 * half)

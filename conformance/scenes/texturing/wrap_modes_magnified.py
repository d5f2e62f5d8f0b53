"""Each wrap on s (columns) by each on t (rows): a 4x4 texture magnified, LINEAR, s, t in -1..2."""

from OpenGL.GL import *

from texture_images import begin_frame, random_image, set_image, textured_square, wrap_cells

WRAPS = [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT]
CELL = 40
WIDTH, HEIGHT = CELL * len(WRAPS), CELL * len(WRAPS)


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    set_image(random_image(4, 4, 4, 3), (GL_LINEAR, GL_LINEAR))
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.0, 0.75))
    for _cell in wrap_cells(WRAPS, CELL):
        textured_square(-1, -1, 2, 2)

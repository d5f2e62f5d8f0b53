"""The texture matrix: rotated, scaled, translated, loaded, pushed and popped, on a checkerboard."""

from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, checkerboard, new_texture, textured_square

CELL = 48
WIDTH, HEIGHT = CELL * 3, CELL * 2
SHEAR = (1, 0, 0, 0, 0.4, 1, 0, 0, 0, 0, 1, 0, 0.1, 0.2, 0, 1)  # column-major


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    image = checkerboard(16, 16, 4, (255, 230, 80, 255), (40, 120, 220, 255))
    image[:4, :4] = (230, 40, 40, 255)  # the corner at s, t = 0 red
    new_texture(image, (GL_LINEAR, GL_LINEAR))
    cells = [
        lambda: glRotatef(30, 0, 0, 1),
        lambda: glScalef(2.5, 0.6, 1),
        lambda: glTranslatef(0.3, -0.2, 0),
        lambda: (glTranslatef(0.5, 0.5, 0), glRotatef(-60, 0, 0, 1), glTranslatef(-0.5, -0.5, 0)),
        lambda: glLoadMatrixf(SHEAR),
        lambda: (glScalef(3, 3, 1), glPushMatrix(), glRotatef(45, 0, 0, 1), glPopMatrix()),
    ]
    for k, transform in enumerate(cells):
        cell_viewport(k, 3, CELL)
        glMatrixMode(GL_TEXTURE)
        glLoadIdentity()
        transform()
        glMatrixMode(GL_MODELVIEW)
        textured_square()
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()

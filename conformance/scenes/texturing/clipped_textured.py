"""Textured triangles cut by the near plane, a user clip plane and the window."""

from OpenGL.GL import *

from shapes import perspective
from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 128, 96


def draw():
    begin_frame((0, 0, 0, 1), depth=True)
    new_texture(
        checkerboard(32, 32, 8, second=(200, 40, 40, 255)), (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR)
    )
    glTexImage2D(
        GL_TEXTURE_2D, 1, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, checkerboard(16, 16, 8)
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glMatrixMode(GL_PROJECTION)
    perspective(60, WIDTH / HEIGHT, 0.5, 20)
    glMatrixMode(GL_MODELVIEW)
    glBegin(GL_TRIANGLES)  # from in front of the eye to far away
    glColor3f(1, 1, 1)
    glTexCoord2f(0, 0)
    glVertex3f(-3, -1, 2)
    glColor3f(1, 1, 0.5)
    glTexCoord2f(4, 0)
    glVertex3f(3, -1, 2)
    glColor3f(0.5, 1, 1)
    glTexCoord2f(2, 8)
    glVertex3f(0, -1, -15)
    glEnd()
    glClipPlane(GL_CLIP_PLANE0, (1, 0.3, 0, 0.4))
    glEnable(GL_CLIP_PLANE0)
    glBegin(GL_QUADS)  # a tilted wall, reaching past the window's left edge
    for s, t, x, y, z in [
        (0, 0, -6, -0.5, -3),
        (3, 0, 1, -0.5, -5),
        (3, 2, 1, 2, -5),
        (0, 2, -6, 2, -3),
    ]:
        glTexCoord2f(s, t)
        glVertex3f(x, y, z)
    glEnd()
    glDisable(GL_CLIP_PLANE0)

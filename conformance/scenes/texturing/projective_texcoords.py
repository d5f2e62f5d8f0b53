"""Projective texture coordinates: glTexCoord4f with q on a trapezoid; a projecting matrix."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 192, 96


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE)
    new_texture(checkerboard(32, 32, 8), (GL_LINEAR, GL_LINEAR), GL_CLAMP_TO_EDGE)
    glColor3f(1, 0.9, 0.7)
    # Left: a trapezoid whose top edge is a third as long; q scales its coordinates.
    glViewport(0, 0, 96, 96)
    q = 1 / 3
    glBegin(GL_QUADS)
    glTexCoord4f(0, 0, 0, 1)
    glVertex2f(-0.9, -0.9)
    glTexCoord4f(1, 0, 0, 1)
    glVertex2f(0.9, -0.9)
    glTexCoord4f(q, q, 0, q)
    glVertex2f(0.3, 0.9)
    glTexCoord4f(0, q, 0, q)
    glVertex2f(-0.3, 0.9)
    glEnd()
    # Right: the texture matrix projects (x, y, z, 1) as a slide projector would.
    glViewport(96, 0, 96, 96)
    glMatrixMode(GL_TEXTURE)
    glTranslatef(0.5, 0.5, 0)
    glScalef(0.5, 0.5, 1)
    gluPerspective(40, 1, 1, 10)
    gluLookAt(0.5, 0.4, 2, 0, 0, 0, 0, 1, 0)
    glMatrixMode(GL_MODELVIEW)
    glBegin(GL_TRIANGLES)
    for x, y in [(-0.9, -0.8), (0.9, -0.6), (0.1, 0.9)]:
        glTexCoord4f(x, y, 0, 1)
        glVertex2f(x, y)
    glEnd()
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)

"""Textured glRect (one texture coordinate for all corners), smooth and attenuated wide points."""

from OpenGL.GL import *

from texture_images import begin_frame, gradient, new_texture

WIDTH, HEIGHT = 128, 64


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_MODULATE)
    new_texture(gradient(8, 8), (GL_NEAREST, GL_NEAREST))
    glColor3f(1, 1, 1)
    glViewport(0, 0, 64, 64)
    for k in range(4):  # each rect one texel: the current coordinate
        glTexCoord2f(0.1 + 0.25 * k, 0.8 - 0.2 * k)
        glRectf(-0.9 + 0.45 * k, -0.9, -0.5 + 0.45 * k, 0.9)
    glViewport(64, 0, 64, 64)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.5, 0.0))
    glPointParameterf(GL_POINT_SIZE_MAX, 14)
    glPointSize(6)
    glBegin(GL_POINTS)
    for k in range(12):
        glTexCoord2f((k % 4) / 4 + 0.1, (k // 4) / 3 + 0.1)
        glVertex3f(-0.75 + 0.5 * (k % 4), -0.7 + 0.7 * (k // 4), 0.3 * (k % 3) - 0.3)
    glEnd()

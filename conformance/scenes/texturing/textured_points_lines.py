"""Wide textured points (one texel each) and lines, smooth and stippled, on a random texture."""

from OpenGL.GL import *

from texture_images import begin_frame, random_image, set_image

WIDTH, HEIGHT = 128, 64


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE)
    set_image(random_image(8, 8, 3, 6), (GL_NEAREST, GL_LINEAR), GL_RGB, GL_RGB)
    glColor3f(1, 1, 1)
    glViewport(0, 0, 64, 64)
    for k, size in enumerate([1, 4, 7, 10]):
        glPointSize(size)
        glBegin(GL_POINTS)
        for j in range(4):
            glTexCoord2f(0.1 + 0.25 * j, 0.15 + 0.25 * k)
            glVertex2f(-0.75 + 0.5 * j, -0.75 + 0.5 * k)
        glEnd()
    glViewport(64, 0, 64, 64)
    for k, width in enumerate([1, 3, 5, 8]):
        glLineWidth(width)
        if k == 3:
            glEnable(GL_LINE_STIPPLE)
            glLineStipple(2, 0x3F3F)
        glBegin(GL_LINES)
        glTexCoord2f(0, 0.2 * k)
        glVertex2f(-0.9, -0.8 + 0.45 * k)
        glTexCoord2f(1, 0.2 * k + 0.3)
        glVertex2f(0.9, -0.6 + 0.45 * k)
        glEnd()
    glDisable(GL_LINE_STIPPLE)
    glEnable(GL_LINE_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glLineWidth(2)
    glBegin(GL_LINE_STRIP)
    for k in range(5):
        glTexCoord2f(0.2 * k, 1 - 0.2 * k)
        glVertex2f(-0.9 + 0.45 * k, 0.9 - 0.4 * (k % 2))
    glEnd()

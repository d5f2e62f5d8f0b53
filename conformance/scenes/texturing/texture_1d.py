"""1D textures (glTexImage1D) on lines, wide lines and triangles; OBJECT_LINEAR texgen contours."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame

WIDTH, HEIGHT = 128, 96


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE, texture=GL_TEXTURE_1D)
    rainbow = np.array(
        [(255, 0, 0), (255, 160, 0), (255, 255, 0), (0, 220, 0), (0, 120, 255), (160, 0, 255)],
        np.uint8,
    )
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 6, 0, GL_RGB, GL_UNSIGNED_BYTE, rainbow)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glColor3f(1, 1, 1)
    glViewport(0, 0, 64, 96)
    for k, width in enumerate([1, 3, 6]):  # lines of several widths, s along each
        glLineWidth(width)
        glBegin(GL_LINES)
        glTexCoord1f(0)
        glVertex2f(-0.9, -0.8 + 0.6 * k)
        glTexCoord1f(1)
        glVertex2f(0.9, -0.5 + 0.6 * k)
        glEnd()
    glLineWidth(1)
    glViewport(64, 48, 64, 48)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 1, 1)
    glTexCoord1f(-0.2)
    glVertex2f(-0.9, -0.9)
    glColor3f(0.5, 0.5, 1)
    glTexCoord1f(1.2)
    glVertex2f(0.9, -0.7)
    glColor3f(1, 1, 0.5)
    glTexCoord1f(0.5)
    glVertex2f(0, 0.9)
    glEnd()
    # Contour stripes: s from the object's x + y, a repeating 8-texel stripe texture.
    stripes = np.array([255, 255, 60, 60, 60, 60, 60, 60], np.uint8)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, stripes)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (1.5, 1.5, 0, 0))
    glEnable(GL_TEXTURE_GEN_S)
    glViewport(64, 0, 64, 48)
    glColor3f(0.3, 1, 0.6)
    glBegin(GL_TRIANGLE_FAN)
    for x, y in [(0, 0), (-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1)]:
        glVertex2f(0.9 * x, 0.9 * y)
    glEnd()
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_1D)

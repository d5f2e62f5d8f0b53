"""The five environments on LINEAR-filtered L, LA, I and RGBA gradients, blended over stripes."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, gradient, set_image

MODES = [GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD]
# Each base format and which channels of the RGBA gradient its image takes.
FORMATS = [
    (GL_LUMINANCE, GL_LUMINANCE, [0]),
    (GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, [1, 3]),
    (GL_INTENSITY, GL_LUMINANCE, [1]),
    (GL_RGBA, GL_RGBA, [0, 1, 2, 3]),
]
CELL = 40
WIDTH, HEIGHT = CELL * len(MODES), CELL * len(FORMATS)


def draw():
    begin_frame((0, 0, 0, 1), texture=None)
    glColor3f(0.9, 0.9, 0.2)
    for x in range(0, WIDTH, 8):  # stripes to blend over
        glViewport(x, 0, 4, HEIGHT)
        glRectf(-1, -1, 1, 1)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, (1.0, 0.3, 0.6, 0.7))
    for row, (internal, fmt, channels) in enumerate(FORMATS):
        image = np.ascontiguousarray(gradient(8, 8)[..., channels])
        set_image(image, (GL_LINEAR, GL_LINEAR), internal, fmt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
        for column, mode in enumerate(MODES):
            glViewport(CELL * column, CELL * row, CELL, CELL)
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
            glBegin(GL_TRIANGLES)
            glColor4f(0.2, 0.4, 1.0, 1.0)
            glTexCoord2f(0, 0)
            glVertex2f(-0.9, -0.9)
            glColor4f(1.0, 1.0, 1.0, 0.5)
            glTexCoord2f(1, 0)
            glVertex2f(0.9, -0.9)
            glColor4f(1.0, 0.3, 0.0, 0.8)
            glTexCoord2f(0.5, 1)
            glVertex2f(0.0, 0.9)
            glEnd()

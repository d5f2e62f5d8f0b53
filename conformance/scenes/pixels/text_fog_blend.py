"""Text and images over fog and blending: fog coordinate 0, translucent and additive text."""

# Text and images over fog and blending: a lit sphere and floor under GL_EXP fog (density
# 0.25, bluish gray), then GLUT bitmap text and glDrawPixels images drawn over it with the fog
# still on. Mesa gives bitmap and image fragments a fog coordinate of 0, so GL_EXP leaves them
# unfogged and GL_LINEAR from -10 to 10 fogs them halfway, wherever they are. Text translucent
# at raster alpha 0.5 (GL_SRC_ALPHA), additive text (GL_ONE, GL_ONE), and an image blended
# with its own alpha, each group followed by a glFlush so that Mesa's bitmap cache draws it
# before the state changes.

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop, test_image

WIDTH, HEIGHT = 192, 128
FONT = GLUT_BITMAP_HELVETICA_18


def text(x, y, color, string):
    glColor4f(*color)
    glRasterPos2f(x, y)
    glutBitmapString(FONT, string)


def draw():
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogf(GL_FOG_DENSITY, 0.25)
    glFogfv(GL_FOG_COLOR, (0.5, 0.55, 0.65, 1))
    glEnable(GL_FOG)
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16), clear=(0.5, 0.55, 0.65, 1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    text(6, 108, (1, 1, 1, 1), b"EXP fog: none")
    glRasterPos2f(160, 108)
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, test_image(24, 16))
    glFlush()
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, -10)
    glFogf(GL_FOG_END, 10)
    text(6, 88, (1, 1, 0.3, 1), b"LINEAR: half")
    glRasterPos2f(160, 88)
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, test_image(24, 16))
    glFlush()
    glDisable(GL_FOG)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    text(6, 66, (1, 0.2, 0.2, 0.5), b"translucent, alpha 0.5")
    text(8, 64, (0.2, 0.4, 1, 0.5), b"translucent, alpha 0.5")
    glFlush()
    glBlendFunc(GL_ONE, GL_ONE)
    text(6, 44, (0.5, 0.3, 0.1, 1), b"additive text")
    glFlush()
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    image = test_image(48, 24)
    image[..., 3] = np.linspace(255, 40, 48).astype(np.uint8)[None, :]
    glRasterPos2f(6, 8)
    glDrawPixels(48, 24, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glRasterPos2f(110, 8)
    glPixelZoom(1.5, 1)
    glDrawPixels(48, 24, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glPixelZoom(1, 1)
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

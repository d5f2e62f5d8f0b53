"""glPixelTransfer RGBA scale and bias on glDrawPixels, float and luminance images too."""

# glPixelTransfer scale and bias on glDrawPixels of one 24x20 image (top left, as is):
# GL_RED_SCALE 0.4; GL_GREEN_BIAS 0.5; GL_BLUE_SCALE -1 with GL_BLUE_BIAS 1 (blue inverted);
# GL_RED_SCALE 3 and GL_GREEN_SCALE 2 (clamped after); GL_ALPHA_SCALE 0.4, blended over a
# stripe; all four biased -0.3; a GL_FLOAT image with values beyond [0, 1] scaled by 0.5 (kept
# unclamped until the scale brings them in); and a GL_LUMINANCE image with GL_RED_SCALE 0.2
# (luminance becomes red, green and blue first).

import numpy as np
from OpenGL.GL import *

from pixel_images import reset_transfer, test_image, window_coordinates

WIDTH, HEIGHT = 128, 64
CELLS = [
    {},
    {GL_RED_SCALE: 0.4},
    {GL_GREEN_BIAS: 0.5},
    {GL_BLUE_SCALE: -1, GL_BLUE_BIAS: 1},
    {GL_RED_SCALE: 3, GL_GREEN_SCALE: 2},
    {GL_ALPHA_SCALE: 0.4},
    {GL_RED_BIAS: -0.3, GL_GREEN_BIAS: -0.3, GL_BLUE_BIAS: -0.3, GL_ALPHA_BIAS: -0.3},
    {GL_RED_SCALE: 0.5, GL_GREEN_SCALE: 0.5, GL_BLUE_SCALE: 0.5},
    {GL_RED_SCALE: 0.2},
]


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glColor3f(0.9, 0.9, 0.9)
    glRecti(0, 14, WIDTH, 18)
    glRecti(0, 44, WIDTH, 48)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    image = test_image(24, 20)
    float_image = (image.astype(np.float32) / 255) * 2 - 0.2
    lum = image[..., :3].mean(-1).astype(np.uint8)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    for k, transfer in enumerate(CELLS):
        for name, value in transfer.items():
            glPixelTransferf(name, value)
        glRasterPos2i(2 + 26 * (k % 5) - (0 if k < 5 else -13), 36 - 30 * (k // 5) + 2)
        if k == 7:
            glDrawPixels(24, 20, GL_RGBA, GL_FLOAT, float_image)
        elif k == 8:
            glDrawPixels(24, 20, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum)
        else:
            glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, image)
        reset_transfer()
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

"""glDrawPixels and glBitmap textured at the current texture coordinates, not the raster's."""

# glDrawPixels and glBitmap with GL_TEXTURE_2D on: a 4x4 NEAREST texture of colored squares,
# GL_MODULATE, no texture coordinate array. The fragments take the texel at the current
# texture coordinate, not the raster position's: a texture matrix translating s by 0.25 moves
# the raster coordinates (GL_CURRENT_RASTER_TEXTURE_COORDS) but not the texel the images take.
# Each gray image is tinted by one texel: texcoords (0.1, 0.1), (0.6, 0.1), (0.1, 0.6), (0.85,
# 0.85); then GL_REPLACE (the image becomes the texel's color) and GL_DECAL with a translucent
# texel; and bitmaps, a white raster color times the texel at (0.1, 0.1), (0.35, 0.1), (0.6,
# 0.35), (0.85, 0.1), (0.35, 0.85), (0.6, 0.85), with a glFlush after each bitmap (Mesa's
# bitmap cache reads the texture coordinate when it draws). Each glTexCoord is given before
# the glRasterPos: Mesa reads the coordinate its vbo module last flushed into the current
# values, and one given between glRasterPos and the image reaches it only in some sequences
# (conformance/MESA_DEVIATIONS.md: late-texcoord-for-pixel-rectangles).

import numpy as np
from OpenGL.GL import *

from pixel_images import bitmap_rows, pack_bitmap, test_image, window_coordinates

WIDTH, HEIGHT = 128, 96
TEXELS = np.array(
    [
        [(255, 60, 60, 255), (60, 255, 60, 255), (255, 255, 60, 255), (60, 60, 255, 255)],
        [(60, 255, 255, 255), (255, 60, 255, 255), (255, 160, 60, 255), (200, 200, 200, 255)],
        [(60, 60, 255, 255), (255, 255, 255, 255), (255, 60, 60, 128), (60, 255, 60, 255)],
        [(255, 255, 60, 255), (255, 60, 255, 255), (60, 255, 255, 255), (255, 160, 60, 64)],
    ],
    np.uint8,
)
BLOCK = bitmap_rows(["#" * 16] * 3 + ["###" + "." * 10 + "###"] * 6 + ["#" * 16] * 3)


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, TEXELS)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    gray = test_image(24, 20)
    gray[..., :3] = gray[..., :3].mean(-1, keepdims=True).astype(np.uint8)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glMatrixMode(GL_TEXTURE)
    glTranslatef(0.25, 0, 0)  # moves the raster position's coordinates only
    glMatrixMode(GL_MODELVIEW)
    for k, st in enumerate([(0.1, 0.1), (0.6, 0.1), (0.1, 0.6), (0.85, 0.85)]):
        glTexCoord2f(*st)
        glRasterPos2i(4 + 30 * k, 70)
        glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, gray)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glColor3f(0.4, 0.4, 0.45)
    glDisable(GL_TEXTURE_2D)
    glRecti(0, 40, WIDTH, 66)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexCoord2f(0.6, 0.6)
    glRasterPos2i(4, 44)
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, gray)
    glTexCoord2f(0.85, 0.85)
    glRasterPos2i(34, 44)
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, gray)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glTexCoord2f(0.6, 0.6)
    glRasterPos2i(64, 44)
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, gray)
    glTexCoord2f(0.85, 0.85)
    glRasterPos2i(94, 44)
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, gray)
    glDisable(GL_BLEND)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    bits = pack_bitmap(BLOCK)
    glColor3f(1, 1, 1)
    for k, st in enumerate(
        [(0.1, 0.1), (0.35, 0.1), (0.6, 0.35), (0.85, 0.1), (0.35, 0.85), (0.6, 0.85)]
    ):
        glTexCoord2f(*st)
        glRasterPos2i(4 + 20 * k, 12)
        glBitmap(16, 12, 0, 0, 0, 0, bits)
        glFlush()
    glDisable(GL_TEXTURE_2D)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

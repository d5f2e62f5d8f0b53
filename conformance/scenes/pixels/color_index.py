"""glDrawPixels of GL_COLOR_INDEX images through the I_TO_R/G/B/A maps."""

# glDrawPixels of GL_COLOR_INDEX images in an RGBA context, colored by the
# GL_PIXEL_MAP_I_TO_R/G/B/A maps: a 4-entry palette on GL_UNSIGNED_BYTE indices 0 to 15 (Mesa
# takes index & (size - 1), so the palette repeats), a 16-entry palette on the same, a
# 256-entry ramp on GL_UNSIGNED_SHORT indices (taken & 255), a GL_BITMAP image (one bit an
# index, 0 or 1, MSB first) through the 4-entry palette, the same with GL_UNPACK_LSB_FIRST,
# and the 16-entry palette with GL_INDEX_OFFSET 2 and GL_INDEX_SHIFT 1 (Mesa 22.3 does not
# apply them to a color index image). Each image is its own array, kept alive: Mesa keeps the
# textures of recent glDrawPixels calls keyed on the client pointer, the size, format, type
# and the bytes (for GL_BITMAP none), not the maps or GL_UNPACK_LSB_FIRST, so drawing one
# array again would show the first call's colors. The alpha map is translucent for some
# entries, blended over a stripe. No RGBA scale, bias or color map is set: Mesa applies to a
# color index image the ones in effect later, not at the call (conformance/MESA_DEVIATIONS.md:
# index-image-transfer-later).

import numpy as np
from OpenGL.GL import *

from pixel_images import reset_transfer, window_coordinates

WIDTH, HEIGHT = 128, 64
PALETTE_4 = [(1, 0.2, 0.2, 1), (0.2, 1, 0.3, 1), (0.3, 0.4, 1, 0.5), (1, 1, 0.2, 1)]


def set_palette(colors):
    colors = np.asarray(colors, np.float32)
    for k, name in enumerate(
        (GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A)
    ):
        glPixelMapfv(name, len(colors), np.ascontiguousarray(colors[:, k]))


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glColor3f(0.9, 0.9, 0.9)
    glRecti(0, 14, WIDTH, 18)
    glRecti(0, 46, WIDTH, 50)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    keep = []  # every image drawn, alive until the end (distinct client pointers)

    def image(data):
        keep.append(np.array(data, copy=True))
        return keep[-1]

    y, x = np.mgrid[0:24, 0:32]
    indices = ((x // 2 + y // 6 * 4) % 16).astype(np.uint8)
    hsv = np.linspace(0, 1, 16, endpoint=False)
    palette_16 = np.stack(
        [
            0.5 + 0.5 * np.cos(6.283 * hsv),
            0.5 + 0.5 * np.cos(6.283 * (hsv - 0.33)),
            0.5 + 0.5 * np.cos(6.283 * (hsv - 0.67)),
            np.where(np.arange(16) % 4 == 3, 0.4, 1),
        ],
        -1,
    )
    set_palette(PALETTE_4)
    glRasterPos2i(4, 36)
    glDrawPixels(32, 24, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, image(indices))
    set_palette(palette_16)
    glRasterPos2i(46, 36)
    glDrawPixels(32, 24, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, image(indices))
    ramp = np.stack(
        [
            np.linspace(0, 1, 256),
            np.linspace(1, 0, 256),
            0.5 + 0.5 * np.sin(np.linspace(0, 12.6, 256)),
            np.ones(256),
        ],
        -1,
    )
    set_palette(ramp)
    glRasterPos2i(88, 36)
    glDrawPixels(
        32, 24, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, image((x * 37 + y * 11 + 200).astype(np.uint16))
    )
    set_palette(PALETTE_4)
    bits = np.packbits(((x // 3 + y // 3) % 2 == 0) | (x == y), axis=1)
    glRasterPos2i(4, 4)
    glDrawPixels(32, 24, GL_COLOR_INDEX, GL_BITMAP, image(bits))
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE)
    glRasterPos2i(46, 4)
    glDrawPixels(32, 24, GL_COLOR_INDEX, GL_BITMAP, image(bits))
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE)
    set_palette(palette_16)
    glPixelTransferi(GL_INDEX_OFFSET, 2)
    glPixelTransferi(GL_INDEX_SHIFT, 1)
    glRasterPos2i(88, 4)
    glDrawPixels(32, 24, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, image(indices))
    reset_transfer()
    glDisable(GL_BLEND)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

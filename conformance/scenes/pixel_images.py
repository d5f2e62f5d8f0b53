"""Client images made in code and the few calls the pixel scenes share: window coordinates
for the raster position, a lit backdrop to draw text and images over, and putting the
pixel transfer state back (the freeglut reference reads its back buffer with glReadPixels,
which the transfer state would change)."""

import numpy as np
from OpenGL.GL import *


def window_coordinates(width, height):
    """Projection and modelview that put object (x, y) at window (x, y), z in [-1, 1]."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, width, 0, height, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def lit_backdrop(sphere, clear=(0.12, 0.14, 0.2, 1)):
    """Clear, then a lit floor of quads and a lit sphere (``sphere()`` draws one of radius 1)
    in perspective, depth-tested; leaves lighting and the depth test off and window
    coordinates set up for the scene's ``WIDTH`` x ``HEIGHT`` (the viewport's)."""
    glClearColor(*clear)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    x, y, width, height = glGetIntegerv(GL_VIEWPORT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, -0.3, -4)
    glRotatef(20, 1, 0, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    glNormal3f(0, 1, 0)
    glBegin(GL_QUADS)
    for i in range(-4, 4):
        for k in range(-4, 2):
            glColor3f(*((0.55, 0.5, 0.4) if (i + k) % 2 else (0.3, 0.35, 0.45)))
            glVertex3f(i, -1, k)
            glVertex3f(i, -1, k + 1)
            glVertex3f(i + 1, -1, k + 1)
            glVertex3f(i + 1, -1, k)
    glEnd()
    glColor3f(0.8, 0.35, 0.2)
    glPushMatrix()
    glTranslatef(0.2, 0, -0.5)
    sphere()
    glPopMatrix()
    glDisable(GL_COLOR_MATERIAL)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    window_coordinates(width, height)


def test_image(width, height, alpha=255):
    """RGBA bytes (height, width, 4), row 0 the bottom row: red grows to the right, green
    upwards, blue in a 4-pixel checker; the bottom row and left column are white, so a
    flipped or shifted image shows."""
    x = np.arange(width)[None, :].repeat(height, 0)
    y = np.arange(height)[:, None].repeat(width, 1)
    red = 40 + 215 * x // max(width - 1, 1)
    green = 40 + 215 * y // max(height - 1, 1)
    blue = np.where((x // 4 + y // 4) % 2 == 1, 200, 30)
    image = np.stack([red, green, blue, np.full_like(x, alpha)], axis=-1).astype(np.uint8)
    image[0, :, :3] = 255
    image[:, 0, :3] = 255
    return image


def reset_transfer():
    """The pixel transfer state as at start: scales 1, biases 0, no color map, zoom 1."""
    for name in (GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE):
        glPixelTransferf(name, 1)
    for name in (GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS):
        glPixelTransferf(name, 0)
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE)
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE)
    glPixelTransferi(GL_INDEX_SHIFT, 0)
    glPixelTransferi(GL_INDEX_OFFSET, 0)
    glPixelZoom(1, 1)


def bitmap_rows(rows):
    """A glBitmap image from strings, top row first, ``#`` a set bit: a (height, width)
    bool array, row 0 the bottom row."""
    return np.array([[c == "#" for c in row] for row in reversed(rows)], bool)


def pack_bitmap(bits, alignment=1, lsb_first=False, row_bytes=None):
    """The bytes of a bool image (row 0 the bottom row) as glBitmap reads them: each row
    MSB first (or LSB first), padded to ``alignment`` bytes or to ``row_bytes``."""
    height, width = bits.shape
    size = row_bytes or -(-((width + 7) // 8) // alignment) * alignment
    out = np.zeros((height, size), np.uint8)
    packed = np.packbits(bits, axis=1, bitorder="little" if lsb_first else "big")
    out[:, : packed.shape[1]] = packed
    return out.tobytes()


def checker_quads(width, height, size=8, colors=((0.35, 0.35, 0.4), (0.6, 0.6, 0.55))):
    """A checkerboard of ``size``-pixel quads over the window (window coordinates)."""
    glBegin(GL_QUADS)
    for j in range(0, height, size):
        for i in range(0, width, size):
            glColor3f(*colors[(i // size + j // size) % 2])
            glVertex2f(i, j)
            glVertex2f(i + size, j)
            glVertex2f(i + size, j + size)
            glVertex2f(i, j + size)
    glEnd()

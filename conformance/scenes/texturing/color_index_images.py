"""GL_COLOR_INDEX textures through the I_TO_R/G/B/A maps: index types, shift and offset, bitmaps."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, cell_viewport, textured_square

COLUMNS, CELL = 4, 32
WIDTH, HEIGHT = CELL * COLUMNS, CELL * 2


def palette():
    """A 16-entry palette in the maps (alpha only 4 entries: indices wrap by the size)."""
    k = np.arange(16, dtype=np.float32) / 15
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, k)
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 16, (1 - k) ** 2)
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 8, np.linspace(0.2, 1, 8, dtype=np.float32))
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, np.array([1, 0.75, 0.5, 0.25], np.float32))


def indices(width, height, seed):
    return np.random.default_rng(seed).integers(0, 40, (height, width), np.uint8)


def draw():
    begin_frame((0.3, 0.3, 0.3, 1), GL_REPLACE)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    palette()
    cells = []
    # Bytes, tightly packed; then 6 wide in rows padded to 8 bytes, under alignment 4,
    # which Mesa reads as one run of indices (its rows not padded), so the image slants.
    padded = np.zeros((6, 8), np.uint8)
    padded[:, :6] = indices(6, 6, 2)
    cells.append((GL_RGBA, 1, GL_UNSIGNED_BYTE, indices(8, 8, 1), 8))
    cells.append((GL_RGBA, 4, GL_UNSIGNED_BYTE, padded, 6))
    cells.append((GL_RGB5_A1, 1, GL_UNSIGNED_SHORT, indices(8, 8, 3).astype(np.uint16), 8))
    cells.append((GL_RGBA, 1, GL_FLOAT, indices(8, 8, 4).astype(np.float32) * 0.7, 8))
    cells.append((GL_INTENSITY, 1, GL_INT, indices(8, 8, 5).astype(np.int32) - 10, 8))
    cells.append((GL_LUMINANCE_ALPHA, 1, GL_SHORT, indices(8, 8, 6).astype(np.int16), 8))
    bits = np.packbits(np.random.default_rng(7).integers(0, 2, (8, 8), np.uint8), axis=1)
    cells.append((GL_RGBA, 1, GL_BITMAP, bits, 8))
    for k, (internal, alignment, kind, data, width) in enumerate(cells):
        glBindTexture(GL_TEXTURE_2D, k + 1)
        glPixelStorei(GL_UNPACK_ALIGNMENT, alignment)
        shift, offset = (1, 3) if k in (2, 6) else (0, 0)
        glPixelTransferi(GL_INDEX_SHIFT, shift)
        glPixelTransferi(GL_INDEX_OFFSET, offset)
        glTexImage2D(GL_TEXTURE_2D, 0, internal, width, width, 0, GL_COLOR_INDEX, kind, data)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
        cell_viewport(k, COLUMNS, CELL)
        textured_square()
    # The slanting image compiled into a list: Mesa's list keeps its rows as rows.
    glPixelTransferi(GL_INDEX_SHIFT, 0)
    glPixelTransferi(GL_INDEX_OFFSET, 0)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    glNewList(1, GL_COMPILE)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, padded)
    glEndList()
    glCallList(1)
    cell_viewport(7, COLUMNS, CELL)
    textured_square()

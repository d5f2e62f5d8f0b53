"""One glyph given to glBitmap in every unpack layout: alignments, LSB first, row length, skips."""

# One 13x9 glyph given to glBitmap in different client layouts, each drawn in a color of its
# own: MSB first with GL_UNPACK_ALIGNMENT 1 (the reference), 2, 4 and 8 with rows padded to
# match; GL_UNPACK_LSB_FIRST with the bytes bit-reversed (the same glyph) and on the MSB data
# (each byte mirrored); GL_UNPACK_ROW_LENGTH 40 with GL_UNPACK_SKIP_PIXELS 11 (not a byte
# boundary) and GL_UNPACK_SKIP_ROWS 3 picking it out of a wider image; and ALIGNMENT 4 on rows
# packed to 1 byte's alignment (read at the wrong stride: sheared).

import numpy as np
from OpenGL.GL import *

from pixel_images import bitmap_rows, pack_bitmap, window_coordinates

WIDTH, HEIGHT = 128, 64

GLYPH = bitmap_rows(
    [
        "#########....",
        "##......##...",
        "##.......##..",
        "##......##...",
        "#########....",
        "##....##.....",
        "##.....##....",
        "##......##...",
        "##.......####",
    ]
)


def cell(k, color):
    glColor3f(*color)
    glRasterPos2i(6 + 30 * (k % 4), 42 - 28 * (k // 4))


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    height, width = GLYPH.shape
    cells = []
    for alignment in (1, 2, 4, 8):
        cells.append(dict(alignment=alignment, data=pack_bitmap(GLYPH, alignment)))
    cells.append(dict(alignment=1, lsb=True, data=pack_bitmap(GLYPH, 1, lsb_first=True)))
    cells.append(dict(alignment=1, lsb=True, data=pack_bitmap(GLYPH, 1)))
    wide = np.zeros((height + 5, 40), bool)
    wide[3 : 3 + height, 11 : 11 + width] = GLYPH
    wide[0, :] = True  # rows and columns that must be skipped
    wide[:, 3] = True
    cells.append(
        dict(alignment=1, row_length=40, skip_pixels=11, skip_rows=3, data=pack_bitmap(wide, 1))
    )
    # (padded to the 36 bytes the wrong stride reads: Mesa would read past the array)
    cells.append(dict(alignment=4, data=pack_bitmap(GLYPH, 1) + bytes(20)))
    colors = [
        (1, 1, 1),
        (1, 0.6, 0.3),
        (0.4, 1, 0.5),
        (0.4, 0.7, 1),
        (1, 1, 0.3),
        (1, 0.4, 0.8),
        (0.5, 1, 1),
        (0.9, 0.5, 0.4),
    ]
    for k, c in enumerate(cells):
        glPixelStorei(GL_UNPACK_ALIGNMENT, c["alignment"])
        glPixelStorei(GL_UNPACK_LSB_FIRST, c.get("lsb", False))
        glPixelStorei(GL_UNPACK_ROW_LENGTH, c.get("row_length", 0))
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, c.get("skip_pixels", 0))
        glPixelStorei(GL_UNPACK_SKIP_ROWS, c.get("skip_rows", 0))
        cell(k, colors[k])
        glBitmap(width, height, 0, 0, 0, 0, c["data"])
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)

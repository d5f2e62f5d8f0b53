"""glBitmap origins, fractional raster positions, move chains and empty moving bitmaps."""

# glBitmap directly, with hand-made bitmaps: the same 10x12 glyph at one raster position with
# xorig/yorig (0, 0), (5, 0), (-3, 0), (0, 6) and (4.5, -2.5) (gray points mark the raster
# positions); at fractional positions from glWindowPos2f (x 20, 40.4999, 60.5, 80.99995,
# 100.9998: Mesa draws at floor(x + 1e-4 - xorig), so 80.99995 draws at 81 and 100.9998 at
# 100); a chain of dots each moving (7.5, 1.25) from the last, the fractions adding up; and
# glyphs separated by glBitmap(0, 0, ..., None) moves (10.5, -3) and by a zero-width bitmap
# that still moves.

from OpenGL.GL import *

from pixel_images import bitmap_rows, pack_bitmap, window_coordinates

WIDTH, HEIGHT = 128, 96

GLYPH = bitmap_rows(
    [
        "##########",
        "##########",
        "##........",
        "##........",
        "########..",
        "########..",
        "##........",
        "##........",
        "##......#.",
        "##.....###",
        "##......#.",
        "##........",
    ]
)
DOT = bitmap_rows([".##.", "####", "####", ".##."])


def marker(x, y):
    glColor3f(0.5, 0.5, 0.5)
    glBegin(GL_POINTS)
    glVertex2f(int(x) + 0.5, int(y) + 0.5)
    glEnd()


def draw():
    glClearColor(0.08, 0.08, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glyph, dot = pack_bitmap(GLYPH), pack_bitmap(DOT)
    origins = [(0, 0), (5, 0), (-3, 0), (0, 6), (4.5, -2.5)]
    colors = [(1, 1, 1), (1, 0.5, 0.3), (0.4, 1, 0.4), (0.4, 0.7, 1), (1, 1, 0.3)]
    for k, ((xorig, yorig), color) in enumerate(zip(origins, colors, strict=True)):
        x, y = 10 + 24 * k, 74
        marker(x, y)
        glColor3f(*color)
        glRasterPos2i(x, y)
        glBitmap(10, 12, xorig, yorig, 0, 0, glyph)
    for k, x in enumerate((20, 40.4999, 60.5, 80.99995, 100.9998)):
        marker(x, 50)
        glColor3f(*colors[k])
        glWindowPos2f(x, 50)
        glBitmap(10, 12, 0, 0, 0, 0, glyph)
    # A chain: every dot moves the next by a fraction of a pixel too.
    glColor3f(1, 0.6, 0.9)
    glWindowPos2f(6.25, 30.5)
    for _ in range(8):
        glBitmap(4, 4, 0, 0, 7.5, 1.25, dot)
    # Moves only: a NULL bitmap of size 0, and a zero-width one with data.
    glColor3f(0.6, 0.9, 1)
    glWindowPos2i(70, 30)
    for _ in range(3):
        glBitmap(10, 12, 0, 0, 10, 0, glyph)
        glBitmap(0, 0, 0, 0, 0.5, -3, None)
    glColor3f(1, 0.9, 0.5)
    glWindowPos2i(6, 6)
    for _ in range(4):
        glBitmap(10, 12, 0, 0, 12, 0, glyph)
        glBitmap(0, 12, 0, 0, 6, 0, glyph)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

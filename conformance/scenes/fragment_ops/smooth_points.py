"""GL_POINT_SMOOTH of sizes 1 to 16, opaque and translucent, blended or not, off pixel centers."""

from OpenGL.GL import *

WIDTH, HEIGHT = 168, 96


def draw():
    glClearColor(0.1, 0.1, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glEnable(GL_POINT_SMOOTH)
    glHint(GL_POINT_SMOOTH_HINT, GL_NICEST)  # llvmpipe ignores the hint
    for row, (blend, alpha) in enumerate(((False, 1.0), (True, 1.0), (True, 0.45), (True, 0.2))):
        if blend:
            glEnable(GL_BLEND)
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
        for size in range(1, 17):
            glPointSize(size if row % 2 == 0 else size - 0.5)
            x = 2 + sum(k + 1.5 for k in range(1, size)) + size / 2 + 0.25 * row
            y = 12 + 22 * row + 0.37 * (size % 3)
            glBegin(GL_POINTS)
            glColor4f(1.0, 0.9 - 0.05 * size, 0.2 + 0.04 * size, alpha)
            glVertex2f(x, y)
            glEnd()
        glDisable(GL_BLEND)

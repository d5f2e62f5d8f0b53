"""GL_SAMPLES_PASSED counts drawn as bars: depth, alpha and stencil tests, masks, points, pixels."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 128, 96


def _square(x0, y0, size, z=0.0):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x0 + size, y0, z)
    glVertex3f(x0 + size, y0 + size, z)
    glVertex3f(x0, y0 + size, z)
    glEnd()


def _two_points():
    glBegin(GL_POINTS)
    glVertex2f(100.5, 60.5)
    glVertex2f(110.5, 60.5)
    glEnd()


def _counted(query, action):
    glBeginQuery(GL_SAMPLES_PASSED, query)
    action()
    glEndQuery(GL_SAMPLES_PASSED)
    return int(glGetQueryObjectuiv(query, GL_QUERY_RESULT))


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    (query,) = glGenQueries(1)
    counts = []
    glColor3f(0.3, 0.3, 0.3)
    counts.append(_counted(query, lambda: _square(2, 50, 20)))
    glEnable(GL_DEPTH_TEST)  # half hidden behind a nearer square
    _square(10, 50, 20, -0.5)
    counts.append(_counted(query, lambda: _square(2.5, 60.5, 17.3, 0.2)))
    glDisable(GL_DEPTH_TEST)
    glColorMask(False, False, False, False)  # counted all the same
    counts.append(_counted(query, lambda: _square(40, 50, 13.5)))
    glColorMask(True, True, True, True)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.5)
    glColor4f(1, 1, 1, 0.25)
    counts.append(_counted(query, lambda: _square(60, 50, 10)))
    glDisable(GL_ALPHA_TEST)
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    _square(80, 50, 8)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    counts.append(_counted(query, lambda: _square(76, 46, 12)))
    glDisable(GL_STENCIL_TEST)
    glPointSize(3)
    counts.append(_counted(query, _two_points))
    glRasterPos2f(100, 80)
    image = np.full((5, 7, 4), 200, np.uint8)
    counts.append(_counted(query, lambda: glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, image)))
    counts.append(_counted(query, lambda: glClear(GL_DEPTH_BUFFER_BIT)))
    counts.append(_counted(query, lambda: glCopyPixels(100, 80, 7, 5, GL_COLOR)))
    # Each count as a bar of that many pixels, 128 to a row.
    glColor3f(1, 0.8, 0)
    for i, count in enumerate(counts):
        rows, rest = divmod(count, 128)
        y = 2 + 4 * i
        if rows:
            glRecti(0, y, 128, y + 1)
        glRecti(0, y + 1, rest, y + 3)
        if rows > 1:
            glRecti(0, y + 3, rows, y + 4)
    glDeleteQueries(1, [query])

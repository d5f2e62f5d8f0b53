"""Contours and callbacks shared by the tessellation scenes: GLU's tessellator as legacy
PyOpenGL programs drive it."""

from math import cos, pi, sin

from OpenGL.GL import *
from OpenGL.GLU import *

STAR = [(0, 1), (0.588, -0.809), (-0.951, 0.309), (0.951, 0.309), (-0.588, -0.809)]
SQUARE = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
RULES = [
    GLU_TESS_WINDING_ODD,
    GLU_TESS_WINDING_NONZERO,
    GLU_TESS_WINDING_POSITIVE,
    GLU_TESS_WINDING_NEGATIVE,
    GLU_TESS_WINDING_ABS_GEQ_TWO,
]


def scaled(contour, scale, dx=0.0, dy=0.0):
    return [(dx + scale * x, dy + scale * y, 0.0) for x, y in contour]


def circle(n, radius, dx=0.0, dy=0.0):
    return [
        (dx + radius * cos(2 * pi * i / n), dy + radius * sin(2 * pi * i / n)) for i in range(n)
    ]


class Counter:
    """Colors each vertex by the order the tessellator emits it in, so that flat shading
    (the last vertex's color) shows the primitives and their order."""

    def __init__(self):
        self.count = 0

    def vertex(self, data):
        self.count += 1
        k = self.count
        glColor3f((k * 37 % 101) / 100, (k * 59 % 103) / 102, (k * 83 % 107) / 106)
        glVertex3dv(data[:3])

    def combine(self, coords, data, weights):
        return (coords[0], coords[1], coords[2])


def counting_tessellator(rule=GLU_TESS_WINDING_ODD):
    """A tessellator whose vertices are colored by a Counter, with a combine callback."""
    tess = gluNewTess()
    counter = Counter()
    gluTessCallback(tess, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tess, GLU_TESS_VERTEX, counter.vertex)
    gluTessCallback(tess, GLU_TESS_END, glEnd)
    gluTessCallback(tess, GLU_TESS_COMBINE, counter.combine)
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule)
    return tess


def polygon(tess, contours, data=None):
    gluTessBeginPolygon(tess, data)
    for contour in contours:
        gluTessBeginContour(tess)
        for point in contour:
            gluTessVertex(tess, point, point)
        gluTessEndContour(tess)
    gluTessEndPolygon(tess)


def ortho(width, height, depth=1):
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, width, 0, height, -depth, depth)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

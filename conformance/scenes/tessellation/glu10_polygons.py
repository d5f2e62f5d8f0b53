"""GLU 1.0's gluBeginPolygon/gluNextContour with GL entry points as callbacks, in a list."""

# GLU 1.0's interface: gluBeginPolygon, gluNextContour and gluEndPolygon, with GLU_BEGIN,
# GLU_VERTEX, GLU_END and GLU_ERROR callbacks and the GL entry points themselves as the callbacks
# (glBegin, glVertex3dv, glEnd); a spiral that crosses itself (combine), a square with a hole and
# an island in it, and a polygon given a clockwise normal by gluTessNormal, drawn with flat colors
# per polygon and in a display list called twice.

from math import cos, pi, sin

from OpenGL.GL import *
from OpenGL.GLU import *

from tess_shapes import SQUARE, ortho, scaled

WIDTH, HEIGHT = 160, 80
errors = []


def spiral(n, turns, radius, dx, dy):
    points = []
    for i in range(n):
        a = 2 * pi * turns * i / n
        r = radius * (0.3 + 0.7 * i / n)
        points.append((dx + r * cos(a), dy + r * sin(a), 0.0))
    return points


def draw():
    ortho(WIDTH, HEIGHT)
    tess = gluNewTess()
    gluTessCallback(tess, GLU_BEGIN, glBegin)
    gluTessCallback(tess, GLU_VERTEX, glVertex3dv)
    gluTessCallback(tess, GLU_END, glEnd)
    gluTessCallback(tess, GLU_ERROR, errors.append)
    gluTessCallback(tess, GLU_TESS_COMBINE, lambda coords, data, weights: coords)
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    glNewList(1, GL_COMPILE)
    glColor3f(1, 0.6, 0.2)
    gluBeginPolygon(tess)
    for point in spiral(40, 2.5, 18, 20, 20):
        gluTessVertex(tess, point, point)
    gluEndPolygon(tess)
    glColor3f(0.3, 0.8, 1)
    gluBeginPolygon(tess)
    for contour, kind in (
        (SQUARE, GLU_EXTERIOR),
        (SQUARE[::-1], GLU_INTERIOR),
        (SQUARE, GLU_UNKNOWN),
    ):
        if kind != GLU_EXTERIOR:
            gluNextContour(tess, kind)
        scale = {GLU_EXTERIOR: 16, GLU_INTERIOR: 10, GLU_UNKNOWN: 4}[kind]
        for point in scaled(contour, scale, 60, 20):
            gluTessVertex(tess, point, point)
    gluEndPolygon(tess)
    glColor3f(0.9, 0.3, 0.9)
    gluTessNormal(tess, 0, 0, -1)  # the contour is clockwise seen from +z
    gluBeginPolygon(tess)
    for point in scaled([(-1, 1), (0, 0.2), (1, 1), (1, -1), (-1, -1)], 14, 100, 20):
        gluTessVertex(tess, point, point)
    gluEndPolygon(tess)
    glEndList()
    gluDeleteTess(tess)
    glCallList(1)
    glTranslatef(0, 40, 0)
    glCallList(1)
    assert errors == [], errors

"""The _DATA callbacks: colored vertices mixed by combine weights, polygon data, a tilt."""

# The _DATA callbacks: vertices carrying colors, a combine callback that mixes the four colors by
# libGLU's weights, and polygon data (a brightness) passed to every callback; smooth-shaded self-
# intersecting polygons under the nonzero and odd rules, and a polygon in a tilted plane whose
# normal libGLU computes, seen through a rotation.

from OpenGL.GL import *
from OpenGL.GLU import *

from tess_shapes import STAR, ortho, scaled

WIDTH, HEIGHT = 150, 64
COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1)]


def vertex(data, brightness):
    glColor3f(*(brightness * c for c in data[3:]))
    glVertex3dv(data[:3])


def combine(coords, data, weights, brightness):
    mixed = [(w, d) for w, d in zip(weights, data, strict=True) if d is not None]
    color = [sum(w * d[3 + i] for w, d in mixed) for i in range(3)]
    return (*coords, *color)


def tessellate(tess, contours, brightness):
    gluTessBeginPolygon(tess, brightness)
    for contour in contours:
        gluTessBeginContour(tess)
        for k, point in enumerate(contour):
            vertex_data = (*point, *COLORS[k % len(COLORS)])
            gluTessVertex(tess, point, vertex_data)
        gluTessEndContour(tess)
    gluTessEndPolygon(tess)


def draw():
    ortho(WIDTH, HEIGHT, depth=40)
    glShadeModel(GL_SMOOTH)
    tess = gluNewTess()
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, lambda mode, brightness: glBegin(mode))
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, vertex)
    gluTessCallback(tess, GLU_TESS_END_DATA, lambda brightness: glEnd())
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, combine)
    for column, rule in enumerate((GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_ODD)):
        gluTessProperty(tess, GLU_TESS_WINDING_RULE, rule)
        tessellate(tess, [scaled(STAR, 28, 30 + 56 * column, 32)], 1.0 - 0.3 * column)
    glTranslatef(128, 32, 0)
    glRotatef(35, 1, 0.3, 0)
    tilted = [(-14, -14, 6), (14, -14, -6), (14, 14, 0), (0, 4, 3), (-14, 14, 12)]
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD)
    tessellate(tess, [tilted], 0.9)
    gluDeleteTess(tess)

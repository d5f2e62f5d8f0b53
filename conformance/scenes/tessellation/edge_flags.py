"""Concave polygons with holes filled, and outlined by their glEdgeFlag boundary edges."""

# A concave polygon with two holes (one clockwise, one counter-clockwise) and a circle of 120
# vertices (more than libGLU caches) around a hole: filled, flat-shaded in libGLU's order (top),
# and with glEdgeFlag as the edge flag callback, outlined by GL_LINE so that only the polygon's
# boundary edges are drawn (bottom).

from OpenGL.GL import *
from OpenGL.GLU import *

from tess_shapes import SQUARE, circle, counting_tessellator, ortho, polygon, scaled

WIDTH, HEIGHT = 140, 132
CONCAVE = [(-1, -1), (1, -1), (1, 1), (0.2, -0.2), (0, 1), (-0.2, -0.2), (-1, 1)]


def draw():
    ortho(WIDTH, HEIGHT)
    glShadeModel(GL_FLAT)
    for row, flags in enumerate((True, False)):
        y = 34 + 66 * row
        tess = counting_tessellator(GLU_TESS_WINDING_NONZERO)
        if flags:
            gluTessCallback(tess, GLU_TESS_EDGE_FLAG, glEdgeFlag)
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        else:
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
        holes = [scaled(SQUARE, 7, 20, y - 16), scaled(SQUARE[::-1], 7, 48, y - 16)]
        polygon(tess, [scaled(CONCAVE, 30, 34, y), *holes])
        polygon(
            tess, [scaled(circle(120, 1), 30, 102, y), scaled(circle(7, 1)[::-1], 12, 96, y + 5)]
        )
        gluDeleteTess(tess)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)

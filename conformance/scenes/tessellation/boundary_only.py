"""GLU_TESS_BOUNDARY_ONLY outlines of self-intersecting contours under three rules."""

# GLU_TESS_BOUNDARY_ONLY: the outlines (line loops) of a self-intersecting pentagram around a
# square hole, of two overlapping squares and of a figure eight, under the odd, nonzero and abs >=
# 2 rules, each loop's vertices colored in libGLU's order.

from OpenGL.GL import *
from OpenGL.GLU import *

from tess_shapes import SQUARE, STAR, counting_tessellator, ortho, polygon, scaled

WIDTH, HEIGHT = 132, 132
EIGHT = [(-1, -1), (1, 1), (1, -1), (-1, 1)]


def draw():
    ortho(WIDTH, HEIGHT)
    glShadeModel(GL_FLAT)
    rules = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_ABS_GEQ_TWO)
    for row, rule in enumerate(rules):
        y = 22 + 44 * row
        tess = counting_tessellator(rule)
        gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE)
        polygon(tess, [scaled(STAR, 20, 22, y), scaled(SQUARE[::-1], 5, 22, y)])
        polygon(tess, [scaled(SQUARE, 12, 60, y - 4), scaled(SQUARE, 12, 68, y + 4)])
        polygon(tess, [scaled(EIGHT, 16, 108, y), scaled(EIGHT, 8, 108, y)])
        gluDeleteTess(tess)

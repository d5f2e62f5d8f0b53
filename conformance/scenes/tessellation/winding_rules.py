"""A pentagram over a square with a hole under each winding rule, flat in libGLU's order."""

# A pentagram overlapping a square with a square hole, tessellated under each winding rule (left
# to right: odd, nonzero, positive, negative, abs >= 2) with a combine callback for the crossings,
# flat-shaded with each vertex colored by the order libGLU emits it in; below, the same contours
# with the hole turned clockwise.

from OpenGL.GL import *

from tess_shapes import RULES, SQUARE, STAR, counting_tessellator, ortho, polygon, scaled

WIDTH, HEIGHT = 200, 84


def draw():
    ortho(WIDTH, HEIGHT)
    glShadeModel(GL_FLAT)
    for row, hole in enumerate((SQUARE, SQUARE[::-1])):
        for column, rule in enumerate(RULES):
            x, y = 20 + 40 * column, 22 + 40 * row
            tess = counting_tessellator(rule)
            contours = [scaled(STAR, 19, x, y), scaled(SQUARE, 12, x + 4, y - 4)]
            contours.append(scaled(hole, 5, x + 6, y - 5))
            polygon(tess, contours)

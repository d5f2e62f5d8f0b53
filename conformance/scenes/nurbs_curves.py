"""Curves and calls shared by the NURBS scenes: GLU's NURBS renderer as legacy PyOpenGL
programs drive it."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

R = math.sqrt(0.5)
# a clamped cubic B-spline with a double inner knot
SPLINE_KNOTS = [0, 0, 0, 0, 1, 2, 2, 3, 4, 4, 4, 4]
SPLINE = [(-6, 0, 0), (-5, 5, 0), (-2, 6, 0), (0, -6, 0), (2, 1, 0), (3, 6, 0), (5, -4, 0),
          (6, 3, 0)]  # fmt: skip
# a rational circle of four quarter arcs (GL_MAP1_VERTEX_4)
CIRCLE_KNOTS = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
CIRCLE = [(6, 0, 0, 1), (6 * R, 6 * R, 0, R), (0, 6, 0, 1), (-6 * R, 6 * R, 0, R), (-6, 0, 0, 1),
          (-6 * R, -6 * R, 0, R), (0, -6, 0, 1), (6 * R, -6 * R, 0, R), (6, 0, 0, 1)]  # fmt: skip


def ortho(size):
    """A black square view of -size to size."""
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-size, size, -size, size, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def curve(nurb, knots, control, type=GL_MAP1_VERTEX_3):
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, knots, control, type)
    gluEndCurve(nurb)

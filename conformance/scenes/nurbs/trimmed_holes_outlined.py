"""A NURBS surface with a pwl hole and a circle hole, GLU_OUTLINE_PATCH, two tolerances."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 160, 80

KNOTS = [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
POINTS = [[(-2.5 + i, -2.5 + j, math.cos(i * 0.8 - j * 0.6) * 0.7) for j in range(6)]
          for i in range(6)]  # fmt: skip
R = math.sqrt(0.5)
ENCLOSING = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
SQUARE = [(0.15, 0.2), (0.15, 0.45), (0.4, 0.45), (0.4, 0.2), (0.15, 0.2)]  # clockwise
CIRCLE_KNOTS = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
CIRCLE = [(0.65 + 0.2 * x * w, 0.6 + 0.2 * y * w, w) for x, y, w in
          ((1, 0, 1), (R, -R, R), (0, -1, 1), (-R, -R, R), (-1, 0, 1), (-R, R, R), (0, 1, 1),
           (R, R, R), (1, 0, 1))]  # fmt: skip


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 40)
    glMatrixMode(GL_MODELVIEW)
    for k, tolerance in enumerate((25, 6)):
        nurb = gluNewNurbsRenderer()
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)
        gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance)
        glLoadIdentity()
        glTranslatef(-3.2 + 6.4 * k, 0, -11)
        glRotatef(-35, 1, 0.2, 0)
        glColor3f(0.5 + 0.5 * k, 1, 0.6)
        gluBeginSurface(nurb)
        gluNurbsSurface(nurb, KNOTS, KNOTS, POINTS, GL_MAP2_VERTEX_3)
        gluBeginTrim(nurb)
        gluPwlCurve(nurb, ENCLOSING, GLU_MAP1_TRIM_2)
        gluEndTrim(nurb)
        gluBeginTrim(nurb)
        gluPwlCurve(nurb, SQUARE, GLU_MAP1_TRIM_2)
        gluEndTrim(nurb)
        gluBeginTrim(nurb)
        gluNurbsCurve(nurb, CIRCLE_KNOTS, CIRCLE, GLU_MAP1_TRIM_3)
        gluEndTrim(nurb)
        gluEndSurface(nurb)
        gluDeleteNurbsRenderer(nurb)

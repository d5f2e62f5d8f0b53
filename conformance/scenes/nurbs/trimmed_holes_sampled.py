"""A lit NURBS surface with a pwl hole and a circle hole, filled at two tolerances and outlined."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 180, 90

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
SETTINGS = [  # (display mode, tolerance, x)
    (GLU_FILL, 25.0, -4.4),
    (GLU_FILL, 6.0, 0.0),
    (GLU_OUTLINE_POLYGON, 12.0, 4.4),
]


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 40)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1, 2, 0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.4, 0.7, 0.9, 1))
    for mode, tolerance, x in SETTINGS:
        nurb = gluNewNurbsRenderer()
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, mode)
        gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, tolerance)
        glLoadIdentity()
        glTranslatef(x, 0, -13)
        glRotatef(-35, 1, 0.2, 0)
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

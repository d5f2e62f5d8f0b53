"""NURBS surfaces with holes and a diagonal trim, sampled coarsely, filled and outlined."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 160, 120

SKNOTS = [0, 0, 0, 0, 0.4, 1, 1, 1, 1]
TKNOTS = [0, 0, 0, 0.3, 0.6, 1, 1, 1]  # quadratic in t
POINTS = [[(-2 + i, -2 + j, math.sin(i * 1.1) * math.cos(j * 0.9) * 0.8) for j in range(5)]
          for i in range(5)]  # fmt: skip
R = math.sqrt(0.5)
ENCLOSING = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]
DIAMOND = [(0.5, 0.2), (0.2, 0.5), (0.5, 0.8), (0.8, 0.5), (0.5, 0.2)]  # clockwise
SQUARE = [(0.4, 0.4), (0.4, 0.6), (0.6, 0.6), (0.6, 0.4), (0.4, 0.4)]
DIAGONAL = [(0.1, 0.1), (0.9, 0.2), (0.8, 0.9), (0.1, 0.1)]
CIRCLE_KNOTS = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
CIRCLE = [(0.65 + 0.15 * x * w, 0.6 + 0.15 * y * w, w) for x, y, w in
          ((1, 0, 1), (R, -R, R), (0, -1, 1), (-R, -R, R), (-1, 0, 1), (-R, R, R), (0, 1, 1),
           (R, R, R), (1, 0, 1))]  # fmt: skip
SETTINGS = [  # (properties, holes, position)
    ([(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE), (GLU_U_STEP, 9), (GLU_V_STEP, 2)],
     [DIAMOND], (-2.6, 1.6)),
    ([(GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE), (GLU_U_STEP, 1), (GLU_V_STEP, 1)],
     ["circle"], (2.6, 1.6)),
    ([(GLU_SAMPLING_TOLERANCE, 200.0)], [SQUARE], (-2.6, -1.8)),
    ([(GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON), (GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE),
      (GLU_U_STEP, 2), (GLU_V_STEP, 9)], [], (2.6, -1.8)),
]  # fmt: skip


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 40)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.6, 0.3, 1))
    for properties, holes, (x, y) in SETTINGS:
        nurb = gluNewNurbsRenderer()
        for name, value in properties:
            gluNurbsProperty(nurb, name, value)
        glLoadIdentity()
        glTranslatef(x, y, -11)
        glRotatef(-30, 1, 0.3, 0)
        gluBeginSurface(nurb)
        gluNurbsSurface(nurb, SKNOTS, TKNOTS, POINTS, GL_MAP2_VERTEX_3)
        gluBeginTrim(nurb)
        gluPwlCurve(nurb, ENCLOSING if holes else DIAGONAL, GLU_MAP1_TRIM_2)
        gluEndTrim(nurb)
        for hole in holes:
            gluBeginTrim(nurb)
            if hole == "circle":
                gluNurbsCurve(nurb, CIRCLE_KNOTS, CIRCLE, GLU_MAP1_TRIM_3)
            else:
                gluPwlCurve(nurb, hole, GLU_MAP1_TRIM_2)
            gluEndTrim(nurb)
        gluEndSurface(nurb)
        gluDeleteNurbsRenderer(nurb)

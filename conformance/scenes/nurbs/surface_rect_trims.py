"""NURBS surfaces trimmed by rectangles: pwl, linear NURBS and mixed loops, lit, one outlined."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 180, 72

KNOTS = [0, 0, 0, 0, 0.35, 0.7, 1, 1, 1, 1]
POINTS = [[(-2.5 + i, -2.5 + j, math.sin(i * 0.9 + j * 0.7) * 0.8) for j in range(6)]
          for i in range(6)]  # fmt: skip
RECT = [(0.1, 0.2), (0.9, 0.2), (0.9, 0.8), (0.1, 0.8), (0.1, 0.2)]


def _surface(nurb, trims):
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, KNOTS, KNOTS, POINTS, GL_MAP2_VERTEX_3)
    gluBeginTrim(nurb)
    trims()
    gluEndTrim(nurb)
    gluEndSurface(nurb)


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-9, 9, -3.6, 3.6, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 8)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glLoadIdentity()
    glTranslatef(-6, 0, 0)
    glRotatef(-30, 1, 0, 0)
    _surface(nurb, lambda: gluPwlCurve(nurb, RECT, GLU_MAP1_TRIM_2))
    glLoadIdentity()
    glRotatef(-30, 1, 0.3, 0)
    rational = [(2 * s, 2 * t, 2) for s, t in RECT]
    _surface(nurb, lambda: gluNurbsCurve(nurb, [0, 0, 1, 2, 3, 4, 4], rational, GLU_MAP1_TRIM_3))
    glDisable(GL_LIGHTING)
    glColor3f(1, 1, 0.4)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH)
    glLoadIdentity()
    glTranslatef(6, 0, 0)

    def halves():
        gluPwlCurve(nurb, RECT[:3], GLU_MAP1_TRIM_2)
        gluNurbsCurve(nurb, [0, 0, 0, 2, 2, 2], RECT[2:], GLU_MAP1_TRIM_2)

    _surface(nurb, halves)
    gluDeleteNurbsRenderer(nurb)

"""Untrimmed NURBS surfaces, lit: a Bezier hill with GL_AUTO_NORMAL, a B-spline with normals."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 160, 120

BEZIER = [0, 0, 0, 0, 1, 1, 1, 1]
SKNOTS = [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
TKNOTS = [0, 0, 0, 0.5, 1, 1, 1]


def _grid(n, m, height):
    return [[(-3 + 6 * i / (n - 1), -3 + 6 * j / (m - 1), height(i, j)) for j in range(m)]
            for i in range(n)]  # fmt: skip


HILL = _grid(4, 4, lambda i, j: 3.0 if i in (1, 2) and j in (1, 2) else 0.0)
WAVE = _grid(6, 4, lambda i, j: math.sin(i * 1.3) * math.cos(j * 1.1) * 1.5)
NORMALS = [[(math.sin(i), math.cos(j), 2.0) for j in range(4)] for i in range(6)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.8, 0.5, 0.2, 1))
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 50)
    glMatrixMode(GL_MODELVIEW)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 10)
    glLoadIdentity()
    glTranslatef(-3.5, 0, -16)
    glRotatef(-55, 1, 0, 0)
    glEnable(GL_AUTO_NORMAL)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, BEZIER, BEZIER, HILL, GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glDisable(GL_AUTO_NORMAL)
    glLoadIdentity()
    glTranslatef(3.5, 0, -16)
    glRotatef(-60, 1, 0.2, 0)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, SKNOTS, TKNOTS, NORMALS, GL_MAP2_NORMAL)
    gluNurbsSurface(nurb, SKNOTS, TKNOTS, WAVE, GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    gluDeleteNurbsRenderer(nurb)

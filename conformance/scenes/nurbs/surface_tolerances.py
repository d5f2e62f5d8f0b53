"""One NURBS surface outlined at several sampling tolerances, methods and GLU_U_STEP limits."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 192, 96

KNOTS = [0, 0, 0, 0, 1, 1, 1, 1]
POINTS = [[(-2 + 4 * i / 3, -2 + 4 * j / 3, math.cos(i * 1.7 + j) * 1.5) for j in range(4)]
          for i in range(4)]  # fmt: skip


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 60)
    glMatrixMode(GL_MODELVIEW)
    settings = [
        [],
        [(GLU_SAMPLING_TOLERANCE, 15)],
        [(GLU_SAMPLING_TOLERANCE, 4)],
        [(GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR), (GLU_PARAMETRIC_TOLERANCE, 0.2)],
        [(GLU_SAMPLING_TOLERANCE, 2), (GLU_U_STEP, 5), (GLU_V_STEP, 5)],
        [(GLU_SAMPLING_METHOD, GLU_OBJECT_PATH_LENGTH), (GLU_SAMPLING_TOLERANCE, 0.5)],
    ]
    for k, properties in enumerate(settings):
        nurb = gluNewNurbsRenderer()
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)
        for name, value in properties:
            gluNurbsProperty(nurb, name, value)
        glLoadIdentity()
        glTranslatef(-6 + 6 * (k % 3), 3 - 6 * (k // 3), -20)
        glRotatef(-40, 1, 0.3, 0)
        glColor3f(1, 0.9 - 0.12 * k, 0.3 + 0.1 * k)
        gluBeginSurface(nurb)
        gluNurbsSurface(nurb, KNOTS, KNOTS, POINTS, GL_MAP2_VERTEX_3)
        gluEndSurface(nurb)
        gluDeleteNurbsRenderer(nurb)

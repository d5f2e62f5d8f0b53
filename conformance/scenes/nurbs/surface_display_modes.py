"""One B-spline surface in each GLU_DISPLAY_MODE (fill, outline polygon, outline patch), listed."""

import math

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 180, 72

KNOTS = [0, 0, 0, 0, 0.5, 1, 1, 1, 1]
POINTS = [[(-3 + 1.5 * i, -3 + 1.5 * j, math.sin(i + j) * 1.2) for j in range(5)]
          for i in range(5)]  # fmt: skip


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-12, 12, -4.8, 4.8, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 6)
    modes = [(GLU_FILL, (1, 0.6, 0.2)), (GLU_OUTLINE_POLYGON, (0.4, 1, 0.4)),
             (GLU_OUTLINE_PATCH, (1, 1, 1))]  # fmt: skip
    listed = glGenLists(1)
    for k, (mode, color) in enumerate(modes):
        glLoadIdentity()
        glTranslatef(-8 + 8 * k, 0, 0)
        glRotatef(20, 1, 0.5, 0)
        glColor3f(*color)
        gluNurbsProperty(nurb, GLU_DISPLAY_MODE, mode)
        if k == 1:  # compiled: libGLU's GL calls replayed
            glNewList(listed, GL_COMPILE)
        gluBeginSurface(nurb)
        gluNurbsSurface(nurb, KNOTS, KNOTS, POINTS, GL_MAP2_VERTEX_3)
        gluEndSurface(nurb)
        if k == 1:
            glEndList()
            glCallList(listed)
    gluDeleteNurbsRenderer(nurb)

"""Maps in display lists: glMap2 copies its points, GL_EVAL_BIT pushed, glMap1d's C form."""

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 96


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    points = np.zeros((2, 3, 3), np.float32)
    for i in range(2):
        for j in range(3):
            points[i, j] = (-0.4 + 0.8 * i, -0.4 + 0.4 * j, 0)
    points[0, 1, 0] = -0.1
    mesh = glGenLists(3)
    glNewList(mesh, GL_COMPILE)
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, points)
    glMapGrid2f(6, 0, 1, 4, 0, 1)
    glEnable(GL_MAP2_VERTEX_3)
    glEvalMesh2(GL_LINE, 0, 6, 0, 4)
    glEndList()
    points[:, :, 1] *= -1.5  # not what the list draws
    glColor3f(0.9, 0.9, 0.3)
    glPushMatrix()
    glTranslatef(-0.5, 0.5, 0)
    glCallList(mesh)
    glColor3f(0.3, 0.9, 0.9)
    glTranslatef(1.0, 0, 0)
    glPushAttrib(GL_EVAL_BIT)
    glMapGrid2f(2, 0, 1, 2, 0, 1)
    glCallList(mesh)  # its own grid again
    glPopAttrib()
    glPopMatrix()
    glNewList(mesh + 1, GL_COMPILE_AND_EXECUTE)
    # PyOpenGL's C form: a stride of 4 over a flat list (every fourth value skipped)
    curve = [-0.8, -0.2, 0, 9, 0, -0.9, 0, 9, 0.8, -0.2, 0, 9]
    glMap1d.baseFunction(GL_MAP1_VERTEX_3, -1, 1, 4, 3, curve)
    glEnable(GL_MAP1_VERTEX_3)
    glEndList()
    glNewList(mesh + 2, GL_COMPILE)
    for i in range(11):
        glEvalCoord1f(-1 + i / 5)
    glEndList()
    glColor3f(1, 0.4, 0.7)
    glBegin(GL_LINE_STRIP)
    glCallList(mesh + 2)
    glEnd()
    glPushAttrib(GL_EVAL_BIT)
    glDisable(GL_MAP1_VERTEX_3)
    glPopAttrib()
    glColor3f(0.5, 1, 0.5)
    glPointSize(3)
    glBegin(GL_POINTS)
    glEvalCoord1f(0.0)  # enabled again by glPopAttrib
    glEnd()
    glDeleteLists(mesh, 3)

"""glPolygonMode outlines and points drawn smooth: front faces as lines, back faces as points."""

from math import cos, pi, sin

from OpenGL.GL import *

from shapes import grid

WIDTH, HEIGHT = 96, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-3, 3, -2, 2, -3, 3)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glEnable(GL_LINE_SMOOTH)
    glEnable(GL_POINT_SMOOTH)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_POINT)
    glPointSize(3.5)
    glColor4f(0.3, 1, 0.5, 0.8)
    glPushMatrix()
    glTranslatef(-1.5, 0, 0)
    glRotatef(50, 1, 1, 0)
    grid(2.4, 5)
    glPopMatrix()
    glColor4f(1, 0.6, 0.2, 0.9)
    glTranslatef(1.5, 0, 0)
    glBegin(GL_TRIANGLE_FAN)  # a disc seen from behind: its back faces' points
    glVertex2f(0, 0)
    for k in range(13):
        glVertex2f(1.4 * cos(-2 * pi * k / 12), 1.4 * sin(-2 * pi * k / 12))
    glEnd()
    glFrontFace(GL_CW)
    glScalef(0.5, 0.5, 1)
    glBegin(GL_TRIANGLE_FAN)  # and now as front faces: outlines
    glVertex2f(0, 0)
    for k in range(13):
        glVertex2f(1.4 * cos(-2 * pi * k / 12), 1.4 * sin(-2 * pi * k / 12))
    glEnd()

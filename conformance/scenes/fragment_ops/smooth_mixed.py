"""Smooth lines and points in perspective: stippled, flat, fogged, depth-tested, alpha-tested."""

from math import cos, sin

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.1, 0.12, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    perspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, -0.5, -6)
    glRotatef(-60, 1, 0, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 4)
    glFogf(GL_FOG_END, 10)
    glFogfv(GL_FOG_COLOR, (0.1, 0.12, 0.15, 1))
    glEnable(GL_LINE_SMOOTH)
    glLineWidth(2.0)
    glBegin(GL_LINES)  # a receding grid, colors along each line
    for i in range(-4, 5):
        glColor4f(0.2, 0.9, 0.4, 1)
        glVertex3f(i * 0.5, -3, 0)
        glColor4f(0.2, 0.4, 1.0, 1)
        glVertex3f(i * 0.5, 3, 0)
    glEnd()
    glEnable(GL_LINE_STIPPLE)  # dashes, each antialiased
    glLineStipple(2, 0x0F0F)
    glShadeModel(GL_FLAT)
    glLineWidth(3.5)
    glBegin(GL_LINE_LOOP)
    for k in range(7):
        glColor4f(1, 0.3 + 0.1 * k, 0.2, 0.9)
        glVertex3f(1.6 * cos(k * 0.9), 1.6 * sin(k * 0.9), 0.3)
    glEnd()
    glDisable(GL_LINE_STIPPLE)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_ALPHA_TEST)  # the translucent points' dim rims discarded
    glAlphaFunc(GL_GREATER, 0.3)
    glPointSize(7.0)
    glBegin(GL_POINTS)
    for k in range(12):
        glColor4f(1, 1, 0.5, 0.25 + 0.06 * k)
        glVertex3f(-2.5 + 0.45 * k, 0.5 * sin(k), 0.6)
    glEnd()
    glDisable(GL_ALPHA_TEST)
    glPointSize(2.0)  # below the grid's plane: hidden where the depth test says so
    glBegin(GL_POINTS)
    for k in range(20):
        glColor4f(1, 0.5, 1, 1)
        glVertex3f(-2 + 0.2 * k, -1 + 0.1 * k, -0.01 * k)
    glEnd()

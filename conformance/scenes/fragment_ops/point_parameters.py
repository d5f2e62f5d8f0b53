"""glPointParameter: distance attenuation, minimum and maximum, for square and smooth points."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 128, 64


def draw():
    glClearColor(0, 0, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    perspective(60, 2, 0.5, 50)
    glMatrixMode(GL_MODELVIEW)
    glPointSize(12)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.4, 0.02))
    glBegin(GL_POINTS)
    for k in range(12):
        glColor3f(1, 0.1 * k, 0.3)
        glVertex3f(-3 + 0.5 * k, 1, -1 - 1.5 * k)
    glEnd()
    glPointParameterf(GL_POINT_SIZE_MIN, 3.0)
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glBegin(GL_POINTS)
    for k in range(12):
        glColor4f(0.3, 1, 0.1 * k, 0.6)
        glVertex3f(-3 + 0.5 * k, -1, -1 - 1.5 * k)
    glEnd()
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.0, 0.0))
    glPointSize(1.0)  # below the minimum
    glBegin(GL_POINTS)
    for k in range(6):
        glVertex3f(-2 + 0.8 * k, 0, -4)
    glEnd()
    glDisable(GL_POINT_SMOOTH)
    glPointSize(20.0)  # above the maximum
    glBegin(GL_POINTS)
    glVertex3f(2.5, 0.5, -4)
    glEnd()

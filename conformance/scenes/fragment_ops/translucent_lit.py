"""Translucent lit spheres, masked blended lines and points, an alpha-tested fringe."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 96, 80


def draw():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 1, 7, 0, 0, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    quadric = gluNewQuadric()
    for x, color in ((-1.2, (0.9, 0.2, 0.2, 1)), (1.2, (0.2, 0.4, 0.9, 1))):
        glPushMatrix()
        glTranslatef(x, 0, -1)
        glColor4f(*color)
        gluSphere(quadric, 1.0, 20, 14)
        glPopMatrix()
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    for x, color in ((0.0, (0.2, 0.9, 0.3, 0.45)), (0.6, (0.9, 0.9, 0.2, 0.3))):
        glPushMatrix()
        glTranslatef(x, -0.3, 0.8)
        glColor4f(*color)
        gluSphere(quadric, 0.9, 18, 12)
        glPopMatrix()
    glDepthMask(GL_TRUE)
    glDisable(GL_LIGHTING)
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glColor4f(1, 0.6, 0.8, 0.5)
    glBegin(GL_LINES)
    for i in range(-4, 5):
        glVertex3f(i * 0.5, -2, 0)
        glVertex3f(i * 0.5, 2, 0)
    glEnd()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glPointSize(3)
    glBegin(GL_POINTS)
    for i in range(8):
        glColor4f(0.1 * i, 1 - 0.1 * i, 0.5, 0.125 * (i + 1))
        glVertex3f(-1.75 + 0.5 * i, 1.5, 1)
    glEnd()
    glDisable(GL_BLEND)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.5)
    glBegin(GL_TRIANGLES)  # alpha ramps: only the half above 0.5 is drawn
    glColor4f(1, 1, 1, 0)
    glVertex3f(-2, -1.6, 1.5)
    glColor4f(0.5, 0.2, 1, 1)
    glVertex3f(2, -1.6, 1.5)
    glColor4f(1, 0.2, 0.2, 1)
    glVertex3f(0, -0.6, 1.5)
    glEnd()
    gluDeleteQuadric(quadric)

"""An antialiased HUD over a fogged lit scene: stencil-masked panel, smooth lines and points."""

from math import cos, sin

from OpenGL.GL import *

from shapes import perspective, sphere

WIDTH, HEIGHT = 128, 96


def draw():
    glClearColor(0.15, 0.15, 0.2, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    perspective(45, WIDTH / HEIGHT, 1, 30)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogf(GL_FOG_DENSITY, 0.12)
    glFogfv(GL_FOG_COLOR, (0.15, 0.15, 0.2, 1))
    for k in range(5):
        glPushMatrix()
        glTranslatef(-2 + k, -0.3 * k, -4 - 2.5 * k)
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.5 + 0.1 * k, 0.2, 1))
        sphere(0.7, 14, 8)
        glPopMatrix()
    glDisable(GL_FOG)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_STENCIL_TEST)  # the panel's shape into the stencil, rounded corners cut
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glRectf(6, 6, 62, 40)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    for x, y in ((6, 6), (62, 6), (62, 40), (6, 40)):
        glRectf(x - 3, y - 3, x + 3, y + 3)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(0.05, 0.1, 0.2, 0.7)
    glRectf(0, 0, 70, 50)
    glDisable(GL_STENCIL_TEST)
    glEnable(GL_LINE_SMOOTH)
    glLineWidth(1.5)
    glColor4f(0.4, 1, 0.6, 1)
    glBegin(GL_LINE_STRIP)  # a graph in the panel
    for i in range(20):
        glVertex2f(10 + 2.6 * i, 20 + 10 * sin(0.7 * i) * cos(0.2 * i))
    glEnd()
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.5)
    glPointSize(5)
    glBegin(GL_POINTS)
    for i in range(0, 20, 3):
        glColor4f(1, 1, 0.3, 0.3 + 0.04 * i)
        glVertex2f(10 + 2.6 * i, 20 + 10 * sin(0.7 * i) * cos(0.2 * i))
    glEnd()
    glDisable(GL_ALPHA_TEST)
    glLineWidth(2.5)  # a reticle over the scene
    glColor4f(1, 0.3, 0.3, 0.8)
    glBegin(GL_LINE_LOOP)
    for i in range(16):
        glVertex2f(96 + 14 * cos(i * 0.3927), 60 + 14 * sin(i * 0.3927))
    glEnd()
    glBegin(GL_LINES)
    for x0, y0, x1, y1 in (
        (96, 40, 96, 52),
        (96, 68, 96, 80),
        (76, 60, 88, 60),
        (104, 60, 116, 60),
    ):
        glVertex2f(x0, y0)
        glVertex2f(x1, y1)
    glEnd()

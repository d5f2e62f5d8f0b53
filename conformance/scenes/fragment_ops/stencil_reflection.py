"""A stencil-masked reflection under a translucent floor; a fringe counted in the stencil."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 96, 80


def floor():
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    glVertex3f(-1.5, 0, 1.5)
    glVertex3f(1.5, 0, 1.5)
    glVertex3f(1.5, 0, -1.5)
    glVertex3f(-1.5, 0, -1.5)
    glEnd()


def thing(quadric):
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(0, 0.7, 0)
    glRotatef(30, 1, 1, 0)
    glColor3f(0.9, 0.4, 0.2)
    gluCylinder(quadric, 0.4, 0.2, 0.8, 16, 4)
    glColor3f(0.3, 0.6, 0.9)
    gluSphere(quadric, 0.35, 16, 10)
    glPopMatrix()


def draw():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 2.2, 4.5, 0, 0.2, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 3, 2, 0))
    glEnable(GL_COLOR_MATERIAL)
    quadric = gluNewQuadric()
    # The floor into the stencil only.
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    floor()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    # The reflection where the floor is.
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glPushMatrix()
    glScalef(1, -1, 1)
    glFrontFace(GL_CW)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 3, 2, 0))
    thing(quadric)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 3, 2, 0))
    glDisable(GL_STENCIL_TEST)
    # The floor, translucent, over the reflection.
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(0.6, 0.6, 0.7, 0.6)
    floor()
    glDisable(GL_BLEND)
    thing(quadric)
    # An alpha-tested fringe counts its passes in the stencil (INCR where it passes).
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.4)
    glDisable(GL_LIGHTING)
    glBegin(GL_TRIANGLES)
    glColor4f(1, 1, 0, 0)
    glVertex3f(-1.8, 1.6, 0.5)
    glColor4f(1, 0.5, 0, 1)
    glVertex3f(1.8, 1.6, 0.5)
    glColor4f(1, 1, 1, 1)
    glVertex3f(0, 2.2, 0.5)
    glEnd()
    glDisable(GL_ALPHA_TEST)
    glStencilFunc(GL_EQUAL, 1, 0xFF)  # the fringe's passes, shown as a second pass
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_BLEND)
    glColor4f(0, 0.3, 1, 0.5)
    glBegin(GL_TRIANGLES)
    glVertex3f(-1.8, 1.5, 0.6)
    glVertex3f(1.8, 1.5, 0.6)
    glVertex3f(0, 2.3, 0.6)
    glEnd()
    glDisable(GL_BLEND)
    glDisable(GL_STENCIL_TEST)
    gluDeleteQuadric(quadric)

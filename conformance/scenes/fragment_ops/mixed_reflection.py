"""Lit spheres mirrored in a stencilled floor, the checkered floor blended over them, all fogged."""

from OpenGL.GL import *
from OpenGL.GLU import *

from shapes import sphere

WIDTH, HEIGHT = 112, 84
LIGHT = (-1, 3, 2, 0)


def floor(alpha):
    """The floor y = 0, 6 x 6 checkered cells of side 0.75, unlit."""
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    for i in range(6):
        for j in range(6):
            if (i + j) % 2:
                glColor4f(0.7, 0.7, 0.8, alpha)
            else:
                glColor4f(0.3, 0.35, 0.5, alpha)
            x, z = -2.25 + 0.75 * i, -2.25 + 0.75 * j
            glVertex3f(x, 0, z + 0.75)
            glVertex3f(x + 0.75, 0, z + 0.75)
            glVertex3f(x + 0.75, 0, z)
            glVertex3f(x, 0, z)
    glEnd()


def things(quadric):
    """Two lit spheres and a cone above the floor."""
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(-0.8, 0.7, 0.2)
    glRotatef(-90, 1, 0, 0)
    glColor3f(0.9, 0.3, 0.2)
    sphere(0.6, 20, 12)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.9, 0.5, -0.8)
    glColor3f(0.2, 0.8, 0.4)
    gluSphere(quadric, 0.45, 16, 12)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.4, 0.15, 1.0)
    glRotatef(-90, 1, 0, 0)
    glColor3f(0.3, 0.5, 1.0)
    gluCylinder(quadric, 0.35, 0.0, 0.9, 14, 3)
    glPopMatrix()


def draw():
    glClearColor(0.55, 0.6, 0.65, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.5, 2.5, 5.5, 0, 0.1, -0.5, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.9, 0.9, 0.9, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 25)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogf(GL_FOG_DENSITY, 0.12)
    glFogfv(GL_FOG_COLOR, (0.55, 0.6, 0.65, 1))
    quadric = gluNewQuadric()
    # The floor into the stencil only.
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glDepthMask(GL_FALSE)
    floor(1)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDepthMask(GL_TRUE)
    # The mirrored things where the floor is, lit by the mirrored light.
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glPushMatrix()
    glScalef(1, -1, 1)
    glFrontFace(GL_CW)
    glLightfv(GL_LIGHT0, GL_POSITION, LIGHT)
    things(quadric)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glDisable(GL_STENCIL_TEST)
    # The floor blended over the reflection, then the things themselves.
    glLightfv(GL_LIGHT0, GL_POSITION, LIGHT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    floor(0.65)
    glDisable(GL_BLEND)
    things(quadric)
    gluDeleteQuadric(quadric)

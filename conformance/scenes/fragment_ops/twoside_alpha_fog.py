"""A curled two-sided lit sheet and a disk, alpha-tested, blended and fogged (linear)."""

from math import cos, pi, sin

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 112, 80


def sheet(columns, rows):
    """Three quarters of a cylinder's wall of radius 1 about the y axis, y in [-1, 1],
    normals outward, its outside the front, alpha falling from 1 at its bottom to 0 at its top."""
    for j in range(rows):
        glBegin(GL_QUAD_STRIP)
        for i in range(columns + 1):
            angle = 1.5 * pi * i / columns - 0.25 * pi
            x, z = cos(angle), sin(angle)
            glNormal3f(x, 0, z)
            for k in (j, j + 1):
                glColor4f(0.4 + 0.5 * i / columns, 0.7, 0.3, 1 - k / rows)
                glVertex3f(x, -1 + 2 * k / rows, z)
        glEnd()


def draw():
    glClearColor(0.8, 0.8, 0.85, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 25)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 2.5, 6, 0, 0, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 4, 3, 1))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 1, 0.9, 1))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.3, 1))
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30)
    glMaterialfv(GL_BACK, GL_AMBIENT, (0.3, 0.1, 0.1, 0.9))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.9, 0.2, 0.3, 0.9))
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 4.0)
    glFogf(GL_FOG_END, 11.0)
    glFogfv(GL_FOG_COLOR, (0.8, 0.8, 0.85, 1))
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.25)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    # An opaque-ish disk behind, its back (red, alpha 0.9) facing the viewer.
    quadric = gluNewQuadric()
    glPushMatrix()
    glTranslatef(-1.2, 0.2, -2.5)
    glRotatef(160, 0, 1, 0)
    glRotatef(-20, 1, 0, 0)
    glColor4f(0.2, 0.5, 0.9, 1)
    gluDisk(quadric, 0.3, 1.3, 20, 3)
    glPopMatrix()
    gluDeleteQuadric(quadric)
    # The sheet, its inside (the back faces) seen through the open quarter.
    for x, angle in ((-1.0, 20), (1.5, -70)):
        glPushMatrix()
        glTranslatef(x, 0, -0.5 * x)
        glRotatef(angle, 0, 1, 0)
        glRotatef(15, 1, 0, 0)
        sheet(18, 6)
        glPopMatrix()
    glDisable(GL_BLEND)
    glDisable(GL_ALPHA_TEST)

"""Two-sided lighting: an open tube seen from outside and through its mouth.

The left tube lights its back faces with their own material and the reversed normal
(GL_LIGHT_MODEL_TWO_SIDE), so its inside is lit blue; the right one, with one-sided
lighting, lights the inside as if it faced outward, with the front material and the
normals pointing away from the viewer.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

SEGMENTS = 48


def tube():
    """An open cylinder along z, radius 1, length 2, normals pointing outward."""
    glBegin(GL_QUAD_STRIP)
    for i in range(SEGMENTS + 1):
        angle = 2.0 * math.pi * i / SEGMENTS
        x, y = math.cos(angle), math.sin(angle)
        glNormal3f(x, y, 0.0)
        glVertex3f(x, y, 1.0)
        glVertex3f(x, y, -1.0)
    glEnd()


def init():
    glClearColor(0.9, 0.9, 0.88, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.35, 0.35, 0.35, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.45, 0.35, 0.1, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.7, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    glMaterialfv(GL_BACK, GL_AMBIENT, (0.1, 0.2, 0.45, 1.0))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.4, 0.9, 1.0))


def draw_tube(x, two_sided):
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE if two_sided else GL_FALSE)
    glPushMatrix()
    glTranslatef(x, 0.0, -6.0)
    glRotatef(-35.0, 1.0, 0.0, 0.0)
    glRotatef(25.0, 0.0, 1.0, 0.0)
    tube()
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    draw_tube(-1.6, True)
    draw_tube(1.6, False)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glFrustum(-0.35 * aspect, 0.35 * aspect, -0.35, 0.35, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(420, 220)
glutCreateWindow(b"twoside")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

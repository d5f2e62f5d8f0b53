"""Three spotlights, red, green and blue, on a finely divided floor and a sphere.

The floor is a grid of small quads because fixed-function lighting is computed at the
vertices: the spots' edges are only as sharp as the grid is fine. Each spot has its own
cutoff and exponent.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

SPOTS = [  # color, position, where it points, cutoff in degrees, exponent
    ((1.0, 0.2, 0.2), (-2.5, 3.0, 1.5), (-1.6, 0.0, 0.6), 15.0, 2.0),
    ((0.2, 1.0, 0.2), (2.5, 3.0, 1.5), (0.0, 0.7, 0.0), 14.0, 8.0),
    ((0.3, 0.4, 1.0), (0.0, 3.5, 3.5), (1.2, 0.0, 1.6), 13.0, 0.0),
]
CELLS = 64


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.08, 0.08, 0.08, 1.0))
    # a dim white light from the front, so that what no spot reaches still shows
    glLightfv(GL_LIGHT3, GL_DIFFUSE, (0.25, 0.25, 0.25, 1.0))
    glEnable(GL_LIGHT3)
    for index, (color, _, _, cutoff, exponent) in enumerate(SPOTS):
        light = GL_LIGHT0 + index
        glLightfv(light, GL_DIFFUSE, (*color, 1.0))
        glLightfv(light, GL_SPECULAR, (*color, 1.0))
        glLightf(light, GL_SPOT_CUTOFF, cutoff)
        glLightf(light, GL_SPOT_EXPONENT, exponent)
        glEnable(light)


def floor():
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.2, 0.2, 0.2, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0)
    size = 8.0 / CELLS
    glNormal3f(0.0, 1.0, 0.0)
    for row in range(CELLS):
        z0 = -4.0 + row * size
        glBegin(GL_QUAD_STRIP)
        for column in range(CELLS + 1):
            x = -4.0 + column * size
            glVertex3f(x, 0.0, z0 + size)
            glVertex3f(x, 0.0, z0)
        glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -1.0, -7.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glLightfv(GL_LIGHT3, GL_POSITION, (0.0, 1.0, 1.0, 0.0))
    for index, (_, position, target, _, _) in enumerate(SPOTS):
        light = GL_LIGHT0 + index
        glLightfv(light, GL_POSITION, (*position, 1.0))
        direction = [t - p for t, p in zip(target, position, strict=True)]
        glLightfv(light, GL_SPOT_DIRECTION, direction)
    floor()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)
    glPushMatrix()
    glTranslatef(0.0, 0.7, 0.0)
    glutSolidSphere(0.7, 40, 30)
    glPopMatrix()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glFrustum(-0.4 * aspect, 0.4 * aspect, -0.4, 0.4, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutCreateWindow(b"spotlights")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

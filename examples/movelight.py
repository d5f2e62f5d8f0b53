"""A moving light: a point light circles a torus, and the shading follows it.

Each frame moves the light 30 degrees (a timer set after each frame asks for the next), so
``glemu run --frames 12 -o movelight{:02d}.png examples/movelight.py`` makes a full turn.
The light is drawn as a small unlit cube where it is.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

step = 0


def init():
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 0.95, 0.8, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.15)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.1, 0.15, 0.3, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.5, 0.9, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.5)
    glRotatef(25.0, 1.0, 0.0, 0.0)

    glPushMatrix()  # the light moves with its own rotation
    glRotatef(30.0 * step, 0.0, 1.0, 0.0)
    glTranslatef(0.0, 0.6, 2.2)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 0.0, 1.0))
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 0.9, 0.3)
    glutWireCube(0.15)
    glEnable(GL_LIGHTING)
    glPopMatrix()

    glRotatef(90.0, 1.0, 0.0, 0.0)
    glutSolidTorus(0.4, 1.2, 24, 48)
    glutSwapBuffers()
    glutTimerFunc(50, advance, step + 1)


def advance(value):
    global step
    step = value
    glutPostRedisplay()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutCreateWindow(b"movelight")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

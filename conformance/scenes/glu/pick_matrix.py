"""gluPickMatrix magnifies a 16 x 12 pixel region of a lit gluSphere."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 64, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPickMatrix(30, 26, 16, 12, (0, 0, WIDTH, HEIGHT))
    gluPerspective(50, WIDTH / HEIGHT, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -4)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1, 1, 2, 0))
    quadric = gluNewQuadric()
    gluSphere(quadric, 1.2, 32, 20)
    gluDeleteQuadric(quadric)

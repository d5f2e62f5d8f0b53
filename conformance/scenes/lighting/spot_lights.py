"""Spot lights on a plane: cutoffs 20 and 35 degrees, spot exponents 0 and 25, one tilted."""

from OpenGL.GL import *

from shapes import grid, perspective

WIDTH, HEIGHT = 96, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1))
    spots = [
        (GL_LIGHT0, (-1.8, 0, 2.5, 1), (0, 0, -1), 20, 0, (1, 0.9, 0.5, 1)),
        (GL_LIGHT1, (1.8, 0, 2.5, 1), (0, 0, -1), 35, 25, (0.5, 0.8, 1, 1)),
        (GL_LIGHT2, (0, -2.5, 1.5, 1), (0.1, 1, -0.6), 30, 5, (1, 0.3, 0.6, 1)),
    ]
    for light, position, direction, cutoff, exponent, color in spots:
        glEnable(light)
        glLightfv(light, GL_POSITION, position)
        glLightfv(light, GL_SPOT_DIRECTION, direction)
        glLightf(light, GL_SPOT_CUTOFF, cutoff)
        glLightf(light, GL_SPOT_EXPONENT, exponent)
        glLightfv(light, GL_DIFFUSE, color)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    grid(9, 48)

"""All eight lights at once, each a different color and direction, on one sphere."""

from math import cos, pi, sin

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 80, 80

COLORS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]
COLORS += [(0, 1, 1), (1, 0, 1), (1, 0.5, 0), (0.5, 0.5, 1)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1.2, 1.2, -1.2, 1.2, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    for i, (r, g, b) in enumerate(COLORS):
        light = GL_LIGHT0 + i
        angle = 2 * pi * i / 8
        glEnable(light)
        glLightfv(light, GL_POSITION, (cos(angle), sin(angle), 1.2, 0))
        glLightfv(light, GL_DIFFUSE, (0.3 * r, 0.3 * g, 0.3 * b, 1))
        glLightfv(light, GL_SPECULAR, (0.7 * r, 0.7 * g, 0.7 * b, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 40)
    sphere(1.1, 32, 24)

"""Light positions are fixed in eye space when glLightfv is called, under the modelview then."""

from OpenGL.GL import *

from shapes import grid, perspective

WIDTH, HEIGHT = 80, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    glTranslatef(0, 0, -5)
    glRotatef(-50, 1, 0, 0)
    # A point light placed in the plane's own coordinates, above its corner.
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.5, 1.5, 0.8, 1))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 0.6, 0.2, 1))
    glPushMatrix()
    glRotatef(90, 0, 0, 1)
    # A second light given under a further rotation: a quarter turn from the first.
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT1, GL_POSITION, (-1.5, 1.5, 0.8, 1))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.2, 0.6, 1, 1))
    glPopMatrix()
    # Moving the plane afterwards does not move the lights.
    glTranslatef(0.4, 0, 0)
    grid(4, 32)

"""glColorMaterial in four modes (ambient and diffuse, diffuse, specular, emission) with glColor."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 128, 40

MODES = [GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-4, 4, -1.25, 1.25, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.3, 0.3, 0.3, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 10)
    glEnable(GL_COLOR_MATERIAL)
    for i, mode in enumerate(MODES):
        glColorMaterial(GL_FRONT, mode)
        glPushMatrix()
        glTranslatef(-3 + 2 * i, 0, 0)
        glRotatef(-90, 1, 0, 0)
        glColor3f(0.9, 0.2 + 0.2 * i, 0.1)
        sphere(0.95, 24, 14)
        glPopMatrix()
    glDisable(GL_COLOR_MATERIAL)

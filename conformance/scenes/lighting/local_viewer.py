"""GL_LIGHT_MODEL_LOCAL_VIEWER off (left) and on (right): the highlight moves on a near plane."""

from OpenGL.GL import *

from shapes import grid, perspective

WIDTH, HEIGHT = 96, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.2, 0.3, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    for index, local in enumerate((GL_FALSE, GL_TRUE)):
        glViewport(48 * index, 0, 48, 48)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        perspective(60, 1, 0.5, 10)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local)
        glLightfv(GL_LIGHT0, GL_POSITION, (0.25, 0.2, 1, 0))
        glTranslatef(0, 0, -2)
        glRotatef(-8, 0, 1, 0)
        grid(3, 24)

"""GL_RESCALE_NORMAL off (left) and on (right) under a uniform scale of the modelview."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 96, 48


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2, 2, -1, 1, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-0.4, 0.6, 1, 0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.5, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 16)
    for x, enabled in ((-1, False), (1, True)):
        if enabled:
            glEnable(GL_RESCALE_NORMAL)
        glPushMatrix()
        glTranslatef(x, 0, 0)
        glScalef(0.45, 0.45, 0.45)  # the unit normals come out 0.45 long
        glRotatef(-90, 1, 0, 0)
        sphere(2, 24, 14)
        glPopMatrix()
        glDisable(GL_RESCALE_NORMAL)

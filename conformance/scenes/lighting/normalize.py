"""GL_NORMALIZE off (left) and on (right) under a non-uniform scale and unit-less normals."""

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
    glLightfv(GL_LIGHT0, GL_POSITION, (0.3, 0.5, 1, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.9, 0.4, 1))
    for x, enabled in ((-1, False), (1, True)):
        if enabled:
            glEnable(GL_NORMALIZE)
        glPushMatrix()
        glTranslatef(x, 0.3, 0)
        glScalef(0.9, 0.5, 0.3)
        glRotatef(-90, 1, 0, 0)
        sphere(1, 20, 12)
        glPopMatrix()
        # A strip whose normal has length 3.
        glPushMatrix()
        glTranslatef(x, -0.65, 0)
        glScalef(1, 0.25, 1)
        glRotatef(-25, 1, 0, 0)
        glNormal3f(0, 0, 3)
        glBegin(GL_QUADS)
        glVertex2f(-0.9, -1)
        glVertex2f(0.9, -1)
        glVertex2f(0.9, 1)
        glVertex2f(-0.9, 1)
        glEnd()
        glPopMatrix()
        glDisable(GL_NORMALIZE)

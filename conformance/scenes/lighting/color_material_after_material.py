"""Red Book colormat.c: glMaterial, then GL_COLOR_MATERIAL on; the material until a new color."""

from OpenGL.GL import *

from shapes import sphere

WIDTH, HEIGHT = 96, 32


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3, 3, -1, 1, -5, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 25)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    # the current color is still (1, 1, 1, 1): white again, then a new color
    for x, color in ((-2, None), (0, (1, 1, 1)), (2, (0.9, 0.4, 0.1))):
        if color is not None:
            glColor3f(*color)
        glPushMatrix()
        glTranslatef(x, 0, 0)
        glRotatef(-90, 1, 0, 0)
        sphere(0.9, 24, 14)
        glPopMatrix()

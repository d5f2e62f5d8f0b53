"""The five platonic solids, glutSolid*, flat-shaded and lit, with GL_NORMALIZE on scaled ones."""

from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 160, 96


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-5, 5, -3, 3, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1))
    solids = [
        ((-3.4, 1.3), 1.1, (0.9, 0.3, 0.3, 1), glutSolidTetrahedron),
        ((0, 1.3), 1.0, (0.3, 0.9, 0.3, 1), lambda: glutSolidCube(1.3)),
        ((3.4, 1.3), 1.2, (0.3, 0.4, 0.9, 1), glutSolidOctahedron),
        ((-1.7, -1.4), 0.7, (0.9, 0.8, 0.3, 1), glutSolidDodecahedron),
        ((1.7, -1.4), 1.2, (0.8, 0.4, 0.9, 1), glutSolidIcosahedron),
    ]
    for (x, y), scale, color, solid in solids:
        glPushMatrix()
        glTranslatef(x, y, 0)
        glRotatef(30, 1, 0.5, 0)
        glRotatef(20, 0, 1, 0)
        glScalef(scale, scale, scale)
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color)
        solid()
        glPopMatrix()

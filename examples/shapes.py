"""Every GLUT shape, lit: the solids on top, the wire forms below.

Sphere, cube, cone, torus, teapot, tetrahedron, octahedron, dodecahedron, icosahedron,
rhombic dodecahedron and cylinder, as freeglut draws them.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

SHAPES = [  # (solid, wire, arguments, scale)
    (glutSolidSphere, glutWireSphere, (0.8, 16, 12), 1.0),
    (glutSolidCube, glutWireCube, (1.2,), 1.0),
    (glutSolidCone, glutWireCone, (0.7, 1.4, 16, 4), 1.0),
    (glutSolidTorus, glutWireTorus, (0.25, 0.6, 12, 24), 1.0),
    (glutSolidTeapot, glutWireTeapot, (0.6,), 1.0),
    (glutSolidTetrahedron, glutWireTetrahedron, (), 0.8),
    (glutSolidOctahedron, glutWireOctahedron, (), 0.8),
    (glutSolidDodecahedron, glutWireDodecahedron, (), 0.45),
    (glutSolidIcosahedron, glutWireIcosahedron, (), 0.8),
    (glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron, (), 0.8),
    (glutSolidCylinder, glutWireCylinder, (0.5, 1.2, 16, 3), 1.0),
]
COLUMNS = 6


def init():
    glClearColor(0.95, 0.95, 0.95, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)  # the polyhedra are scaled
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 2.0, 3.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.45, 0.85, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0)


def place(index, wire, solid):
    row = index // COLUMNS + (2 if wire else 0)
    glTranslatef(1.0 + 2.0 * (index % COLUMNS), 7.0 - 2.0 * row, 0.0)
    if solid is glutSolidTeapot:  # the teapot stands on y, the others on z
        glRotatef(20.0, 1.0, 0.0, 0.0)
        return
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(30.0, 0.0, 0.0, 1.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for index, (solid, wire, args, scale) in enumerate(SHAPES):
        glEnable(GL_LIGHTING)
        glPushMatrix()
        place(index, False, solid)
        glScalef(scale, scale, scale)
        solid(*args)
        glPopMatrix()
        glDisable(GL_LIGHTING)
        glColor3f(0.2, 0.25, 0.35)
        glPushMatrix()
        place(index, True, solid)
        glScalef(scale, scale, scale)
        wire(*args)
        glPopMatrix()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 2.0 * COLUMNS, 0.0, 8.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 320)
glutCreateWindow(b"shapes")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

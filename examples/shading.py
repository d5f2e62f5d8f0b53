"""Flat, Gouraud and Phong shading side by side, on the same lit sphere.

Flat shading lights each facet once; Gouraud lights the vertices and interpolates the
colors, so the highlight breaks up on a coarse mesh; Phong interpolates the normal and
lights every pixel. The fixed-function pipeline has no Phong shading: where the GL offers
the GL_WIN_phong_shading extension (glemu does) the third sphere uses it, elsewhere (or
with --portable) it is drawn as Gouraud on a mesh fine enough to look the same.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

GL_PHONG_WIN = 0x80EA  # from GL_WIN_phong_shading


def phong_available():
    return "--portable" not in sys.argv and bool(glutExtensionSupported(b"GL_WIN_phong_shading"))


def init():
    glClearColor(0.12, 0.12, 0.14, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-2.0, 3.0, 4.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.1, 0.05, 0.05, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.8, 0.25, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0)


def sphere_at(x, model, slices, stacks):
    glShadeModel(model)
    glPushMatrix()
    glTranslatef(x, 0.0, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)  # poles up and down
    glutSolidSphere(0.9, slices, stacks)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    sphere_at(-2.1, GL_FLAT, 16, 12)
    sphere_at(0.0, GL_SMOOTH, 16, 12)
    if phong_available():
        sphere_at(2.1, GL_PHONG_WIN, 16, 12)
    else:
        sphere_at(2.1, GL_SMOOTH, 96, 72)
    glShadeModel(GL_SMOOTH)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glOrtho(-1.2 * aspect, 1.2 * aspect, -1.2, 1.2, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 170)
glutCreateWindow(b"shading")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

"""What normals do to lighting: one faceted dome, four ways.

Top left: one normal per face (each facet flat). Top right: the sphere's normal at each
vertex (smooth), with the normals drawn as lines. Bottom left: the same, squashed by
glScalef without GL_NORMALIZE, so the normals are no longer unit length and the lighting is
wrong. Bottom right: squashed with GL_NORMALIZE, lit correctly.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

RINGS, SEGMENTS = 6, 12


def point(ring, segment):
    """A point of the unit hemisphere (z up): ring 0 is the pole."""
    theta = 0.5 * math.pi * ring / RINGS
    phi = 2.0 * math.pi * segment / SEGMENTS
    return (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))


def face_normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n))
    return tuple(x / length for x in n)


def dome(per_face):
    glBegin(GL_TRIANGLES)
    for ring in range(RINGS):
        for segment in range(SEGMENTS):
            quad = [point(ring, segment), point(ring + 1, segment),
                    point(ring + 1, segment + 1), point(ring, segment + 1)]  # fmt: skip
            for triangle in ((0, 1, 2), (0, 2, 3)) if ring else ((0, 1, 2),):
                corners = [quad[i] for i in triangle]
                normal = face_normal(*corners)
                for corner in corners:
                    glNormal3fv(normal if per_face else corner)
                    glVertex3f(*corner)
    glEnd()


def normal_lines():
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 0.4)
    glBegin(GL_LINES)
    for ring in range(RINGS + 1):
        for segment in range(SEGMENTS if ring else 1):
            x, y, z = point(ring, segment)
            glVertex3f(x, y, z)
            glVertex3f(1.3 * x, 1.3 * y, 1.3 * z)
    glEnd()
    glEnable(GL_LIGHTING)


def panel(x, y, per_face=False, squash=False, normalize=False, lines=False):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(15.0, 0.0, 0.0, 1.0)
    if squash:
        glScalef(1.0, 1.0, 0.45)
    if normalize:
        glEnable(GL_NORMALIZE)
    dome(per_face)
    glDisable(GL_NORMALIZE)
    if lines:
        normal_lines()
    glPopMatrix()


def init():
    glClearColor(0.15, 0.17, 0.2, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.6, 1.0, 0.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.3, 0.7, 0.5, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    panel(-1.5, 1.1, per_face=True)
    panel(1.5, 1.1, lines=True)
    panel(-1.5, -1.4, squash=True)
    panel(1.5, -1.4, squash=True, normalize=True)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glOrtho(-2.6 * aspect, 2.6 * aspect, -2.6, 2.6, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 320)
glutCreateWindow(b"normals")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

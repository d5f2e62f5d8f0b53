"""A lit torus drawn from vertex buffer objects, with PyOpenGL's OpenGL.arrays.vbo helper.

The positions and normals are interleaved in one VBO (the normals at ``vertices + 12``), the
triangles' indices in a second one bound to GL_ELEMENT_ARRAY_BUFFER; each frame binds them,
points the arrays into them and draws with one glDrawElements. Keys: space turns the torus,
q or Esc quits.
"""

import math
import sys

import numpy as np
from OpenGL.arrays import vbo
from OpenGL.GL import *
from OpenGL.GLUT import *

RINGS, SIDES = 24, 12
angle = 30.0
vertices = indices = None


def torus(major, minor):
    """(position, normal) rows of float32 and the triangles' uint16 indices."""
    rows = []
    for i in range(RINGS):
        theta = 2.0 * math.pi * i / RINGS
        for j in range(SIDES):
            phi = 2.0 * math.pi * j / SIDES
            ring = (math.cos(theta), math.sin(theta))
            normal = (ring[0] * math.cos(phi), ring[1] * math.cos(phi), math.sin(phi))
            centre = (major * ring[0], major * ring[1], 0.0)
            rows.append([c + minor * n for c, n in zip(centre, normal, strict=True)] + list(normal))
    triangles = []
    for i in range(RINGS):
        for j in range(SIDES):
            a, b = i * SIDES + j, ((i + 1) % RINGS) * SIDES + j
            c, d = ((i + 1) % RINGS) * SIDES + (j + 1) % SIDES, i * SIDES + (j + 1) % SIDES
            triangles += [a, b, c, a, c, d]
    return np.array(rows, np.float32), np.array(triangles, np.uint16)


def init():
    global vertices, indices
    data, elements = torus(0.6, 0.25)
    vertices = vbo.VBO(data, usage=GL_STATIC_DRAW)
    indices = vbo.VBO(elements, usage=GL_STATIC_DRAW, target=GL_ELEMENT_ARRAY_BUFFER)
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(angle, 1.0, 0.3, 0.0)
    vertices.bind()
    indices.bind()
    try:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, vertices)
        glNormalPointer(GL_FLOAT, 24, vertices + 12)
        glDrawElements(GL_TRIANGLES, len(indices), GL_UNSIGNED_SHORT, indices)
    finally:
        indices.unbind()
        vertices.unbind()
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableClientState(GL_NORMAL_ARRAY)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.5 * height / max(width, 1), 0.5 * height / max(width, 1), 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    global angle
    if key in (b"q", b"\x1b"):
        sys.exit(0)
    if key == b" ":
        angle += 15.0
        glutPostRedisplay()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(320, 240)
    glutCreateWindow(b"VBO torus")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutMainLoop()


if __name__ == "__main__":
    main()

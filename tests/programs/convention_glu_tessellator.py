"""Convention: GLU's tessellator as PyOpenGL programs drive it (after the Red Book's
tess.c): GL entry points passed as the callbacks, Python tuples as vertex data, a combine
callback that returns a new vertex's data (its color mixed by the weights; later the
coordinates array it was given), the _DATA forms with a function as the polygon data,
gluTessCallback(tess, GLU_TESS_VERTEX_DATA, None) in the cleanup, and the polygons
compiled into display lists."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

RECTANGLE = [(50.0, 50.0, 0.0), (200.0, 50.0, 0.0), (200.0, 200.0, 0.0), (50.0, 200.0, 0.0)]
TRIANGLE = [(75.0, 75.0, 0.0), (125.0, 175.0, 0.0), (175.0, 75.0, 0.0)]
STAR = [
    (250.0, 50.0, 0.0, 1.0, 0.0, 1.0),
    (325.0, 200.0, 0.0, 1.0, 1.0, 0.0),
    (400.0, 50.0, 0.0, 0.0, 1.0, 1.0),
    (250.0, 150.0, 0.0, 1.0, 0.0, 0.0),
    (400.0, 150.0, 0.0, 0.0, 1.0, 0.0),
]


def error(code):
    print("Tessellation Error:", gluErrorString(code))
    sys.exit(1)


def vertex(data):
    glColor3dv(data[3:6])
    glVertex3dv(data[0:3])


def combine(coords, data, weights):
    mixed = [0.0, 0.0, 0.0]
    for vertex_data, weight in zip(data, weights, strict=True):
        if vertex_data is not None:
            for i in range(3):
                mixed[i] += weight * vertex_data[3 + i]
    return (coords[0], coords[1], coords[2], *mixed)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tobj, GLU_TESS_END, glEnd)
    gluTessCallback(tobj, GLU_TESS_ERROR, error)

    glNewList(1, GL_COMPILE)
    glShadeModel(GL_FLAT)
    glColor3f(0.2, 0.6, 1.0)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for point in RECTANGLE:
        gluTessVertex(tobj, point, point)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for point in TRIANGLE:
        gluTessVertex(tobj, point, point)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    gluTessCallback(tobj, GLU_TESS_VERTEX, vertex)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combine)
    glNewList(2, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for point in STAR:
        gluTessVertex(tobj, point[:3], point)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()

    # The _DATA forms: the polygon data (a scale and an offset) reaches every callback.
    gluTessCallback(tobj, GLU_TESS_BEGIN_DATA, lambda mode, data: glBegin(mode))
    gluTessCallback(tobj, GLU_TESS_VERTEX_DATA, lambda v, data: glVertex2d(*data(v)))
    gluTessCallback(tobj, GLU_TESS_END_DATA, lambda data: glEnd())
    gluTessCallback(tobj, GLU_TESS_COMBINE, lambda coords, data, weights: coords)
    glNewList(3, GL_COMPILE)
    glColor3f(1.0, 0.5, 0.0)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD)
    gluTessBeginPolygon(tobj, lambda v: (0.3 * v[0] + 405.0, 0.3 * v[1] + 165.0))
    overlapping_star = [(x - 120.0, y, z) for x, y, z, *_ in STAR]
    for contour in (RECTANGLE, TRIANGLE, overlapping_star):
        gluTessBeginContour(tobj)
        for point in contour:
            gluTessVertex(tobj, point, point)
        gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluTessCallback(tobj, GLU_TESS_VERTEX_DATA, None)  # leaves a callback that fails
    gluDeleteTess(tobj)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glCallList(1)
    glCallList(2)
    glCallList(3)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 500.0, 0.0, 250.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(500, 250)
glutCreateWindow(b"tess")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()

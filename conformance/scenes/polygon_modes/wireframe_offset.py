"""glPolygonOffset: a lit sphere pushed back by (1, 1) with its white wireframe drawn over it."""

from OpenGL.GL import *

from shapes import perspective, sphere

WIDTH, HEIGHT = 96, 80


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(40, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glTranslatef(0, 0, -5)
    glRotatef(-60, 1, 0, 0)
    glRotatef(20, 0, 0, 1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.6, 0.9, 1))
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1, 1)
    sphere(1.6, 16, 10)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glColor3f(1, 1, 1)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    sphere(1.6, 16, 10)

"""GLU_LINE, GLU_SILHOUETTE and GLU_POINT quadrics, and a flat-normal GLU_FILL sphere."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 128, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(-4, 4, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    quadric = gluNewQuadric()
    styles = [
        (-3, GLU_LINE, (1, 1, 0)),
        (-1, GLU_SILHOUETTE, (0, 1, 1)),
        (1, GLU_POINT, (1, 0.5, 1)),
    ]
    for x, style, color in styles:
        gluQuadricDrawStyle(quadric, style)
        glColor3f(*color)
        glPushMatrix()
        glTranslatef(x, 0.6, 0)
        glRotatef(70, 1, 0, 0)
        gluSphere(quadric, 0.8, 12, 8)
        glPopMatrix()
        glPushMatrix()
        glTranslatef(x, -1.2, 0)
        gluDisk(quadric, 0.2, 0.7, 10, 3)
        glPopMatrix()
    gluQuadricDrawStyle(quadric, GLU_FILL)
    gluQuadricNormals(quadric, GLU_FLAT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 1, 0))
    glTranslatef(3, 0, 0)
    glRotatef(30, 1, 1, 0)
    gluSphere(quadric, 0.9, 10, 7)
    gluDeleteQuadric(quadric)

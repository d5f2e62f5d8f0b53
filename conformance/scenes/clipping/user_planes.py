"""glClipPlane: a lit two-sided sphere cut by two planes set under different modelviews."""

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
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.6, 0.2, 1))
    glMaterialfv(GL_BACK, GL_DIFFUSE, (0.2, 0.5, 0.9, 1))
    glTranslatef(0, 0, -6)
    glClipPlane(GL_CLIP_PLANE0, (1, 0.4, 0, 0.3))
    glRotatef(35, 1, 0, 0)
    glClipPlane(GL_CLIP_PLANE1, (0, -1, 0.3, 0.6))
    glEnable(GL_CLIP_PLANE0)
    glEnable(GL_CLIP_PLANE1)
    glRotatef(-70, 1, 0, 0)
    sphere(1.7, 24, 16)

"""glPolygonMode per face: a cube with front faces as lines, back faces as points, then culled."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 64

FACES = [
    [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
    [(-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)],
    [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)],
    [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
    [(-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)],
    [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
]


def cube():
    glBegin(GL_QUADS)
    for k, face in enumerate(FACES):
        for i, corner in enumerate(face):
            glColor3f((k + i) % 2, (k // 2) % 2, 0.3 + 0.1 * k)
            glVertex3f(*corner)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLineWidth(2)
    glPointSize(4)
    glPolygonMode(GL_FRONT, GL_LINE)
    glPolygonMode(GL_BACK, GL_POINT)
    for x, cull in ((-1.6, None), (1.6, GL_FRONT)):
        glLoadIdentity()
        glTranslatef(x, 0, -7)
        glRotatef(35, 1, 0, 0)
        glRotatef(30, 0, 1, 0)
        if cull is not None:
            glEnable(GL_CULL_FACE)
            glCullFace(cull)
        cube()

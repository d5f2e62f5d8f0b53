"""A cube in perspective with back faces culled and no depth test: only its front shows."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 80, 80

CORNERS = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
# Counter-clockwise seen from outside.
FACES = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_CULL_FACE)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glRotatef(35, 1, 0, 0)
    glRotatef(-40, 0, 1, 0)
    glBegin(GL_QUADS)
    for face in FACES:
        for corner in face:
            x, y, z = CORNERS[corner]
            glColor3f((x + 1) / 2, (y + 1) / 2, (z + 1) / 2)
            glVertex3f(x, y, z)
    glEnd()

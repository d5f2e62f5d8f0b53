"""Three triangles piercing one another in perspective, depth tested with GL_LESS."""

from OpenGL.GL import *

from shapes import perspective

WIDTH, HEIGHT = 96, 80


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glRotatef(30, 1, 0, 0)
    glRotatef(20, 0, 1, 0)
    for angle, color in ((0, (1, 0.2, 0.2)), (120, (0.2, 1, 0.2)), (240, (0.3, 0.3, 1))):
        glPushMatrix()
        glRotatef(angle, 0, 1, 0)
        glBegin(GL_TRIANGLES)
        glColor3f(*color)
        glVertex3f(-2, -1, 1)
        glColor3f(1, 1, 1)
        glVertex3f(2, -1, 1)
        glColor3f(*color)
        glVertex3f(0, 1.5, -1.5)
        glEnd()
        glPopMatrix()

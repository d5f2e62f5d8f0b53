"""All eight glDepthFunc functions, one per viewport, on crossing ramps with equal depths."""

from OpenGL.GL import *

WIDTH, HEIGHT = 128, 64

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]


def ramp(z0, z1, size):
    glBegin(GL_QUADS)
    glVertex3f(-size, -size, z0)
    glVertex3f(size, -size, z1)
    glVertex3f(size, size, z1)
    glVertex3f(-size, size, z0)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for index, func in enumerate(FUNCS):
        glViewport(32 * (index % 4), 32 * (index // 4), 32, 32)
        glDepthFunc(GL_LESS)
        glColor3f(1, 0, 0)
        ramp(-0.8, 0.8, 0.9)
        glDepthFunc(func)
        glColor3f(0, 1, 0)
        glBegin(GL_TRIANGLES)
        glVertex3f(-0.8, -0.8, 0.7)
        glVertex3f(0.8, -0.6, -0.7)
        glVertex3f(0.0, 0.9, 0.0)
        glEnd()
        # The inner part of the first ramp again: exactly equal depths where not overdrawn.
        glColor3f(0, 0, 1)
        ramp(-0.4, 0.4, 0.5)

"""glDepthRange narrowed and reversed: the same two crossing ramps in three depth ranges."""

from OpenGL.GL import *

WIDTH, HEIGHT = 96, 32


def crossing_ramps():
    glBegin(GL_QUADS)
    glColor3f(1, 0.5, 0)
    glVertex3f(-0.9, -0.9, -0.9)
    glVertex3f(0.9, -0.9, 0.9)
    glVertex3f(0.9, 0.9, 0.9)
    glVertex3f(-0.9, 0.9, -0.9)
    glColor3f(0, 0.5, 1)
    glVertex3f(-0.9, -0.7, 0.6)
    glVertex3f(0.9, -0.7, -0.6)
    glVertex3f(0.9, 0.7, -0.6)
    glVertex3f(-0.9, 0.7, 0.6)
    glEnd()


def draw():
    glClearColor(0, 0, 0, 1)
    glEnable(GL_DEPTH_TEST)
    for index, (near, far, func, clear) in enumerate(
        [(0.0, 1.0, GL_LESS, 1.0), (0.4, 0.6, GL_LESS, 1.0), (1.0, 0.0, GL_GREATER, 0.0)]
    ):
        glViewport(32 * index, 0, 32, 32)
        glDepthRange(near, far)
        glDepthFunc(func)
        glClearDepth(clear)
        glClear(GL_DEPTH_BUFFER_BIT)
        crossing_ramps()

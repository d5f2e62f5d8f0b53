"""A picking program: each click selects what is under it (gluPickMatrix and GL_SELECT),
prints the hit records and the nearest object's name, and draws that object highlighted."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 64, 48
# (name, color, corners at their depths): two overlapping quads, a triangle, a tilted quad
OBJECTS = [
    (1, (1, 0, 0), [(-1.5, -1, -4), (0.5, -1, -4), (0.5, 1, -4), (-1.5, 1, -4)]),
    (2, (0, 1, 0), [(-0.5, -0.5, -3), (1.5, -0.5, -3), (1.5, 1.5, -3.5), (-0.5, 1.5, -3.5)]),
    (3, (0, 0, 1), [(-2.5, -1.8, -5), (-1, -1.8, -5), (-1.8, -0.6, -6)]),
    (4, (1, 1, 0), [(1, -1.8, -4), (2.5, -1.8, -6), (2.5, -0.8, -6), (1, -0.8, -4)]),
]
selected = None


def draw_objects(names):
    for name, color, corners in OBJECTS:
        if names:
            glLoadName(name)
        glColor3f(*((1, 1, 1) if name == selected else color))
        glBegin(GL_POLYGON)
        for corner in corners:
            glVertex3f(*corner)
        glEnd()


def projection():
    gluPerspective(50, WIDTH / HEIGHT, 1, 20)


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    projection()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    draw_objects(False)
    glutSwapBuffers()


def pick(x, y):
    global selected
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(64)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluPickMatrix(x, viewport[3] - y, 3, 3, viewport)
    projection()
    glMatrixMode(GL_MODELVIEW)
    draw_objects(True)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    hits = glRenderMode(GL_RENDER)
    for record in hits:
        names = [int(name) for name in record.names]
        print(f"  hit {names} near {float(record.near)!r} far {float(record.far)!r}")
    nearest = min(hits, key=lambda record: record.near, default=None)
    selected = int(nearest.names[-1]) if nearest is not None else None
    print(f"click at {x} {y}: {selected}")
    glutPostRedisplay()


def mouse(button, state, x, y):
    print(f"mouse {button} {state} {x} {y}")
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        pick(x, y)


def motion(x, y):
    print(f"drag {x} {y}")


def passive(x, y):
    print(f"move {x} {y}")


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(WIDTH, HEIGHT)
glutCreateWindow(b"picking")
glutDisplayFunc(display)
glutMouseFunc(mouse)
glutMotionFunc(motion)
glutPassiveMotionFunc(passive)
glutMainLoop()

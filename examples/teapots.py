"""A grid of lit teapots, one material each: the classic material table of the Red Book.

Run it with ``glemu run examples/teapots.py -o teapots.png``, or with python and PyOpenGL
on a real display.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

# name: ambient, diffuse, specular (RGB), shininess (times 128)
MATERIALS = [
    (
        "emerald",
        (0.0215, 0.1745, 0.0215),
        (0.07568, 0.61424, 0.07568),
        (0.633, 0.727811, 0.633),
        0.6,
    ),
    ("jade", (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1),
    (
        "obsidian",
        (0.05375, 0.05, 0.06625),
        (0.18275, 0.17, 0.22525),
        (0.332741, 0.328634, 0.346435),
        0.3,
    ),
    ("pearl", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088),
    (
        "ruby",
        (0.1745, 0.01175, 0.01175),
        (0.61424, 0.04136, 0.04136),
        (0.727811, 0.626959, 0.626959),
        0.6,
    ),
    (
        "turquoise",
        (0.1, 0.18725, 0.1745),
        (0.396, 0.74151, 0.69102),
        (0.297254, 0.30829, 0.306678),
        0.1,
    ),
    (
        "brass",
        (0.329412, 0.223529, 0.027451),
        (0.780392, 0.568627, 0.113725),
        (0.992157, 0.941176, 0.807843),
        0.21794872,
    ),
    (
        "bronze",
        (0.2125, 0.1275, 0.054),
        (0.714, 0.4284, 0.18144),
        (0.393548, 0.271906, 0.166721),
        0.2,
    ),
    ("chrome", (0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    (
        "copper",
        (0.19125, 0.0735, 0.0225),
        (0.7038, 0.27048, 0.0828),
        (0.256777, 0.137622, 0.086014),
        0.1,
    ),
    (
        "gold",
        (0.24725, 0.1995, 0.0745),
        (0.75164, 0.60648, 0.22648),
        (0.628281, 0.555802, 0.366065),
        0.4,
    ),
    (
        "silver",
        (0.19225, 0.19225, 0.19225),
        (0.50754, 0.50754, 0.50754),
        (0.508273, 0.508273, 0.508273),
        0.4,
    ),
    (
        "cyan plastic",
        (0.0, 0.1, 0.06),
        (0.0, 0.50980392, 0.50980392),
        (0.50196078, 0.50196078, 0.50196078),
        0.25,
    ),
    ("green plastic", (0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
    ("red plastic", (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    ("yellow plastic", (0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.6, 0.6, 0.5), 0.25),
    ("cyan rubber", (0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125),
    ("green rubber", (0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125),
    ("red rubber", (0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125),
    ("yellow rubber", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
]
COLUMNS, ROWS = 5, 4


def init():
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 3.0, 3.0, 0.0))
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.1, 0.1, 0.12, 1.0)


def teapot(x, y, material):
    _, ambient, diffuse, specular, shininess = material
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, (*ambient, 1.0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (*diffuse, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (*specular, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, shininess * 128.0)
    glutSolidTeapot(0.7)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for index, material in enumerate(MATERIALS):
        column, row = index % COLUMNS, index // COLUMNS
        teapot(1.0 + 2.0 * column, 1.0 + 2.0 * (ROWS - 1 - row), material)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / height
    glOrtho(0.0, 2.0 * ROWS * aspect, 0.0, 2.0 * ROWS, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 400)
glutCreateWindow(b"teapots")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()

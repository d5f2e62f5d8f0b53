#! /usr/bin/env python
# rotating color cube
# Copyright (C) 2007  "Peter Roesch" <Peter.Roesch@fh-augsburg.de>
#
# This code is licensed under the PyOpenGL License.
# Details are given in the file license.txt included in this distribution.

from __future__ import absolute_import
from __future__ import print_function
import sys

try:
    from OpenGL.GLUT import *
    from OpenGL.GL import *
    from OpenGL.GLU import *
except:
    print(""" Error: PyOpenGL not installed properly """)
    sys.exit()

import array

vertices = array.array(
    "f",
    [
        -1,
        -1,
        1,
        -1,
        1,
        1,
        1,
        1,
        1,
        1,
        -1,
        1,
        -1,
        -1,
        -1,
        -1,
        1,
        -1,
        1,
        1,
        -1,
        1,
        -1,
        -1,
    ],
)

colors = array.array(
    "f", [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]
)

cIndices = array.array(
    "B", [0, 3, 2, 1, 2, 3, 7, 6, 0, 4, 7, 3, 1, 2, 6, 5, 4, 5, 6, 7, 0, 1, 5, 4]
)


def ar_as_bytes(ar):
    return ar.tobytes() if hasattr(ar, "tobytes") else ar.tostring()


animationAngle = 0.0
frameRate = 25

from time import sleep


def animationStep():
    global animationAngle
    global frameRate
    animationAngle += 2
    while animationAngle > 360:
        animationAngle -= 360
    sleep(1 / float(frameRate))
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2, 2, -2, 2, -2, 2)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glRotatef(animationAngle, 1, 1, 1)
    glEnableClientState(GL_COLOR_ARRAY)
    glEnableClientState(GL_VERTEX_ARRAY)
    glColorPointer(3, GL_FLOAT, 0, ar_as_bytes(colors))
    glVertexPointer(3, GL_FLOAT, 0, ar_as_bytes(vertices))
    glDrawElements(GL_QUADS, 24, GL_UNSIGNED_BYTE, ar_as_bytes(cIndices))
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def init():
    if not (glColorPointer and glVertexPointer and glDrawElements):
        print(""" Error: no vertex array support""")
        sys.exit()
    glClearColor(0, 0, 0, 0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0])
init()
glutDisplayFunc(display)
glutIdleFunc(animationStep)
glutMainLoop()

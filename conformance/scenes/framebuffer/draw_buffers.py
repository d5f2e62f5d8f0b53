"""glDrawBuffer, glReadBuffer in a double-buffered window: front, back, both, none; front read."""

import numpy
from OpenGL.GL import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 64, 48


def draw():
    glClearColor(0.6, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)  # the back, drawn into by default
    glDrawBuffer(GL_FRONT)
    glClearColor(0.1, 0.1, 0.6, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.2, 0.8, 0.2)
    glRectf(-0.2, -1, 0.6, 0.2)  # into the front only
    glDrawBuffer(GL_FRONT_AND_BACK)  # blended into each with its own destination
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor4f(0.3, 0.3, 0.3, 0)
    glRectf(-1, 0, 1, 0.8)
    glDisable(GL_BLEND)
    glDrawBuffer(GL_NONE)  # the depth written, no color
    glEnable(GL_DEPTH_TEST)
    glRectf(-0.9, -0.9, -0.3, -0.1)
    glDrawBuffer(GL_BACK)
    glColor3f(1, 1, 0)
    glBegin(GL_QUADS)  # behind the invisible rectangle: only its outside shows
    for x, y in ((-1, -0.95), (-0.2, -0.95), (-0.2, -0.05), (-1, -0.05)):
        glVertex3f(x, y, 0.5)
    glEnd()
    glDisable(GL_DEPTH_TEST)
    # The front's right half, read with glReadBuffer, drawn into the back as points.
    glReadBuffer(GL_FRONT)
    front = glReadPixels(WIDTH // 2, 0, WIDTH // 2, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE)
    pixels = numpy.frombuffer(front, numpy.uint8).reshape(HEIGHT, WIDTH // 2, 4)
    glReadBuffer(GL_BACK)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glBegin(GL_POINTS)
    for y in range(0, HEIGHT, 2):
        for x in range(0, WIDTH // 2, 2):
            glColor4ubv(pixels[y, x])
            glVertex2f(WIDTH // 2 + x + 0.5, y + 0.5)
    glEnd()
    glTranslatef(12, 38, 0)
    glScalef(6, 6, 6)
    glutWireTeapot(1.0)

"""glLineStipple on a strip and a loop, and glPolygonStipple on a smooth polygon."""

from math import cos, pi, sin

from OpenGL.GL import *

WIDTH, HEIGHT = 80, 72


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    rows = [0x0F0F0F0F if (y // 4) % 2 else 0xF0F0F0F0 for y in range(32)]
    glPolygonStipple(b"".join(row.to_bytes(4, "big") for row in rows))
    glEnable(GL_POLYGON_STIPPLE)
    glBegin(GL_POLYGON)
    for i in range(8):
        angle = 2 * pi * i / 8
        glColor3f(0.5 + 0.5 * cos(angle), 0.5 + 0.5 * sin(angle), 0.6)
        glVertex2f(24 + 20 * cos(angle), 36 + 30 * sin(angle))
    glEnd()
    glDisable(GL_POLYGON_STIPPLE)
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(2, 0x1C47)
    glLineWidth(2)
    glBegin(GL_LINE_STRIP)
    for i in range(7):
        glColor3f(1, i / 6, 0)
        glVertex2f(50 + 4 * i, 6 + 10 * (i % 2) + 1.5 * i)
    glEnd()
    glLineWidth(1)
    glLineStipple(1, 0x00FF)
    glBegin(GL_LINE_LOOP)
    for i in range(5):
        angle = 2 * pi * i / 5
        glColor3f(0, 1, i / 4)
        glVertex2f(62 + 14 * cos(angle), 50 + 14 * sin(angle))
    glEnd()

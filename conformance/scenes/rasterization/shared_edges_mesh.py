"""A mesh of fans at random 1/256-pixel positions: a pixel drawn twice or not at all shows."""

import random
from math import atan2

from OpenGL.GL import *

WIDTH, HEIGHT = 128, 128


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    rng = random.Random(4321)
    for _ in range(36):
        cx, cy = rng.uniform(10, 118), rng.uniform(10, 118)
        ring = [(cx + rng.uniform(-10, 10), cy + rng.uniform(-10, 10)) for _ in range(7)]
        ring.sort(key=lambda p: atan2(p[1] - cy, p[0] - cx))
        glBegin(GL_TRIANGLE_FAN)
        glColor3f(rng.random(), rng.random(), rng.random())
        glVertex2f(cx, cy)
        for i, (x, y) in enumerate(ring + ring[:1]):
            glColor3f((i * 37 % 256) / 255, rng.random(), (i * 91 % 256) / 255)
            glVertex2f(x, y)
        glEnd()

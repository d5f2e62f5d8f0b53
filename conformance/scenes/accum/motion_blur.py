"""The accumulation buffer's motion blur and antialiasing: a lit sphere at 8 jittered places."""

from OpenGL.GL import *

from shapes import perspective, sphere

WIDTH, HEIGHT = 64, 64
ACCUM_BITS = 16
FRAMES = 8


def draw():
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 2, 3, 0))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.5, 0.2, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    glClearColor(0.1, 0.1, 0.2, 1)
    glClearAccum(0, 0, 0, 0)
    glClear(GL_ACCUM_BUFFER_BIT)
    for frame in range(FRAMES):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        # accpersp's jitter: the projection moved by a fraction of a pixel
        glTranslatef((frame % 3 - 1) * 0.5 / WIDTH, (frame % 2 - 0.5) * 0.5 / HEIGHT, 0)
        perspective(40, 1, 1, 10)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        glTranslatef(-0.6 + 0.15 * frame, 0, -5)
        sphere(0.9, 20, 10)
        glAccum(GL_ACCUM if frame else GL_LOAD, 1.0 / FRAMES)
    glAccum(GL_RETURN, 1.0)

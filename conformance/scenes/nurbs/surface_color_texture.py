"""NURBS surfaces with color, texture-coordinate and rational maps (one GLU_DOMAIN_DISTANCE)."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 168, 64

BEZIER = [0, 0, 0, 0, 1, 1, 1, 1]
QUAD = [0, 0, 0, 1, 1, 1]
FLAT = [[(-2 + 4 * i / 3, -2 + 4 * j / 3, (i - 1.5) * (j - 1.5) * 0.4) for j in range(4)]
        for i in range(4)]  # fmt: skip
COLORS = [[(i / 3, j / 3, 1 - i / 3, 1) for j in range(4)] for i in range(4)]
TEXCOORDS = [[(0, 0), (0, 1)], [(1, 0), (1, 1)]]
LINEAR = [0, 0, 1, 1]
ARCH = [[(-2, -2, 0, 1), (-2, 2, 0, 1)], [(0, -1, 2, 0.5), (0, 1, 2, 0.5)],
        [(2, -2, 0, 1), (2, 2, 0, 1)]]  # fmt: skip


def _checker():
    texels = bytes(255 if (x // 2 + y // 2) % 2 else 40 for y in range(8) for x in range(8)
                   for _ in range(3))  # fmt: skip
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-7.5, 7.5, -2.8, 2.8, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 4)
    glLoadIdentity()
    glTranslatef(-5, 0, 0)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, BEZIER, BEZIER, COLORS, GL_MAP2_COLOR_4)
    gluNurbsSurface(nurb, BEZIER, BEZIER, FLAT, GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    _checker()
    glEnable(GL_TEXTURE_2D)
    glColor3f(1, 1, 1)
    glLoadIdentity()
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, LINEAR, LINEAR, TEXCOORDS, GL_MAP2_TEXTURE_COORD_2)
    gluNurbsSurface(nurb, BEZIER, BEZIER, FLAT, GL_MAP2_VERTEX_3)
    gluEndSurface(nurb)
    glDisable(GL_TEXTURE_2D)
    glLoadIdentity()
    glTranslatef(5, 0, 0)
    glRotatef(-50, 1, 0, 0)
    glColor3f(0.3, 0.8, 1)
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)
    gluNurbsProperty(nurb, GLU_U_STEP, 7)
    gluNurbsProperty(nurb, GLU_V_STEP, 3)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON)
    gluBeginSurface(nurb)
    gluNurbsSurface(nurb, QUAD, LINEAR, ARCH, GL_MAP2_VERTEX_4)
    gluEndSurface(nurb)
    gluDeleteNurbsRenderer(nurb)

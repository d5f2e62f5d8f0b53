"""A textured perspective floor and wall in LINEAR and EXP2 fog: mipmapped, MODULATE and REPLACE."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, colored_mipmaps, floor

CELL = 96
WIDTH, HEIGHT = CELL * 2, CELL


def draw():
    begin_frame((0.6, 0.65, 0.7, 1), depth=True)
    colored_mipmaps(32)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, (0.6, 0.65, 0.7, 1.0))
    glFogf(GL_FOG_START, 2.0)
    glFogf(GL_FOG_END, 25.0)
    glFogf(GL_FOG_DENSITY, 0.09)
    glMatrixMode(GL_PROJECTION)
    gluPerspective(60, 1, 0.5, 60)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 0.5, 2, 0, -0.5, -10, 0, 1, 0)
    for column, (fog, mode) in enumerate([(GL_LINEAR, GL_MODULATE), (GL_EXP2, GL_REPLACE)]):
        glViewport(CELL * column, 0, CELL, CELL)
        glFogi(GL_FOG_MODE, fog)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
        glColor3f(1, 0.8, 0.6)
        floor(5)
        glBegin(GL_QUADS)  # a wall along the right side
        glColor3f(0.6, 0.8, 1)
        for s, t, z in [(0, 0, 0), (8, 0, -40), (8, 1, -40), (0, 1, 0)]:
            glTexCoord2f(s, t)
            glVertex3f(2.5, -1 + 3 * t, z)
        glEnd()

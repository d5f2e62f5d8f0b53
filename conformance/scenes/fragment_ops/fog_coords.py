"""glFogCoord per vertex (negative ones by magnitude), from arrays and from a display list."""

import numpy
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_FOG)
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD)
    glFogfv(GL_FOG_COLOR, (0.2, 0.4, 1.0, 1.0))
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 9.0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1, 3)  # perspective: the coordinate interpolated with it
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glViewport(0, 0, 48, 64)
    glBegin(GL_QUADS)
    for (x, y, z), coordinate in zip(
        ((-1, -1, -1), (1, -1, -1), (2, 2, -2), (-2, 2, -2)), (0.0, 10.0, -6.0, 3.0), strict=True
    ):
        glColor3f(1, 0.6, 0.1)
        glFogCoordf(coordinate)
        glVertex3f(x, y, z)
    glEnd()
    glFogi(GL_FOG_MODE, GL_EXP2)
    glFogf(GL_FOG_DENSITY, 0.25)
    glViewport(48, 0, 48, 64)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_FOG_COORD_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, [-1, -1, 1, -1, 1, 0, -1, 0])
    glFogCoordPointer(GL_DOUBLE, 0, numpy.array([0.0, 8.0, 2.0, -4.0]))
    glColor3f(0.9, 0.9, 0.9)
    glDrawArrays(GL_QUADS, 0, 4)
    glDisableClientState(GL_FOG_COORD_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glNewList(1, GL_COMPILE)
    glBegin(GL_TRIANGLES)
    glColor3f(0.2, 1, 0.3)
    glFogCoordd(5.0)
    glVertex2f(-1, 0.1)
    glFogCoordd(0.0)
    glVertex2f(1, 0.1)
    glFogCoordfv([-7.0])
    glVertex2f(0, 1)
    glEnd()
    glEndList()
    glCallList(1)

"""The scene ``glemu render`` draws when given no other: legacy GL code, runnable unchanged
by glemu (``glemu.GL``) and by PyOpenGL on Mesa (``OpenGL.GL``)."""

from __future__ import annotations

import math
from typing import Any

# A cube's faces, counter-clockwise from outside, and a color per corner.
_CORNERS = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
_FACES = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]


def draw_demo(gl: Any, width: int = 512, height: int = 384) -> None:
    """A smooth-shaded cube over a checkered floor, in perspective, depth tested."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.08, 0.09, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)

    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    near, aspect = 0.5, width / height
    top = near * math.tan(math.radians(25))
    gl.glFrustum(-top * aspect, top * aspect, -top, top, near, 40.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, -0.6, -7.0)
    gl.glRotatef(22, 1, 0, 0)

    # The floor: a checkerboard of flat-shaded quads.
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_QUADS)
    for i in range(-6, 6):
        for j in range(-6, 6):
            shade = 0.32 if (i + j) % 2 else 0.2
            gl.glColor3f(shade, shade, shade + 0.05)
            gl.glVertex3f(i, -1.0, j)
            gl.glVertex3f(i, -1.0, j + 1)
            gl.glVertex3f(i + 1, -1.0, j + 1)
            gl.glVertex3f(i + 1, -1.0, j)
    gl.glEnd()

    # The cube: colors interpolated from its corners.
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glTranslatef(0.0, 0.75, 0.0)
    gl.glRotatef(35, 0, 1, 0)
    gl.glRotatef(-15, 0, 0, 1)
    gl.glBegin(gl.GL_QUADS)
    for face in _FACES:
        for corner in face:
            x, y, z = _CORNERS[corner]
            gl.glColor3f((x + 1) / 2, (y + 1) / 2, (z + 1) / 2)
            gl.glVertex3f(x, y, z)
    gl.glEnd()

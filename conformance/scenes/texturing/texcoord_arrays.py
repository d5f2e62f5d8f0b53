"""Texture coordinates from arrays (strided, 2 to 4 values, float and short), drawn and indexed."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 192, 64


def draw():
    begin_frame((0, 0, 0, 1), GL_REPLACE)
    new_texture(checkerboard(16, 16, 4, second=(200, 60, 20, 255)), (GL_LINEAR, GL_LINEAR))
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    # A 4x4 grid of vertices with coordinates warped: drawn by glDrawElements.
    points = np.array([(x, y) for y in range(4) for x in range(4)], np.float32) / 1.5 - 1
    coords = (points + 1) / 2 + 0.08 * np.sin(points[:, ::-1] * 4)
    glViewport(0, 0, 64, 64)
    glVertexPointer(2, GL_FLOAT, 0, points)
    glTexCoordPointer(2, GL_FLOAT, 0, coords.astype(np.float32))
    indices = [(i, i + 1, i + 5, i, i + 5, i + 4) for i in range(12) if i % 4 != 3]
    glDrawElements(GL_TRIANGLES, 54, GL_UNSIGNED_SHORT, np.array(indices, np.uint16))
    # Records of (x, y, s, t, r, q) floats, 24 bytes apart: projective coordinates.
    records = np.array(
        [
            (-0.9, -0.9, 0, 0, 0, 1),
            (0.9, -0.9, 2, 0, 0, 2),
            (0.9, 0.9, 2, 2, 0, 2),
            (-0.9, 0.9, 0, 1, 0, 1),
        ],
        np.float32,
    ).ravel()
    glViewport(64, 0, 64, 64)
    glVertexPointer(2, GL_FLOAT, 24, records)
    glTexCoordPointer(4, GL_FLOAT, 24, records[2:])
    glDrawArrays(GL_QUADS, 0, 4)
    # Short texture coordinates, 3 of them per vertex (r unused by a 2D texture), a strip.
    glViewport(128, 0, 64, 64)
    strip = np.array(
        [(-0.9, -0.9), (-0.9, 0.9), (0, -0.5), (0, 0.5), (0.9, -0.9), (0.9, 0.9)], np.float32
    )
    texels = np.array([(0, 0, 5), (0, 4, 5), (2, 1, 5), (2, 3, 5), (4, 0, 5), (4, 4, 5)], np.int16)
    glVertexPointer(2, GL_FLOAT, 0, strip)
    glTexCoordPointer(3, GL_SHORT, 0, texels)
    glMatrixMode(GL_TEXTURE)
    glScalef(0.25, 0.25, 1)
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glDisableClientState(GL_TEXTURE_COORD_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)

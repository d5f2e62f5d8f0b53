"""A 3D texture's slices: quads at fixed r, an oblique slice, NEAREST and LINEAR, wrap r."""

import numpy as np
from OpenGL.GL import *

from texture_images import begin_frame

WIDTH, HEIGHT = 160, 96


def _volume(size):
    """A size^3 RGB volume: red along s, green along t, a blue shell about the center."""
    axis = (np.arange(size) + 0.5) / size
    r, t, s = np.meshgrid(axis, axis, axis, indexing="ij")
    shell = np.abs(np.sqrt((s - 0.5) ** 2 + (t - 0.5) ** 2 + (r - 0.5) ** 2) - 0.35) < 0.12
    rgb = np.stack([s, t, shell * 1.0], axis=-1) * 255
    return np.ascontiguousarray(rgb.astype(np.uint8))


def draw():
    begin_frame((0.1, 0.1, 0.1, 1), GL_REPLACE, texture=GL_TEXTURE_3D)
    glBindTexture(GL_TEXTURE_3D, 1)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, _volume(8))
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    cells = []
    for filt in (GL_NEAREST, GL_LINEAR):  # slices at fixed r, across and past the volume
        for r in (0.1, 0.45, 0.8, 1.3):
            cells.append((filt, GL_REPEAT, ((0, 0, r), (1, 0, r), (1, 1, r), (0, 1, r))))
    for filt in (GL_NEAREST, GL_LINEAR):  # oblique slices, r from 0 to 1 across them
        for wrap in (GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_MIRRORED_REPEAT):
            corners = ((-0.2, 0, -0.3), (1.2, 0, 0.6), (1.2, 1, 1.3), (-0.2, 1, 0.4))
            cells.append((filt, wrap, corners))
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    for k, (filt, wrap, corners) in enumerate(cells):
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, filt)
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, wrap)
        x, y = 4 + 39 * (k % 4), 4 + 23 * (k // 4)
        glBegin(GL_QUADS)
        for (s, t, r), (dx, dy) in zip(corners, ((0, 0), (36, 0), (36, 20), (0, 20)), strict=True):
            glTexCoord3f(s, t, r)
            glVertex2f(x + dx, y + dy)
        glEnd()
    glDisable(GL_TEXTURE_3D)

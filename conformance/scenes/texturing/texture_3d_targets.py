"""GL_TEXTURE_3D over 2D and 1D, incomplete 3D falling back, copies into slices, lists, GLU."""

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import gluBuild3DMipmaps

from texture_images import begin_frame, cell_viewport

WIDTH, HEIGHT = 128, 64


def _quad(r0=0.5, r1=0.5):
    glBegin(GL_QUADS)
    for (x, y), (s, t) in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)),
                              ((0, 0), (1, 0), (1, 1), (0, 1)), strict=True):  # fmt: skip
        glTexCoord3f(s, t, r0 + (r1 - r0) * s)
        glVertex2f(0.9 * x, 0.9 * y)
    glEnd()


def _receding():
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10)
    glBegin(GL_QUADS)
    for x, z, s, t in (
        (-1, -1.3, 0, 0),
        (1, -1.3, 2.1, 0),
        (1, -8.7, 2.1, 3.7),
        (-1, -8.7, 0, 3.7),
    ):
        glTexCoord3f(s, t, 0.2 * t)
        glVertex3f(x, -0.5, z)
    glEnd()
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)


def draw():
    begin_frame((0.2, 0.2, 0.2, 1), GL_MODULATE, texture=None)
    rng = np.random.default_rng(3)
    glBindTexture(GL_TEXTURE_2D, 1)
    stripes = np.tile(np.array([[255, 255, 0], [0, 128, 255]], np.uint8), (4, 1))[None]
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glBindTexture(GL_TEXTURE_3D, 2)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rng.integers(0, 256, (4, 4, 4, 4), np.uint8))  # fmt: skip
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glColor3f(1, 1, 1)
    # 1: 3D and 2D enabled, the 3D texture applies; 2: incomplete 3D, the 2D one applies
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_TEXTURE_3D)
    cell_viewport(0, 4, 32)
    _quad(0.1, 0.9)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    cell_viewport(1, 4, 32)
    _quad()
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glDisable(GL_TEXTURE_2D)
    # 3: a slice replaced from the framebuffer (the two cells drawn), r across the quad
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 1, 14, 14, 4, 4)
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 46, 14, 4, 4)
    cell_viewport(2, 4, 32)
    _quad(0.2, 0.8)
    # 4: a volume compiled into a list and its sub-image, r from 0 to 1
    glNewList(1, GL_COMPILE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 2, 2, 3, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 rng.integers(0, 256, (3, 2, 2, 3), np.uint8))  # fmt: skip
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 0, 1, 1, 2, 1, GL_RGB, GL_UNSIGNED_BYTE,
                    np.array([255, 255, 255, 0, 0, 0], np.uint8))  # fmt: skip
    glEndList()
    glBindTexture(GL_TEXTURE_3D, 3)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glCallList(1)
    cell_viewport(3, 4, 32)
    _quad(0.0, 1.0)
    # 5, 6: gluBuild3DMipmaps of an NPOT volume (scaled to 8 x 4 x 4), trilinear, receding
    glBindTexture(GL_TEXTURE_3D, 4)
    volume = rng.integers(0, 256, (3, 5, 7, 3), np.uint8)
    gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, 7, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, volume)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glViewport(0, 32, 64, 32)
    _receding()
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP)
    glViewport(64, 32, 64, 32)
    _receding()
    glDisable(GL_TEXTURE_3D)

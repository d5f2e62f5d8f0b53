"""Solid texturing: lit quadrics carved from a 3D volume by object-linear s, t, r texgen."""

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import gluCylinder, gluNewQuadric, gluPerspective, gluSphere

from texture_images import begin_frame

WIDTH, HEIGHT = 128, 96


def _marble(size):
    """A size^3 RGB volume of bands bent by a few sines (marble-like), repeating."""
    axis = np.arange(size) * (2 * np.pi / size)
    r, t, s = np.meshgrid(axis, axis, axis, indexing="ij")
    wave = np.sin(3 * s + 2.0 * np.sin(t) + 1.5 * np.sin(2 * r))
    light = (0.55 + 0.45 * wave)[..., None]
    rgb = light * np.array([235, 220, 200]) + (1 - light) * np.array([70, 40, 90])
    return np.ascontiguousarray(rgb.astype(np.uint8))


def draw():
    begin_frame((0.1, 0.1, 0.15, 1), GL_MODULATE, depth=True, texture=GL_TEXTURE_3D)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
    glBindTexture(GL_TEXTURE_3D, 1)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 16, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, _marble(16))
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    for coord, plane in ((GL_S, (0.4, 0, 0, 0)), (GL_T, (0, 0.4, 0, 0)), (GL_R, (0, 0, 0.4, 0))):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
        glTexGenfv(coord, GL_OBJECT_PLANE, plane)
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R):
        glEnable(cap)
    quadric = gluNewQuadric()
    glPushMatrix()
    glTranslatef(-1.0, 0, 0)
    glRotatef(30, 1, 1, 0)
    gluSphere(quadric, 0.9, 24, 16)
    glPopMatrix()
    # the cylinder in eye-linear r: the volume stays put while the cylinder turns
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_R, GL_EYE_PLANE, (0.2, 0.3, 0.5, 0))
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT)
    glPushMatrix()
    glTranslatef(1.1, -0.8, 0)
    glRotatef(-70, 1, 0, 0)
    glRotatef(20, 0, 1, 0)
    gluCylinder(quadric, 0.6, 0.4, 1.6, 20, 4)
    glPopMatrix()
    for cap in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_3D, GL_LIGHTING):
        glDisable(cap)

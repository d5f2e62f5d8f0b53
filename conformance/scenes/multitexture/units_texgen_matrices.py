"""Texgen and texture matrices of their own on each unit: object-linear, sphere map, scales."""

from OpenGL.GL import *

from texture_images import checkerboard, gradient, unit_texture

WIDTH, HEIGHT = 120, 120


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    unit_texture(0, checkerboard(16, 16, 4), (GL_LINEAR, GL_LINEAR), GL_MODULATE)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    unit_texture(1, gradient(8, 8), (GL_LINEAR, GL_LINEAR), GL_ADD)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)
    glTexGenfv(GL_S, GL_OBJECT_PLANE, (0.7, 0.2, 0, 0.5))
    glEnable(GL_TEXTURE_GEN_S)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glScalef(1, 3, 1)
    glRotatef(30, 0, 0, 1)
    glActiveTexture(GL_TEXTURE0)
    glLoadIdentity()
    glTranslatef(0.25, 0, 0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 2, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -4)
    glRotatef(35, 1, 0.5, 0)
    faces = [
        ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
        ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
        ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
        ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
    ]
    glColor3f(0.8, 0.8, 0.8)
    glBegin(GL_QUADS)
    for normal, corners in faces:
        glNormal3f(*normal)
        for k, corner in enumerate(corners):
            glMultiTexCoord2f(GL_TEXTURE1, 0, k / 3)
            glVertex3f(*corner)
    glEnd()

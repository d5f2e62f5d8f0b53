"""A textured, lit glutSolidTeapot (its own texture coordinates) with GL_MODULATE and specular."""

from OpenGL.GL import *
from OpenGL.GLUT import *

from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 128, 96


def draw():
    begin_frame((0.1, 0.1, 0.15, 1), GL_MODULATE, depth=True)
    new_texture(
        checkerboard(16, 16, 4, (255, 240, 200, 255), (200, 60, 40, 255)), (GL_LINEAR, GL_LINEAR)
    )
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.1, -0.1, -3.8)
    glRotatef(35, 1, 0, 0)
    glRotatef(50, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightfv(GL_LIGHT0, GL_POSITION, (-2, 4, 5, 0))
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.9, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    glutSolidTeapot(1.0)

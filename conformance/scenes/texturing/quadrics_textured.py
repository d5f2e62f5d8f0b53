"""gluQuadricTexture: textured, lit gluSphere, gluCylinder, gluDisk and gluPartialDisk."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 128, 96


def draw():
    begin_frame((0.05, 0.05, 0.1, 1), GL_MODULATE, depth=True)
    image = checkerboard(32, 32, 8, (255, 255, 255, 255), (60, 90, 220, 255))
    image[:, :4] = (230, 40, 40, 255)  # a red stripe at s = 0
    new_texture(image, (GL_LINEAR, GL_LINEAR))
    glMatrixMode(GL_PROJECTION)
    gluPerspective(40, WIDTH / HEIGHT, 1, 30)
    glMatrixMode(GL_MODELVIEW)
    gluLookAt(0, 2, 9, 0, 0, 0, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 0))
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    gluQuadricNormals(quadric, GLU_SMOOTH)
    shapes = [
        ((-2.4, 1.1, 0), lambda: gluSphere(quadric, 1.0, 24, 16)),
        ((0, 1.1, 0), lambda: gluCylinder(quadric, 0.9, 0.3, 1.8, 20, 4)),
        ((2.4, 1.1, 0), lambda: gluCylinder(quadric, 0.7, 0.7, 1.5, 16, 3)),
        ((-1.3, -1.4, 0), lambda: gluDisk(quadric, 0.3, 1.0, 20, 3)),
        ((1.3, -1.4, 0), lambda: gluPartialDisk(quadric, 0.2, 1.1, 18, 2, 30, 250)),
    ]
    for position, shape in shapes:
        glPushMatrix()
        glTranslatef(*position)
        glRotatef(-60, 1, 0, 0)
        glRotatef(30, 0, 0, 1)
        shape()
        glPopMatrix()
    gluQuadricDrawStyle(quadric, GLU_LINE)  # a wire sphere, textured too
    glPushMatrix()
    glTranslatef(0, -1.4, 1)
    gluSphere(quadric, 0.6, 10, 8)
    glPopMatrix()
    gluDeleteQuadric(quadric)

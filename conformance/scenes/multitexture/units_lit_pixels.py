"""Two texture units on bitmaps, then on a lit sphere with separate specular."""

from OpenGL.GL import *
from OpenGL.GLU import *

from texture_images import checkerboard, random_image, unit_texture

WIDTH, HEIGHT = 128, 64


def _bitmaps():
    """Textured by both units' current coordinates. Mesa's fragment program reads them as
    constants only while no draw made them vary and no texgen is on (else it reads them
    from no vertex): so these come first."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMultiTexCoord2f(GL_TEXTURE0, 0.3, 0.6)
    glMultiTexCoord2f(GL_TEXTURE1, 0.8, 0.1)
    glRasterPos2i(80, 34)
    glBitmap(16, 16, 0, 0, 0, 0, bytes(range(0, 256, 8)))
    glFlush()  # (Mesa's bitmap cache would draw it with the coordinates below)
    glMultiTexCoord2f(GL_TEXTURE1, 0.1, 0.9)
    glRasterPos2i(100, 10)
    glBitmap(16, 16, 0, 0, 0, 0, bytes(range(255, 0, -8)))
    glLoadIdentity()


def draw():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    unit_texture(0, checkerboard(8, 8, 4), mode=GL_MODULATE)
    unit_texture(1, random_image(4, 4, 4, 11), mode=GL_DECAL)
    _bitmaps()
    # A lit sphere, GLU's texture coordinates on unit 0, unit 1's generated.
    glMatrixMode(GL_MODELVIEW)
    glViewport(0, 0, 64, 64)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_S, GL_EYE_PLANE, (1.5, 0, 0, 0.5))
    glTexGenfv(GL_T, GL_EYE_PLANE, (0, 1.5, 0, 0.5))
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1, 1, 2, 0))
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    glEnable(GL_DEPTH_TEST)
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    gluSphere(quadric, 0.8, 16, 12)
    gluDeleteQuadric(quadric)

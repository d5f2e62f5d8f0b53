"""Text colored by the lit raster position, as Mesa lights it."""

# Text colored by the lit raster position (glRasterPos with GL_LIGHTING on, GLUT bitmap
# fonts): one directional light and the current normal give each line its color; the glColor
# after a glRasterPos does not change the text drawn after it; GL_COLOR_MATERIAL takes the
# color given before the glRasterPos; GL_NORMALIZE is ignored for the raster position (a
# normal of length 3 saturates the color); a normal facing away leaves the ambient term; and a
# positional light over the first of two lines, the second drawn after a glTranslatef: Mesa
# lights the raster position at its object coordinates, so both lines come out the same.

from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop

WIDTH, HEIGHT = 192, 128
FONT = GLUT_BITMAP_HELVETICA_12


def line(x, y, text, after=None):
    glRasterPos2f(x, y)
    if after is not None:
        glColor3f(*after)
    glutBitmapString(FONT, text)


def draw():
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16), clear=(0.05, 0.05, 0.08, 1))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.6, 0.0, 0.8, 0))  # in window coordinates' eye space
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0, 0, 0, 1))
    glMaterialfv(GL_FRONT, GL_AMBIENT, (0.6, 0.6, 0.9, 1))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.9, 0.2, 0.2, 1))
    glNormal3f(0, 0, 1)
    line(4, 114, b"lit: normal (0, 0, 1)")
    glNormal3f(0.6, 0, 0.8)
    line(4, 100, b"lit: normal toward the light", after=(0, 1, 0))
    glNormal3f(0, 0, -1)
    line(4, 86, b"lit: normal away (ambient)")
    glEnable(GL_NORMALIZE)
    glNormal3f(0, 0, 3)
    line(4, 72, b"normal length 3, GL_NORMALIZE on")
    glDisable(GL_NORMALIZE)
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glColor3f(0.2, 0.9, 0.4)
    glNormal3f(0, 0, 1)
    line(4, 58, b"color material: green", after=(1, 0, 1))
    glColor3f(0.3, 0.5, 1.0)
    line(4, 44, b"color material: blue")
    glDisable(GL_COLOR_MATERIAL)
    # A positional light just above (8, 24) in eye space, and the same glRasterPos2f
    # drawn as is and after a translation.
    glDisable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT1, GL_POSITION, (8, 24, 12, 1))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1, 1, 1, 1))
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.02)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0.8, 0.2, 1))
    glNormal3f(0, 0, 1)
    line(8, 24, b"point light")
    glPushMatrix()
    glTranslatef(88, -16, 0)
    line(8, 24, b"translated")
    glPopMatrix()
    glDisable(GL_LIGHT1)
    glDisable(GL_LIGHTING)

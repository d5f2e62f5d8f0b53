"""GLUT's stroke fonts scaled, rotated, with newlines and wide lines, one depth-tested."""

# GLUT's stroke fonts, GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN (line strips in font
# units, about 120 to a line), scaled, rotated and drawn with wide lines over a lit sphere:
# glutStrokeString with a newline (back to the line's start, down one font height),
# glutStrokeCharacter chains (each glyph translates the modelview by its width) and a
# character outside the font (skipped), and a string in the perspective scene itself, depth-
# tested against the sphere.

from OpenGL.GL import *
from OpenGL.GLUT import *

from pixel_images import lit_backdrop

WIDTH, HEIGHT = 256, 128


def draw():
    lit_backdrop(lambda: glutSolidSphere(1, 24, 16))
    # In the perspective scene: a string standing through the sphere, depth-tested.
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5 * WIDTH / HEIGHT, 0.5 * WIDTH / HEIGHT, -0.5, 0.5, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, -0.3, -4)
    glRotatef(20, 1, 0, 0)
    glEnable(GL_DEPTH_TEST)
    glPushMatrix()
    glTranslatef(-1.5, -0.25, -0.4)
    glRotatef(-15, 0, 1, 0)
    glScalef(0.008, 0.008, 0.008)
    glLineWidth(2)
    glColor3f(0.3, 1, 0.9)
    glutStrokeString(GLUT_STROKE_ROMAN, b"DEPTH")
    glPopMatrix()
    glDisable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    # Roman, scaled, one line width each.
    glPushMatrix()
    glTranslatef(6, 104, 0)
    glScalef(0.15, 0.15, 1)
    glLineWidth(1)
    glColor3f(1, 1, 1)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Roman 1px\nsecond line")
    glPopMatrix()
    glPushMatrix()
    glTranslatef(130, 100, 0)
    glScalef(0.2, 0.16, 1)
    glLineWidth(3)
    glColor3f(1, 0.8, 0.2)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Wide 3")
    glPopMatrix()
    # Mono Roman rotated, glyph by glyph, a character outside the font among them.
    glPushMatrix()
    glTranslatef(20, 12, 0)
    glRotatef(25, 0, 0, 1)
    glScalef(0.12, 0.12, 1)
    glLineWidth(2)
    glColor3f(1, 0.5, 0.7)
    for c in (ord("M"), ord("o"), 200, ord("n"), ord("o"), 1000, ord("!")):
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, c)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(150, 44, 0)
    glRotatef(-15, 0, 0, 1)
    glScalef(0.1, 0.14, 1)
    glLineWidth(4)
    glColor3f(0.5, 0.7, 1)
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, b"mono\n4px")
    glPopMatrix()
    glLineWidth(1)

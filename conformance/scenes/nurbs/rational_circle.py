"""Rational curves (GL_MAP1_VERTEX_4): circles and an arc, in a display list too."""

# A circle of four quarter arcs at the default and a fine tolerance, an ellipse's arc under
# heavy weights, drawn inside a display list too.

from OpenGL.GL import *
from OpenGL.GLU import *

from nurbs_curves import CIRCLE, CIRCLE_KNOTS, curve, ortho

WIDTH, HEIGHT = 128, 128

ARC_KNOTS = [0, 0, 0, 0, 1, 1, 1, 1]
ARC = [(-5, -3, 0, 1), (-4, 6 * 4, 0, 4), (4, -2 * 0.25, 0, 0.25), (5, 3, 0, 1)]


def draw():
    ortho(14)
    nurb = gluNewNurbsRenderer()
    glTranslatef(-6.5, 6.5, 0)
    glColor3f(1, 0.8, 0.2)
    curve(nurb, CIRCLE_KNOTS, CIRCLE, GL_MAP1_VERTEX_4)  # the default 50 pixels: few segments
    glTranslatef(13, 0, 0)
    glColor3f(0.2, 0.8, 1)
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 2)
    curve(nurb, CIRCLE_KNOTS, CIRCLE, GL_MAP1_VERTEX_4)
    glLoadIdentity()
    glTranslatef(-6.5, -7, 0)
    glColor3f(1, 0.3, 0.6)
    curve(nurb, ARC_KNOTS, ARC, GL_MAP1_VERTEX_4)
    lines = glGenLists(1)  # the GL calls compiled, the matrices read at compile time
    glNewList(lines, GL_COMPILE)
    glColor3f(0.5, 1, 0.5)
    glScalef(0.6, 0.6, 1)
    curve(nurb, CIRCLE_KNOTS, CIRCLE, GL_MAP1_VERTEX_4)
    glEndList()
    glLoadIdentity()
    glTranslatef(6.5, -7, 0)
    glCallList(lines)
    gluDeleteNurbsRenderer(nurb)

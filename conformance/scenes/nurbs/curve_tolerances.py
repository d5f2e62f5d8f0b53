"""A cubic B-spline with a double inner knot at four sampling tolerances."""

# Under GLU_PATH_LENGTH at four sampling tolerances (the default 50 pixels to 0.5), and
# subdivided for a small GLU_U_STEP.

from OpenGL.GL import *
from OpenGL.GLU import *

from nurbs_curves import SPLINE, SPLINE_KNOTS, curve, ortho

WIDTH, HEIGHT = 128, 128


def draw():
    ortho(14)
    nurb = gluNewNurbsRenderer()
    settings = [
        ((-7, 7), (1, 1, 0), [(GLU_SAMPLING_TOLERANCE, 50)]),
        ((7, 7), (0, 1, 1), [(GLU_SAMPLING_TOLERANCE, 15)]),
        ((-7, -7), (1, 0.4, 1), [(GLU_SAMPLING_TOLERANCE, 3)]),
        ((7, -7), (0.4, 1, 0.4), [(GLU_SAMPLING_TOLERANCE, 0.5), (GLU_U_STEP, 8)]),
    ]
    for (x, y), color, properties in settings:
        for name, value in properties:
            gluNurbsProperty(nurb, name, value)
        glLoadIdentity()
        glTranslatef(x, y, 0)
        glColor3f(*color)
        curve(nurb, SPLINE_KNOTS, SPLINE)
    gluDeleteNurbsRenderer(nurb)

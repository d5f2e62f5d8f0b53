"""GLU_NURBS_TESSELLATOR mode: the evaluated points through the callbacks."""

# The evaluated points handed to GL entry points given as the callbacks (glBegin,
# glVertex3fv, glColor4fv, glEnd), the _DATA forms with user data, and the maps libGLU
# leaves enabled, never loaded in this mode: the program's own GL_MAP1_VERTEX_3 curve comes
# out white, GL's default GL_MAP1_COLOR_4.

from OpenGL.GL import *
from OpenGL.GLU import *

from nurbs_curves import CIRCLE, CIRCLE_KNOTS, SPLINE, SPLINE_KNOTS, ortho

WIDTH, HEIGHT = 128, 128

COLORS = [(1, 0, 0, 1), (1, 1, 0, 1), (0, 1, 0, 1), (0, 1, 1, 1), (0, 0, 1, 1), (1, 0, 1, 1),
          (1, 1, 1, 1), (1, 0.5, 0, 1), (1, 0, 0, 1)]  # fmt: skip


def draw():
    ortho(14)
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR)
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 4)
    gluNurbsCallback(nurb, GLU_NURBS_BEGIN, glBegin)
    gluNurbsCallback(nurb, GLU_NURBS_VERTEX, glVertex3fv)
    gluNurbsCallback(nurb, GLU_NURBS_COLOR, glColor4fv)
    gluNurbsCallback(nurb, GLU_NURBS_END, glEnd)
    glTranslatef(-6.5, 6.5, 0)
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, CIRCLE_KNOTS, COLORS, GL_MAP1_COLOR_4)
    gluNurbsCurve(nurb, CIRCLE_KNOTS, CIRCLE, GL_MAP1_VERTEX_4)  # w not divided out
    gluEndCurve(nurb)
    # the _DATA forms: the user data (an offset) reaches each callback
    gluNurbsCallbackData(nurb, (7.0, -13.0))
    gluNurbsCallback(nurb, GLU_NURBS_BEGIN_DATA, lambda mode, d: glBegin(GL_POINTS))
    gluNurbsCallback(nurb, GLU_NURBS_VERTEX_DATA, lambda v, d: glVertex2f(v[0] + d[0], v[1] + d[1]))
    gluNurbsCallback(nurb, GLU_NURBS_END_DATA, lambda d: glEnd())
    glColor3f(0.4, 1, 0.4)
    glPointSize(2)
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, SPLINE_KNOTS, SPLINE, GL_MAP1_VERTEX_3)
    gluEndCurve(nurb)
    gluDeleteNurbsRenderer(nurb)
    # the color and vertex maps are left enabled (GL_MAP1_VERTEX_4's default, a point, would
    # win over the program's GL_MAP1_VERTEX_3)
    glLoadIdentity()
    glDisable(GL_MAP1_VERTEX_4)
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, [(-12, -12, 0), (-2, 0, 0), (-12, 12, 0)])
    glColor3f(1, 0.6, 0.2)
    glMapGrid1f(8, 0, 1)
    glEvalMesh1(GL_LINE, 0, 8)

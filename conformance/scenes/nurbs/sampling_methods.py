"""B-splines under the parametric, domain and object-space sampling methods."""

# An unclamped cubic and a quadratic B-spline under GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE
# and GLU_OBJECT_PATH_LENGTH, in perspective, each curve's color map evaluated with it.

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 144, 96

UNIFORM = list(range(10))
WAVE = [(-6, -4, 0), (-4, 5, 0), (-1, -5, 0), (1, 5, 0), (4, -5, 0), (6, 4, 0)]
COLORS = [(1, 0, 0, 1), (1, 1, 0, 1), (0, 1, 0, 1), (0, 1, 1, 1), (0, 0, 1, 1), (1, 0, 1, 1)]
QUADRATIC = [0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1]
ZIGZAG = [(-6, -6, 0), (-6, 6, 0), (-2, 6, 0), (0, -6, 0), (4, -6, 0), (6, 6, 0)]


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, 1.5, 1, 60)
    glMatrixMode(GL_MODELVIEW)
    methods = [
        (GLU_PARAMETRIC_ERROR, [(GLU_SAMPLING_TOLERANCE, 2)]),
        (GLU_DOMAIN_DISTANCE, [(GLU_U_STEP, 1.7)]),
        (GLU_OBJECT_PATH_LENGTH, [(GLU_U_STEP, 3)]),
    ]
    for row, (method, properties) in enumerate(methods):
        nurb = gluNewNurbsRenderer()
        gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, method)
        for name, value in properties:
            gluNurbsProperty(nurb, name, value)
        glLoadIdentity()
        glTranslatef(-6, 6 - 6 * row, -18)
        glRotatef(35, 1, 0.2, 0)
        gluBeginCurve(nurb)
        gluNurbsCurve(nurb, UNIFORM, COLORS, GL_MAP1_COLOR_4)
        gluNurbsCurve(nurb, UNIFORM, WAVE, GL_MAP1_VERTEX_3)
        gluEndCurve(nurb)
        glLoadIdentity()
        glTranslatef(7, 6 - 6 * row, -18)
        glScalef(0.5, 0.5, 1)
        glColor3f(1, 1, 1)
        gluBeginCurve(nurb)
        gluNurbsCurve(nurb, QUADRATIC, ZIGZAG, GL_MAP1_VERTEX_3)
        gluEndCurve(nurb)
        gluDeleteNurbsRenderer(nurb)

"""An XOR cursor, crosshair and rubber band over blended fogged geometry; drawn twice, erased."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 96, 80


def band(x0, y0, x1, y1):
    """A rubber-band rectangle's outline, in pixel coordinates."""
    glBegin(GL_LINE_LOOP)
    glVertex2f(x0, y0)
    glVertex2f(x1, y0)
    glVertex2f(x1, y1)
    glVertex2f(x0, y1)
    glEnd()


def draw():
    glClearColor(0.2, 0.25, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    glRotatef(-50, 1, 0, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP2)
    glFogf(GL_FOG_DENSITY, 0.18)
    glFogfv(GL_FOG_COLOR, (0.2, 0.25, 0.3, 1))
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glBegin(GL_TRIANGLES)  # overlapping translucent triangles on a tilted plane
    for k, (dx, color) in enumerate(
        ((-1.2, (1, 0.2, 0.2, 0.6)), (0.0, (0.2, 1, 0.2, 0.5)), (1.2, (0.3, 0.3, 1, 0.7)))
    ):
        glColor4f(*color)
        glVertex3f(dx - 1.2, -1.8, 0.1 * k)
        glColor4f(1, 1, 1, 0.3)
        glVertex3f(dx + 1.2, -1.8, 0.1 * k)
        glColor4f(color[2], color[0], color[1], 0.9)
        glVertex3f(dx, 2.2, 0.1 * k)
    glEnd()
    glDisable(GL_FOG)
    # The cursor: pixel coordinates, no depth, GL_XOR (blending stays enabled: the logic
    # op replaces it).
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    glColor4f(1, 1, 1, 0.5)
    glBegin(GL_LINES)  # a crosshair
    glVertex2f(30.5, 10)
    glVertex2f(30.5, 70)
    glVertex2f(0, 40.5)
    glVertex2f(96, 40.5)
    glEnd()
    glColor4f(0.5, 0.75, 0.25, 1)
    band(50.5, 20.5, 85.5, 60.5)
    band(55.5, 25.5, 80.5, 55.5)  # drawn twice: erased, the blended pixels back
    band(55.5, 25.5, 80.5, 55.5)
    glRectf(26, 36, 35, 45)  # the cursor's block, and a point erased by a second one
    glPointSize(5)
    glBegin(GL_POINTS)
    glVertex2f(70, 10)
    glVertex2f(12, 66)
    glVertex2f(12, 66)
    glEnd()
    glLogicOp(GL_INVERT)
    glLineWidth(3)
    glBegin(GL_LINE_STRIP)
    glVertex2f(5, 5)
    glVertex2f(45, 25)
    glVertex2f(90, 8)
    glEnd()
    glLineWidth(1)
    glLogicOp(GL_EQUIV)
    glColor4f(0.25, 0.5, 0.75, 1)
    glRecti(60, 62, 92, 76)
    glDisable(GL_COLOR_LOGIC_OP)
    glDisable(GL_BLEND)

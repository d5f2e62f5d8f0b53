"""A HUD over a lit scene: translucent text boxes, line and point glyphs, alpha-tested, no depth."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 128, 96

# Glyphs as line segments in a 4 x 6 cell: a few letters' strokes.
GLYPHS = [
    [(0, 0, 0, 6), (0, 6, 4, 6), (0, 3, 3, 3)],  # F
    [(0, 0, 0, 6), (0, 0, 4, 0)],  # L
    [(0, 0, 2, 6), (2, 6, 4, 0), (1, 3, 3, 3)],  # A
    [(0, 6, 4, 6), (2, 6, 2, 0)],  # T
    [(0, 0, 4, 6), (0, 6, 4, 0)],  # X
]


def scene():
    """A lit sphere and torus-like ring of cylinders in perspective, depth-tested."""
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 1.5, 5, 0, 0, 0, 0, 1, 0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2, 3, 4, 1))
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 50)
    quadric = gluNewQuadric()
    glColor3f(0.8, 0.5, 0.2)
    gluSphere(quadric, 1.0, 20, 14)
    glColor3f(0.3, 0.6, 0.9)
    for i in range(8):
        glPushMatrix()
        glRotatef(45 * i, 0, 1, 0)
        glTranslatef(1.6, 0, 0)
        glRotatef(90, 1, 0, 0)
        gluCylinder(quadric, 0.15, 0.15, 0.6, 10, 1)
        glPopMatrix()
    gluDeleteQuadric(quadric)
    glDisable(GL_LIGHTING)


def text(x, y, scale, color):
    """A row of glyphs from (x, y), in pixels, their strokes as GL_LINES."""
    glColor4f(*color)
    glBegin(GL_LINES)
    for k, glyph in enumerate(GLYPHS):
        for x0, y0, x1, y1 in glyph:
            glVertex2f(x + scale * (x0 + 6 * k), y + scale * y0)
            glVertex2f(x + scale * (x1 + 6 * k), y + scale * y1)
    glEnd()


def draw():
    glClearColor(0.1, 0.12, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    scene()
    # The overlay: pixel coordinates, no depth test, blended.
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glDisable(GL_DEPTH_TEST)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    # Text boxes, translucent, overlapping.
    glColor4f(0.0, 0.0, 0.0, 0.55)
    glRectf(3, 66, 70, 92)
    glColor4f(0.2, 0.3, 0.8, 0.4)
    glRecti(60, 4, 124, 28)
    glBegin(GL_QUADS)  # a box fading out to the right
    glColor4f(0.9, 0.9, 0.2, 0.6)
    glVertex2f(4, 4)
    glColor4f(0.9, 0.9, 0.2, 0.0)
    glVertex2f(56, 4)
    glVertex2f(56, 20)
    glColor4f(0.9, 0.9, 0.2, 0.6)
    glVertex2f(4, 20)
    glEnd()
    # Outlines of the boxes.
    glColor4f(1, 1, 1, 0.8)
    glBegin(GL_LINE_LOOP)
    glVertex2f(3.5, 66.5)
    glVertex2f(69.5, 66.5)
    glVertex2f(69.5, 91.5)
    glVertex2f(3.5, 91.5)
    glEnd()
    glLineWidth(2)
    glColor4f(0.5, 0.8, 1.0, 0.7)
    glBegin(GL_LINE_STRIP)
    glVertex2f(60, 4)
    glVertex2f(124, 4)
    glVertex2f(124, 28)
    glVertex2f(60, 28)
    glEnd()
    glLineWidth(1)
    # Text: one line of small glyphs and one of large, each glyph's strokes a line.
    text(7.5, 80.5, 1, (1, 1, 1, 0.9))
    text(7.5, 69.5, 1.5, (1, 0.8, 0.3, 0.7))
    text(64.5, 9.5, 2, (1, 1, 1, 0.6))
    # Points: a dotted status bar, sizes 1 to 4, and a fading row the alpha test thins out.
    for size in range(1, 5):
        glPointSize(size)
        glBegin(GL_POINTS)
        glColor4f(0.3, 1.0, 0.4, 0.8)
        for i in range(5):
            glVertex2f(80 + 10 * (size - 1) + 2 * i, 40 + 2 * size)
        glEnd()
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.3)
    glPointSize(3)
    glBegin(GL_POINTS)
    for i in range(16):
        glColor4f(1, 0.4, 0.4, i / 15)
        glVertex2f(6 + 4 * i, 30)
    glEnd()
    glBegin(GL_QUADS)  # a ramp whose left part the alpha test discards
    glColor4f(0.9, 0.2, 0.9, 0.0)
    glVertex2f(4, 36)
    glColor4f(0.9, 0.2, 0.9, 1.0)
    glVertex2f(60, 36)
    glVertex2f(60, 46)
    glColor4f(0.9, 0.2, 0.9, 0.0)
    glVertex2f(4, 46)
    glEnd()
    glBegin(GL_LINES)  # strokes fading along their length, cut where alpha is 0.3
    for i in range(6):
        glColor4f(0.2, 1, 1, 0.0)
        glVertex2f(76.5 + 7 * i, 52.5)
        glColor4f(0.2, 1, 1, 1.0)
        glVertex2f(76.5 + 7 * i + 4, 62.5)
    glEnd()
    glDisable(GL_ALPHA_TEST)
    glDisable(GL_BLEND)

"""Three meshing gears in display lists, turning: the classic gears demo, flat shaded.

Each gear is built once into a display list from quads and quad strips with flat normals;
each frame turns them 2 degrees further and the idle callback asks for the next, so the
frames of ``glemu run --frames 30 -o gears{:02d}.png examples/gears.py`` animate.
"""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0
gears = []


def gear(inner, outer, width, teeth, depth):
    """A gear in the z = +-width/2 slab: faces, teeth and the inner hole."""
    r0, r1, r2 = inner, outer - depth / 2.0, outer + depth / 2.0
    step = 2.0 * math.pi / teeth / 4.0  # a tooth is four steps: rise, top, fall, gap
    half = width * 0.5

    def at(i, part):
        return i * 2.0 * math.pi / teeth + part * step

    glShadeModel(GL_FLAT)
    glNormal3f(0.0, 0.0, 1.0)
    for z in (half, -half):  # the two faces
        glNormal3f(0.0, 0.0, 1.0 if z > 0 else -1.0)
        glBegin(GL_QUAD_STRIP)
        for i in range(teeth + 1):
            for part in (0, 3):
                a = at(i, part)
                glVertex3f(r0 * math.cos(a), r0 * math.sin(a), z)
                glVertex3f(r1 * math.cos(a), r1 * math.sin(a), z)
        glEnd()
        glBegin(GL_QUADS)
        for i in range(teeth):
            for part in (0, 1, 2, 3):
                radius = r1 if part in (0, 3) else r2
                glVertex3f(radius * math.cos(at(i, part)), radius * math.sin(at(i, part)), z)
        glEnd()

    glBegin(GL_QUAD_STRIP)  # the teeth's outer sides
    for i in range(teeth):
        corners = [(r1, at(i, 0)), (r2, at(i, 1)), (r2, at(i, 2)), (r1, at(i, 3)), (r1, at(i, 4))]
        for (ra, a), (rb, b) in zip(corners, corners[1:], strict=False):
            xa, ya = ra * math.cos(a), ra * math.sin(a)
            xb, yb = rb * math.cos(b), rb * math.sin(b)
            length = math.hypot(xb - xa, yb - ya)
            glNormal3f((yb - ya) / length, -(xb - xa) / length, 0.0)
            glVertex3f(xa, ya, half)
            glVertex3f(xa, ya, -half)
    glVertex3f(r1, 0.0, half)
    glVertex3f(r1, 0.0, -half)
    glEnd()

    glShadeModel(GL_SMOOTH)
    glBegin(GL_QUAD_STRIP)  # the hole
    for i in range(teeth + 1):
        a = at(i, 0)
        glNormal3f(-math.cos(a), -math.sin(a), 0.0)
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), -half)
        glVertex3f(r0 * math.cos(a), r0 * math.sin(a), half)
    glEnd()


def init():
    glLightfv(GL_LIGHT0, GL_POSITION, (5.0, 5.0, 10.0, 0.0))
    glEnable(GL_CULL_FACE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    for color, shape in (
        ((0.8, 0.1, 0.0, 1.0), (1.0, 4.0, 1.0, 20, 0.7)),
        ((0.0, 0.8, 0.2, 1.0), (0.5, 2.0, 2.0, 10, 0.7)),
        ((0.2, 0.2, 1.0, 1.0), (1.3, 2.0, 0.5, 10, 0.7)),
    ):
        number = glGenLists(1)
        glNewList(number, GL_COMPILE)
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color)
        gear(*shape)
        glEndList()
        gears.append(number)


def display():
    global angle
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glRotatef(20.0, 1.0, 0.0, 0.0)
    glRotatef(30.0, 0.0, 1.0, 0.0)
    for (x, y, turn), number in zip(
        ((-3.0, -2.0, angle), (3.1, -2.0, -2.0 * angle - 9.0), (-3.1, 4.2, -2.0 * angle - 25.0)),
        gears,
        strict=True,
    ):
        glPushMatrix()
        glTranslatef(x, y, 0.0)
        glRotatef(turn, 0.0, 0.0, 1.0)
        glCallList(number)
        glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()
    angle += 2.0  # counted in frames, not time: every run draws the same frames


def idle():
    glutPostRedisplay()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = height / width
    glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -40.0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutCreateWindow(b"gears")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutIdleFunc(idle)
glutMainLoop()

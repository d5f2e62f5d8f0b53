"""Geometry and projections shared by the scenes, in plain GL 1.x calls (no GLU)."""

from math import cos, pi, radians, sin, tan

from OpenGL.GL import *


def perspective(fovy, aspect, near, far):
    """Multiply the current matrix by gluPerspective's projection, made with glFrustum."""
    top = near * tan(radians(fovy) / 2)
    glFrustum(-top * aspect, top * aspect, -top, top, near, far)


def sphere(radius, slices, stacks):
    """A UV sphere around the origin, poles on the z axis, as quad strips with unit
    normals; its faces are counter-clockwise seen from outside."""
    for i in range(stacks):
        low, high = (pi * (k / stacks - 0.5) for k in (i, i + 1))
        glBegin(GL_QUAD_STRIP)
        for j in range(slices + 1):
            theta = 2 * pi * j / slices
            for phi in (high, low):
                x, y, z = cos(phi) * cos(theta), cos(phi) * sin(theta), sin(phi)
                glNormal3f(x, y, z)
                glVertex3f(radius * x, radius * y, radius * z)
        glEnd()


def grid(size, divisions):
    """A square of side ``size`` centred on the origin in the z = 0 plane, facing +z, as
    quad strips of ``divisions`` x ``divisions`` cells (lighting is per vertex, so the
    cells sample it)."""
    step = size / divisions
    glNormal3f(0, 0, 1)
    for i in range(divisions):
        x0 = -size / 2 + i * step
        glBegin(GL_QUAD_STRIP)
        for j in range(divisions + 1):
            y = -size / 2 + j * step
            glVertex3f(x0, y, 0)
            glVertex3f(x0 + step, y, 0)
        glEnd()


def colored_square(colors):
    """The square [-1, 1]^2 at z = 0, counter-clockwise from (-1, -1), each corner in the
    RGBA color of ``colors`` (four)."""
    glBegin(GL_QUADS)
    for (x, y), color in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)), colors, strict=True):
        glColor4f(*color)
        glVertex2f(x, y)
    glEnd()


def show_stencil():
    """The stencil buffer into the color buffer's red channel, exactly: one additive
    full-window pass per bit, drawn where that bit is set (green and blue kept)."""
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    glDisable(GL_DEPTH_TEST)
    glDisable(GL_LIGHTING)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE)
    glViewport(0, 0, 4096, 4096)  # beyond any scene's window
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glColor4f(0, 0, 0, 1)
    glDisable(GL_BLEND)
    glStencilFunc(GL_ALWAYS, 0, 0)
    glRectf(-1, -1, 1, 1)  # red to 0
    glEnable(GL_BLEND)
    for bit in range(8):
        glStencilFunc(GL_EQUAL, 1 << bit, 1 << bit)
        glColor4f((1 << bit) / 255, 0, 0, 1)
        glRectf(-1, -1, 1, 1)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glPopAttrib()

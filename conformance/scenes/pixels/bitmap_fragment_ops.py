"""Bitmaps through the depth, alpha, stencil and scissor tests, blending, XOR and the color mask."""

# Bitmaps (a filled 24x14 block with a hole) through the fragment operations, a glFlush after
# each group so that Mesa's bitmap cache draws it under that group's state: the depth test
# against two quads (the raster z decides: in front of one, behind the other), the alpha test
# on the raster alpha (0.3 discarded, 0.8 kept), blending with the raster alpha over a quad,
# the stencil test against a stencilled diagonal band, GL_XOR logic op over a quad, the
# scissor test cutting one in half, and the color mask keeping green only.

from OpenGL.GL import *

from pixel_images import bitmap_rows, checker_quads, pack_bitmap, window_coordinates

WIDTH, HEIGHT = 128, 96

BLOCK = bitmap_rows(["#" * 24] * 4 + ["#" * 8 + "." * 8 + "#" * 8] * 6 + ["#" * 24] * 4)


def block(x, y, z=0.0, color=(1, 1, 1, 1)):
    glColor4f(*color)
    glRasterPos3f(x, y, z)
    glBitmap(24, 14, 0, 0, 0, 0, BITS)


def draw():
    global BITS
    BITS = pack_bitmap(BLOCK)
    glClearColor(0.1, 0.1, 0.12, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    # Depth: quads at z -0.5 (far, ortho) and 0.5 (near), bitmaps at z 0.
    glEnable(GL_DEPTH_TEST)
    glColor3f(0.3, 0.3, 0.6)
    glBegin(GL_QUADS)
    for x0, z in ((4, -0.5), (34, 0.5)):
        glVertex3f(x0, 74, z)
        glVertex3f(x0 + 26, 74, z)
        glVertex3f(x0 + 26, 92, z)
        glVertex3f(x0, 92, z)
    glEnd()
    block(8, 76, 0.0, (1, 0.9, 0.3, 1))
    block(38, 76, 0.0, (1, 0.5, 0.3, 1))
    glFlush()
    glDisable(GL_DEPTH_TEST)
    # Alpha test on the raster alpha.
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.5)
    block(66, 76, 0, (0.4, 1, 0.4, 0.3))
    block(96, 76, 0, (0.4, 1, 0.4, 0.8))
    glFlush()
    glDisable(GL_ALPHA_TEST)
    # Blending with the raster alpha over a checker.
    glPushMatrix()
    glTranslatef(2, 48, 0)
    checker_quads(60, 24, 4)
    glPopMatrix()
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    block(6, 52, 0, (1, 0.2, 0.2, 0.5))
    block(34, 52, 0, (0.2, 0.4, 1, 0.25))
    glFlush()
    glDisable(GL_BLEND)
    # Stencil: a diagonal band written with 1, bitmaps drawn where the stencil is 1.
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glBegin(GL_QUADS)
    glVertex2f(66, 40)
    glVertex2f(78, 40)
    glVertex2f(122, 70)
    glVertex2f(110, 70)
    glEnd()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilFunc(GL_EQUAL, 1, 0xFF)
    block(68, 44, 0, (0.5, 1, 1, 1))
    block(96, 52, 0, (1, 0.5, 1, 1))
    glFlush()
    glDisable(GL_STENCIL_TEST)
    # XOR over a quad.
    glColor3f(0.2, 0.6, 0.4)
    glRecti(4, 6, 40, 30)
    glEnable(GL_COLOR_LOGIC_OP)
    glLogicOp(GL_XOR)
    block(10, 10, 0, (1, 1, 1, 1))
    glFlush()
    glDisable(GL_COLOR_LOGIC_OP)
    # Scissor: the right half of a block cut away.
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 58, HEIGHT)
    block(46, 10, 0, (1, 0.8, 0.5, 1))
    glDisable(GL_SCISSOR_TEST)
    # Color mask: green only, over a white quad.
    glColor3f(0.9, 0.9, 0.9)
    glRecti(84, 6, 124, 30)
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)
    block(92, 10, 0, (0, 0, 0, 1))
    glFlush()
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)

"""glCopyPixels of depth and stencil, shown by geometry tested against them afterwards."""

# glCopyPixels of GL_DEPTH and GL_STENCIL, made visible by geometry tested afterwards. Depth:
# a depth-tested pyramid of quads (nearer toward the middle), its depth copied to the right at
# zoom 1 and at zoom 1.5 x 1 (both on Mesa's textured path, llvmpipe having no blit into a
# depth buffer: it also writes the current color, dark gray, where the depth test passes),
# then a flat quad at one depth over all three: the inner rings show through where they are
# nearer, the pyramid's own colors at the left, the gray in the copies. Stencil: rings of
# values 1 to 3 drawn with GL_REPLACE, copied at zoom 1 and at zoom 1.75 x 1.25, then a quad
# of each value's color with GL_EQUAL.

from OpenGL.GL import *

from pixel_images import window_coordinates

WIDTH, HEIGHT = 160, 96
COLORS = [(1, 0.3, 0.3), (0.3, 1, 0.4), (0.3, 0.5, 1)]


def rect(x0, y0, x1, y1, z=0.0):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z)
    glVertex3f(x1, y0, z)
    glVertex3f(x1, y1, z)
    glVertex3f(x0, y1, z)
    glEnd()


def draw():
    glClearColor(0.1, 0.1, 0.12, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    window_coordinates(WIDTH, HEIGHT)
    glEnable(GL_DEPTH_TEST)
    for k in range(4):  # z 0.6 down to -0.3 (ortho z: larger is nearer)
        glColor3f(0.2 + 0.2 * k, 0.2, 0.5)
        rect(4 + 4 * k, 52 + 4 * k, 44 - 4 * k, 92 - 4 * k, -0.3 + 0.3 * k)
    glColor3f(0.25, 0.25, 0.25)
    glRasterPos2i(50, 52)
    glCopyPixels(4, 52, 40, 40, GL_DEPTH)
    glRasterPos2i(96, 52)
    glPixelZoom(1.5, 1)
    glCopyPixels(4, 52, 40, 40, GL_DEPTH)
    glPixelZoom(1, 1)
    glColor3f(1, 0.85, 0.3)
    rect(0, 50, WIDTH, 94, 0.15)
    glDisable(GL_DEPTH_TEST)
    # Stencil rings.
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    for k in range(3):
        glStencilFunc(GL_ALWAYS, k + 1, 0xFF)
        rect(4 + 5 * k, 4 + 5 * k, 40 - 5 * k, 40 - 5 * k)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDisable(GL_STENCIL_TEST)
    glRasterPos2i(48, 4)
    glCopyPixels(4, 4, 36, 36, GL_STENCIL)
    glRasterPos2i(92, 4)
    glPixelZoom(1.75, 1.25)
    glCopyPixels(4, 4, 36, 36, GL_STENCIL)
    glPixelZoom(1, 1)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for value, color in enumerate(COLORS, start=1):
        glStencilFunc(GL_EQUAL, value, 0xFF)
        glColor3f(*color)
        rect(0, 0, WIDTH, 50)
    glDisable(GL_STENCIL_TEST)

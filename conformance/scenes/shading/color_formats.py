"""glColor's integer forms map to [0, 1] as GL's conversion table says, alpha included."""

from OpenGL.GL import *

WIDTH, HEIGHT = 64, 48

# One quad per form, in a 4 x 3 grid.
FORMS = [
    lambda: glColor3ub(255, 128, 7),
    lambda: glColor4ub(12, 200, 99, 130),
    lambda: glColor3b(127, 64, -20),
    lambda: glColor4b(10, 100, 127, 64),
    lambda: glColor3us(65535, 32768, 1000),
    lambda: glColor4us(20000, 40000, 60000, 30000),
    lambda: glColor3s(32767, 8000, -5),
    lambda: glColor3i(2147483647, 1073741824, 300000000),
    lambda: glColor3ui(4294967295, 2147483648, 100000000),
    lambda: glColor3d(0.3333333333, 0.6666666667, 0.1),
    lambda: glColor3fv((0.25, 0.5, 0.75)),
    lambda: glColor4dv((0.9, 0.1, 0.5, 0.25)),
]


def draw():
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 4, 0, 3, -1, 1)
    glBegin(GL_QUADS)
    for i, set_color in enumerate(FORMS):
        x, y = i % 4, i // 4
        set_color()
        glVertex2f(x, y)
        glVertex2f(x + 1, y)
        glVertex2f(x + 1, y + 1)
        glVertex2f(x, y + 1)
    glEnd()

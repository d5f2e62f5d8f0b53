"""Point lights near a plane with constant, linear and quadratic attenuation."""

from OpenGL.GL import *

from shapes import grid, perspective

WIDTH, HEIGHT = 96, 64


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    perspective(50, WIDTH / HEIGHT, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    lights = [
        (GL_LIGHT0, (-2.5, 0, 0.6, 1), (1, 0.4, 0.2, 1), (1.0, 0.0, 0.0)),
        (GL_LIGHT1, (0, 0, 0.6, 1), (0.3, 1, 0.3, 1), (0.2, 1.2, 0.0)),
        (GL_LIGHT2, (2.5, 0, 0.6, 1), (0.3, 0.5, 1, 1), (0.1, 0.0, 1.5)),
    ]
    for light, position, color, (constant, linear, quadratic) in lights:
        glEnable(light)
        glLightfv(light, GL_POSITION, position)  # under the modelview: in front of the plane
        glLightfv(light, GL_DIFFUSE, color)
        glLightf(light, GL_CONSTANT_ATTENUATION, constant)
        glLightf(light, GL_LINEAR_ATTENUATION, linear)
        glLightf(light, GL_QUADRATIC_ATTENUATION, quadratic)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 1, 1, 1))
    grid(9, 36)

"""A shadow map: the light's depths copied into a depth texture, compared by eye-linear texgen."""

from OpenGL.GL import *
from OpenGL.GLU import *

WIDTH, HEIGHT = 128, 128
MAP = 64
LIGHT = (3.0, 5.0, 2.5)


def _casters(quadric):
    glColor3f(0.8, 0.3, 0.2)
    glPushMatrix()
    glTranslatef(-0.4, 0.7, 0.2)
    gluSphere(quadric, 0.6, 24, 16)
    glPopMatrix()
    glColor3f(0.3, 0.6, 0.9)
    glPushMatrix()
    glTranslatef(0.8, 0.0, -0.6)
    glRotatef(-90, 1, 0, 0)
    gluCylinder(quadric, 0.3, 0.3, 1.2, 20, 2)
    glPopMatrix()


def _scene(quadric):
    glColor3f(0.7, 0.75, 0.7)
    glNormal3f(0, 1, 0)
    glBegin(GL_QUADS)
    for x, z in ((-2.5, -2.5), (-2.5, 2.5), (2.5, 2.5), (2.5, -2.5)):
        glVertex3f(x, 0, z)
    glEnd()
    _casters(quadric)


def _light_view():
    gluPerspective(55, 1, 2, 12)
    gluLookAt(*LIGHT, 0, 0, 0, 0, 1, 0)


def draw():
    quadric = gluNewQuadric()
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)
    # Pass 1: the light's view into the depth buffer, pushed back, copied into the map.
    glViewport(0, 0, MAP, MAP)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    _light_view()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClear(GL_DEPTH_BUFFER_BIT)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(2.0, 4.0)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    _scene(quadric)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glDisable(GL_POLYGON_OFFSET_FILL)
    shadow = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, shadow)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL)
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY)
    # Pass 2: the camera's view, lit by the ambient light alone.
    glViewport(0, 0, WIDTH, HEIGHT)
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(-1.5, 3.5, 6.0, 0, 0.3, 0, 0, 1, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, (*LIGHT, 1.0))
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.25, 0.25, 0.25, 1))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.2, 0.2, 0.2, 1))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (0, 0, 0, 1))
    _scene(quadric)
    # Pass 3: full light where the map says lit (eye planes from world coordinates: the
    # camera's view was current), the shadowed fragments dropped by the alpha test.
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1, 1, 1, 1))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1, 1, 1, 1))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    glMaterialf(GL_FRONT, GL_SHININESS, 24)
    for coord, gen, plane in (
        (GL_S, GL_TEXTURE_GEN_S, (1, 0, 0, 0)), (GL_T, GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
        (GL_R, GL_TEXTURE_GEN_R, (0, 0, 1, 0)), (GL_Q, GL_TEXTURE_GEN_Q, (0, 0, 0, 1)),
    ):  # fmt: skip
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
        glTexGenfv(coord, GL_EYE_PLANE, plane)
        glEnable(gen)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.5)
    glScalef(0.5, 0.5, 0.5)
    _light_view()
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.99)
    glDepthFunc(GL_LEQUAL)
    _scene(quadric)
    gluDeleteQuadric(quadric)

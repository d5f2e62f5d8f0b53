"""Shadows from a shadow map, the GL 1.4 way: the scene drawn from the light into the depth
buffer, those depths copied into a depth texture, then the scene drawn from the eye twice,
lit by the ambient light everywhere and by the light where the texture's comparison says
the fragment is nearest the light.

The texture coordinates come from eye-linear texgen (set while the eye's view is current,
so they are world coordinates), taken into the light's clip space by the texture matrix and
its r compared with the stored depth (GL_COMPARE_R_TO_TEXTURE); the alpha test keeps the
fragments the comparison passed. A polygon offset in the light's pass keeps surfaces from
shadowing themselves.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

LIGHT = (3.0, 6.0, 2.0)
MAP = 256  # the shadow map's side (the window must be at least that large)


def scene(quadric):
    glColor3f(0.75, 0.75, 0.7)
    glNormal3f(0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for x, z in ((-4, -4), (-4, 4), (4, 4), (4, -4)):
        glVertex3f(x, 0.0, z)
    glEnd()
    glColor3f(0.9, 0.3, 0.2)
    glPushMatrix()
    glTranslatef(-0.6, 1.0, 0.3)
    glutSolidTeapot(0.8)
    glPopMatrix()
    glColor3f(0.3, 0.5, 0.9)
    glPushMatrix()
    glTranslatef(1.3, 0.0, -1.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    gluCylinder(quadric, 0.35, 0.35, 1.8, 24, 1)
    glTranslatef(0.0, 0.0, 1.8)
    gluDisk(quadric, 0.0, 0.35, 24, 1)
    glPopMatrix()


def light_view():
    gluPerspective(50.0, 1.0, 3.0, 14.0)
    gluLookAt(*LIGHT, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def init():
    global quadric, shadow_map
    quadric = gluNewQuadric()
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0)
    shadow_map = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, shadow_map)
    glTexImage2D(
        GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, MAP, MAP, 0, GL_DEPTH_COMPONENT, GL_FLOAT, None
    )
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL)
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY)


def display():
    width, height = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    # 1: the light's view, depths only, into the shadow map
    glViewport(0, 0, MAP, MAP)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    light_view()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glClear(GL_DEPTH_BUFFER_BIT)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(2.0, 4.0)
    scene(quadric)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glBindTexture(GL_TEXTURE_2D, shadow_map)
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, MAP, MAP)

    # 2: the eye's view in the ambient light alone
    glViewport(0, 0, width, height)
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / height, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(-2.0, 4.5, 8.0, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (*LIGHT, 1.0))
    glEnable(GL_LIGHTING)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.15, 0.15, 0.15, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    scene(quadric)

    # 3: the full light where the shadow map says lit
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    for coord, plane in ((GL_S, (1, 0, 0, 0)), (GL_T, (0, 1, 0, 0)), (GL_R, (0, 0, 1, 0))):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
        glTexGenfv(coord, GL_EYE_PLANE, plane)
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)
    glTexGenfv(GL_Q, GL_EYE_PLANE, (0, 0, 0, 1))
    for gen in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q):
        glEnable(gen)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.5)  # clip space [-1, 1] to the map's [0, 1]
    glScalef(0.5, 0.5, 0.5)
    light_view()
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GEQUAL, 0.99)
    glDepthFunc(GL_LEQUAL)
    scene(quadric)
    glDepthFunc(GL_LESS)
    glDisable(GL_ALPHA_TEST)
    glDisable(GL_TEXTURE_2D)
    for gen in (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q):
        glDisable(gen)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glDisable(GL_LIGHTING)
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 300)
glutCreateWindow(b"shadows")
init()
glutDisplayFunc(display)
glutMainLoop()

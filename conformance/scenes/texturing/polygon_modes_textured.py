"""Textured polygons in GL_LINE and GL_POINT modes (front and back), offset over a filled copy."""

from OpenGL.GL import *

from shapes import perspective
from texture_images import begin_frame, checkerboard, new_texture

WIDTH, HEIGHT = 192, 64


def cube_faces():
    faces = [
        ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
        ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)),
        ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)),
        ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)),
        ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)),
        ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),
    ]
    glBegin(GL_QUADS)
    for face in faces:
        for (s, t), corner in zip([(0, 0), (1, 0), (1, 1), (0, 1)], face, strict=True):
            glTexCoord2f(s, t)
            glVertex3f(*corner)
    glEnd()


def draw():
    begin_frame((0, 0, 0, 1), GL_MODULATE, depth=True)
    new_texture(
        checkerboard(8, 8, 4, (255, 200, 0, 255), (0, 150, 255, 255)), (GL_LINEAR, GL_LINEAR)
    )
    glMatrixMode(GL_PROJECTION)
    perspective(40, 1, 1, 20)
    glMatrixMode(GL_MODELVIEW)
    glLineWidth(2)
    glPointSize(3)
    for column, (front, back) in enumerate(
        [(GL_LINE, GL_LINE), (GL_POINT, GL_LINE), (GL_FILL, GL_LINE)]
    ):
        glViewport(64 * column, 0, 64, 64)
        glLoadIdentity()
        glTranslatef(0, 0, -6)
        glRotatef(30 + 15 * column, 1, 1, 0)
        if column == 2:  # a dim filled cube, its edges textured lines offset in front
            glColor3f(0.3, 0.3, 0.3)
            glEnable(GL_POLYGON_OFFSET_FILL)
            glPolygonOffset(1, 1)
            cube_faces()
            glDisable(GL_POLYGON_OFFSET_FILL)
            front = GL_LINE
        glColor3f(1, 1, 1)
        glPolygonMode(GL_FRONT, front)
        glPolygonMode(GL_BACK, back)
        cube_faces()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)

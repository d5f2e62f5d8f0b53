"""OpenGL.arrays.vbo.VBO as programs use it: bind, offsets, a slice changed, elements, delete."""

import numpy as np
from OpenGL.arrays import vbo
from OpenGL.GL import *

WIDTH, HEIGHT = 64, 64


def draw():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    data = np.array(
        [
            [-0.8, -0.8, 0, 1, 0, 0],
            [0.8, -0.8, 0, 0, 1, 0],
            [0.0, 0.8, 0, 0, 0, 1],
            [-0.9, 0.5, 0, 1, 1, 0],
            [-0.5, 0.9, 0, 1, 1, 0],
            [-0.9, 0.9, 0, 1, 1, 0],
        ],
        np.float32,
    )
    buffer = vbo.VBO(data)
    indices = vbo.VBO(np.array([0, 1, 2, 3, 4, 5], np.uint16), target=GL_ELEMENT_ARRAY_BUFFER)
    buffer.bind()
    try:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 24, buffer)
        glColorPointer(3, GL_FLOAT, 24, buffer + 12)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        buffer[3:4] = np.array([[0.9, 0.5, 0, 1, 0, 1]], np.float32)
        buffer.bind()
        indices.bind()
        glTranslatef(0.05, -0.1, 0)
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, indices + 6)
        indices.unbind()
    finally:
        buffer.unbind()
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableClientState(GL_COLOR_ARRAY)
    buffer.delete()

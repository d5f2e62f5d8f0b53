"""Vertex arrays and elements read from buffer objects: offsets, strides, ranges and multi-draws."""

import ctypes

import numpy as np
from OpenGL.GL import *

WIDTH, HEIGHT = 96, 64

# Interleaved position (2 floats) and color (4 unsigned bytes), 12 bytes a vertex, after a
# 16-byte header the pointers skip.
_QUADS = [
    ((-0.95, -0.9), (255, 60, 0, 255)),
    ((-0.55, -0.9), (255, 200, 0, 255)),
    ((-0.55, -0.3), (0, 200, 90, 255)),
    ((-0.95, -0.3), (40, 90, 255, 255)),
    ((-0.45, -0.9), (200, 0, 200, 255)),
    ((-0.05, -0.9), (0, 255, 255, 255)),
    ((-0.05, -0.3), (255, 255, 255, 255)),
    ((-0.45, -0.3), (90, 90, 90, 255)),
]


def _vertex_bytes(points) -> bytes:
    record = np.dtype([("xy", np.float32, 2), ("rgba", np.uint8, 4)])
    return np.array(points, record).tobytes()


def draw():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    vertices, elements = glGenBuffers(2)
    glBindBuffer(GL_ARRAY_BUFFER, vertices)
    data = bytes(16) + _vertex_bytes(_QUADS)
    glBufferData(GL_ARRAY_BUFFER, len(data), None, GL_STATIC_DRAW)
    glBufferSubData(GL_ARRAY_BUFFER, 0, len(data), data)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 12, ctypes.c_void_p(16))
    glColorPointer(4, GL_UNSIGNED_BYTE, 12, ctypes.c_void_p(24))
    glDrawArrays(GL_QUADS, 0, 8)
    # A display list keeps the vertices as they were when it was compiled.
    glNewList(1, GL_COMPILE)  # (a fan: Mesa's lists split quads their own way)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    glEndList()
    blue = _vertex_bytes([(p, (0, 0, 255, 255)) for p, _ in _QUADS[:4]])
    glBufferSubData(GL_ARRAY_BUFFER, 16, len(blue), blue)
    glPushMatrix()
    glTranslatef(1.0, 0, 0)
    glCallList(1)  # the first colors
    glTranslatef(0.0, 0.65, 0)
    glDrawArrays(GL_QUADS, 0, 4)  # the new blue
    glPopMatrix()
    # Elements from an element array buffer, at an offset; a range; two strips at once.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements)
    indices = np.array([9, 9, 4, 5, 6, 4, 6, 7, 0, 1, 2, 3], np.uint16)
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, GL_DYNAMIC_DRAW)
    glPushMatrix()
    glTranslatef(0.0, 1.2, 0)
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, ctypes.c_void_p(4))
    glTranslatef(-0.3, -0.55, 0)
    glDrawRangeElements(GL_TRIANGLES, 4, 7, 3, GL_UNSIGNED_SHORT, ctypes.c_void_p(10))
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.45, 0.7, 0)
    glScalef(0.5, 0.5, 1)
    glMultiDrawArrays(GL_TRIANGLE_FAN, [0, 4], [4, 4], 2)
    glTranslatef(0.0, 1.3, 0)
    glMultiDrawElements(GL_TRIANGLES, [3, 3], GL_UNSIGNED_SHORT, np.array([16, 4], np.uint64), 2)
    glPopMatrix()
    # Written through the mapped pointer, then drawn.
    address = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY)
    first = np.frombuffer((ctypes.c_ubyte * 64).from_address(address), np.uint8)
    first[16 + 8 : 16 + 12] = (255, 0, 0, 255)
    glUnmapBuffer(GL_ARRAY_BUFFER)
    glPushMatrix()
    glTranslatef(1.0, 1.3, 0)
    glScalef(0.5, 0.5, 1)
    glDrawArrays(GL_QUADS, 0, 4)
    glPopMatrix()
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)
    glDeleteBuffers(2, [vertices, elements])

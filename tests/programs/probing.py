"""PyOpenGL's switches and extension probing, as legacy programs use them."""

import OpenGL

OpenGL.ERROR_CHECKING = False  # before OpenGL.GL is imported, as PyOpenGL wants

from OpenGL.arrays import GLfloatArray, vbo
from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import glActiveTextureARB, glInitMultitextureARB
from OpenGL.GL.ARB.vertex_program import glGenProgramsARB, glInitVertexProgramARB
from OpenGL.GL.EXT.framebuffer_object import *
from OpenGL.GLUT import *

glutInit()
glutCreateWindow(b"probing")
glEnable(0x1234)  # an invalid enum: no exception with checking off
print("error", glGetError() == GL_INVALID_ENUM)
print("multitexture", glInitMultitextureARB(), bool(glActiveTextureARB))
print("vertex program", glInitVertexProgramARB(), bool(glGenProgramsARB))
print("fbo", glInitFramebufferObjectEXT())
print("array", GLfloatArray.zeros((2, 3)).shape, "vbo", vbo.VBO.__name__)
try:
    glGenProgramsARB(1)
except OpenGL.error.NullFunctionError as exc:
    print("null", exc)

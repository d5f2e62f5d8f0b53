"""``OpenGL.constants`` (and ``OpenGL.raw.GL._types``): the GL data types as ctypes types
(``GLfloat``, ``GLfloat_4``, ``GLsizei``, ...), the type constants (``GL_TRUE``,
``GL_FLOAT``, ...) and the helpers that module binds, as PyOpenGL 4.0 defines them.

PyOpenGL star-imports ``OpenGL.raw.GL._types`` (``TYPES``: all this but the array
module's tables) into ``OpenGL.GL``, ``OpenGL.GLUT`` and every version and extension
module, so glemu's namespaces take it from here.
"""

# ruff: noqa: N816 - PyOpenGL's names

from __future__ import annotations

import ctypes
import sys
from ctypes import c_int, sizeof  # noqa: F401 - bound by PyOpenGL's module
from typing import Any

from ._bytes import as_8_bit, bytes, long, unicode  # noqa: F401 - bound by PyOpenGL's module


class Constant:
    """A GL constant that shows its name (``repr(GL_TRUE)`` is ``GL_TRUE``): made as an
    :class:`IntConstant` for an int and a :class:`FloatConstant` for a float, as
    PyOpenGL's ``OpenGL.constant.Constant`` is."""

    name: str

    def __new__(cls, name: str, value: Any = None) -> Any:
        if cls is Constant:
            cls = FloatConstant if isinstance(value, float) else IntConstant
        if isinstance(value, int) and value > sys.maxsize:
            value -= 2 * (sys.maxsize + 1)  # PyOpenGL wraps these to the signed range
        made = super().__new__(cls, value)  # type: ignore[call-arg]
        made.name = name
        return made

    def __repr__(self) -> str:
        return self.name

    def __str__(self) -> str:
        return f"{self.name} ({super().__str__()})"


class IntConstant(Constant, int):
    """An integer GL constant."""


class FloatConstant(Constant, float):
    """A floating-point GL constant."""


GL_FALSE = Constant("GL_FALSE", 0x0)
GL_TRUE = Constant("GL_TRUE", 0x1)
GL_BYTE = Constant("GL_BYTE", 0x1400)
GL_UNSIGNED_BYTE = Constant("GL_UNSIGNED_BYTE", 0x1401)
GL_SHORT = Constant("GL_SHORT", 0x1402)
GL_UNSIGNED_SHORT = Constant("GL_UNSIGNED_SHORT", 0x1403)
GL_INT = Constant("GL_INT", 0x1404)
GL_UNSIGNED_INT = Constant("GL_UNSIGNED_INT", 0x1405)
GL_UNSIGNED_INT64 = Constant("GL_UNSIGNED_INT64_AMD", 0x8BC2)
GL_INT64 = Constant("GL_INT64_NV", 0x140E)
GL_FLOAT = Constant("GL_FLOAT", 0x1406)
GL_DOUBLE = Constant("GL_DOUBLE", 0x140A)
GL_CHAR = bytes
GL_HALF_FLOAT = Constant("GL_HALF_FLOAT_ARB", 0x140B)
GL_HALF_NV = Constant("GL_HALF_NV", 0x1401)
GL_FIXED = Constant("GL_FIXED", 0x140C)
GL_VOID_P = object()  # markers PyOpenGL uses for the pointer-sized types
GL_INTPTR = object()
GL_SIZEIPTR = object()

BYTE_SIZES = {
    GL_BYTE: 1,
    GL_CHAR: 1,
    GL_UNSIGNED_BYTE: 1,
    GL_SHORT: 2,
    GL_UNSIGNED_SHORT: 2,
    GL_INT: 4,
    GL_UNSIGNED_INT: 4,
    GL_UNSIGNED_INT64: 8,
    GL_INT64: 8,
    GL_HALF_FLOAT: 2,
    GL_FLOAT: 4,
    GL_DOUBLE: 8,
}
# array-module type codes -> GL types
ARRAY_TO_GL_TYPE_MAPPING = {
    "c": GL_UNSIGNED_BYTE,
    "e": GL_HALF_FLOAT,
    "f": GL_FLOAT,
    "b": GL_BYTE,
    "i": GL_INT,
    "l": GL_INT,
    "?": GL_INT,
    "d": GL_DOUBLE,
    "L": GL_UNSIGNED_INT,
    "h": GL_SHORT,
    "H": GL_UNSIGNED_SHORT,
    "B": GL_UNSIGNED_BYTE,
    "I": GL_UNSIGNED_INT,
    None: None,
}

# -- the GL types ----------------------------------------------------------------------

GLvoid = void = None
GLboolean = ctypes.c_ubyte
GLenum = ctypes.c_uint
GLfloat = ctypes.c_float
GLfloat_2, GLfloat_3, GLfloat_4 = GLfloat * 2, GLfloat * 3, GLfloat * 4
GLdouble = ctypes.c_double
GLdouble_2, GLdouble_3, GLdouble_4 = GLdouble * 2, GLdouble * 3, GLdouble * 4
GLbyte = ctypes.c_byte
GLshort = ctypes.c_short
GLint = ctypes.c_int
GLuint = ctypes.c_uint
GLfixed = GLclampx = ctypes.c_int32
GLsizei = ctypes.c_uint  # PyOpenGL's choice (GL's is a signed int)
GLintptr = GLintptrARB = GLvdpauSurfaceNV = ctypes.c_ssize_t
GLsizeiptr = GLsizeiptrARB = ctypes.c_size_t
GLubyte = ctypes.c_ubyte
GLubyte_3 = GLubyte * 3
GLushort = ctypes.c_ushort
GLulong = ctypes.c_ulong
GLhandle = GLhandleARB = ctypes.c_uint
GLchar = GLcharARB = ctypes.c_char
GLbitfield = ctypes.c_uint
GLclampd = ctypes.c_double
GLclampf = ctypes.c_float
GLuint64 = GLuint64EXT = ctypes.c_uint64
GLint64 = GLint64EXT = ctypes.c_int64
GLhalfNV = GLhalfARB = ctypes.c_ushort  # half floats as their bits, as PyOpenGL has them
size_t = ctypes.c_size_t
int32_t = ctypes.c_int32
int64_t = ctypes.c_int64
GLvoidp = GLeglImageOES = GLeglClientBufferEXT = ctypes.c_void_p


class _Opaque(ctypes.Structure):
    """What a GLsync points to: nothing a program reads."""


GLsync = ctypes.POINTER(_Opaque)
GLDEBUGPROC = GLDEBUGPROCARB = GLDEBUGPROCKHR = ctypes.CFUNCTYPE(
    None, GLenum, GLenum, GLuint, GLenum, GLsizei, ctypes.c_char_p, GLvoidp
)
GLDEBUGPROCAMD = ctypes.CFUNCTYPE(None, GLuint, GLenum, GLenum, GLsizei, ctypes.c_char_p, GLvoidp)
GLVULKANPROCNV = ctypes.CFUNCTYPE(None)

ARRAY_TYPE_TO_CONSTANT = [
    ("GLclampd", GL_DOUBLE),
    ("GLclampf", GL_FLOAT),
    ("GLfloat", GL_FLOAT),
    ("GLdouble", GL_DOUBLE),
    ("GLbyte", GL_BYTE),
    ("GLshort", GL_SHORT),
    ("GLint", GL_INT),
    ("GLubyte", GL_UNSIGNED_BYTE),
    ("GLushort", GL_UNSIGNED_SHORT),
    ("GLuint", GL_UNSIGNED_INT),
    ("GLenum", GL_UNSIGNED_INT),
]

# What the module offers to a star import (it has no __all__ in PyOpenGL): its names not
# starting with an underscore, the ctypes module among them; not glemu's own imports and
# Constant's subclasses (PyOpenGL's live in OpenGL.constant).
_OWN = {"annotations", "sys", "Any", "IntConstant", "FloatConstant"}
PUBLIC = [name for name in globals() if not name.startswith("_") and name not in _OWN]
_ARRAY_TABLES = {"BYTE_SIZES", "ARRAY_TO_GL_TYPE_MAPPING", "GL_INTPTR", "GL_SIZEIPTR"}
TYPES = [name for name in PUBLIC if name not in _ARRAY_TABLES]
__all__ = PUBLIC

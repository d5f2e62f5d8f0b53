"""``OpenGL.arrays`` (with ``arraydatatype``, ``numpymodule`` and ``vbo``) as glemu has it.

PyOpenGL's typed array helpers make and measure arrays of one GL type:
``GLfloatArray.zeros((4,))``, ``GLubyteArray.asArray(data)``,
``ArrayDatatype.arrayByteCount(a)``. glemu's entry points take numpy arrays directly, so
here they are numpy arrays of the type's dtype. ``vbo`` is :mod:`glemu.pyopengl.vbo`.
"""

# ruff: noqa: N802, N803 - PyOpenGL's names

from __future__ import annotations

import ctypes
import sys
from typing import Any

import numpy as np

from . import constants as C

# GL type -> its array type (PyOpenGL's table), and the numpy dtype of its arrays
GL_CONSTANT_TO_ARRAY_TYPE: dict[Any, type[ArrayDatatype]] = {}
_DTYPES: dict[Any, np.dtype] = {}


class ArrayDatatype:
    """PyOpenGL's array type: class methods that make and measure arrays. This base class
    takes the type from ``typeCode`` (a GL type constant) or from the value itself."""

    typeConstant: Any = None

    @classmethod
    def _dtype(cls, typeCode: Any) -> np.dtype | None:
        kind = typeCode if typeCode is not None else cls.typeConstant
        return None if kind is None else _DTYPES[kind]

    @classmethod
    def zeros(cls, dims: Any, typeCode: Any = None) -> np.ndarray:
        return np.zeros(dims, cls._dtype(typeCode) or np.float64)

    @classmethod
    def asArray(cls, value: Any, typeCode: Any = None) -> np.ndarray:
        if isinstance(value, bytes | bytearray | memoryview):
            value = np.frombuffer(value, np.uint8)
        return np.ascontiguousarray(np.asarray(value, cls._dtype(typeCode)))

    @classmethod
    def arraySize(cls, value: Any, typeCode: Any = None) -> int:
        return int(cls.asArray(value, typeCode).size)

    @classmethod
    def arrayByteCount(cls, value: Any, typeCode: Any = None) -> int:
        return int(cls.asArray(value, typeCode).nbytes)

    @classmethod
    def dimensions(cls, value: Any, typeCode: Any = None) -> tuple[int, ...]:
        return tuple(np.shape(value))

    @classmethod
    def unitSize(cls, value: Any, typeCode: Any = None) -> int:
        """The number of values in the last dimension."""
        shape = np.shape(value)
        return int(shape[-1]) if shape else 1

    @classmethod
    def dataPointer(cls, value: Any) -> int:
        """The address of the array's data (of a numpy array: no copy is made)."""
        return int(np.asarray(value).ctypes.data)

    voidDataPointer = dataPointer


def _array_type(name: str, constant: Any, dtype: Any) -> type[ArrayDatatype]:
    made = type(name, (ArrayDatatype,), {"typeConstant": constant})
    if constant is not C.GL_VOID_P:  # not in PyOpenGL's table
        GL_CONSTANT_TO_ARRAY_TYPE.setdefault(constant, made)
    _DTYPES.setdefault(constant, np.dtype(dtype))
    return made


# The first type of each GL constant gives the constant's dtype.
GLfloatArray = _array_type("GLfloatArray", C.GL_FLOAT, np.float32)
GLdoubleArray = _array_type("GLdoubleArray", C.GL_DOUBLE, np.float64)
GLbyteArray = _array_type("GLbyteArray", C.GL_BYTE, np.int8)
GLcharArray = _array_type("GLcharArray", C.GL_BYTE, np.int8)
GLcharARBArray = _array_type("GLcharARBArray", C.GL_BYTE, np.int8)
GLshortArray = _array_type("GLshortArray", C.GL_SHORT, np.int16)
GLintArray = _array_type("GLintArray", C.GL_INT, np.int32)
GLsizeiArray = _array_type("GLsizeiArray", C.GL_INT, np.int32)
GLubyteArray = _array_type("GLubyteArray", C.GL_UNSIGNED_BYTE, np.uint8)
GLbooleanArray = _array_type("GLbooleanArray", C.GL_UNSIGNED_BYTE, np.uint8)
GLushortArray = _array_type("GLushortArray", C.GL_UNSIGNED_SHORT, np.uint16)
GLuintArray = _array_type("GLuintArray", C.GL_UNSIGNED_INT, np.uint32)
GLenumArray = _array_type("GLenumArray", C.GL_UNSIGNED_INT, np.uint32)
GLclampfArray = _array_type("GLclampfArray", C.GL_FLOAT, np.float32)
GLclampdArray = _array_type("GLclampdArray", C.GL_DOUBLE, np.float64)
GLfloat16Array = _array_type("GLfloat16Array", C.GL_HALF_FLOAT, np.float16)
GLfixedArray = _array_type("GLfixedArray", C.GL_FIXED, np.int32)
GLint64Array = _array_type("GLint64Array", C.GL_INT64, np.int64)
GLuint64Array = _array_type("GLuint64Array", C.GL_UNSIGNED_INT64, np.uint64)
GLintptrArray = _array_type("GLintptrArray", C.GL_INTPTR, np.int64)
GLsizeiptrArray = _array_type("GLsizeiptrArray", C.GL_SIZEIPTR, np.uint64)
GLvoidpArray = _array_type("GLvoidpArray", C.GL_VOID_P, np.uint64)


def buffer_offset(value: Any) -> ctypes.c_void_p | None:
    """A plain int as a byte offset into a bound buffer (PyOpenGL 4.0's helper); None for
    anything else."""
    return ctypes.c_void_p(value) if type(value) is int else None


def as_int(value: Any) -> int:
    """A size-1 query result as an int, unpacked or not (``OpenGL._scalar.as_int``)."""
    if hasattr(value, "__len__"):
        value = value[0]
    return int(getattr(value, "value", value))


class NumpyHandler:
    """``OpenGL.arrays.numpymodule.NumpyHandler``: programs set its ``ERROR_ON_COPY``;
    glemu copies what it is given, so the setting changes nothing."""

    ERROR_ON_COPY = False


def __getattr__(name: str) -> Any:
    """``from OpenGL.arrays import vbo``: the VBO module (imported when first asked: it uses
    glemu's GL, which imports this module)."""
    if name == "vbo":
        from . import vbo

        return vbo
    raise AttributeError(f"module 'OpenGL.arrays' has no attribute {name!r} in glemu")


# ``from OpenGL.arrays import arraydatatype`` and ``numpymodule``: this module again
arraydatatype = numpymodule = sys.modules[__name__]

__all__ = [name for name in globals() if name.endswith("Array")] + [
    "ArrayDatatype",
    "as_int",
    "buffer_offset",
    "GL_CONSTANT_TO_ARRAY_TYPE",
    "NumpyHandler",
]

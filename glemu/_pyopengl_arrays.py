"""A minimal ``OpenGL.arrays`` (and ``OpenGL.arrays.vbo``) for programs run on glemu.

PyOpenGL's typed array helpers are numpy arrays of the GL type: ``GLfloatArray.zeros((4,))``,
``GLubyteArray.asArray(data)``. glemu's entry points take numpy arrays directly, so these
are thin. ``vbo.VBO`` exists so that importing it works; buffer objects are not implemented,
and using one raises ``NullFunctionError`` naming the command.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np

from .errors import NullFunctionError


class ArrayDatatype:
    """PyOpenGL's array type of one GL type: class methods that make and measure arrays."""

    dtype: np.dtype = np.dtype(np.float32)

    @classmethod
    def zeros(cls, dims: Any, typeCode: Any = None) -> np.ndarray:  # noqa: N803 - PyOpenGL's name
        return np.zeros(dims, cls.dtype)

    @classmethod
    def asArray(cls, value: Any, typeCode: Any = None) -> np.ndarray:  # noqa: N802, N803
        return np.ascontiguousarray(np.asarray(value, cls.dtype))

    @classmethod
    def arraySize(cls, value: Any, typeCode: Any = None) -> int:  # noqa: N802, N803
        return int(np.asarray(value).size)

    @classmethod
    def arrayByteCount(cls, value: Any) -> int:  # noqa: N802
        return int(np.asarray(value, cls.dtype).nbytes)

    @classmethod
    def dimensions(cls, value: Any) -> tuple[int, ...]:
        return tuple(np.asarray(value).shape)


def _array_type(name: str, dtype: Any) -> type[ArrayDatatype]:
    return type(name, (ArrayDatatype,), {"dtype": np.dtype(dtype)})


GLbyteArray = _array_type("GLbyteArray", np.int8)
GLubyteArray = _array_type("GLubyteArray", np.uint8)
GLcharArray = GLubyteArray
GLshortArray = _array_type("GLshortArray", np.int16)
GLushortArray = _array_type("GLushortArray", np.uint16)
GLintArray = _array_type("GLintArray", np.int32)
GLuintArray = _array_type("GLuintArray", np.uint32)
GLenumArray = GLuintArray
GLsizeiArray = GLintArray
GLfloatArray = _array_type("GLfloatArray", np.float32)
GLclampfArray = GLfloatArray
GLdoubleArray = _array_type("GLdoubleArray", np.float64)
GLclampdArray = GLdoubleArray


class VBO:
    """``OpenGL.arrays.vbo.VBO``: buffer objects are not implemented by glemu."""

    def __init__(self, data: Any, usage: Any = None, target: Any = None, size: Any = None):
        self.data = data

    def _unavailable(self, *args: Any, **kwargs: Any) -> Any:
        raise NullFunctionError(
            "glGenBuffers is not implemented by glemu yet (OpenGL.arrays.vbo.VBO needs it)"
        )

    bind = create_buffers = copy_data = __enter__ = _unavailable

    def unbind(self) -> None:
        """Nothing is bound, since binding fails."""

    def __exit__(self, *exc: object) -> None:
        self.unbind()


vbo = sys.modules[__name__]  # ``from OpenGL.arrays import vbo``: VBO lives here too

__all__ = [name for name in globals() if name.endswith("Array")] + ["ArrayDatatype", "VBO"]

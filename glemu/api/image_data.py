"""Image data as PyOpenGL 3.1 and 4.0 hand it to the GL (``OpenGL/GL/images.py``: the
``ImageInputConverter`` of glTexImage1D/2D, glTexSubImage1D/2D and glDrawPixels), measured
against both on Mesa 22.3:

- The array is converted to the array type of the ``type`` argument
  (``images.TYPE_TO_ARRAYTYPE``, a packed type's unit: GL_UNSIGNED_SHORT_5_6_5 is
  GL_UNSIGNED_SHORT): a numpy array of another dtype is *converted* by value with C casts
  (``numpy.ascontiguousarray(a, dtype)``: floats into GL_UNSIGNED_BYTE truncate and wrap,
  uint8 values into GL_UNSIGNED_INT_8_8_8_8 become whole words), a list element by element
  (a float in an integer type: TypeError). bytes, bytearray, memoryview and str (UTF-8
  encoded) are passed as their bytes, a ctypes array as its memory whatever its type.
  ``None`` and an empty list are a NULL pointer (nothing is read). A type PyOpenGL does
  not know (also an invalid enum) raises KeyError before the GL is called; a plain int is
  refused (ctypes ArgumentError).
- Nothing checks the size: the GL reads as many bytes as the image needs, past a shorter
  array (``unpack.read_components`` reads zeros there).
- Before the call it sets pack (not unpack) state: GL_PACK_SWAP_BYTES and GL_PACK_LSB_FIRST
  to 0, and the packing of the image's rank (``PACKING``): a 2D upload sets
  GL_PACK_SKIP_IMAGES, GL_PACK_IMAGE_HEIGHT to 0 and GL_PACK_ALIGNMENT to 1; a 1D one
  GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS to 0 and GL_PACK_ALIGNMENT to 1; a 3D one
  GL_PACK_ALIGNMENT to 1 only. The values stay.
- The typed forms ``gl{TexImage,TexSubImage}{1D,2D,3D}{b,s,i,ub,us,ui,f}`` and
  ``glDrawPixels{b,s,i,ub,us,ui,f}`` (no ``d``) drop the width, height (, depth) and type
  arguments: the type is the suffix's, width = shape[0], height = shape[1] (depth =
  shape[2]) of the converted
  array (``typed_image_size``; so a numpy image of shape (rows, columns, 4) is read as
  ``rows`` pixels wide). bytes have no shape (TypeError), a 1D array none for a height
  (IndexError). glTexImage2Dub(target, level, internalformat, border, format, pixels).
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ..core import enums as E
from ..pixels.convert import numpy_type
from ..pixels.formats import ARRAY_TYPES, PACKED_TYPES
from .convert import array_shape, c_array

GL_HALF_FLOAT = 0x140B  # GL 3.0's, which PyOpenGL's table has
_PACKED_UNITS = {8: E.GL_UNSIGNED_BYTE, 16: E.GL_UNSIGNED_SHORT, 32: E.GL_UNSIGNED_INT}
# PyOpenGL's TYPE_TO_ARRAYTYPE: the array type of each pixel type it knows.
ARRAY_TYPE_OF = {
    **{kind: kind for kind in ARRAY_TYPES},
    E.GL_DOUBLE: E.GL_DOUBLE,
    GL_HALF_FLOAT: GL_HALF_FLOAT,
    E.GL_BITMAP: E.GL_UNSIGNED_BYTE,
    **{kind: _PACKED_UNITS[p.word_bits] for kind, p in PACKED_TYPES.items()},
}

# What PyOpenGL sets before an image upload of each rank (dimensions + 1).
PACKING = {
    2: {E.GL_PACK_ROW_LENGTH: 0, E.GL_PACK_SKIP_ROWS: 0, E.GL_PACK_ALIGNMENT: 1},
    3: {E.GL_PACK_SKIP_IMAGES: 0, E.GL_PACK_IMAGE_HEIGHT: 0, E.GL_PACK_ALIGNMENT: 1},
    4: {E.GL_PACK_ALIGNMENT: 1},
}
TRANSFER_MODE = {E.GL_PACK_SWAP_BYTES: 0, E.GL_PACK_LSB_FIRST: 0}


def _dtype(kind: int) -> np.dtype:
    if kind == E.GL_DOUBLE:
        return np.dtype(np.float64)
    if kind == GL_HALF_FLOAT:
        return np.dtype(np.float16)
    return numpy_type(ARRAY_TYPES[kind])


def client_bytes(pixels: Any, kind: int, argument: int = 9) -> np.ndarray | None:
    """The flat uint8 bytes a glTexImage-like command passes for ``pixels`` of GL type
    ``kind`` (see the module notes), None for a NULL pointer; ``argument``: its position,
    which ctypes names in its error."""
    array_kind = ARRAY_TYPE_OF[kind]  # KeyError, as PyOpenGL's lookup raises
    if pixels is None or (isinstance(pixels, list | tuple) and not pixels):
        return None
    if isinstance(pixels, str):
        return np.frombuffer(pixels.encode("utf-8"), np.uint8)
    if isinstance(pixels, bytes | bytearray | memoryview | ctypes.Array):
        return np.frombuffer(pixels, np.uint8).copy()
    if isinstance(pixels, int):
        raise ctypes.ArgumentError(f"argument {argument}: TypeError: No array-type handler for int")
    return np.ascontiguousarray(c_array(pixels, _dtype(array_kind))).reshape(-1).view(np.uint8)


def typed_image_size(pixels: Any, kind: int, rank: int) -> tuple[int, ...]:
    """The width (and height, depth, for ``rank`` 2, 3) a typed form derives from its
    array."""
    shape = array_shape(
        c_array(pixels, _dtype(kind)) if not isinstance(pixels, ctypes.Array) else pixels
    )
    if isinstance(pixels, bytes | bytearray | str):
        raise TypeError("Cannot calculate dimensions for a String data-type")
    return tuple(shape[i] for i in range(rank))

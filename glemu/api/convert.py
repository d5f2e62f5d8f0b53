"""Argument conversions shared by the entry points: PyOpenGL's argument forms to plain values.

The first half is the C side of a call as PyOpenGL's ctypes layer makes it (``Signature``):
which Python values a parameter of each C type takes, what extra or missing arguments do,
how a sequence, numpy array or ctypes array becomes the C array a command reads. The second
half is GL's own conversions of the values a command receives (normalized integers).
"""

from __future__ import annotations

import ctypes
import math
import operator
from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import enums as E

# GL type enum -> numpy dtype, for arrays and pixel data.
GL_DTYPES: dict[int, np.dtype] = {
    E.GL_BYTE: np.dtype(np.int8),
    E.GL_UNSIGNED_BYTE: np.dtype(np.uint8),
    E.GL_SHORT: np.dtype(np.int16),
    E.GL_UNSIGNED_SHORT: np.dtype(np.uint16),
    E.GL_INT: np.dtype(np.int32),
    E.GL_UNSIGNED_INT: np.dtype(np.uint32),
    E.GL_FLOAT: np.dtype(np.float32),
    E.GL_DOUBLE: np.dtype(np.float64),
}

# -- the C side of a call ----------------------------------------------------------------
#
# PyOpenGL (without PyOpenGL_accelerate, as ``pip install PyOpenGL`` gives it) calls a command
# without array arguments straight through ctypes, and wraps one with array arguments in
# ``OpenGL.wrapper.Wrapper``. The two differ in what a call may get wrong:
# - ctypes converts each argument by its C type: an integer parameter takes ints and what
#   has ``__index__`` (numpy integers; not floats, not numpy.bool_), wrapped to its width; a
#   floating one takes what float() takes but strings. Anything else raises
#   ``ctypes.ArgumentError``. Arguments past the C ones are passed on as a C variadic call's
#   (ints, None, bytes and str; anything else raises ArgumentError), and the command ignores
#   them: ``glColor3f(r, g, b, 1)`` works, ``glColor3f(r, g, b, 1.0)`` does not. Too few
#   raise TypeError.
# - A Wrapper converts the arguments it has converters for and drops the rest, whatever they
#   are; too few raise ValueError. Its array arguments become C arrays as ``asArray`` makes
#   them (``c_array``); the scalar ones go on to ctypes as above.

_INTEGER_WIDTHS = {
    np.dtype(np.int8): (8, True),
    np.dtype(np.uint8): (8, False),
    np.dtype(np.int16): (16, True),
    np.dtype(np.uint16): (16, False),
    np.dtype(np.int32): (32, True),
    np.dtype(np.uint32): (32, False),
    np.dtype(np.int64): (64, True),
}


def c_integer(value: Any, dtype: np.dtype) -> int:
    """``value`` as ctypes stores it in an integer of ``dtype``: through ``__index__`` (a
    float raises TypeError), wrapped to the width."""
    number = value if type(value) is int else operator.index(value)
    bits, signed = _INTEGER_WIDTHS[dtype]
    number &= (1 << bits) - 1
    return number - (1 << bits) if signed and number >> (bits - 1) else number


def c_real(value: Any) -> float:
    """``value`` as ctypes stores it in a float or double: what float() takes but strings."""
    if type(value) is float:
        return value
    if isinstance(value, str | bytes | bytearray) or value is None:
        raise TypeError(f"must be real number, not {type(value).__name__}")
    return float(value)


_INT_TO_FLOAT = 1.0 / 4294967295.0


def parameter_floats(values: tuple, integer: bool, color: bool) -> tuple:
    """The float values of a parameter given by glLightiv, glFogiv & co.: integer colors
    map [-2^31, 2^31 - 1] onto [-1, 1] (Mesa's INT_TO_FLOAT), other integers convert as
    they are."""
    if integer and color:
        return tuple((2.0 * int(v) + 1.0) * _INT_TO_FLOAT for v in values)
    return tuple(float(int(v)) if integer else float(v) for v in values)


def clamped01(value: float) -> float:
    """A GLclampf or GLclampd argument as Mesa keeps it: clamped to [0, 1] (NaN stays NaN,
    as Mesa's CLAMP keeps it)."""
    return min(max(value, 0.0), 1.0)


def clamped01_each(*values: float) -> tuple:
    """``clamped01`` of each argument: a ``convert`` for commands of clamped colors."""
    return tuple(clamped01(value) for value in values)


def _wrong_type(position: int) -> ctypes.ArgumentError:
    return ctypes.ArgumentError(f"argument {position + 1}: TypeError: wrong type")


Converter = Callable[[Any, int, tuple], Any]  # (value, its position, all the arguments)


def _c_scalar(dtype: np.dtype | None) -> Converter:
    """The conversion of a scalar parameter (``dtype`` None: floating), raising what ctypes
    raises for a wrong type."""
    if dtype is None:

        def real(value: Any, position: int, args: tuple) -> float:
            if type(value) is float:
                return value
            try:
                return c_real(value)
            except (TypeError, ValueError, OverflowError):
                raise _wrong_type(position) from None

        return real

    def integer(value: Any, position: int, args: tuple) -> int:
        try:
            return c_integer(value, dtype)
        except TypeError:
            raise _wrong_type(position) from None

    return integer


def check_variadic(extra: tuple, first: int) -> None:
    """Arguments past a command's C parameters, which ctypes passes as a variadic call's (the
    command ignores them): ints, None, bytes, str and ctypes numbers go, others raise as
    ctypes raises. ``first`` is the index of the first of them."""
    for position, value in enumerate(extra, first + 1):
        if value is None or isinstance(value, bytes | str):
            continue
        if isinstance(value, int):
            if not -(2**63) <= value < 2**64:
                raise ctypes.ArgumentError(
                    f"argument {position}: OverflowError: int too long to convert"
                )
            continue
        if isinstance(value, ctypes.c_float):
            raise RuntimeError("ffi_prep_cif_var failed")  # ctypes cannot pass a C float so
        if isinstance(value, ctypes._SimpleCData):
            continue
        raise ctypes.ArgumentError(
            f"argument {position}: TypeError: Don't know how to convert parameter {position}"
        )


def _leaves(value: Any, convert: Callable[[Any], Any]) -> Any:
    """A nested sequence with each number converted (ctypes arrays of arrays, as PyOpenGL's
    list handler builds them)."""
    if isinstance(value, list | tuple):
        return [_leaves(item, convert) for item in value]
    return convert(value)


def _ctypes_shape(kind: type) -> tuple:
    """The dimensions of a ctypes array type (c_float * 3 * 2: (2, 3))."""
    shape = []
    while issubclass(kind, ctypes.Array):
        shape.append(kind._length_)
        kind = kind._type_
    return tuple(shape)


def c_array(value: Any, dtype: np.dtype) -> np.ndarray:
    """The C array of ``dtype`` PyOpenGL makes of an array argument (its ``asArray``), with
    its shape: a numpy array converted to the type (a copy only when it is not already a
    contiguous one); a ctypes array or number (``GLfloat(50.0)``) or bytes as their memory,
    whatever their type; a list or tuple element by element as ctypes converts (TypeError
    for a float in an integer array); a number as one element."""
    if isinstance(value, np.ndarray):
        with np.errstate(invalid="ignore", over="ignore"):  # C's casts, as numpy's astype
            return np.asarray(value, dtype, order="C")
    if isinstance(value, ctypes.Array | ctypes._SimpleCData | bytes | bytearray | memoryview):
        raw = np.frombuffer(value, np.uint8)
        array = raw[: raw.size - raw.size % dtype.itemsize].view(dtype)
        outer = _ctypes_shape(type(value))[:-1] if isinstance(value, ctypes.Array) else ()
        if outer and array.size % math.prod(outer) == 0:
            return array.reshape(*outer, -1)  # a ctypes array's dimensions, the last in items
        return array
    convert = c_real if dtype.kind == "f" else lambda v: c_integer(v, dtype)
    if isinstance(value, list | tuple):
        return np.array(_leaves(value, convert), dtype)
    if value is None:
        raise TypeError("a NULL array: the GL would read address 0")
    if isinstance(value, int | float | np.generic):
        return np.array(convert(value), dtype)
    raise TypeError(
        f"No array-type handler for type {type(value).__module__}.{type(value).__name__} "
        f"(value: {repr(value)[:50]}) registered"
    )


def sized_array(value: Any, dtype: np.dtype, count: int) -> np.ndarray:
    """An array argument PyOpenGL checks the size of (``glColor3fv``'s, ``glLoadMatrixf``'s,
    ``glClipPlane``'s): exactly ``count`` values of ``dtype``, flat."""
    if isinstance(value, int | float | np.generic):
        # PyOpenGL's NumberHandler, which has no byte count to check.
        raise AttributeError(f"a number ({value!r}) where an array of {count} is expected")
    array = c_array(value, dtype)
    if array.nbytes != count * dtype.itemsize:
        raise ValueError(
            f"Expected {count * dtype.itemsize} byte array, got {array.nbytes} byte array"
        )
    return array.reshape(-1)


def read_values(array: np.ndarray, count: int) -> tuple:
    """The ``count`` values a command reads from a C array it does not size (glLightfv's,
    glMaterialfv's): PyOpenGL passes the values given, and the GL reads past a shorter array
    into memory PyOpenGL never wrote. For a list, tuple or number that is the rest of the
    ctypes object's zeroed inline buffer (16 bytes), so Mesa reads zeros there (measured);
    past a numpy or ctypes array, or 16 bytes, it is whatever the allocator left, taken here
    as zeros too."""
    values = array.reshape(-1)[:count].tolist()
    return tuple(values) + (0,) * (count - len(values))


# GL's C type names -> the numpy type of an array of them.
_C_TYPES: dict[str, np.dtype] = {
    name: np.dtype(dtype)
    for names, dtype in (
        (("enum", "uint", "bitfield"), np.uint32),
        (("int", "sizei"), np.int32),
        (("intptr", "sizeiptr"), np.int64),  # GLintptr, GLsizeiptr: ptrdiff_t
        (("boolean", "ubyte"), np.uint8),
        (("byte",), np.int8),
        (("short",), np.int16),
        (("ushort",), np.uint16),
        (("float", "clampf"), np.float32),
        (("double", "clampd"), np.float64),
    )
    for name in names
}


# The C type each type suffix of GL's command names stands for.
SUFFIX_C_TYPES = {"b": "byte", "ub": "ubyte", "s": "short", "us": "ushort", "i": "int"}
SUFFIX_C_TYPES.update(ui="uint", f="float", d="double")


def c_dtype(c_type: str) -> np.dtype:
    """The numpy type of an array of GL's C type ``c_type`` ("float", "uint", ...)."""
    return _C_TYPES[c_type]


def offset_of(pointer: Any) -> int | None:
    """The address (with a buffer bound to GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER, the
    offset into it) that a pointer argument is as PyOpenGL passes it: an int or
    ``ctypes.c_void_p`` as it is, None as NULL, a ``vbo.VBO`` as 0 and a ``VBOOffset`` as
    its offset (their ``offset_in_buffer``); None for client memory (an array)."""
    if pointer is None:
        return 0
    if isinstance(pointer, int) and not isinstance(pointer, bool):
        return pointer
    if isinstance(pointer, ctypes.c_void_p):
        return pointer.value or 0
    offset = getattr(type(pointer), "offset_in_buffer", None)
    return None if offset is None else int(pointer.offset_in_buffer)


def typed_data(value: Any, kind: Any) -> Any:
    """Client memory whose element type another argument names (gl*Pointer's, glDrawElements'
    data): the C array of that type (PyOpenGL's AsArrayOfType), a ctypes array as it is (its
    memory is read whatever its type); as given when the type is not one (the command then
    sets its error), or when it is an address or offset (``offset_of``)."""
    if offset_of(value) is not None:
        return value
    try:
        dtype = GL_DTYPES.get(operator.index(kind))
    except TypeError:
        dtype = None
    return value if dtype is None or isinstance(value, ctypes.Array) else c_array(value, dtype)


def array_shape(value: Any) -> tuple:
    """The dimensions PyOpenGL sees in an array argument: a ctypes array's own (whatever
    its type), a numpy array's shape."""
    if isinstance(value, ctypes.Array):
        return _ctypes_shape(type(value))
    return np.shape(value)


def raw_pointer(value: Any, position: int) -> Any:
    """Memory that PyOpenGL leaves to ctypes to pass (glInterleavedArrays'): a numpy or
    ctypes array or bytes; its array type takes no list (it cannot tell the type)."""
    if isinstance(value, np.ndarray | ctypes.Array | bytes | bytearray) or value is None:
        return value
    reason = (
        "NotImplementedError: Haven't implemented type-inference for lists yet"
        if isinstance(value, list | tuple)
        else "TypeError: wrong type"
    )
    raise ctypes.ArgumentError(f"argument {position + 1}: {reason}")


class Signature:
    """A command's C parameters, as PyOpenGL calls it (see the notes above).

    ``spec`` names the parameters' C types in order (GL's names without the GL prefix):
    scalars (``enum``, ``int``, ``float``, ...), arrays PyOpenGL sizes (``float[4]``: exactly
    four), arrays it does not (``float[]``: the GL reads what it needs; ``float[]?`` or
    None, passed on as NULL), client memory whose
    type parameter ``k`` names (``data@k``) or of one type (``data:boolean``), other memory
    the command converts itself (``pointer``; ``void*`` where PyOpenGL leaves it to ctypes;
    ``ptr:double`` a typed pointer of a command PyOpenGL calls through ctypes, whose array
    type converts what is not an array)
    and a trailing ``out`` (an optional output array). A command with an array, ``data``,
    ``pointer`` or ``out`` parameter is a Wrapper's; the others PyOpenGL calls straight
    through ctypes, but those it defines as Python functions of exactly these parameters
    (``exact``: glBegin, glEnd), which refuse any other number of arguments, and one it
    wraps in a Wrapper that converts nothing (``bare``: glInterleavedArrays), whose arguments
    ctypes checks but whose GLError carries them as a Wrapper's."""

    def __init__(self, name: str, spec: str, exact: bool = False, bare: bool = False) -> None:
        self.name = name
        self.exact = exact
        tokens = spec.split()
        self.converters = [self._converter(token) for token in tokens]
        self.count = len(tokens)
        self.required = self.count - tokens.count("out")
        # Whether PyOpenGL converts the arguments (a Wrapper's converters), and whether its
        # GLError carries them as a Wrapper's.
        self.converted = any(
            t.endswith(("]", "]?")) or t.startswith(("data", "pointer", "out")) for t in tokens
        )
        self.wrapped = self.converted or bare

    @staticmethod
    def _converter(token: str) -> Converter:
        if token in ("out", "pointer"):
            return lambda value, position, args: value
        if token == "void*":
            return lambda value, position, args: raw_pointer(value, position)
        if token.startswith("ptr:"):  # a raw function's typed pointer (glGetMapdv's)
            fixed = _C_TYPES[token[4:]]
            return lambda value, position, args: (
                value if isinstance(value, np.ndarray | ctypes.Array) else c_array(value, fixed)
            )
        if token.startswith("data@"):
            index = int(token[5:])
            return lambda value, position, args: typed_data(value, args[index])
        if token.startswith("data:"):
            fixed = _C_TYPES[token[5:]]
            return lambda value, position, args: (
                value if isinstance(value, ctypes.Array) else c_array(value, fixed)
            )
        base, bracket, size = token.partition("[")
        dtype = _C_TYPES[base]
        if not bracket:
            return _c_scalar(None if dtype.kind == "f" else dtype)
        if size == "]":
            return lambda value, position, args: c_array(value, dtype)
        if size == "]?":  # None passed on as NULL (glMap1's points: Mesa refuses NULL)
            return lambda value, position, args: None if value is None else c_array(value, dtype)
        count = int(size[:-1])
        return lambda value, position, args: sized_array(value, dtype, count)

    def __call__(self, args: tuple) -> tuple:
        """The C arguments of a call: each converted, the extra ones dropped (after
        ctypes' checks of them, for a command PyOpenGL calls straight through ctypes)."""
        if len(args) != self.count:
            args = self._fitted(args)
        converters = self.converters  # (a list made into a tuple: faster than a generator)
        return tuple([converters[i](value, i, args) for i, value in enumerate(args)])

    def _fitted(self, args: tuple) -> tuple:
        """The arguments of a call with another number of them than the C parameters."""
        given = len(args)
        if self.exact:
            raise TypeError(f"{self.name}() takes {self.count} arguments ({given} given)")
        if given < self.required:
            if self.converted:
                raise ValueError(
                    f"{self.name} requires {self.required} arguments, received {given}: {args!r}"
                )
            raise TypeError(
                f"this function takes at least {self.count} argument"
                f"{'s' if self.count != 1 else ''} ({given} given)"
            )
        if given > self.count:
            if not self.converted:
                check_variadic(args[self.count :], self.count)
            args = args[: self.count]
        return args


# -- GL's conversions of the values a command receives ------------------------------------

# Integer components as normalized colors and normals (GL 2.1 table 2.9), computed as
# Mesa's macros compute them (so they round as Mesa's do): BYTE_TO_FLOAT and SHORT_TO_FLOAT
# (2c + 1) * (1 / (2^b - 1)) in float32, INT_TO_FLOAT and UINT_TO_FLOAT in double then
# float32, UBYTE_TO_FLOAT c / 255 and USHORT_TO_FLOAT c * (1 / 65535) in float32.
_f32 = np.float32
_NORMALIZE = {
    "b": lambda c: float((_f32(2.0) * _f32(c) + _f32(1.0)) * _f32(1.0 / 255.0)),
    "s": lambda c: float((_f32(2.0) * _f32(c) + _f32(1.0)) * _f32(1.0 / 65535.0)),
    "i": lambda c: float(_f32((2.0 * c + 1.0) * (1.0 / 4294967295.0))),
    "ub": lambda c: float(_f32(c) / _f32(255.0)),
    "us": lambda c: float(_f32(c) * _f32(1.0 / 65535.0)),
    "ui": lambda c: float(_f32(c * (1.0 / 4294967295.0))),
}

TYPE_SUFFIXES = ("b", "s", "i", "f", "d", "ub", "us", "ui")


def to_float(suffix: str, value: Any, normalized: bool) -> float:
    """One component given with a type suffix, as a float (normalized for colors/normals)."""
    if suffix in ("f", "d"):
        return float(value)
    wrapped = c_integer(value, _C_TYPES[SUFFIX_C_TYPES[suffix]])  # as ctypes wraps it
    return _NORMALIZE[suffix](wrapped) if normalized else float(wrapped)


def floats(suffix: str, values: tuple, normalized: bool = False) -> tuple:
    return tuple(to_float(suffix, v, normalized) for v in values)

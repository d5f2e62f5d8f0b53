"""Pixel transfer state: glPixelTransfer{f,i}, glPixelZoom, glPixelMap{fv,uiv,usv} and
glGetPixelMap{fv,uiv,usv} (GL 2.1 sections 3.6.3-3.6.5), as Mesa 22.3's ``pixel.c`` takes
them; and the color-index state an RGBA context keeps without using it: glIndexMask and
glClearIndex (glIndex is a vertex attribute, ``api/vertex.py``).

Mesa keeps the values as GLfloat and checks none: glPixelTransfer stores any float (the
index shift and offset truncated to GLint, the flags as "not zero"), glPixelZoom any two.
glPixelMap checks the size (1 to 256) before the map, and the power of two only for the
maps whose enums lie from GL_PIXEL_MAP_S_TO_S to GL_PIXEL_MAP_I_TO_A, so not for I_TO_I.
The transfer operations themselves are ``pixels/transfer.py``.
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from .command import gl_command
from .convert import read_values, to_float

F32 = np.float32
_SCALES = {E.GL_RED_SCALE: 0, E.GL_GREEN_SCALE: 1, E.GL_BLUE_SCALE: 2, E.GL_ALPHA_SCALE: 3}
_BIASES = {E.GL_RED_BIAS: 0, E.GL_GREEN_BIAS: 1, E.GL_BLUE_BIAS: 2, E.GL_ALPHA_BIAS: 3}
# The maps whose size must be a power of two in Mesa: those with enums in this range.
_POWER_OF_TWO_MAPS = range(E.GL_PIXEL_MAP_S_TO_S, E.GL_PIXEL_MAP_I_TO_A + 1)
_INTEGER_MAPS = (E.GL_PIXEL_MAP_I_TO_I, E.GL_PIXEL_MAP_S_TO_S)  # not in [0, 1]


def float32(value: float) -> float:
    """A GLfloat argument as Mesa keeps it."""
    return float(F32(value))


def c_int_of_float(value: float) -> int:
    """C's (GLint) of a float on x86-64 (cvttss2si): truncated; out of range, or NaN,
    INT_MIN."""
    if not -2147483649.0 < value < 2147483648.0:
        return -2147483648
    return int(value)


def c_uint_of_float(value: float) -> int:
    """C's (GLuint) of a float or double on x86-64: truncated to int64 (cvttsd2si; out of
    range or NaN, INT64_MIN), its low 32 bits."""
    if not -(2.0**63) < value < 2.0**63:
        return 0
    return int(value) & 0xFFFFFFFF


# -- glPixelTransfer, glPixelZoom ---------------------------------------------------------


def _pixel_transfer(ctx: Context, pname: int, param: float) -> None:
    mode = ctx.pixel_mode
    if pname == E.GL_MAP_COLOR:
        mode.map_color = param != 0  # (NaN is true, as in C)
    elif pname == E.GL_MAP_STENCIL:
        mode.map_stencil = param != 0
    elif pname == E.GL_INDEX_SHIFT:
        mode.index_shift = c_int_of_float(param)
    elif pname == E.GL_INDEX_OFFSET:
        mode.index_offset = c_int_of_float(param)
    elif pname in _SCALES:
        scale = list(mode.scale)
        scale[_SCALES[pname]] = param
        mode.scale = tuple(scale)
    elif pname in _BIASES:
        bias = list(mode.bias)
        bias[_BIASES[pname]] = param
        mode.bias = tuple(bias)
    elif pname == E.GL_DEPTH_SCALE:
        mode.depth_scale = param
    elif pname == E.GL_DEPTH_BIAS:
        mode.depth_bias = param
    else:
        ctx.set_error(E.GL_INVALID_ENUM)


# glPixelTransferi passes (GLfloat) param on, in a display list too.
glPixelTransferf = gl_command(
    "glPixelTransferf", "enum float", convert=lambda p, v: (p, float32(v)), dirties=Dirty.NONE
)(_pixel_transfer)
glPixelTransferi = gl_command(
    "glPixelTransferi", "enum int", convert=lambda p, v: (p, float32(v)), dirties=Dirty.NONE
)(_pixel_transfer)


@gl_command(
    "glPixelZoom",
    "float float",
    convert=lambda x, y: (float32(x), float32(y)),
    dirties=Dirty.NONE,
)
def pixel_zoom(ctx: Context, x: float, y: float) -> None:
    """Any factors, zero and negative ones too (Mesa checks none)."""
    ctx.pixel_mode.zoom = (x, y)


# -- glPixelMap ---------------------------------------------------------------------------


def _map_values(kind: str):
    """The convert of glPixelMap{fv,uiv,usv}: the ``mapsize`` values read (at most 256; a
    shorter array reads as zeros past it, convert.read_values), as the floats Mesa converts
    them to before storing (in a display list too, ``save_PixelMapuiv``): the integer forms
    give I_TO_I and S_TO_S (GLfloat) v, the color maps UINT_TO_FLOAT and USHORT_TO_FLOAT."""

    def convert(pixel_map: int, size: int, values: np.ndarray) -> tuple:
        read = read_values(values, min(max(size, 0), S.MAX_PIXEL_MAP_TABLE))
        if kind == "f":
            floats = np.array(read, F32)
        elif pixel_map in _INTEGER_MAPS:
            floats = np.array([float(v) for v in read], F32)
        else:
            floats = np.array([to_float(kind, v, True) for v in read], F32)
        return pixel_map, size, floats

    return convert


def _round_half_away(values: np.ndarray) -> np.ndarray:
    """C's roundf: to the nearest integer, halves away from zero (float32)."""
    whole = np.trunc(values)
    with np.errstate(invalid="ignore"):
        away = np.abs(values - whole) >= F32(0.5)
    return np.where(away, whole + np.sign(values), whole).astype(F32)


def _pixel_map(ctx: Context, pixel_map: int, size: int, values: np.ndarray) -> None:
    if not 1 <= size <= S.MAX_PIXEL_MAP_TABLE:
        ctx.set_error(E.GL_INVALID_VALUE)  # before the map is looked at
        return
    if pixel_map in _POWER_OF_TWO_MAPS and size & (size - 1):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if pixel_map not in ctx.pixel_maps.maps:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if pixel_map == E.GL_PIXEL_MAP_S_TO_S:
        stored = _round_half_away(values)
    elif pixel_map == E.GL_PIXEL_MAP_I_TO_I:
        stored = values.copy()
    else:  # Mesa's CLAMP: NaN stays
        stored = np.where(values < 0, F32(0), np.where(values > 1, F32(1), values)).astype(F32)
    ctx.pixel_maps.maps[pixel_map] = stored


glPixelMapfv = gl_command(
    "glPixelMapfv", "enum int float[]", convert=_map_values("f"), dirties=Dirty.NONE
)(_pixel_map)
glPixelMapuiv = gl_command(
    "glPixelMapuiv", "enum int uint[]", convert=_map_values("ui"), dirties=Dirty.NONE
)(_pixel_map)
glPixelMapusv = gl_command(
    "glPixelMapusv", "enum int ushort[]", convert=_map_values("us"), dirties=Dirty.NONE
)(_pixel_map)


# -- glGetPixelMap ------------------------------------------------------------------------


def _as_uints(pixel_map: int, values: np.ndarray) -> np.ndarray:
    """glGetPixelMapuiv's values: S_TO_S the bits of its floats (Mesa's memcpy), the others
    FLOAT_TO_UINT, (GLuint)(v * 4294967295.0) in double (I_TO_I's integers too)."""
    if pixel_map == E.GL_PIXEL_MAP_S_TO_S:
        return values.view(np.uint32).copy()
    return np.array([c_uint_of_float(float(v) * 4294967295.0) for v in values], np.uint32)


def _as_ushorts(pixel_map: int, values: np.ndarray) -> np.ndarray:
    """glGetPixelMapusv's values: I_TO_I and S_TO_S (GLushort) clamp(v, 0, 65535), the
    color maps lroundeven(v * 65535) (NaN: 0, lrintf's LONG_MIN)."""
    if pixel_map in _INTEGER_MAPS:
        clamped = np.where(values < 0, F32(0), np.where(values > 65535, F32(65535), values))
        return np.array([c_int_of_float(float(v)) & 0xFFFF for v in clamped], np.uint16)
    with np.errstate(invalid="ignore"):
        scaled = np.nan_to_num(np.rint(values * F32(65535)), nan=0.0)
    return (scaled.astype(np.int64) & 0xFFFF).astype(np.uint16)


def _get_pixel_map(as_type: str):
    def get(ctx: Context, pixel_map: int) -> np.ndarray | None:
        values = ctx.pixel_maps.maps.get(pixel_map)
        if values is None:
            ctx.set_error(E.GL_INVALID_ENUM)
            return None
        if as_type == "uint":
            return _as_uints(pixel_map, values)
        if as_type == "ushort":
            return _as_ushorts(pixel_map, values)
        return values.copy()

    return get


def _query(name: str, as_type: str):
    return gl_command(
        name,
        "enum out",
        convert=lambda pixel_map, _output=None: (pixel_map,),
        compiled=False,
        dirties=Dirty.NONE,
    )(_get_pixel_map(as_type))


get_pixel_mapfv = _query("glGetPixelMapfv", "float")
get_pixel_mapuiv = _query("glGetPixelMapuiv", "uint")
get_pixel_mapusv = _query("glGetPixelMapusv", "ushort")


# -- color index state --------------------------------------------------------------------


@gl_command("glIndexMask", "uint", dirties=Dirty.NONE)
def index_mask(ctx: Context, mask: int) -> None:
    ctx.color_buffer.index_mask = mask


@gl_command("glClearIndex", "float", convert=lambda c: (float32(c),), dirties=Dirty.NONE)
def clear_index(ctx: Context, c: float) -> None:
    """(GLuint) c. Run from a display list, Mesa passes on the bits of the float it stored
    read as a GLuint, converted to a float (``OPCODE_CLEAR_INDEX``: 2.0 runs as 1073741824.0)."""
    if ctx.list_depth:
        c = float32(float(np.array(c, F32).view(np.uint32)))
    ctx.color_buffer.clear_index = c_uint_of_float(c)

"""Rasterization state: glLineWidth, glPointSize, glLineStipple, glPolygonMode,
glPolygonOffset, glPolygonStipple and glScissor (GL 2.1 sections 3.3 to 3.6 and 4.1.2).

Mesa 22.3 rejects a width or size that is <= 0 with GL_INVALID_VALUE and keeps any other
float, NaN and infinity included: glGet reads back what was set, and the rasterizer clamps
it to the supported range when it draws (see ``glemu.raster_lines``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..pixels.unpack import bitmap_layout
from .command import gl_command
from .convert import c_array, read_values


def _glfloat(*values: float) -> tuple:
    # The GLfloats the C call receives: too large a double becomes infinity.
    with np.errstate(over="ignore"):
        return tuple(float(np.float32(value)) for value in values)


@gl_command("glLineWidth", "float", convert=_glfloat, dirties=Dirty.LINE)
def line_width(ctx: Context, width: float) -> None:
    if width <= 0.0:  # false for NaN, which Mesa keeps
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.line.width = width


@gl_command("glPointSize", "float", convert=_glfloat, dirties=Dirty.POINT)
def point_size(ctx: Context, size: float) -> None:
    if size <= 0.0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.point.size = size


# glPointParameter (GL 1.4 section 3.3), as Mesa's point.c: the scalar forms pass
# (param, 0, 0) on to the vector one; the sizes and the threshold refuse a negative value.
_POINT_PARAMETERS = {
    E.GL_POINT_SIZE_MIN: "size_min",
    E.GL_POINT_SIZE_MAX: "size_max",
    E.GL_POINT_FADE_THRESHOLD_SIZE: "fade_threshold",
}


def _point_parameter_convert(vector: bool, integer: bool):
    def convert(pname: int, params: Any) -> tuple:
        count = 3 if pname == E.GL_POINT_DISTANCE_ATTENUATION else 1
        if vector and integer and current_context().compiling is not None:
            count = 1  # Mesa's save_PointParameterivNV (MESA_DEVIATIONS.md)
        values = read_values(params, count) if vector else (params,)
        values = tuple(float(np.float32(int(v) if integer else v)) for v in values)
        return pname, values + (0.0,) * (3 - len(values))

    return convert


def _point_parameter(ctx: Context, pname: int, values: tuple) -> None:
    point = ctx.point
    if pname == E.GL_POINT_DISTANCE_ATTENUATION:
        point.distance_attenuation = values
    elif pname in _POINT_PARAMETERS:
        if values[0] < 0.0:
            ctx.set_error(E.GL_INVALID_VALUE)
            return
        setattr(point, _POINT_PARAMETERS[pname], values[0])
    else:
        ctx.set_error(E.GL_INVALID_ENUM)


def _point_parameter_command(name: str, params: str, vector: bool, integer: bool):
    convert = _point_parameter_convert(vector, integer)
    return gl_command(name, params, convert=convert, dirties=Dirty.POINT)(_point_parameter)


glPointParameterf = _point_parameter_command("glPointParameterf", "enum float", False, False)
glPointParameteri = _point_parameter_command("glPointParameteri", "enum int", False, True)
glPointParameterfv = _point_parameter_command("glPointParameterfv", "enum float[]", True, False)
glPointParameteriv = _point_parameter_command("glPointParameteriv", "enum int[]", True, True)


@gl_command("glLineStipple", "int ushort", dirties=Dirty.LINE)
def line_stipple(ctx: Context, factor: int, pattern: int) -> None:
    ctx.line.stipple_factor = min(max(factor, 1), 256)  # GL 2.1 section 3.4.2: clamped
    ctx.line.stipple_pattern = pattern


_FACES = (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)


@gl_command("glPolygonMode", "enum enum", dirties=Dirty.POLYGON)
def polygon_mode(ctx: Context, face: int, mode: int) -> None:
    if face not in _FACES or mode not in (E.GL_POINT, E.GL_LINE, E.GL_FILL):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if face != E.GL_BACK:
        ctx.polygon.front_mode = mode
    if face != E.GL_FRONT:
        ctx.polygon.back_mode = mode


@gl_command("glPolygonOffset", "float float", convert=_glfloat, dirties=Dirty.POLYGON)
def polygon_offset(ctx: Context, factor: float, units: float) -> None:
    ctx.polygon.offset_factor = factor
    ctx.polygon.offset_units = units


@gl_command("glScissor", "int int sizei sizei", dirties=Dirty.SCISSOR)
def scissor(ctx: Context, x: int, y: int, width: int, height: int) -> None:
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.scissor.box = (x, y, width, height)


# -- the polygon stipple: a 32 x 32 bitmap in client memory (GL 2.1 sections 3.6.4, 3.5) --


def _bitmap_layout(values: dict, prefix: str) -> tuple[int, int, int, bool]:
    """(bytes per row, first byte, first bit, lsb first) of a 32 x 32 bitmap under the
    GL_PACK_* or GL_UNPACK_* pixel store values."""
    get = lambda name: values[getattr(E, f"GL_{prefix}_{name}")]  # noqa: E731
    first, row_bytes = bitmap_layout(values, prefix, 32)
    return row_bytes, first, get("SKIP_PIXELS") % 8, bool(get("LSB_FIRST"))


def _bit_positions(layout: tuple[int, int, int, bool]) -> tuple[np.ndarray, np.ndarray]:
    """Byte index and bit mask of each of the 32 x 32 pattern's pixels."""
    row_bytes, first, first_bit, lsb_first = layout
    bit = first_bit + np.arange(32)
    offsets = first + np.arange(32)[:, None] * row_bytes + bit[None, :] // 8
    shifts = bit % 8 if lsb_first else 7 - bit % 8
    return offsets, np.broadcast_to(1 << shifts, (32, 32)).astype(np.uint8)


def _unpacked_stipple(mask: np.ndarray) -> tuple:
    """The pattern as (32, 32) bools, unpacked under the current GL_UNPACK_* state when the
    command is called (as GL unpacks client data even into a display list)."""
    data = mask.reshape(-1)
    ctx = current_context()
    offsets, bits = _bit_positions(_bitmap_layout(ctx.pixel_store.values, "UNPACK"))
    if offsets.max() >= len(data):
        raise ValueError(f"glPolygonStipple needs {offsets.max() + 1} bytes, got {len(data)}")
    return ((data[offsets] & bits) != 0,)


@gl_command("glPolygonStipple", "ubyte[]", convert=_unpacked_stipple, dirties=Dirty.POLYGON)
def polygon_stipple(ctx: Context, pattern: np.ndarray) -> None:
    ctx.polygon_stipple.pattern = pattern


@gl_command(
    "glGetPolygonStipple",
    "out",
    convert=lambda target=None: (target,),
    compiled=False,
    dirties=Dirty.NONE,
)
def _get_polygon_stipple(ctx: Context, target: np.ndarray | None) -> np.ndarray:
    """Pack the pattern under GL_PACK_* into ``target`` (a new zeroed array if None) as
    Mesa's _mesa_pack_bitmap does: row by row, each row's bytes cleared and then written, so
    a row spilling into the next row's first byte is overwritten by it and the skipped rows
    and bytes are left as they were."""
    offsets, bits = _bit_positions(_bitmap_layout(ctx.pixel_store.values, "PACK"))
    if target is None:
        target = np.zeros(offsets.max() + 1, np.uint8)
    if offsets.max() >= target.size:
        raise ValueError(f"glGetPolygonStipple needs {offsets.max() + 1} bytes")
    pattern = ctx.polygon_stipple.pattern
    for row in range(32):
        target[offsets[row, 0] : offsets[row, -1] + 1] = 0
        np.bitwise_or.at(target, offsets[row][pattern[row]], bits[row][pattern[row]])
    return target


def glGetPolygonStipple(*args: Any) -> np.ndarray:  # noqa: N802 - GL's name
    """glGetPolygonStipple([mask]): the pattern as GLubytes packed under GL_PACK_*; into
    ``mask`` when given. (PyOpenGL 3.1's own wrapper of this command fails without an array
    passed in.)"""
    (mask,) = _get_polygon_stipple.signature(args) or (None,)
    if mask is None:
        return _get_polygon_stipple(None)
    # A numpy array is written as the memory it is; anything else becomes PyOpenGL's array.
    target = mask if isinstance(mask, np.ndarray) else c_array(mask, np.dtype(np.uint8))
    _get_polygon_stipple(target.reshape(-1).view(np.uint8))
    return target


glGetPolygonStipple.command = _get_polygon_stipple.command  # type: ignore[attr-defined]

"""Whole-framebuffer commands: clears, glFlush/glFinish, pixel store and glReadPixels."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..framebuffer.accum import clear_value as accum_clear_value
from ..framebuffer.buffers import depth_to_unorm24, float_to_unorm8
from ..pixels import convert, depth, teximage, transfer
from ..pixels.formats import ARRAY_TYPES, PACKED_TYPES, STORAGE
from .command import gl_command
from .convert import GL_DTYPES, clamped01_each
from .occlusion import flush_queries
from .ops import validate_state

_CLEAR_BITS = (
    E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT | E.GL_ACCUM_BUFFER_BIT
)


@gl_command(
    "glClearColor",
    "clampf clampf clampf clampf",
    convert=clamped01_each,
    dirties=Dirty.COLOR,
)
def clear_color(ctx: Context, r: float, g: float, b: float, a: float) -> None:
    ctx.color_buffer.clear_color = (r, g, b, a)


@gl_command("glClearDepth", "clampd", convert=clamped01_each, dirties=Dirty.DEPTH)
def clear_depth(ctx: Context, depth: float) -> None:
    ctx.depth.clear_value = depth


@gl_command("glClearStencil", "int", dirties=Dirty.STENCIL)
def clear_stencil(ctx: Context, s: int) -> None:
    ctx.stencil.clear_value = s


@gl_command("glClear", "bitfield", dirties=Dirty.FRAMEBUFFER)
def clear(ctx: Context, mask: int) -> None:
    if mask & ~_CLEAR_BITS:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if ctx.render_mode != E.GL_RENDER:  # Mesa clears in GL_RENDER only
        return
    # No state validation: Mesa's glClear does not analyse the matrices (measured: a matrix
    # made singular before it still multiplies 3 x 4 after it, unlike after a glBegin).
    fb = ctx.framebuffer
    box = ctx.scissor.box if ctx.enabled[E.GL_SCISSOR_TEST] else None  # GL 2.1 section 4.2.3
    if mask & E.GL_COLOR_BUFFER_BIT:
        rgba = float_to_unorm8(ctx.color_buffer.clear_color)
        for color in ctx.draw_colors():
            fb.clear_color(color, rgba, ctx.color_buffer.color_mask, box)
    if mask & E.GL_DEPTH_BUFFER_BIT and ctx.depth.mask and ctx.has_depth_buffer:
        fb.clear_depth(depth_to_unorm24(ctx.depth.clear_value), box)
    if mask & E.GL_STENCIL_BUFFER_BIT and ctx.stencil_bits:
        fb.clear_stencil(ctx.stencil.clear_value, ctx.stencil.write_mask, box)
    if mask & E.GL_ACCUM_BUFFER_BIT and fb.accum is not None:  # no mask applies
        fb.accum[fb.region(box)] = [accum_clear_value(c) for c in ctx.accum.clear_value]


# glDrawBuffer and glReadBuffer's names: those a window without stereo or aux buffers has,
# and those it has not (GL_INVALID_OPERATION; Mesa 22.3, measured).
_BUFFER_NAMES = frozenset(
    (E.GL_NONE, E.GL_FRONT_LEFT, E.GL_BACK_LEFT, E.GL_FRONT, E.GL_BACK, E.GL_LEFT)
) | {E.GL_FRONT_AND_BACK}
_COLOR_ATTACHMENT0 = 0x8CE0  # GL 3.0's, which Mesa knows here
_MISSING_BUFFERS = frozenset(
    (E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT, E.GL_RIGHT, *(E.GL_AUX0 + i for i in range(4)))
) | {_COLOR_ATTACHMENT0 + i for i in range(16)}


def _buffer_error(buffer: int) -> int:
    if buffer in _BUFFER_NAMES:
        return E.GL_NO_ERROR
    return E.GL_INVALID_OPERATION if buffer in _MISSING_BUFFERS else E.GL_INVALID_ENUM


@gl_command("glDrawBuffer", "enum", dirties=Dirty.COLOR)
def draw_buffer(ctx: Context, buffer: int) -> None:
    """The color buffers drawn into (``Context.color_buffers``)."""
    error = _buffer_error(buffer)
    if error:
        ctx.set_error(error)
        return
    ctx.color_buffer.draw_buffer = buffer


@gl_command("glReadBuffer", "enum", dirties=Dirty.NONE)
def read_buffer(ctx: Context, buffer: int) -> None:
    """The color buffer glReadPixels and glAccum read."""
    error = _buffer_error(buffer)
    if error:
        ctx.set_error(error)
        return
    ctx.pixel_mode.read_buffer = buffer


@gl_command("glFlush", compiled=False, dirties=Dirty.FRAMEBUFFER)
def flush(ctx: Context) -> None:
    """Rendering is synchronous: nothing waits. A window system listening for the end of
    a frame (GLUT's single-buffered windows) hears of it."""
    flush_queries(ctx)
    if ctx.on_flush is not None:
        ctx.on_flush()


@gl_command("glFinish", compiled=False, dirties=Dirty.FRAMEBUFFER)
def finish(ctx: Context) -> None:
    """As glFlush: rendering is finished already."""
    flush_queries(ctx)
    if ctx.on_flush is not None:
        ctx.on_flush()


_BOOLEAN_PIXEL_STORE = frozenset(
    {E.GL_PACK_SWAP_BYTES, E.GL_UNPACK_SWAP_BYTES, E.GL_PACK_LSB_FIRST, E.GL_UNPACK_LSB_FIRST}
)


def _pixel_store(ctx: Context, pname: int, value: Any) -> None:
    values = ctx.pixel_store.values
    if pname not in values:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if pname in _BOOLEAN_PIXEL_STORE:
        values[pname] = int(value != 0)  # Mesa: any value, stored as GL_TRUE or GL_FALSE
        return
    value = int(value)
    if pname in (E.GL_PACK_ALIGNMENT, E.GL_UNPACK_ALIGNMENT) and value not in (1, 2, 4, 8):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if value < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    values[pname] = value


glPixelStorei = gl_command("glPixelStorei", "enum int", compiled=False, dirties=Dirty.NONE)(
    _pixel_store
)
glPixelStoref = gl_command(
    "glPixelStoref",
    "enum float",
    convert=lambda p, v: (p, round(v)),
    compiled=False,
    dirties=Dirty.NONE,
)(_pixel_store)


# glReadPixels: the color formats as channels of the RGBA buffer.
_COLOR_FORMATS: dict[int, tuple[int, ...]] = {
    E.GL_RED: (0,),
    E.GL_GREEN: (1,),
    E.GL_BLUE: (2,),
    E.GL_ALPHA: (3,),
    E.GL_RGB: (0, 1, 2),
    E.GL_RGBA: (0, 1, 2, 3),
    E.GL_BGR: (2, 1, 0),
    E.GL_BGRA: (2, 1, 0, 3),
}
_PIXEL_FORMATS = frozenset(
    [
        *_COLOR_FORMATS,
        E.GL_DEPTH_COMPONENT,
        E.GL_STENCIL_INDEX,
        E.GL_LUMINANCE,
        E.GL_LUMINANCE_ALPHA,
        E.GL_COLOR_INDEX,
    ]
)
_PACKED_TYPES = frozenset(
    {
        E.GL_UNSIGNED_BYTE_3_3_2,
        E.GL_UNSIGNED_BYTE_2_3_3_REV,
        E.GL_UNSIGNED_SHORT_5_6_5,
        E.GL_UNSIGNED_SHORT_5_6_5_REV,
        E.GL_UNSIGNED_SHORT_4_4_4_4,
        E.GL_UNSIGNED_SHORT_4_4_4_4_REV,
        E.GL_UNSIGNED_SHORT_5_5_5_1,
        E.GL_UNSIGNED_SHORT_1_5_5_5_REV,
        E.GL_UNSIGNED_INT_8_8_8_8,
        E.GL_UNSIGNED_INT_8_8_8_8_REV,
        E.GL_UNSIGNED_INT_10_10_10_2,
        E.GL_UNSIGNED_INT_2_10_10_10_REV,
        E.GL_BITMAP,
    }
)
_COMPONENT_TYPES = (
    E.GL_UNSIGNED_BYTE,
    E.GL_BYTE,
    E.GL_UNSIGNED_SHORT,
    E.GL_SHORT,
    E.GL_UNSIGNED_INT,
    E.GL_INT,
    E.GL_FLOAT,
)


def _color_to_type(u8: np.ndarray, kind: int) -> np.ndarray:
    """8-bit color channels as Mesa's packing converts them: wider unsigned types repeat
    the byte, signed types are the unsigned value halved, floats u * (1/255) in float32."""
    u = u8.astype(np.uint64)
    if kind == E.GL_FLOAT:
        return u8.astype(np.float32) * np.float32(1.0 / 255.0)
    wide = {
        E.GL_UNSIGNED_BYTE: u,
        E.GL_BYTE: u,
        E.GL_UNSIGNED_SHORT: u * 0x0101,
        E.GL_SHORT: u * 0x0101,
        E.GL_UNSIGNED_INT: u * 0x01010101,
        E.GL_INT: u * 0x01010101,
    }[kind]
    if GL_DTYPES[kind].kind == "i":
        wide = wide >> 1
    return wide.astype(GL_DTYPES[kind])


def _depth_to_type(ctx: Context, z24: np.ndarray, kind: int) -> np.ndarray:
    """24-bit depth as Mesa's glReadPixels converts it (measured against Mesa 22.3): the
    32-bit form repeats the high bits (its fast path: no depth scale or bias, no byte swap);
    the others go through the float depth, scaled, biased and clamped, as
    ``_mesa_pack_depth_span`` (``depth.client_values``)."""
    mode = ctx.pixel_mode
    scaled = mode.depth_scale != 1.0 or mode.depth_bias != 0.0
    if (
        kind == E.GL_UNSIGNED_INT
        and not scaled
        and not ctx.pixel_store.values[E.GL_PACK_SWAP_BYTES]
    ):
        z = z24.astype(np.uint64)
        return ((z << 8) | (z >> 16)).astype(np.uint32)
    zf = transfer.depth_scale_bias(mode, depth.texel_floats(z24, 24))
    return depth.client_values(zf, kind)


def _color_values(ctx: Context, u8: np.ndarray, fmt: int, kind: int) -> np.ndarray:
    """RGBA8 pixels in a color or luminance format and a component type, as Mesa's
    ``read_rgba_pixels`` converts them. Straight from the 8-bit channels when no transfer
    operation is on (``PixelModeState.transfer_ops``) and the format has no luminance;
    else through RGBA float: the transfer operations (clamping only for luminance: Mesa
    drops IMAGE_CLAMP_BIT for an unsigned normalized buffer, so GL_FLOAT reads give scaled
    values beyond [0, 1]), then L = R + G + B clamped, then each component to the type
    (clamped to its range)."""
    mode = ctx.pixel_mode
    luminance = fmt in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA)
    if not luminance and not mode.transfer_ops:
        return _color_to_type(u8[..., list(_COLOR_FORMATS[fmt])], kind)
    rgba = transfer.rgba_transfer_cpu(
        mode, ctx.pixel_maps, convert.to_float(u8.astype(np.int64), "u8"), clamp=luminance
    )
    if luminance:
        total = np.clip(rgba[..., 0] + rgba[..., 1] + rgba[..., 2], 0, 1).astype(np.float32)
        rgba = np.stack([total, rgba[..., 3]] if fmt == E.GL_LUMINANCE_ALPHA else [total], -1)
    else:
        rgba = rgba[..., list(_COLOR_FORMATS[fmt])]
    dst = ARRAY_TYPES[kind]
    return convert.direct(rgba, "f32", dst).astype(convert.numpy_type(dst))


def _packed_values(ctx: Context, u8: np.ndarray, fmt: int, kind: int) -> np.ndarray:
    """RGBA8 pixels as words of a packed type, the format's components in its order, as
    Mesa's ``_mesa_format_convert`` packs them: from the 8-bit channels by its RGBA8
    shortcut (as glGetTexImage packs an RGBA8 level: ``teximage.get_values``), or, with a
    transfer operation on, from RGBA float after it (``transfer.rgba_transfer_cpu``)."""
    mode = ctx.pixel_mode
    if not mode.transfer_ops:
        level = teximage.StoredLevel(
            E.GL_RGBA8, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"], u8.astype(np.int64)
        )
        return teximage.get_values(level, fmt, kind)
    packed = PACKED_TYPES[kind]
    rgba = transfer.rgba_transfer_cpu(
        mode, ctx.pixel_maps, convert.to_float(u8.astype(np.int64), "u8")
    )
    word = np.zeros(u8.shape[:2], np.int64)
    components = [rgba[..., c] for c in _COLOR_FORMATS[fmt]]
    for value, bits, shift in zip(components, packed.widths, packed.shifts(), strict=True):
        word |= convert.direct(value, "f32", ("unorm", bits)).astype(np.int64) << shift
    return word.astype(f"u{packed.word_bits // 8}")


def read_pixel_values(
    ctx: Context, x: int, y: int, width: int, height: int, fmt: int, kind: int
) -> np.ndarray | None:
    """Pixels of the window rectangle, bottom row first, (height, width, components) of the
    numpy type of ``kind``, or None with the error flag set. Pixels outside the window read
    as zero."""
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return None
    validate_state(ctx)  # after the size is checked, as Mesa's glReadPixels
    if fmt not in _PIXEL_FORMATS or kind not in _COMPONENT_TYPES + tuple(_PACKED_TYPES):
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    color = fmt in _COLOR_FORMATS or fmt in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA)
    if (
        (fmt == E.GL_DEPTH_COMPONENT and not ctx.has_depth_buffer)
        or (fmt == E.GL_STENCIL_INDEX and not ctx.stencil_bits)
        or (color and ctx.pixel_mode.read_buffer == E.GL_NONE)
        or fmt == E.GL_COLOR_INDEX  # (no index buffer in an RGBA context)
    ):
        ctx.set_error(E.GL_INVALID_OPERATION)  # GL 2.1 section 4.3.2: no such buffer
        return None
    packed = PACKED_TYPES.get(kind)
    if packed is not None and fmt not in packed.formats:
        ctx.set_error(E.GL_INVALID_OPERATION)  # (Mesa: a packed type of another format)
        return None
    flush_queries(ctx)  # (llvmpipe flushes its scene to read it)
    fb = ctx.framebuffer
    channels = (
        len(_COLOR_FORMATS[fmt]) if fmt in _COLOR_FORMATS else 1 + (fmt == E.GL_LUMINANCE_ALPHA)
    )
    dtype = np.dtype(f"u{packed.word_bits // 8}") if packed else GL_DTYPES[kind]
    out = np.zeros((height, width, 1 if packed else channels), dtype)
    # The part of the rectangle inside the window, in GL's bottom-up rows.
    x0, x1 = max(x, 0), min(x + width, fb.width)
    y0, y1 = max(y, 0), min(y + height, fb.height)
    if x0 >= x1 or y0 >= y1:
        return out
    rows = slice(fb.height - y1, fb.height - y0)  # the same rows, top-down in storage
    if fmt == E.GL_STENCIL_INDEX:
        # Stencil indices as Mesa packs them (measured): through the index shift, offset
        # and S_TO_S map, then cast to the type, for GL_BYTE the low 7 bits.
        stencil = fb.stencil[rows, x0:x1][::-1, :, None]
        stencil = transfer.stencil_transfer(ctx.pixel_mode, ctx.pixel_maps, stencil)
        values = (stencil & 0x7F if kind == E.GL_BYTE else stencil).astype(GL_DTYPES[kind])
    elif fmt == E.GL_DEPTH_COMPONENT:
        values = _depth_to_type(ctx, fb.depth[rows, x0:x1][::-1, :, None], kind)
    else:
        source = ctx.read_color()[rows, x0:x1][::-1]  # type: ignore[index]
        if packed is not None:
            values = _packed_values(ctx, source, fmt, kind)[..., None]
        else:
            values = _color_values(ctx, source, fmt, kind)
    out[y0 - y : y1 - y, x0 - x : x1 - x] = values
    return out


def pack_layout(ctx: Context, width: int, pixel_bytes: int) -> tuple[int, int]:
    """(byte offset of the first pixel, bytes from one row to the next) of an image ``width``
    pixels wide in client memory under the GL_PACK_* state (GL 2.1 section 4.3.2, with the
    rules of section 3.6.4): rows GL_PACK_ROW_LENGTH pixels long (the width if 0), padded to
    GL_PACK_ALIGNMENT, after GL_PACK_SKIP_ROWS rows and GL_PACK_SKIP_PIXELS pixels. (The
    spec pads only when a component is smaller than the alignment; as both are powers of
    two, a row of larger components is a multiple of the alignment already.)"""
    values = ctx.pixel_store.values
    row_bytes = (values[E.GL_PACK_ROW_LENGTH] or width) * pixel_bytes
    row_bytes += -row_bytes % values[E.GL_PACK_ALIGNMENT]
    first = values[E.GL_PACK_SKIP_ROWS] * row_bytes + values[E.GL_PACK_SKIP_PIXELS] * pixel_bytes
    return first, row_bytes


def pack_into(ctx: Context, x: int, y: int, pixels: np.ndarray, target: np.ndarray) -> None:
    """Write the pixels read at (x, y) (``read_pixel_values``) into the client memory
    ``target`` (a flat uint8 array) as Mesa does (measured): only the bytes of the pixels
    inside the window, neither those outside it nor the rows' padding; row after row from
    the bottom, so where a short GL_PACK_ROW_LENGTH makes rows overlap the upper row wins;
    under GL_PACK_SWAP_BYTES (section 4.3.2) each row's components are then byte-swapped in
    place, row after row, so a component where rows overlap is swapped twice. Nothing is
    written beyond the end of ``target``."""
    height, width, channels = pixels.shape
    item = pixels.dtype.itemsize
    first, row_bytes = pack_layout(ctx, width, channels * item)
    fb = ctx.framebuffer
    columns = range(max(-x, 0), min(fb.width - x, width))
    rows = range(max(-y, 0), min(fb.height - y, height))
    if not columns or not rows:
        return
    starts = [first + r * row_bytes + columns.start * channels * item for r in rows]
    length = len(columns) * channels * item
    low, high = starts[0], min(starts[-1] + length, target.size)  # row_bytes is never < 0
    if low >= high:
        return
    # The bytes from the first written to the last (one component more, so a component
    # across the end of ``target`` can be swapped whole), starting as they are.
    work = np.zeros(high - low + item, np.uint8)
    work[: high - low] = target[low:high]
    for row, start in zip(rows, starts, strict=True):
        data = pixels[row, columns.start : columns.stop].reshape(-1).view(np.uint8)
        part = data[: max(min(length, work.size - (start - low)), 0)]
        work[start - low : start - low + part.size] = part
    if item > 1 and ctx.pixel_store.values[E.GL_PACK_SWAP_BYTES]:
        for start in starts:
            count = max(min(length, work.size - (start - low)), 0) // item
            swapped = work[start - low : start - low + count * item].reshape(count, item)
            swapped[:] = swapped[:, ::-1]
    target[low:high] = work[: high - low]


def client_bytes(array: Any) -> np.ndarray:
    """The bytes of a client array, to be written in place."""
    return np.asarray(array).reshape(-1).view(np.uint8)


@gl_command(
    "glReadPixels",
    "int int sizei sizei enum enum pointer",
    convert=lambda x, y, w, h, fmt, kind, array: (x, y, w, h, fmt, kind, client_bytes(array)),
    compiled=False,
    dirties=Dirty.NONE,
)
def read_pixels(
    ctx: Context, x: int, y: int, width: int, height: int, fmt: int, kind: int, target: np.ndarray
) -> None:
    """The GL command: the pixels into the client memory ``target``."""
    pixels = read_pixel_values(ctx, x, y, width, height, fmt, kind)
    if pixels is not None:
        pack_into(ctx, x, y, pixels, target)

"""Pixel rectangles at the raster position: glBitmap, glDrawPixels and glCopyPixels (GL 2.1
sections 3.6.4, 3.7 and 4.3.3), as Mesa 22.3 runs them (``drawpix.c``, ``st_cb_bitmap.c``,
``st_cb_drawpixels.c``); the rectangles are drawn by ``primitive/rectangles.py``.

glBitmap refuses a negative size (GL_INVALID_VALUE), and does nothing at all, the raster
position's move included, while the raster position is invalid (Mesa returns before the
move: GL 2.1 says the same). Otherwise it draws the set bits in the raster color with
their lower left corner at floor(raster position + 1e-4 - origin), in float32, and then
moves the raster position, also for an empty bitmap. The bits are unpacked under the
GL_UNPACK_* state when the command is called or compiled (a list keeps its image); Mesa
compiles no glBitmap of a NULL image (GL_OUT_OF_MEMORY, even for the usual empty bitmap
that only moves), so a list drops such moves.

glDrawPixels checks the size, then the format and type (``formats.format_type_error``),
then that a depth or stencil image has its buffer, and draws nothing for an invalid raster
position. The image goes at lround(raster position) (halves away from zero), zoomed by
glPixelZoom (the quad from x to x + width * zoom x), and does not move the raster
position. A color image's texels are the client's components as floats (as Mesa's
texture of the image samples them: out of [0, 1] kept, 32-bit integers through 16 bits),
then the fragment shader's transfer operations (``transfer.rgba_transfer_shader``); a
color index image is its I_TO_* maps' colors (no index shift or offset: Mesa ignores
them), then the RGBA transfer on the CPU (``transfer.rgba_transfer_cpu``, measured); a
depth image's fragments take its depths (DEPTH_SCALE and DEPTH_BIAS applied,
clamped) and the raster color, untextured and unfogged; a stencil image is written
through the stencil write mask with the tests off (MAP_STENCIL applied except to
GL_UNSIGNED_BYTE data, which Mesa copies; shift and offset never).

glCopyPixels reads the rectangle first, then draws it as glDrawPixels would at
lround(raster position). A color copy at zoom 1 with no transfer operation and none of
blending, the alpha test, a logic op, a depth test that can fail or write, fog or a
stencil op is Mesa's blit: every channel written whatever glColorMask, texturing ignored,
source pixels outside the window skipped; where source and destination overlap Mesa draws
instead. Depth and stencil copies are drawn (llvmpipe cannot blit them), without the
depth and stencil transfer operations; a depth copy writes the current color.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..fragment.stages import IMAGE_DEPTH, IMAGE_DRAWN, IMAGE_WIDTH
from ..framebuffer.buffers import DEPTH_MAX, read_rectangle
from ..pixels import convert, transfer
from ..pixels.formats import FORMAT_SWIZZLES, ONE, ZERO, format_type_error
from ..pixels.unpack import read_components, unpack_bitmap
from ..primitive import feedback
from ..primitive.rectangles import draw_rectangle, write_stencil_rectangle
from .command import compile_error, gl_command
from .image_data import client_bytes
from .ops import validate_state

F32 = np.float32


_UNPACKING = (
    E.GL_UNPACK_ROW_LENGTH,
    E.GL_UNPACK_ALIGNMENT,
    E.GL_UNPACK_SKIP_PIXELS,
    E.GL_UNPACK_SKIP_ROWS,
    E.GL_UNPACK_LSB_FIRST,
)


@functools.lru_cache(maxsize=2048)
def _unpacked(data: bytes, width: int, height: int, unpacking: tuple) -> np.ndarray:
    """``unpack_bitmap`` of the bytes, kept: text draws the same glyphs over and over."""
    bits = unpack_bitmap(
        np.frombuffer(data, np.uint8), width, height, dict(zip(_UNPACKING, unpacking, strict=True))
    )
    bits.flags.writeable = False
    return bits


def _bitmap_convert(*args: Any) -> tuple:
    width, height, xorig, yorig, xmove, ymove, bitmap = args
    data = client_bytes(bitmap, E.GL_UNSIGNED_BYTE)
    bits = None
    if data is not None:
        store = current_context().pixel_store.values
        unpacking = tuple(store[name] for name in _UNPACKING)
        bits = _unpacked(data.tobytes(), width, height, unpacking)
    return width, height, xorig, yorig, xmove, ymove, bits


def _bitmap_compiled(values: tuple) -> bool:
    """Whether a glBitmap is compiled: not with a NULL image, which Mesa's save_Bitmap
    cannot make its texture of (``_bitmap`` sets the error)."""
    return values[-1] is not None


@gl_command(
    "glBitmap",
    "sizei sizei float float float float pointer",
    convert=_bitmap_convert,
    compiled=_bitmap_compiled,
    dirties=Dirty.FRAMEBUFFER,
)
def bitmap(
    ctx: Context,
    width: int,
    height: int,
    xorig: float,
    yorig: float,
    xmove: float,
    ymove: float,
    bits: np.ndarray | None,
) -> None:
    if ctx.compiling is not None and bits is None:
        if ctx.compiling.primitive_open:  # save_Bitmap's begin/end check comes first
            compile_error(ctx, E.GL_INVALID_OPERATION)
            return
        # Mesa records nothing for a NULL image, whatever the size, nor executes it under
        # GL_COMPILE_AND_EXECUTE (measured): the move is lost.
        ctx.set_error(E.GL_OUT_OF_MEMORY)
        return
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    raster = ctx.raster
    if not raster.valid:
        return
    validate_state(ctx)  # only now, as Mesa's _mesa_bitmap
    rx, ry, rz, _ = raster.position
    drawn = not _outside_render(ctx, E.GL_BITMAP_TOKEN) and width and height and _placed(ctx)
    if drawn and bits is not None and bits.any():
        x = int(np.floor(F32(F32(rx) + F32(1e-4)) - F32(xorig)))
        y = int(np.floor(F32(F32(ry) + F32(1e-4)) - F32(yorig)))
        pixels = _image(height, width, raster.color)
        pixels[..., IMAGE_DRAWN] = bits
        draw_rectangle(ctx, (x, y, x + width, y + height), rz, pixels, bitmap=True)
    raster.position = (
        float(F32(rx) + F32(xmove)),
        float(F32(ry) + F32(ymove)),
        *raster.position[2:],
    )


def _image(rows: int, columns: int, rgba: Any) -> np.ndarray:
    """A rectangle's image (stages.IMAGE_WIDTH channels) of color ``rgba``, every texel
    drawn."""
    pixels = np.zeros((rows, columns, IMAGE_WIDTH), np.float32)
    pixels[..., :4] = rgba
    pixels[..., IMAGE_DRAWN] = 1.0
    return pixels


def _placed(ctx: Context) -> bool:
    """Whether a pixel rectangle is drawn at the raster position: it is valid, and a number.
    A position of NaNs (a matrix of infinities) passes Mesa's clip tests, so it stays valid,
    but the quad drawn there has a NaN depth and draws nothing (measured: glBitmap,
    glDrawPixels, glCopyPixels); glCopyPixels' blit copies to (0, 0) (``_lround``)."""
    return ctx.raster.valid and all(np.isfinite(ctx.raster.position[:3]))


def _lround(v: float) -> int:
    """C's lroundf: to the nearest integer, halves away from zero; NaN gives LONG_MIN on
    x86-64, which Mesa's GLint keeps as 0."""
    v32 = F32(v)
    if np.isnan(v32):
        return 0
    return int(np.sign(v32) * np.floor(np.abs(v32) + F32(0.5)))


def _corners(ctx: Context, width: int, height: int) -> tuple[float, float, float, float]:
    """The quad a glDrawPixels or glCopyPixels draws: from lround(raster position) to there
    plus the size times the zoom, in float32."""
    x, y = _lround(ctx.raster.position[0]), _lround(ctx.raster.position[1])
    zoom_x, zoom_y = (F32(z) for z in ctx.pixel_mode.zoom)
    return (x, y, float(F32(x) + F32(width) * zoom_x), float(F32(y) + F32(height) * zoom_y))


def _color_texels(values: np.ndarray, kinds: tuple, fmt: int) -> np.ndarray:
    """Client components as the texels of Mesa's texture of them: (rows, columns, 4)
    float32, each the component's normalized value (floats as they are; 32-bit integers
    kept to 16 bits, Mesa's RGBA16), the format's missing components 0 (alpha 1)."""
    rgba = np.zeros((*values.shape[:2], 4), np.float32)
    for c, source in enumerate(FORMAT_SWIZZLES[fmt]):
        if source >= ZERO:
            rgba[..., c] = 1.0 if source == ONE else 0.0
            continue
        component, kind = values[..., source], kinds[source]
        if kind in ("u32", "s32"):
            narrow = "u16" if kind == "u32" else "s16"
            component, kind = np.right_shift(component, 16), narrow
        rgba[..., c] = convert.to_float(component, kind)
    return rgba


def _indices(
    data: np.ndarray | None, width: int, height: int, fmt: int, kind: int, store
) -> np.ndarray:
    """A color index or stencil image's values as unsigned integers (GL_BITMAP's bits as 0
    and 1; floats truncated, as C converts them)."""
    if kind == E.GL_BITMAP:
        return unpack_bitmap(data, width, height, store).astype(np.int64)
    values, _ = read_components(data, width, height, fmt, kind, store)
    values = values[..., 0]
    if values.dtype.kind == "f":
        values = np.trunc(np.nan_to_num(values)).astype(np.int64)
    return values & 0xFFFFFFFF


def _depths(data: np.ndarray | None, width: int, height: int, kind: int, store) -> np.ndarray:
    """A depth image's values in [0, 1] as Mesa's ``_mesa_unpack_depth_span`` gives them
    (normalized, then DEPTH_SCALE and DEPTH_BIAS, clamped)."""
    values, kinds = read_components(data, width, height, E.GL_DEPTH_COMPONENT, kind, store)
    depth = convert.to_float(values[..., 0], kinds[0])
    return np.clip(depth, 0.0, 1.0).astype(np.float32)


def _draw_pixels_convert(*args: Any) -> tuple:
    width, height, fmt, kind, pixels = args
    data = client_bytes(pixels, kind)
    ctx = current_context()
    if ctx.compiling is not None and data is not None:
        data = data.copy()
    return width, height, fmt, kind, data, dict(ctx.pixel_store.values)


@gl_command(
    "glDrawPixels",
    "sizei sizei enum enum pointer",
    convert=_draw_pixels_convert,
    dirties=Dirty.FRAMEBUFFER,
)
def draw_pixels(
    ctx: Context,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    store: dict[int, int],
) -> None:
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    validate_state(ctx)  # after the size check, as Mesa's _mesa_DrawPixels
    error = format_type_error(fmt, kind)
    if error == E.GL_NO_ERROR and not _buffer_exists(ctx, fmt):
        error = E.GL_INVALID_OPERATION
    if error != E.GL_NO_ERROR:
        ctx.set_error(error)
        return
    if not ctx.raster.valid or _outside_render(ctx, E.GL_DRAW_PIXEL_TOKEN):
        return
    if not _placed(ctx) or width == 0 or height == 0:
        return
    corners = _corners(ctx, width, height)
    mode, maps, raster = ctx.pixel_mode, ctx.pixel_maps, ctx.raster
    z = raster.position[2]
    if fmt == E.GL_STENCIL_INDEX:
        values = _indices(data, width, height, fmt, kind, store).astype(np.uint8)
        if mode.map_stencil and kind != E.GL_UNSIGNED_BYTE:
            values = transfer.map_stencil(maps, values)
        write_stencil_rectangle(ctx, corners, values)
    elif fmt == E.GL_DEPTH_COMPONENT:
        pixels = _image(height, width, raster.color)
        depths = transfer.depth_scale_bias(mode, _depths(data, width, height, kind, store))
        pixels[..., IMAGE_DEPTH] = depths
        draw_rectangle(ctx, corners, z, pixels, image_depth=True)
    elif fmt == E.GL_COLOR_INDEX:
        rgba = transfer.index_to_rgba(maps, _indices(data, width, height, fmt, kind, store))
        if mode.transfer_ops:  # on the CPU, into Mesa's 8-bit texture (measured)
            converted = transfer.rgba_transfer_cpu(mode, maps, rgba / F32(255), clamp=True)
            rgba = convert.float_to_ubyte(converted)
        draw_rectangle(ctx, corners, z, _image(height, width, rgba.astype(np.float32) / F32(255)))
    else:
        values, kinds = read_components(data, width, height, fmt, kind, store)
        rgba = _color_texels(values, kinds, fmt)
        if mode.rgba_scale_bias or mode.map_color:  # the fragment shader's
            rgba = transfer.rgba_transfer_shader(mode, maps, rgba)
        draw_rectangle(ctx, corners, z, _image(height, width, rgba))


def _outside_render(ctx: Context, token: int) -> bool:
    """Whether the render mode is not GL_RENDER, where a valid raster position's pixel
    rectangle is a feedback token (of any size, for glDrawPixels) or, selecting, nothing
    (Mesa's ``drawpix.c``)."""
    if ctx.render_mode == E.GL_FEEDBACK:
        feedback.raster_token(ctx, token)
    return ctx.render_mode != E.GL_RENDER


def _buffer_exists(ctx: Context, fmt: int) -> bool:
    """Whether the buffer a depth or stencil image needs is there (any other has one)."""
    if fmt == E.GL_DEPTH_COMPONENT:
        return ctx.has_depth_buffer
    if fmt == E.GL_STENCIL_INDEX:
        return bool(ctx.stencil_bits)
    return True


def _color_blit(ctx: Context) -> bool:
    """Whether Mesa copies color by a blit (``blit_copy_pixels``): zoom 1, no transfer
    operation, no fragment operation that reads or may drop a fragment, and no occlusion
    query counting (a blit has no fragments to count)."""
    on, st, mode = ctx.enabled, ctx.stencil, ctx.pixel_mode
    depth_may_fail = ctx.depth.func != E.GL_ALWAYS or bool(ctx.depth.mask)
    stencil_ops = (st.fail, st.depth_fail, st.depth_pass) != (E.GL_KEEP,) * 3
    logic = on[E.GL_COLOR_LOGIC_OP] and ctx.color_buffer.logic_op != E.GL_COPY
    return not (
        mode.zoom != (1.0, 1.0)
        or mode.transfer_ops
        or on[E.GL_BLEND]
        or on[E.GL_ALPHA_TEST]
        or logic
        or (on[E.GL_DEPTH_TEST] and depth_may_fail)
        or on[E.GL_FOG]
        or (on[E.GL_STENCIL_TEST] and stencil_ops)
        or ctx.active_query is not None
    )


def _blit(ctx: Context, source: tuple[int, int, int, int], destination: tuple[int, int]) -> bool:
    """The blit of a color rectangle (x, y, width, height) to ``destination``, each part
    clipped to the window and the destination to the scissor box; False (nothing done)
    where the rectangles overlap in one buffer, which Mesa draws instead."""
    fb = ctx.framebuffer
    x, y, width, height = source
    dx, dy = destination
    left, bottom = max(0, -x, -dx), max(0, -y, -dy)
    right = min(width, fb.width - x, fb.width - dx)
    top = min(height, fb.height - y, fb.height - dy)
    if ctx.enabled[E.GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.scissor.box
        left, bottom = max(left, sx - dx), max(bottom, sy - dy)
        right, top = min(right, sx + sw - dx), min(top, sy + sh - dy)
    read = ctx.read_color()
    draws = ctx.draw_colors()
    overlap = abs(dx - x) < width and abs(dy - y) < height
    if overlap and any(target is read for target in draws):
        return False
    if left >= right or bottom >= top or read is None:
        return True
    rows = slice(fb.height - (y + top), fb.height - (y + bottom))
    pixels = read[rows, x + left : x + right].copy()
    for target in draws:
        target[fb.height - (dy + top) : fb.height - (dy + bottom), dx + left : dx + right] = pixels
    return True


def _read_rectangle(ctx: Context, x: int, y: int, width: int, height: int, kind: int) -> np.ndarray:
    """The window's color, depth or stencil values in the rectangle, bottom row first
    (rows, columns[, 4]); outside the window zero (Mesa draws what its allocator gives)."""
    fb = ctx.framebuffer
    buffer = {E.GL_COLOR: ctx.read_color(), E.GL_DEPTH: fb.depth, E.GL_STENCIL: fb.stencil}[kind]
    if buffer is None:  # (no read buffer: GL_NONE)
        return np.zeros((height, width, 4), np.uint8)
    return read_rectangle(buffer, x, y, width, height)


_COPY_TYPES = (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL)


@gl_command("glCopyPixels", "int int sizei sizei enum", dirties=Dirty.FRAMEBUFFER, validates=True)
def copy_pixels(ctx: Context, x: int, y: int, width: int, height: int, kind: int) -> None:
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if kind not in _COPY_TYPES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    validate_state(ctx)  # after the size and type checks, as Mesa's _mesa_CopyPixels
    if (kind == E.GL_DEPTH and not ctx.has_depth_buffer) or (
        kind == E.GL_STENCIL and not ctx.stencil_bits
    ):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if not ctx.raster.valid or width == 0 or height == 0:
        return
    if _outside_render(ctx, E.GL_COPY_PIXEL_TOKEN):
        return
    corners = _corners(ctx, width, height)
    if kind == E.GL_COLOR and _color_blit(ctx):
        if _blit(ctx, (x, y, width, height), (int(corners[0]), int(corners[1]))):
            return
    if not _placed(ctx):
        return
    source = _read_rectangle(ctx, x, y, width, height, kind)
    z = ctx.raster.position[2]
    if kind == E.GL_STENCIL:
        write_stencil_rectangle(ctx, corners, source)
    elif kind == E.GL_DEPTH:
        pixels = _image(height, width, ctx.current.color)
        pixels[..., IMAGE_DEPTH] = source.astype(np.float32) / F32(DEPTH_MAX)
        draw_rectangle(ctx, corners, z, pixels, image_depth=True)
    else:
        rgba = source.astype(np.float32) / F32(255)
        if ctx.pixel_mode.rgba_scale_bias or ctx.pixel_mode.map_color:
            rgba = transfer.rgba_transfer_shader(ctx.pixel_mode, ctx.pixel_maps, rgba)
        draw_rectangle(ctx, corners, z, _image(height, width, rgba))

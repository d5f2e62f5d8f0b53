"""Pixel rectangles at the raster position: glBitmap (GL 2.1 section 3.7), as Mesa 22.3
runs it (``drawpix.c``, ``st_cb_bitmap.c``).

glBitmap refuses a negative size (GL_INVALID_VALUE), and does nothing at all, the raster
position's move included, while the raster position is invalid (Mesa returns before the
move: GL 2.1 says the same). Otherwise it draws the set bits in the raster color with
their lower left corner at floor(raster position + 1e-4 - origin), in float32, and then
moves the raster position, also for an empty bitmap. The bits are unpacked under the
GL_UNPACK_* state when the command is called or compiled (a list keeps its image).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..primitive.rectangles import draw_rectangle, window_depth
from .command import gl_command
from .image_data import client_bytes

F32 = np.float32


def unpack_bitmap(
    data: np.ndarray | None, width: int, height: int, store: dict[int, int]
) -> np.ndarray:
    """(height, width) bool: a GL_BITMAP image's bits under the GL_UNPACK_* values, as
    Mesa's ``_mesa_expand_bitmap`` reads them: rows of ROW_LENGTH (else width) bits padded
    to ALIGNMENT bytes, after SKIP_ROWS rows and SKIP_PIXELS bits, each byte's bits from
    the most significant on (GL_UNPACK_LSB_FIRST: the least). Bytes past the end of
    ``data`` (or all of them, for no data) read as zero."""
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0)), np.bool_)
    row_bits = store[E.GL_UNPACK_ROW_LENGTH] or width
    alignment = store[E.GL_UNPACK_ALIGNMENT]
    row_bytes = alignment * -(-row_bits // (8 * alignment))
    skip = store[E.GL_UNPACK_SKIP_PIXELS]
    bits = skip + np.arange(width)
    offsets = (
        (store[E.GL_UNPACK_SKIP_ROWS] + np.arange(height))[:, None] * row_bytes
        + (bits // 8)[None, :]
    )
    source = np.zeros(0, np.uint8) if data is None else data
    values = np.zeros(offsets.shape, np.uint8)
    inside = offsets < source.size
    values[inside] = source[offsets[inside]]
    shifts = bits % 8 if store[E.GL_UNPACK_LSB_FIRST] else 7 - bits % 8
    return (values >> shifts[None, :].astype(np.uint8)) & 1 != 0


def _bitmap_convert(*args: Any) -> tuple:
    width, height, xorig, yorig, xmove, ymove, bitmap = args
    ctx = current_context()
    bits = unpack_bitmap(
        client_bytes(bitmap, E.GL_UNSIGNED_BYTE), width, height, ctx.pixel_store.values
    )
    return width, height, xorig, yorig, xmove, ymove, bits


@gl_command(
    "glBitmap",
    "sizei sizei float float float float pointer",
    convert=_bitmap_convert,
    dirties=Dirty.FRAMEBUFFER,
    validates=True,
)
def bitmap(
    ctx: Context,
    width: int,
    height: int,
    xorig: float,
    yorig: float,
    xmove: float,
    ymove: float,
    bits: np.ndarray,
) -> None:
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    raster = ctx.raster
    if not raster.valid:
        return
    rx, ry, rz, _ = raster.position
    if width and height and bits.any():
        x = int(np.floor(F32(F32(rx) + F32(1e-4)) - F32(xorig)))
        y = int(np.floor(F32(F32(ry) + F32(1e-4)) - F32(yorig)))
        pixels = np.empty((height, width, 5), np.float32)
        pixels[..., :4] = raster.color
        pixels[..., 4] = bits
        draw_rectangle(ctx, x, y, x + width, y + height, window_depth(rz), pixels)
    raster.position = (
        float(F32(rx) + F32(xmove)),
        float(F32(ry) + F32(ymove)),
        *raster.position[2:],
    )

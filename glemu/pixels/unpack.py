"""Images in client memory under the pixel store state (GL 2.1 sections 3.6.4 and 4.3.2, as
Mesa's ``_mesa_image_address`` and ``_mesa_image_row_stride`` place them): components read
from client bytes (``read_components``, ``unpack_bitmap``, ``read_index_run``), copied as
display lists keep them (``list_copy``) and written back (``write_rows``)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..core import enums as E
from .convert import numpy_type
from .formats import ARRAY_TYPES, FORMAT_COMPONENTS, PACKED_TYPES, bytes_per_pixel


def layout(store: Mapping[int, int], prefix: str, width: int, pixel_bytes: int) -> tuple[int, int]:
    """(byte offset of the first pixel, bytes from one row to the next) of an image
    ``width`` pixels wide under the GL_PACK_* or GL_UNPACK_* values (``prefix``): rows
    ROW_LENGTH pixels long (the width if 0), padded to ALIGNMENT, after SKIP_ROWS rows and
    SKIP_PIXELS pixels. Mesa pads rows whatever the component size (the spec only when a
    component is smaller than the alignment: the same, both being powers of two) and skips
    the rows of 1D images too, unpacked as packed (``_mesa_image_offset``: "SKIP_ROWS _is_
    used for 1D images"; measured with glTexImage1D)."""
    value = lambda name: store[getattr(E, f"GL_{prefix}_{name}")]  # noqa: E731
    row_bytes = (value("ROW_LENGTH") or width) * pixel_bytes
    row_bytes += -row_bytes % value("ALIGNMENT")
    return value("SKIP_ROWS") * row_bytes + value("SKIP_PIXELS") * pixel_bytes, row_bytes


def image_slices(
    data: np.ndarray | None,
    width: int,
    height: int,
    depth: int,
    fmt: int,
    kind: int,
    store: Mapping[int, int],
    prefix: str,
) -> list[tuple[np.ndarray | None, dict[int, int]]]:
    """A 3D image's slices as 2D images: for each, the client memory from its start (the
    slices IMAGE_HEIGHT rows apart, else ``height``) and the GL_PACK_* or GL_UNPACK_*
    values (``prefix``) that place it there, SKIP_IMAGES counted into its SKIP_ROWS. Mesa
    stores and reads 3D images so, slice by slice (``_mesa_store_texsubimage``,
    ``_mesa_image_address``), each slice's swapped copy made from its start."""
    name = lambda key: getattr(E, f"GL_{prefix}_{key}")  # noqa: E731
    if kind == E.GL_BITMAP:
        row_bytes = bitmap_layout(store, prefix, width)[1]
    else:
        row_bytes = layout(store, prefix, width, bytes_per_pixel(fmt, kind))[1]
    image_rows = store[name("IMAGE_HEIGHT")] or height
    values = dict(store)
    values[name("SKIP_ROWS")] += store[name("SKIP_IMAGES")] * image_rows
    stride = row_bytes * image_rows
    return [(None if data is None else data[k * stride :], values) for k in range(depth)]


def _swapped_copy(
    data: np.ndarray, height: int, row_bytes: int, length: int, item: int
) -> np.ndarray:
    """The copy Mesa's texstore_rgba makes under GL_UNPACK_SWAP_BYTES before converting
    (``_mesa_swap_bytes_2d_image``): ``height`` rows of ``length`` bytes from the start of
    the client memory (the skips are not applied to it), each ``item``-byte component
    reversed; its other bytes are never written (malloc'd: zeros here), and the image is then
    read from the copy with the skips, so skipped pixels shift uninitialized bytes in."""
    copy = np.zeros(max(height * row_bytes, 0), np.uint8)
    for row in range(height):
        start = row * row_bytes
        part = data[start : min(start + length, data.size)]
        part = part[: part.size - part.size % item].reshape(-1, item)[:, ::-1].reshape(-1)
        copy[start : start + part.size] = part
    return copy


def read_components(
    data: np.ndarray | None,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    store: Mapping[int, int],
) -> tuple[np.ndarray, tuple]:
    """The (height, width, components) values of a client image of a color format, and the
    kind of each component (``formats``' component kinds): integers as int64, floats as
    float32, packed types split into their fields. Bytes past the end of ``data`` read as
    zero (where C would read past PyOpenGL's array); None (no data) reads as zeros."""
    pixel_bytes = bytes_per_pixel(fmt, kind)
    first, row_bytes = layout(store, "UNPACK", width, pixel_bytes)
    offsets = (
        first
        + np.arange(height)[:, None, None] * row_bytes
        + np.arange(width)[None, :, None] * pixel_bytes
        + np.arange(pixel_bytes)[None, None, :]
    )
    source = np.zeros(0, np.uint8) if data is None else data
    packed = PACKED_TYPES.get(kind)
    item = packed.word_bits // 8 if packed else numpy_type(ARRAY_TYPES[kind]).itemsize
    if item > 1 and store[E.GL_UNPACK_SWAP_BYTES]:
        source = _swapped_copy(source, height, row_bytes, width * pixel_bytes, item)
    raw = np.zeros(offsets.shape, np.uint8)
    inside = offsets < source.size
    raw[inside] = source[offsets[inside]]
    if packed is None:
        array_kind = ARRAY_TYPES[kind]
        values = raw.view(numpy_type(array_kind))
        values = values.astype(np.float32 if array_kind == "f32" else np.int64)
        return values, (array_kind,) * FORMAT_COMPONENTS[fmt]
    words = raw.view(f"u{item}")[..., 0].astype(np.int64)
    fields = [
        (words >> s) & ((1 << w) - 1) for s, w in zip(packed.shifts(), packed.widths, strict=True)
    ]
    return np.stack(fields, axis=-1), tuple(("unorm", w) for w in packed.widths)


def bitmap_layout(store: Mapping[int, int], prefix: str, width: int) -> tuple[int, int]:
    """``layout`` for GL_BITMAP data: (the byte of the first pixel, bytes from one row to
    the next), rows ROW_LENGTH (else ``width``) bits padded to ALIGNMENT bytes, after
    SKIP_ROWS rows and the whole bytes of SKIP_PIXELS bits."""
    value = lambda name: store[getattr(E, f"GL_{prefix}_{name}")]  # noqa: E731
    alignment = value("ALIGNMENT")
    row_bytes = alignment * -(-(value("ROW_LENGTH") or width) // (8 * alignment))
    return value("SKIP_ROWS") * row_bytes + value("SKIP_PIXELS") // 8, row_bytes


def unpack_bitmap(
    data: np.ndarray | None, width: int, height: int, store: Mapping[int, int]
) -> np.ndarray:
    """(height, width) bool: a GL_BITMAP image's bits under the GL_UNPACK_* values, as
    Mesa's ``_mesa_expand_bitmap`` reads them: rows of ROW_LENGTH (else width) bits padded
    to ALIGNMENT bytes, after SKIP_ROWS rows and SKIP_PIXELS bits, each byte's bits from
    the most significant on (GL_UNPACK_LSB_FIRST: the least). Bytes past the end of
    ``data`` (or all of them, for no data) read as zero."""
    if width <= 0 or height <= 0:
        return np.zeros((max(height, 0), max(width, 0)), np.bool_)
    first, row_bytes = bitmap_layout(store, "UNPACK", width)
    bits = store[E.GL_UNPACK_SKIP_PIXELS] % 8 + np.arange(width)
    offsets = first + np.arange(height)[:, None] * row_bytes + (bits // 8)[None, :]
    source = np.zeros(0, np.uint8) if data is None else data
    values = np.zeros(offsets.shape, np.uint8)
    inside = offsets < source.size
    values[inside] = source[offsets[inside]]
    shifts = bits % 8 if store[E.GL_UNPACK_LSB_FIRST] else 7 - bits % 8
    return (values >> shifts[None, :].astype(np.uint8)) & 1 != 0


def read_index_run(
    data: np.ndarray | None, width: int, height: int, kind: int, store: Mapping[int, int]
) -> np.ndarray:
    """The (height, width) color indices of a glTexImage of GL_COLOR_INDEX data, as Mesa's
    texstore reads them (``extract_uint_indexes`` of width x height values): one run of
    values from the first pixel's address on, so rows are neither padded to the alignment
    nor ROW_LENGTH apart; GL_BITMAP's bits from SKIP_PIXELS' bit of its byte on, each
    byte's from the most significant (GL_UNPACK_LSB_FIRST: the least); swapped under
    GL_UNPACK_SWAP_BYTES. As C casts them to GLuint: integers sign-extended, floats
    truncated through 64 bits (NaN and huge ones give 0), kept to 32 bits. Bytes past the
    end of ``data`` read as zero."""
    count = width * height
    source = np.zeros(0, np.uint8) if data is None else data

    def run(first: int, length: int) -> np.ndarray:
        offsets = first + np.arange(length)
        raw = np.zeros(length, np.uint8)
        inside = offsets < source.size
        raw[inside] = source[offsets[inside]]
        return raw

    if kind == E.GL_BITMAP:
        first, _ = bitmap_layout(store, "UNPACK", width)
        skip_bits = store[E.GL_UNPACK_SKIP_PIXELS] % 8
        bits = skip_bits + np.arange(count)
        raw = run(first, -(-(skip_bits + count) // 8))[bits // 8]
        shifts = bits % 8 if store[E.GL_UNPACK_LSB_FIRST] else 7 - bits % 8
        return ((raw >> shifts) & 1).astype(np.int64).reshape(height, width)
    array_kind = ARRAY_TYPES[kind]
    dtype = numpy_type(array_kind)
    first, _ = layout(store, "UNPACK", width, dtype.itemsize)
    order = ">" if store[E.GL_UNPACK_SWAP_BYTES] else "<"  # (the machine's is little-endian)
    values = run(first, count * dtype.itemsize).view(dtype.newbyteorder(order))
    if array_kind == "f32":
        with np.errstate(invalid="ignore"):  # swapped bytes may make signaling NaNs
            wide = values.astype(np.float64)
        fits = np.abs(wide) < 2.0**63  # (False for NaN)
        values = np.where(fits, np.trunc(np.where(fits, wide, 0)), 0).astype(np.int64)
    return (values.astype(np.int64) & 0xFFFFFFFF).reshape(height, width)


def list_copy(
    data: np.ndarray, width: int, height: int, fmt: int, kind: int, store: Mapping[int, int]
) -> np.ndarray:
    """The flat uint8 copy of an image a display list keeps (Mesa's ``_mesa_unpack_image``,
    run when the command is compiled; the list executes it under the default unpack state):
    its rows read under the GL_UNPACK_* values and packed one after the other, components
    byte-swapped under SWAP_BYTES. A GL_BITMAP row is ceil(width / 8) bytes copied from its
    first byte (their bits reversed under LSB_FIRST) or, when SKIP_PIXELS is not a whole
    byte, its bits gathered from the skipped one on, the rest of the last byte 0."""
    source = data
    if kind == E.GL_BITMAP:
        if store[E.GL_UNPACK_SKIP_PIXELS] % 8:
            return np.packbits(unpack_bitmap(data, width, height, store), axis=1).reshape(-1)
        first, stride = bitmap_layout(store, "UNPACK", width)
        row_bytes, item, lsb_first = -(-width // 8), 1, store[E.GL_UNPACK_LSB_FIRST]
    else:
        pixel_bytes = bytes_per_pixel(fmt, kind)
        first, stride = layout(store, "UNPACK", width, pixel_bytes)
        row_bytes, lsb_first = width * pixel_bytes, False
        packed = PACKED_TYPES.get(kind)
        item = packed.word_bits // 8 if packed else numpy_type(ARRAY_TYPES[kind]).itemsize
    offsets = first + np.arange(height)[:, None] * stride + np.arange(row_bytes)[None, :]
    rows = np.zeros(offsets.shape, np.uint8)
    inside = offsets < source.size
    rows[inside] = source[offsets[inside]]
    if lsb_first:
        rows = np.packbits(np.unpackbits(rows, axis=1, bitorder="little"), axis=1)
    if item > 1 and store[E.GL_UNPACK_SWAP_BYTES]:
        rows = rows.reshape(height, -1, item)[..., ::-1]
    return np.ascontiguousarray(rows).reshape(-1)


def write_rows(
    target: np.ndarray,
    starts: list[int],
    rows: list[np.ndarray],
    item: int,
    swap: bool,
    swapped_bytes: int | None = None,
) -> None:
    """Write each row's bytes at its start in the flat uint8 ``target`` as Mesa packs them
    (measured with glReadPixels): row after row, so where rows overlap the later row wins;
    under swap bytes each row's ``item``-byte components are then swapped in place, row
    after row, so a component where rows overlap is swapped twice (``swapped_bytes`` of
    each row, its length unless given). Nothing is written beyond the end of ``target``."""
    if not rows:
        return
    length = rows[0].size
    span = length if swapped_bytes is None or not swap else max(length, swapped_bytes)
    low, high = min(starts), min(max(starts) + span, target.size)
    if low >= high:
        return
    # The bytes from the first written to the last (one component more, so a component
    # across the end of ``target`` can be swapped whole), starting as they are.
    work = np.zeros(high - low + item, np.uint8)
    work[: high - low] = target[low:high]
    for start, data in zip(starts, rows, strict=True):
        part = data[: max(min(length, work.size - (start - low)), 0)]
        work[start - low : start - low + part.size] = part
    if item > 1 and swap:
        for start in starts:
            count = max(min(span, work.size - (start - low)), 0) // item
            swapped = work[start - low : start - low + count * item].reshape(count, item)
            swapped[:] = swapped[:, ::-1]
    target[low:high] = work[: high - low]

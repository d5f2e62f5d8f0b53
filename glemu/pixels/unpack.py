"""Images in client memory under the pixel store state (GL 2.1 sections 3.6.4 and 4.3.2, as
Mesa's ``_mesa_image_address`` and ``_mesa_image_row_stride`` place them): components read
from client bytes (``read_components``) and written back (``write_rows``)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..core import enums as E
from .convert import numpy_type
from .formats import ARRAY_TYPES, FORMAT_COMPONENTS, PACKED_TYPES, bytes_per_pixel


def layout(
    store: Mapping[int, int], prefix: str, width: int, pixel_bytes: int, dims: int = 2
) -> tuple[int, int]:
    """(byte offset of the first pixel, bytes from one row to the next) of an image
    ``width`` pixels wide under the GL_PACK_* or GL_UNPACK_* values (``prefix``): rows
    ROW_LENGTH pixels long (the width if 0), padded to ALIGNMENT, after SKIP_ROWS rows and
    SKIP_PIXELS pixels. Mesa pads rows whatever the component size (the spec only when a
    component is smaller than the alignment: the same, both being powers of two) and, for
    a 1D image (``dims`` 1) unpacked, ignores SKIP_ROWS; packed (glGetTexImage) it skips
    them (``_mesa_image_offset``: "SKIP_ROWS _is_ used for 1D images")."""
    value = lambda name: store[getattr(E, f"GL_{prefix}_{name}")]  # noqa: E731
    row_bytes = (value("ROW_LENGTH") or width) * pixel_bytes
    row_bytes += -row_bytes % value("ALIGNMENT")
    skip_rows = value("SKIP_ROWS") if dims > 1 or prefix == "PACK" else 0
    return skip_rows * row_bytes + value("SKIP_PIXELS") * pixel_bytes, row_bytes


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
    dims: int = 2,
) -> tuple[np.ndarray, tuple]:
    """The (height, width, components) values of a client image of a color format, and the
    kind of each component (``formats``' component kinds): integers as int64, floats as
    float32, packed types split into their fields. Bytes past the end of ``data`` read as
    zero (where C would read past PyOpenGL's array); None (no data) reads as zeros."""
    pixel_bytes = bytes_per_pixel(fmt, kind)
    first, row_bytes = layout(store, "UNPACK", width, pixel_bytes, dims)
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


def write_rows(
    target: np.ndarray, starts: list[int], rows: list[np.ndarray], item: int, swap: bool
) -> None:
    """Write each row's bytes at its start in the flat uint8 ``target`` as Mesa packs them
    (measured with glReadPixels): row after row, so where rows overlap the later row wins;
    under swap bytes each row's ``item``-byte components are then swapped in place, row
    after row, so a component where rows overlap is swapped twice. Nothing is written
    beyond the end of ``target``."""
    if not rows:
        return
    length = rows[0].size
    low, high = min(starts), min(max(starts) + length, target.size)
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
            count = max(min(length, work.size - (start - low)), 0) // item
            swapped = work[start - low : start - low + count * item].reshape(count, item)
            swapped[:] = swapped[:, ::-1]
    target[low:high] = work[: high - low]

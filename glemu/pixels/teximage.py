"""A texture level as llvmpipe stores it: made by glTexImage (``store_image``), changed by
glTexSubImage (``store_subimage``) and glCopyTexImage (``copy_image``), read by
glGetTexImage (``get_image``) and by the sampler (``StoredLevel.rgba8``, ``rgba_float``).

Texels are kept as the storage format's channel codes, row 0 the client's first row. Mesa
converts client data into them as ``texstore_rgba`` does (``_mesa_format_convert``, see
``convert``), and back out as ``get_tex_rgba_uncompressed`` does.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import NamedTuple

import numpy as np

from ..core import enums as E
from ..fragment.stages import CHANNEL_SHIFTS
from . import convert
from .formats import (
    ARRAY_TYPES,
    FORMAT_COMPONENTS,
    FORMAT_SWIZZLES,
    ONE,
    PACKED_TYPES,
    ZERO,
    StorageFormat,
    bytes_per_pixel,
    channel_sizes,
    choose_storage,
)
from .unpack import layout, read_components, write_rows

# The RGBA channel each storage channel of a base format holds (L and I take R).
_STORED_CHANNELS = {
    E.GL_RGBA: (0, 1, 2, 3),
    E.GL_RGB: (0, 1, 2, 3),
    E.GL_LUMINANCE: (0,),
    E.GL_ALPHA: (3,),
    E.GL_INTENSITY: (0,),
    E.GL_LUMINANCE_ALPHA: (0, 3),
}
# What the sampler reads from the storage channels: R, G, B, A as channel indices or 0/1.
_SAMPLED = {
    E.GL_RGBA: (0, 1, 2, 3),
    E.GL_RGB: (0, 1, 2, ONE),
    E.GL_LUMINANCE: (0, 0, 0, ONE),
    E.GL_ALPHA: (ZERO, ZERO, ZERO, 0),
    E.GL_INTENSITY: (0, 0, 0, 0),
    E.GL_LUMINANCE_ALPHA: (0, 0, 0, 1),
}
# What glGetTexImage reads (texgetimage.c: teximage_needs_rebase): L and I as (L, 0, 0, 1).
_READ_BACK = {
    **_SAMPLED,
    E.GL_LUMINANCE: (0, ZERO, ZERO, ONE),
    E.GL_INTENSITY: (0, ZERO, ZERO, ONE),
    E.GL_LUMINANCE_ALPHA: (0, ZERO, ZERO, 1),
}


_RGBA_SOURCES = (E.GL_FLOAT, E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_INT_8_8_8_8_REV)


class StoredLevel(NamedTuple):
    """One texture image: the internal format as given (GL_TEXTURE_INTERNAL_FORMAT reports
    it: 3 stays 3), its base format, the storage llvmpipe chose, and the (height, width,
    channels) int64 codes of that storage."""

    internal: int
    base: int
    storage: StorageFormat
    codes: np.ndarray

    @property
    def width(self) -> int:
        return self.codes.shape[1]

    @property
    def height(self) -> int:
        return self.codes.shape[0]

    def sizes(self) -> tuple[int, ...]:
        """GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY}_SIZE."""
        return channel_sizes(self.storage)

    def _sampled(self, values: np.ndarray, one: object) -> list:
        return [
            values[..., i] if i < ZERO else np.full(self.codes.shape[:2], one * (i == ONE))
            for i in _SAMPLED[self.base]
        ]

    def rgba8(self) -> np.ndarray:
        """(height, width) uint32 RGBA8 words (bytes at CHANNEL_SHIFTS) as llvmpipe's 8-bit
        sampler (``lp_bld_sample_aos``) reads a storage of 8 bits or fewer per channel:
        narrower codes widened by bit replication (a 5-bit 3 reads as 24), channels spread
        by base format (L: L,L,L,255; A: 0,0,0,A; I: I,I,I,I; LA: L,L,L,A; RGB: R,G,B,255).
        Its float sampler (GL_CLAMP, wider storage) reads ``rgba_float`` instead."""
        assert self.storage.bits <= 8, self.storage.name
        widened = np.stack(
            [
                convert.unorm_to_unorm(self.codes[..., j], convert.kind_bits(k), 8)
                for j, k in enumerate(self.storage.kinds)
            ],
            axis=-1,
        )
        channels = self._sampled(widened, 255)
        words = np.zeros(self.codes.shape[:2], np.uint32)
        for value, shift in zip(channels, CHANNEL_SHIFTS, strict=True):
            words |= value.astype(np.uint32) << np.uint32(shift)
        return words

    def rgba_float(self) -> np.ndarray:
        """(height, width, 4) float32 texels as llvmpipe's float sampler reads them: each
        code / (2^bits - 1) in float32 (a 5-bit 3 is 3/31), spread by base format."""
        floats = np.stack(
            [convert.to_float(self.codes[..., j], k) for j, k in enumerate(self.storage.kinds)],
            axis=-1,
        )
        return np.stack(self._sampled(floats, np.float32(1)), axis=-1).astype(np.float32)


def _constant(one: bool, path: tuple, shape: tuple) -> np.ndarray:
    """A swizzle's 0 or 1 along a conversion route: Mesa writes it in the intermediate
    (through float, 1.0 into GL_UNSIGNED_INT wraps to 0: 1.0f * 4294967295 is 2^32)."""
    start = path[-2] if len(path) > 2 else path[-1]
    value = np.full(shape, convert.one(start) if one else 0)
    return convert.run(value, path[-2:] if len(path) > 2 else path[-1:])


def _store_codes(
    values: np.ndarray, kinds: tuple, fmt: int, storage: StorageFormat, rgba_source: bool
) -> np.ndarray:
    """Client components (``read_components``) converted into the storage's channel codes."""
    swizzle = FORMAT_SWIZZLES[fmt]
    dst_bits = storage.bits
    out = np.zeros((*values.shape[:2], len(storage.kinds)), np.int64)
    for j, (channel, dst) in enumerate(
        zip(_STORED_CHANNELS[storage.base], storage.kinds, strict=False)
    ):
        source = swizzle[channel]
        if storage.padded and channel == 3:
            out[..., j] = convert.one(dst)  # an X channel: kept at one
            continue
        src = kinds[source] if source < ZERO else kinds[0]
        path = convert.route(src, dst, dst_bits, rgba_source)
        if source >= ZERO:
            out[..., j] = _constant(source == ONE, path, values.shape[:2])
        else:
            out[..., j] = convert.run(values[..., source], path)
    return out


# The pixel transfer operations on float32 (..., 4) RGBA (``transfer.rgba_transfer_cpu`` under
# the context's state), given when Mesa's texstore takes its transfer path.
RgbaOps = Callable[[np.ndarray], np.ndarray]


def _rgba_float(values: np.ndarray, kinds: tuple, fmt: int) -> np.ndarray:
    """Client components as the RGBA float ``_mesa_format_convert`` makes of them (missing
    channels 0, alpha 1)."""
    channels = []
    for source in FORMAT_SWIZZLES[fmt]:
        if source >= ZERO:
            channels.append(np.full(values.shape[:2], np.float32(source == ONE)))
        else:
            path = convert.route(kinds[source], "f32", 32)
            channels.append(convert.run(values[..., source], path).astype(np.float32))
    return np.stack(channels, axis=-1)


def _stored(
    level: StoredLevel,
    values: np.ndarray,
    kinds: tuple,
    fmt: int,
    rgba_source: bool,
    transfer: RgbaOps | None,
) -> np.ndarray:
    """Components converted into the level's storage; with ``transfer`` as Mesa's
    ``texstore_rgba`` does when transfer operations are on: to RGBA float, through them,
    and stored from that float data (no memcpy or direct path)."""
    if transfer is not None:
        values = transfer(_rgba_float(values, kinds, fmt))
        kinds, fmt, rgba_source = ("f32",) * 4, E.GL_RGBA, True
    return _store_codes(values, kinds, fmt, level.storage, rgba_source)


def _client_components(
    data: np.ndarray | None,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    store: Mapping[int, int],
    dims: int,
) -> tuple[np.ndarray, tuple, bool]:
    if fmt not in FORMAT_SWIZZLES:
        raise NotImplementedError(f"glemu does not unpack format {fmt:#x} into textures yet")
    values, kinds = read_components(data, width, height, fmt, kind, store, dims)
    # Data Mesa sees as RGBA32_FLOAT or RGBA8_UBYTE (R8G8B8A8 on a little-endian CPU).
    return values, kinds, fmt == E.GL_RGBA and kind in _RGBA_SOURCES


def store_image(
    internal: int,
    base: int,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    store: Mapping[int, int],
    dims: int = 2,
    transfer: RgbaOps | None = None,
) -> StoredLevel:
    """The level a glTexImage1D/2D of an error-free ``internal`` (base ``base``),
    ``fmt``/``kind`` data stores, under the GL_UNPACK_* values ``store`` (and the pixel
    ``transfer``, see ``_stored``). ``data`` None leaves the texels zero (Mesa leaves them
    undefined: whatever its allocator gives)."""
    storage = choose_storage(internal, fmt, kind, bool(store[E.GL_UNPACK_SWAP_BYTES]))
    level = StoredLevel(
        internal, base, storage, np.zeros((height, width, len(storage.kinds)), np.int64)
    )
    if data is not None:
        store_subimage(level, 0, 0, width, height, fmt, kind, data, store, dims, transfer)
    return level


def proxy_level(
    internal: int, base: int, width: int, height: int, fmt: int, kind: int,
    store: Mapping[int, int],
) -> StoredLevel:  # fmt: skip
    """What a proxy glTexImage records: the level's sizes and storage, its codes a
    read-only view of one zero (no memory for the texels a proxy never has)."""
    storage = choose_storage(internal, fmt, kind, bool(store[E.GL_UNPACK_SWAP_BYTES]))
    codes = np.broadcast_to(np.zeros(1, np.int64), (height, width, len(storage.kinds)))
    return StoredLevel(internal, base, storage, codes)


def store_subimage(
    level: StoredLevel,
    x: int,
    y: int,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    store: Mapping[int, int],
    dims: int = 2,
    transfer: RgbaOps | None = None,
) -> None:
    """glTexSubImage's texels written into ``level`` at (x, y) (row y = the client's first
    row), converted into its storage as glTexImage converts."""
    if data is None:
        return  # a NULL pointer: nothing read, nothing changed
    values, kinds, rgba_source = _client_components(data, width, height, fmt, kind, store, dims)
    level.codes[y : y + height, x : x + width] = _stored(
        level, values, kinds, fmt, rgba_source, transfer
    )


def strip_border(
    width: int, height: int, border: int, store: Mapping[int, int], dims: int = 2
) -> tuple[int, int, dict[int, int]]:
    """Mesa's state tracker stores no border (teximage.c: ``strip_texture_border``): a
    bordered image is stored without its outer texels, read with the unpack state moved
    past them; GL_TEXTURE_WIDTH/HEIGHT then report the inner size and GL_TEXTURE_BORDER 0.
    The (width, height, unpack values) to store with."""
    values = dict(store)
    if border:
        values[E.GL_UNPACK_ROW_LENGTH] = values[E.GL_UNPACK_ROW_LENGTH] or width
        values[E.GL_UNPACK_SKIP_PIXELS] += border
        width -= 2 * border
        if dims > 1:
            values[E.GL_UNPACK_SKIP_ROWS] += border
            height -= 2 * border
    return width, height, values


def _client_kinds(fmt: int, kind: int) -> tuple:
    packed = PACKED_TYPES.get(kind)
    if packed is not None:
        return tuple(("unorm", w) for w in packed.widths)
    return (ARRAY_TYPES[kind],) * FORMAT_COMPONENTS[fmt]


def get_values(level: StoredLevel, fmt: int, kind: int) -> np.ndarray:
    """The level's texels in a client format and type, as glGetTexImage converts them:
    (height, width, components) of the type's numpy type, or (height, width) words for a
    packed type. L and I read back as (L, 0, 0, 1), LA as (L, 0, 0, A); a GL_LUMINANCE or
    GL_LUMINANCE_ALPHA read into an unsigned type goes through float (Mesa clamps there)."""
    if fmt not in FORMAT_SWIZZLES:
        raise NotImplementedError(f"glemu does not read textures as format {fmt:#x} yet")
    client = _client_kinds(fmt, kind)
    swizzle = FORMAT_SWIZZLES[fmt]
    readback = _READ_BACK[level.base]
    packed = PACKED_TYPES.get(kind)
    dst_bits = max(packed.widths) if packed else 8 * convert.numpy_type(client[0]).itemsize
    clamped = fmt in (E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA) and kind != E.GL_FLOAT
    clamped = clamped and ARRAY_TYPES.get(kind, "u")[0] == "u"
    # A storage Mesa sees as RGBA8_UBYTE packs by its 8-bit shortcut (8 bits into 10 by
    # replication).
    rgba_source = level.storage.name == "R8G8B8A8_UNORM"
    components = []
    for i, dst in enumerate(client):
        channel = swizzle.index(i)  # the first RGBA channel the format puts there
        source = readback[channel]
        src = level.storage.kinds[source if source < ZERO else 0]
        path = (src, "f32", dst) if clamped else convert.route(src, dst, dst_bits, rgba_source)
        if source >= ZERO:
            components.append(_constant(source == ONE, path, level.codes.shape[:2]))
        else:
            components.append(convert.run(level.codes[..., source], path))
    if packed is None:
        return np.stack(components, axis=-1).astype(convert.numpy_type(client[0]))
    word = np.zeros(level.codes.shape[:2], np.int64)
    for value, shift in zip(components, packed.shifts(), strict=True):
        word |= value.astype(np.int64) << shift
    return word.astype(f"u{packed.word_bits // 8}")


def get_image(
    level: StoredLevel,
    fmt: int,
    kind: int,
    target: np.ndarray,
    store: Mapping[int, int],
    dims: int = 2,
) -> None:
    """glGetTexImage: the level packed into the flat uint8 client memory ``target`` under the
    GL_PACK_* values ``store`` (rows as ``unpack.write_rows`` writes them)."""
    values = get_values(level, fmt, kind)
    pixel_bytes = bytes_per_pixel(fmt, kind)
    first, row_bytes = layout(store, "PACK", level.width, pixel_bytes, dims)
    rows = [values[r].reshape(-1).view(np.uint8) for r in range(level.height)]
    starts = [first + r * row_bytes for r in range(level.height)]
    write_rows(target, starts, rows, values.dtype.itemsize, bool(store[E.GL_PACK_SWAP_BYTES]))


def copy_image(
    level: StoredLevel, x: int, y: int, rgba8: np.ndarray, transfer: RgbaOps | None = None
) -> None:
    """glCopyTex(Sub)Image: framebuffer pixels, (height, width, 4) uint8 with the level's
    row order (the bottom framebuffer row first), stored at (x, y) as 8-bit GL_RGBA data;
    with ``transfer``, as Mesa's fallback copy stores them: read as RGBA float, then as a
    glTexSubImage of it."""
    height, width = rgba8.shape[:2]
    values = rgba8.astype(np.int64)
    codes = _stored(level, values, ("u8",) * 4, E.GL_RGBA, False, transfer)
    level.codes[y : y + height, x : x + width] = codes

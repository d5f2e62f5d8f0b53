"""A texture level as llvmpipe stores it: made by glTexImage (``store_image``), changed by
glTexSubImage (``store_subimage``) and glCopyTexImage (``copy_image``), read by
glGetTexImage (``get_image``) and by the sampler (``StoredLevel.rgba8``, ``sampled_codes``).

Texels are kept as the storage format's channel codes, row 0 the client's first row. Mesa
converts client data into them as ``texstore_rgba`` does (``_mesa_format_convert``, see
``convert``), and back out as ``get_tex_rgba_uncompressed`` does.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import NamedTuple

import numpy as np

from ..core import enums as E
from . import convert, depth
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
from .unpack import (
    bitmap_layout,
    image_slices,
    layout,
    read_components,
    read_index_run,
    write_rows,
)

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
    channels) int64 codes of that storage; a 3D image's are (depth, height, width,
    channels), its slices one after another (``slice``)."""

    internal: int
    base: int
    storage: StorageFormat
    codes: np.ndarray
    border: int = 0  # a proxy's (Mesa strips other images' borders)

    @property
    def width(self) -> int:
        return self.codes.shape[-2]

    @property
    def height(self) -> int:
        return self.codes.shape[-3]

    @property
    def depth(self) -> int:
        return self.codes.shape[0] if self.codes.ndim == 4 else 1

    @property
    def three_d(self) -> bool:
        return self.codes.ndim == 4

    def slice(self, z: int) -> StoredLevel:
        """Slice z of a 3D image as a 2D image of its own (a view: writes go through)."""
        return self._replace(codes=self.codes[z])

    def sizes(self) -> tuple[int, ...]:
        """GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY}_SIZE."""
        return channel_sizes(self.storage)

    def _sampled(self, values: np.ndarray, one: object) -> list:
        return [
            values[..., i] if i < ZERO else np.full(self.codes.shape[:-1], one * (i == ONE))
            for i in _SAMPLED[self.base]
        ]

    def rgba8(self) -> np.ndarray:
        """(height, width, 4) uint8 RGBA as llvmpipe's 8-bit sampler (``lp_bld_sample_aos``)
        reads a storage of 8 bits or fewer per channel: narrower codes widened by bit
        replication (a 5-bit 3 reads as 24), channels spread by base format (L: L,L,L,255;
        A: 0,0,0,A; I: I,I,I,I; LA: L,L,L,A; RGB: R,G,B,255). Its float sampler (GL_CLAMP,
        wider storage) reads ``sampled_codes`` instead."""
        assert self.storage.bits <= 8, self.storage.name
        widened = np.stack(
            [
                convert.unorm_to_unorm(self.codes[..., j], convert.kind_bits(k), 8)
                for j, k in enumerate(self.storage.kinds)
            ],
            axis=-1,
        )
        return np.stack(self._sampled(widened, 255), axis=-1).astype(np.uint8)

    @property
    def depth_bits(self) -> int:
        """A depth texture's bits (16, 24 or 32), 0 for a color one."""
        return self.storage.bits if self.base == E.GL_DEPTH_COMPONENT else 0

    def sampled_codes(self) -> np.ndarray:
        """The codes llvmpipe's float sampler (``lp_bld_sample_soa``) reads, (height, width,
        4) int64, spread by base format; times ``code_scales`` they are the channels'
        floats. A constant channel (the alpha of RGB and L, the colors of A) is 1 (or 0).
        A depth texture's are its depth's alone, in the first (``depth.sampled_codes``:
        up to 24 bits), the sampler spreading them by GL_DEPTH_TEXTURE_MODE."""
        if self.depth_bits:
            out = np.zeros((*self.codes.shape[:-1], 4), np.int64)
            out[..., 0] = depth.sampled_codes(self.codes[..., 0], self.depth_bits)
            return out
        return np.stack(self._sampled(self.codes, 1), axis=-1).astype(np.int64)

    def code_scales(self) -> tuple:
        """What the float sampler multiplies each channel of ``sampled_codes`` by:
        ``convert.unorm_scale`` of its bits, 1 for a constant channel (so that it reads
        exactly the 1.0 or 0.0 the format's swizzle gives)."""
        if self.depth_bits:
            return (depth.sampled_scale(self.depth_bits),) + (np.float32(1),) * 3
        return tuple(
            convert.unorm_scale(convert.kind_bits(self.storage.kinds[i]))
            if i < ZERO
            else np.float32(1)
            for i in _SAMPLED[self.base]
        )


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
        path = convert.route(src, dst, dst_bits, rgba_source, into_storage=True)
        if source >= ZERO:
            out[..., j] = _constant(source == ONE, path, values.shape[:2])
        else:
            out[..., j] = convert.run(values[..., source], path)
    return out


# The pixel transfer operations on float32 (..., 4) RGBA (``transfer.rgba_transfer_cpu`` under
# the context's state), given when Mesa's texstore takes its transfer path.
RgbaOps = Callable[[np.ndarray], np.ndarray]
# Color indices to (..., 4) uint8 RGBA (``transfer.texture_index_rgba`` under the context's
# state): how GL_COLOR_INDEX data is stored.
IndexOps = Callable[[np.ndarray], np.ndarray]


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
    index_rgba: IndexOps | None,
) -> tuple[np.ndarray, tuple, int, bool]:
    """The client's components, their kinds, their format and whether Mesa sees them as
    RGBA32_FLOAT or RGBA8_UBYTE (R8G8B8A8 on a little-endian CPU) data. Color indices are
    made RGBA8 by ``index_rgba`` first, as texstore makes them (its transfer operations
    done), into a tightly packed image that Mesa then reads as GL_RGBA/GL_UNSIGNED_BYTE
    data under the client's unpack state still: a row length, skips or an alignment past 4
    move its rows, and what lies past its end (Mesa's uninitialized heap) reads as zero
    (``color-index-texture-unpacked-twice``)."""
    if fmt == E.GL_COLOR_INDEX:
        assert index_rgba is not None, "color index data needs the pixel maps"
        rgba = index_rgba(read_index_run(data, width, height, kind, store))
        fmt, kind = E.GL_RGBA, E.GL_UNSIGNED_BYTE
        data = rgba.astype(np.uint8).reshape(-1)
    values, kinds = read_components(data, width, height, fmt, kind, store)
    return values, kinds, fmt, fmt == E.GL_RGBA and kind in _RGBA_SOURCES


def store_image(
    internal: int,
    base: int,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    store: Mapping[int, int],
    transfer: RgbaOps | None = None,
    index_rgba: IndexOps | None = None,
    slices: int | None = None,
    depth_transfer: tuple[float, float] = (1.0, 0.0),
) -> StoredLevel:
    """The level a glTexImage1D/2D (``slices`` given: 3D) of an error-free ``internal``
    (base ``base``), ``fmt``/``kind`` data stores, under the GL_UNPACK_* values ``store``
    (and the pixel ``transfer``, see ``_stored``; color indices through ``index_rgba``;
    depths under GL_DEPTH_SCALE and GL_DEPTH_BIAS, ``depth_transfer``). ``data`` None
    leaves the texels zero (Mesa leaves them undefined: whatever its allocator gives)."""
    storage = choose_storage(internal, fmt, kind, bool(store[E.GL_UNPACK_SWAP_BYTES]))
    shape = (height, width) if slices is None else (slices, height, width)
    level = StoredLevel(internal, base, storage, np.zeros((*shape, len(storage.kinds)), np.int64))
    if data is not None:
        store_subimage(
            level, 0, 0, width, height, fmt, kind, data, store, transfer, index_rgba, 0,
            1 if slices is None else slices, depth_transfer,
        )  # fmt: skip
    return level


def proxy_level(
    internal: int, base: int, storage: StorageFormat, sides: tuple[int, ...], border: int
) -> StoredLevel:
    """What a proxy glTexImage records: the level's sides (1, 2 or 3, border included, as
    Mesa keeps a proxy's), border and storage, its codes a read-only view of one zero (no
    memory for the texels a proxy never has)."""
    shape = (1, *sides) if len(sides) == 1 else tuple(reversed(sides))
    codes = np.broadcast_to(np.zeros(1, np.int64), (*shape, len(storage.kinds)))
    return StoredLevel(internal, base, storage, codes, border)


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
    transfer: RgbaOps | None = None,
    index_rgba: IndexOps | None = None,
    z: int = 0,
    slices: int = 1,
    depth_transfer: tuple[float, float] = (1.0, 0.0),
) -> None:
    """glTexSubImage's texels written into ``level`` at (x, y) (row y = the client's first
    row; of a 3D level, ``slices`` slices from slice z), converted into its storage as
    glTexImage converts (a depth texture's by ``depth.stored_codes``)."""
    if data is None:
        return  # a NULL pointer: nothing read, nothing changed
    if level.depth_bits:
        values, _ = read_components(data, width, height, fmt, kind, store)
        swapped = bool(store[E.GL_UNPACK_SWAP_BYTES])
        raw = (
            read_components(data, width, height, fmt, kind, _unswapped(store))[0]
            if swapped
            else values
        )
        codes = depth.stored_codes(
            values[..., 0], raw[..., 0], kind, level.depth_bits, *depth_transfer, swapped
        )
        level.codes[y : y + height, x : x + width, 0] = codes
        return
    if level.three_d:
        slices = image_slices(data, width, height, slices, fmt, kind, store, "UNPACK")
        for k, (part, values) in enumerate(slices):
            store_subimage(
                level.slice(z + k), x, y, width, height, fmt, kind, part, values, transfer,
                index_rgba,
            )  # fmt: skip
        return
    values, kinds, fmt_read, rgba_source = _client_components(
        data, width, height, fmt, kind, store, index_rgba
    )
    if fmt == E.GL_COLOR_INDEX:
        transfer = None  # done on the indices
    level.codes[y : y + height, x : x + width] = _stored(
        level, values, kinds, fmt_read, rgba_source, transfer
    )


def _unswapped(store: Mapping[int, int]) -> dict[int, int]:
    return {**store, E.GL_UNPACK_SWAP_BYTES: 0}


def strip_border(
    width: int, height: int, depth: int, border: int, store: Mapping[int, int]
) -> tuple[int, int, int, dict[int, int]]:
    """Mesa's state tracker stores no border (teximage.c: ``strip_texture_border``): a
    bordered image is stored without its outer texels, read with the unpack state moved
    past them; GL_TEXTURE_WIDTH/HEIGHT/DEPTH then report the inner size and
    GL_TEXTURE_BORDER 0. The width always loses its border, the height and the depth only
    from 3 on (a 1D image's height of 1 stays; measured: 8 x 2 with a border is 6 x 2).
    The (width, height, depth, unpack values) to store with."""
    values = dict(store)
    if border:
        values[E.GL_UNPACK_ROW_LENGTH] = values[E.GL_UNPACK_ROW_LENGTH] or width
        values[E.GL_UNPACK_IMAGE_HEIGHT] = values.get(E.GL_UNPACK_IMAGE_HEIGHT, 0) or height
        values[E.GL_UNPACK_SKIP_PIXELS] += border
        width -= 2 * border
        if height >= 3:
            values[E.GL_UNPACK_SKIP_ROWS] += border
            height -= 2 * border
        if depth >= 3:
            values[E.GL_UNPACK_SKIP_IMAGES] += border
            depth -= 2 * border
    return width, height, depth, values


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
    values: np.ndarray | None = None,
) -> None:
    """glGetTexImage: the level packed into the flat uint8 client memory ``target`` under the
    GL_PACK_* values ``store`` (rows as ``unpack.write_rows`` writes them); ``values``: its
    texels in the format and type already, where they are not ``get_values``'. GL_COLOR_INDEX,
    for which Mesa's ``_mesa_format_convert`` has no format, packs one byte per texel at
    each row's start, whatever the type: 1 where the texel's red (as glGetTexImage reads
    it) is 1, else 0 (measured over every storage). A 3D level is packed slice by slice
    (``unpack.image_slices``)."""
    if level.three_d:
        slices = image_slices(
            target, level.width, level.height, level.depth, fmt, kind, store, "PACK"
        )
        for z, (part, values) in enumerate(slices):
            get_image(level.slice(z), fmt, kind, part, values)
        return
    swap = bool(store[E.GL_PACK_SWAP_BYTES])
    pixel_bytes = bytes_per_pixel(fmt, kind)
    if fmt == E.GL_COLOR_INDEX:
        values = (get_values(level, E.GL_RED, E.GL_FLOAT)[..., 0] >= 1).astype(np.uint8)
        item = 1 if kind == E.GL_BITMAP else convert.numpy_type(ARRAY_TYPES[kind]).itemsize
    else:
        values = get_values(level, fmt, kind) if values is None else values
        item = values.dtype.itemsize
    if kind == E.GL_BITMAP:
        first, row_bytes = bitmap_layout(store, "PACK", level.width)
    else:
        first, row_bytes = layout(store, "PACK", level.width, pixel_bytes)
    rows = [values[r].reshape(-1).view(np.uint8) for r in range(level.height)]
    starts = [first + r * row_bytes for r in range(level.height)]
    write_rows(target, starts, rows, item, swap, level.width * pixel_bytes)


def copy_image(
    level: StoredLevel, x: int, y: int, rgba8: np.ndarray, transfer: RgbaOps | None = None
) -> None:
    """glCopyTex(Sub)Image: framebuffer pixels, (height, width, 4) uint8 with the level's
    row order (the bottom framebuffer row first), stored at (x, y). Mesa's state tracker
    blits them (``st_CopyTexSubImage``): each storage channel is the pixel's channel
    written as a render target of the storage writes it (``convert.render_target_codes``:
    a 5-bit field truncated, 3 bits by llvmpipe's shift-and-multiply). With ``transfer``,
    as Mesa's fallback copy stores them: read as RGBA float, then as a glTexSubImage of it
    (where a copy of more than one row reads memory before its image in Mesa,
    ``copy-texture-with-transfer-rows``)."""
    height, width = rgba8.shape[:2]
    values = rgba8.astype(np.int64)
    storage = level.storage
    if transfer is not None:
        codes = _stored(level, values, ("u8",) * 4, E.GL_RGBA, False, transfer)
    else:
        channels = values[..., list(_STORED_CHANNELS[storage.base][: len(storage.kinds)])]
        if storage.bits > 8:  # the 16-bit blend takes the sampler's floats
            channels = convert.to_float(channels, "u8")
        codes = convert.render_target_codes(channels, storage.kinds)
        if storage.padded:  # an X channel: kept at one
            codes[..., 3] = convert.one(storage.kinds[3])
    level.codes[y : y + height, x : x + width] = codes

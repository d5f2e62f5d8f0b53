"""Images as SGI libGLU 9.0's ``src/libutil/mipmap.c`` computes them: client pixels read
and written under the pixel store state, the 16-bit image gluScaleImage scales, and the
halving and box filters of the mipmap builds, type by type.

libGLU works in C on x86-64, and so does this module, value for value: sums in the order
libGLU adds them, in the C type it adds them in (``float`` as numpy float32; a ``float``
added to a ``double`` constant in float64), integer division toward zero, and conversions
of floats to integers as GCC compiles them (``_c_truncate``). Its quirks are kept where they
are deterministic: the box filter's first and last columns drift one pixel per row
(``box_scale``), an odd width is halved one pixel short per pair of rows (``halve``), a
1D halving of floats under GL_UNPACK_SWAP_BYTES converts their words to floats by value.
Where libGLU reads memory it never wrote or past the client's array, zeros are read here
(as ``pixels.unpack`` reads past a short client array).

libGLU was written for big-endian machines: its swap macros (``__GLU_SWAP_2_BYTES``)
assemble an element's bytes little-endian, which on x86 is no swap at all. So under
GL_UNPACK_SWAP_BYTES only fill_image's array types are byte-swapped (it swaps them byte
by byte); packed pixels, and every element the mipmap builds halve or filter, are read as
they are. empty_image swaps everything it writes under GL_PACK_SWAP_BYTES.

Client memory is a flat uint8 array; an image to halve or scale is a ``TypedImage``: the
elements of its GL type (a packed type's words) from its first pixel on, addressed as
libGLU addresses them, by bytes per row.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import NamedTuple

import numpy as np

from ..core import enums as E
from ..pixels.convert import numpy_type
from ..pixels.formats import ARRAY_TYPES, FORMAT_COMPONENTS, PACKED_TYPES, PackedType
from ..pixels.unpack import layout, write_rows

_f32 = np.float32

# libGLU's legalFormat and legalType: the formats and types of GL 1.2.
FORMATS = frozenset(FORMAT_COMPONENTS)
TYPES = frozenset({*ARRAY_TYPES, *PACKED_TYPES, E.GL_BITMAP})
_INDEX_FORMATS = frozenset({E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX})
# The packed types whose shove multiplies in double (``* 7.0``); the others multiply the
# float component by an int (``* 7``), in float.
_DOUBLE_SHOVES = frozenset({E.GL_UNSIGNED_BYTE_2_3_3_REV, E.GL_UNSIGNED_SHORT_5_6_5_REV})


def format_takes(fmt: int, kind: int) -> bool:
    """isLegalFormatForPackedPixelType: a packed type only with the formats it packs."""
    packed = PACKED_TYPES.get(kind)
    return packed is None or fmt in packed.formats


def element_type(kind: int) -> np.dtype:
    """The numpy type of one element of GL type ``kind`` (a packed type's word)."""
    packed = PACKED_TYPES.get(kind)
    if packed is not None:
        return np.dtype(f"<u{packed.word_bits // 8}")
    return numpy_type(ARRAY_TYPES[kind])


def group_elements(fmt: int, kind: int) -> int:
    """elements_per_group: the elements of one pixel (one word for a packed type)."""
    return 1 if kind in PACKED_TYPES else FORMAT_COMPONENTS[fmt]


def image_bytes(width: int, height: int, fmt: int, kind: int) -> int:
    """image_size: the bytes of an unpadded image (what libGLU allocates)."""
    if kind == E.GL_BITMAP:
        return (width + 7) // 8 * height * FORMAT_COMPONENTS[fmt]
    return element_type(kind).itemsize * width * height * group_elements(fmt, kind)


def _c_truncate(x: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """C's conversion of floats (or doubles) to the integer type ``dtype`` as GCC compiles
    it for x86-64: truncated toward zero into 32 bits (cvttss2si; 64 for an unsigned int),
    NaN and values out of that range giving its lowest value, then the type's low bits."""
    bits = 64 if np.dtype(dtype) == np.uint32 else 32
    x = np.asarray(x, np.float64)
    inside = (x >= -(2.0 ** (bits - 1))) & (x < 2.0 ** (bits - 1))
    whole = np.where(inside, np.trunc(np.where(inside, x, 0.0)), -(2.0 ** (bits - 1)))
    return whole.astype(np.int64).astype(dtype)


def _c_divide(n: np.ndarray, d: int) -> np.ndarray:
    """C's integer division (toward zero) by a positive ``d``."""
    return np.where(n < 0, -(-n // d), n // d)


# -- packed pixels ------------------------------------------------------------------------


def _fields(packed: PackedType) -> list[tuple[int, int]]:
    """(lowest bit, largest value) of each component."""
    return [(s, (1 << w) - 1) for s, w in zip(packed.shifts(), packed.widths, strict=True)]


def _extract(words: np.ndarray, kind: int) -> np.ndarray:
    """extract<type>: each component of packed words as a float, its value / (2^bits - 1)
    computed in double (the ``/ 7.0``): shape (..., components)."""
    words = words.astype(np.int64)
    fields = [((words >> shift) & top) / float(top) for shift, top in _fields(PACKED_TYPES[kind])]
    return np.stack(fields, axis=-1).astype(_f32)


def _shove(components: np.ndarray, kind: int) -> np.ndarray:
    """shove<type>: float components in [0, 1] packed into words, each rounded as
    ``(GLubyte)(c * 7 + 0.5)``."""
    packed = PACKED_TYPES[kind]
    words = np.zeros(components.shape[:-1], np.int64)
    for k, (shift, top) in enumerate(_fields(packed)):
        c = components[..., k].astype(_f32)
        scaled = c.astype(np.float64) * top if kind in _DOUBLE_SHOVES else c * _f32(top)
        code = _c_truncate(scaled.astype(np.float64) + 0.5, np.dtype(np.int32)).astype(np.int64)
        words |= (code & top) << shift
    return words.astype(element_type(kind))


# -- images of one GL type ------------------------------------------------------------------


class TypedImage(NamedTuple):
    """An image as libGLU's halving and box filters address it: the elements of its GL type
    (native values, a packed type's words) from its first pixel on, the elements of one
    pixel (libGLU's ``cmpts``: one word for a packed type), its size and the bytes from one
    row to the next (padding included)."""

    elements: np.ndarray
    kind: int
    group: int
    width: int
    height: int
    row_bytes: int

    @property
    def row(self) -> int:
        """The elements from one row to the next."""
        return self.row_bytes // self.elements.itemsize

    def components(self) -> int:
        """The values of one pixel: a packed type's fields, else its elements."""
        packed = PACKED_TYPES.get(self.kind)
        return self.group if packed is None else len(packed.widths)

    def pixels(self, first: np.ndarray, as_float: bool = False) -> np.ndarray:
        """The components of the pixels whose first elements are at ``first`` (any shape):
        shape (*first.shape, components), zeros past the elements. Integer elements come as
        int64, or as C converts them to float (``as_float``)."""
        if self.kind in PACKED_TYPES:
            return _extract(_take(self.elements, first), self.kind)
        values = np.stack([_take(self.elements, first + k) for k in range(self.group)], -1)
        if self.elements.dtype.kind == "f" or as_float:
            return values.astype(_f32)
        return values.astype(np.int64)


def _take(values: np.ndarray, index: np.ndarray) -> np.ndarray:
    """values[index], zero where the index is outside them (memory libGLU reads that glemu
    does not have)."""
    inside = (index >= 0) & (index < values.size)
    if values.size == 0:
        return np.zeros(np.shape(index), values.dtype)
    return np.where(inside, values[np.where(inside, index, 0)], values.dtype.type(0))


def _elements(memory: np.ndarray | None, first: int, dtype: np.dtype) -> np.ndarray:
    """The elements in client memory from byte ``first`` on."""
    raw = np.zeros(0, np.uint8) if memory is None else memory[first:]
    return raw[: raw.size - raw.size % dtype.itemsize].view(dtype)


def client_image(
    memory: np.ndarray | None,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    store: Mapping[int, int],
) -> tuple[TypedImage, int, bool]:
    """A client image as libGLU reads it (its elements as they are: see the module notes),
    the byte of its first pixel in ``memory`` (after GL_UNPACK_SKIP_ROWS rows and
    GL_UNPACK_SKIP_PIXELS pixels) and whether libGLU takes its elements as swapped
    (GL_UNPACK_SWAP_BYTES, elements of 2 or 4 bytes); its rows are GL_UNPACK_ROW_LENGTH
    pixels apart, padded to GL_UNPACK_ALIGNMENT whatever the element size."""
    dtype, group = element_type(kind), group_elements(fmt, kind)
    first, row_bytes = layout(store, "UNPACK", width, dtype.itemsize * group)
    swap = bool(store[E.GL_UNPACK_SWAP_BYTES]) and dtype.itemsize > 1
    elements = _elements(memory, first, dtype)
    return TypedImage(elements, kind, group, width, height, row_bytes), first, swap


def _grid(height: int, width: int, row_step: int, column_step: int) -> np.ndarray:
    return np.arange(height)[:, None] * row_step + np.arange(width)[None, :] * column_step


@np.errstate(over="ignore", invalid="ignore")  # C's float arithmetic, infinities and NaNs
def halve(image: TypedImage, swapped: bool = False) -> np.ndarray:
    """halveImage_<type>, halve1Dimage_<type>, halveImagePackedPixel: the elements of the
    image half as wide and high (a side of 1 stays 1), each pixel the average of the
    2 x 2 pixels it covers, or of 2 when a side is 1. An odd width's last column is left
    out, and libGLU then steps one pixel short to the next pair of rows. ``swapped``: libGLU
    takes the elements as byte-swapped (a 1D halving then converts floats' words to floats
    by value). A 1 x 1 image gives one pixel of zeros (libGLU writes none, and never
    uploads it)."""
    width, height, group, row = image.width, image.height, image.group, image.row
    if width > 1 and height > 1:
        pair = 2 * row - (width % 2) * group
        first = _grid(height // 2, width // 2, pair, 2 * group)
        offsets = (0, group, row, row + group)
    elif height == 1 and width > 1:
        first, offsets = _grid(1, width // 2, 0, 2 * group), (0, group)
    elif width == 1 and height > 1:
        first, offsets = _grid(height // 2, 1, 2 * row, 0), (0, row)
    else:
        return np.zeros(group, element_type(image.kind))
    if swapped and image.kind == E.GL_FLOAT and len(offsets) == 2:
        words = image._replace(elements=image.elements.view(np.uint32))
        samples = [words.pixels(first + offset, as_float=True) for offset in offsets]
    else:
        samples = [image.pixels(first + offset) for offset in offsets]
    return _average(image.kind, samples).reshape(-1)


def _average(kind: int, samples: list[np.ndarray]) -> np.ndarray:
    """The elements averaging 4 (or 2) samples, with each type's arithmetic in libGLU."""
    four = len(samples) == 4
    dtype = element_type(kind)
    if kind in PACKED_TYPES:  # float sums, / 4.0f
        total = samples[0]
        for sample in samples[1:]:
            total = total + sample
        return _shove(total / _f32(len(samples)), kind)
    if kind == E.GL_FLOAT:
        total = samples[0]
        for sample in samples[1:]:
            total = total + sample
        return total / _f32(4) if four else (total.astype(np.float64) / 2.0).astype(_f32)
    if kind == E.GL_INT:
        if four:  # float sums, / 4, + 0.5 in double
            total = samples[0].astype(_f32)
            for sample in samples[1:]:
                total = total + sample.astype(_f32)
            return _c_truncate((total / _f32(4)).astype(np.float64) + 0.5, dtype)
        # two values read as unsigned ints, summed as floats, / 2.0 in double
        low, high = (s.astype(np.uint32).astype(_f32) for s in samples)
        return _c_truncate((low + high).astype(np.float64) / 2.0, dtype)
    total = sum(samples[1:], samples[0])
    if not four:
        return _c_divide(total, 2).astype(dtype)
    return _c_divide(total + 2, 4).astype(dtype)


class _Edges(NamedTuple):
    """The box of each output row (or column) in scale_internal_<type>: the whole input
    pixels it starts and ends in, and the fraction of each it starts and ends at."""

    low: np.ndarray
    low_fraction: np.ndarray
    high: np.ndarray
    high_fraction: np.ndarray


def _edges(size_in: int, size_out: int, clamp: bool) -> _Edges:
    """The boxes along one axis, stepped as libGLU steps them in float; ``clamp``: the
    end of each is kept inside the image (libGLU clamps rows, for array types only)."""
    conv = _f32(_f32(size_in) / _f32(size_out))
    conv_int = math.floor(conv)
    conv_fraction = _f32(conv - _f32(conv_int))
    low, low_fraction, high, high_fraction = 0, _f32(0), conv_int, conv_fraction
    boxes = []
    for _ in range(size_out):
        if clamp and high >= size_in:
            high = size_in - 1
        boxes.append((low, low_fraction, high, high_fraction))
        low, low_fraction = high, high_fraction
        high += conv_int
        high_fraction = _f32(high_fraction + conv_fraction)
        if high_fraction > 1:
            high_fraction = _f32(high_fraction - 1.0)
            high += 1
    low_i, low_f, high_i, high_f = zip(*boxes, strict=True)
    return _Edges(np.array(low_i), np.array(low_f, _f32), np.array(high_i), np.array(high_f, _f32))


@np.errstate(over="ignore", invalid="ignore")
def box_scale(image: TypedImage, width: int, height: int) -> np.ndarray:
    """scale_internal_<type> and scaleInternalPackedPixel: the elements of the image scaled
    to ``width`` x ``height`` by libGLU's box filter (halved when exactly twice the size).
    Each output pixel is the float sum of the input pixels its box covers, each weighted by
    the part it covers, divided by the box's area, in libGLU's order: the first row, the
    last row, the first and last columns of the rows between (two products added first;
    for array types libGLU's pointers there move one pixel right per row), then the whole
    pixels inside, unweighted."""
    if image.width == 2 * width and image.height == 2 * height:
        return halve(image)
    packed = image.kind in PACKED_TYPES
    rows = _edges(image.height, height, clamp=not packed)
    columns = _edges(image.width, width, clamp=False)
    area = _f32(_f32(image.width) / _f32(width)) * _f32(_f32(image.height) / _f32(height))
    # libGLU's lowy_int, lowy_float, highy_int, highy_float of each row, and of each column
    ly, lyf, hy, hyf = (a[:, None] for a in rows)
    lx, lxf, hx, hxf = (a[None, :] for a in columns)
    one = _f32(1)
    total = np.zeros((height, width, image.components()), _f32)

    def value(row: np.ndarray, column: np.ndarray) -> np.ndarray:
        first = row * image.row + column * image.group
        return image.pixels(np.broadcast_to(first, (height, width)), as_float=True)

    def add(where: np.ndarray, term: np.ndarray) -> None:
        nonlocal total
        total = total + np.where(where[..., None], term, _f32(0))

    def add_pixel(where: np.ndarray, row: np.ndarray, column: np.ndarray, weight=None) -> None:
        pixel = value(row, column)
        add(where, pixel if weight is None else pixel * weight[..., None])

    tall, wide = hy > ly, hx > lx  # the box spans more than one input row / column
    inner_rows, inner_columns = hy - ly - 1, hx - lx - 1
    rows_between = range(max(int(inner_rows.max()), 0))
    columns_between = range(max(int(inner_columns.max()), 0))
    # A box over several rows and columns: its first and last rows, then its first and
    # last columns between them.
    both = tall & wide
    for y, y_weight in ((ly, one - lyf), (hy, hyf)):
        add_pixel(both, y, lx, y_weight * (one - lxf))
        for s in columns_between:
            add_pixel(both & (s < inner_columns), y, lx + 1 + s, y_weight)
        add_pixel(both, y, hx, y_weight * hxf)
    for r in rows_between:
        drift = 0 if packed else r
        term = value(ly + 1 + r, lx + drift) * (one - lxf)[..., None]
        term = term + value(ly + 1 + r, hx + drift) * hxf[..., None]
        add(both & (r < inner_rows), term)
    # A box within one column, within one row, within one pixel.
    column_only = tall & ~wide
    x_weight = hxf - lxf
    add_pixel(column_only, ly, lx, (one - lyf) * x_weight)
    for r in rows_between:
        add_pixel(column_only & (r < inner_rows), ly + 1 + r, lx, x_weight)
    add_pixel(column_only, hy, lx, x_weight * hyf)
    row_only = ~tall & wide
    y_weight = hyf - lyf
    add_pixel(row_only, ly, lx, (one - lxf) * y_weight)
    for s in columns_between:
        add_pixel(row_only & (s < inner_columns), ly, lx + 1 + s, y_weight)
    add_pixel(row_only, ly, hx, y_weight * hxf)
    add_pixel(~tall & ~wide, ly, lx, (hyf - lyf) * (hxf - lxf))
    for r in rows_between:  # then the whole pixels inside a box, unweighted
        for s in columns_between:
            inside = both & (r < inner_rows) & (s < inner_columns)
            add_pixel(inside, ly + 1 + r, lx + 1 + s)
    return _typed(total / area, image.kind).reshape(-1)


def _typed(values: np.ndarray, kind: int) -> np.ndarray:
    """Box-filtered float values stored as elements: as C assigns a float (an unsigned
    int clamped at UINT_MAX first), a packed type's shoved."""
    if kind in PACKED_TYPES:
        return _shove(values, kind)
    if kind == E.GL_FLOAT:
        return values
    if kind == E.GL_UNSIGNED_INT:
        top = values >= _f32(4294967295.0)  # (float) UINT_MAX, 2^32
        return np.where(top, np.uint32(0xFFFFFFFF), _c_truncate(values, np.dtype(np.uint32)))
    return _c_truncate(values, element_type(kind))


# -- the 16-bit images of gluScaleImage and of the 1D and GL_BITMAP builds ---------------


def read_image16(
    memory: np.ndarray | None,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    store: Mapping[int, int],
) -> np.ndarray:
    """fill_image: a client image as libGLU's (height, width, components) unsigned shorts,
    color values scaled to [0, 65535] roughly (a byte times 516, a short times 2), index
    values as they are (wrapped to 16 bits)."""
    index = fmt in _INDEX_FORMATS
    if kind == E.GL_BITMAP:
        bits = _bitmap_bits(width, height, FORMAT_COMPONENTS[fmt], store, "UNPACK")
        return np.where(_read_bits(memory, *bits, store), 1 if index else 65535, 0).astype(
            np.uint16
        )
    image, _, swap = client_image(memory, width, height, fmt, kind, store)
    first = _grid(height, width, image.row, image.group)
    if kind in PACKED_TYPES:
        components = image.pixels(first)
        return _c_truncate(components * _f32(65535), np.dtype(np.uint16))
    if swap:
        image = image._replace(elements=image.elements.byteswap())
    values = image.pixels(first)
    if kind == E.GL_FLOAT:
        with np.errstate(over="ignore", invalid="ignore"):  # inf and NaN, as C makes them
            values = values if index else _f32(65535) * values
        return _c_truncate(values, np.dtype(np.uint16))
    if index:
        return values.astype(np.uint16)
    scaled = {
        E.GL_UNSIGNED_BYTE: lambda v: v * 257,
        E.GL_BYTE: lambda v: v * 516,  # libGLU's "rough approx"
        E.GL_UNSIGNED_SHORT: lambda v: v,
        E.GL_SHORT: lambda v: v * 2,
        E.GL_UNSIGNED_INT: lambda v: v >> 16,
        E.GL_INT: lambda v: v >> 15,
    }[kind](values)
    return scaled.astype(np.uint16)


def write_image16(
    image: np.ndarray, fmt: int, kind: int, store: Mapping[int, int], memory: np.ndarray
) -> None:
    """empty_image: libGLU's 16-bit image written into client memory (flat uint8) under
    the GL_PACK_* state, element by element (byte-swapped under GL_PACK_SWAP_BYTES); the
    padding between rows and everything past ``memory`` is left alone."""
    height, width = image.shape[:2]
    index = fmt in _INDEX_FORMATS
    if kind == E.GL_BITMAP:
        bits = _bitmap_bits(width, height, FORMAT_COMPONENTS[fmt], store, "PACK")
        _write_bits(memory, *bits, store, (image & 1 if index else image > 32767).astype(bool))
        return
    dtype, group = element_type(kind), group_elements(fmt, kind)
    first, row_bytes = layout(store, "PACK", width, dtype.itemsize * group)
    u = image.astype(np.int64)
    if kind in PACKED_TYPES:
        elements = _shove((u / 65535.0).astype(_f32), kind)
    elif kind == E.GL_FLOAT:
        elements = u.astype(_f32) if index else u.astype(_f32) / _f32(65535)
    elif index:
        elements = u.astype(dtype)
    else:
        elements = {
            E.GL_UNSIGNED_BYTE: lambda v: v >> 8,
            E.GL_BYTE: lambda v: v >> 9,
            E.GL_UNSIGNED_SHORT: lambda v: v,
            E.GL_SHORT: lambda v: v >> 1,
            E.GL_UNSIGNED_INT: lambda v: v * 65537,
            E.GL_INT: lambda v: v * 65537 // 2,
        }[kind](u).astype(dtype)
    swap = bool(store[E.GL_PACK_SWAP_BYTES]) and dtype.itemsize > 1
    data = elements.astype(dtype.newbyteorder(">") if swap else dtype)
    rows = [row.reshape(-1).view(np.uint8) for row in data.reshape(height, -1)]
    write_rows(memory, [first + i * row_bytes for i in range(height)], rows, 1, False)


def _bitmap_bits(
    width: int, height: int, components: int, store: Mapping[int, int], prefix: str
) -> tuple[np.ndarray, np.ndarray]:
    """The byte and the bit (0 the first) of each element of a GL_BITMAP image, as libGLU
    places them: rows of (ROW_LENGTH x components) bits padded to whole bytes and to the
    ALIGNMENT, after SKIP_ROWS rows and SKIP_PIXELS pixels' bits."""
    value = lambda name: store[getattr(E, f"GL_{prefix}_{name}")]  # noqa: E731
    row_bytes = ((value("ROW_LENGTH") or width) * components + 7) // 8
    row_bytes += -row_bytes % value("ALIGNMENT")
    skipped = value("SKIP_PIXELS") * components
    start = value("SKIP_ROWS") * row_bytes + skipped // 8
    bit = skipped % 8 + np.arange(width * components).reshape(width, components)
    byte = start + np.arange(height)[:, None, None] * row_bytes + bit[None] // 8
    return byte, np.broadcast_to(bit % 8, byte.shape)


def _bit_masks(bit: np.ndarray, store: Mapping[int, int], prefix: str) -> np.ndarray:
    lsb_first = store[getattr(E, f"GL_{prefix}_LSB_FIRST")]
    return (1 << (bit if lsb_first else 7 - bit)).astype(np.uint8)


def _read_bits(
    memory: np.ndarray | None, byte: np.ndarray, bit: np.ndarray, store: Mapping[int, int]
) -> np.ndarray:
    source = np.zeros(0, np.uint8) if memory is None else memory
    return (_take(source, byte) & _bit_masks(bit, store, "UNPACK")) != 0


def _write_bits(
    memory: np.ndarray,
    byte: np.ndarray,
    bit: np.ndarray,
    store: Mapping[int, int],
    values: np.ndarray,
) -> None:
    """Each bit set or cleared in place, row after row as libGLU writes them (a row's bits
    are all different ones); none past ``memory``."""
    masks = _bit_masks(bit, store, "PACK")
    for row_bytes, row_masks, row_values in zip(byte, masks, values, strict=True):
        inside = row_bytes < memory.size
        ones, zeros = inside & row_values, inside & ~row_values
        np.bitwise_or.at(memory, row_bytes[ones], row_masks[ones])
        np.bitwise_and.at(memory, row_bytes[zeros], ~row_masks[zeros])


def scale16(image: np.ndarray, width: int, height: int) -> np.ndarray:
    """scale_internal: libGLU's 16-bit image scaled to ``width`` x ``height``: halved when
    exactly twice the size (``(a + b + c + d + 2) / 4``), else each output pixel's box
    (centred on it, one input pixel wide when enlarging) summed in float over the input
    pixels it covers (wrapping around the edges), weighted by the part covered, and
    divided by the summed weights after adding 0.5."""
    height_in, width_in = image.shape[:2]
    if width_in == 2 * width and height_in == 2 * height:
        u = image.astype(np.int64)
        total = u[0::2, 0::2] + u[0::2, 1::2] + u[1::2, 0::2] + u[1::2, 1::2]
        return ((total + 2) // 4).astype(np.uint16)
    row_index, row_part = _steps(height_in, height)
    column_index, column_part = _steps(width_in, width)
    values = image.astype(_f32)
    total = np.zeros((height, width, image.shape[2]), _f32)
    area = np.zeros((height, width), _f32)
    for a in range(row_index.shape[1]):  # the rows of each box, then its columns
        for b in range(column_index.shape[1]):
            part = row_part[:, a, None] * column_part[None, :, b]
            area = area + part
            pixels = values[row_index[:, a, None], column_index[None, :, b]]
            total = total + pixels * part[..., None]
    mean = (total.astype(np.float64) + 0.5) / area.astype(np.float64)[..., None]
    return _c_truncate(mean, np.dtype(np.uint16))


def _steps(size_in: int, size_out: int) -> tuple[np.ndarray, np.ndarray]:
    """The input pixels each output pixel's box covers along one axis and the part of each
    covered, stepped as libGLU steps them in float; (size_out, most steps) arrays, padded
    with part 0 (which adds nothing to a sum of non-negative floats)."""
    conv = _f32(_f32(size_in) / _f32(size_out))
    half = _f32(conv / _f32(2))
    boxes = []
    for i in range(size_out):
        centre = _f32(float(conv) * (i + 0.5))
        if size_in > size_out:
            low, high = _f32(centre - half), _f32(centre + half)
        else:
            low, high = _f32(float(centre) - 0.5), _f32(float(centre) + 0.5)
        position, whole, box = low, math.floor(low), []
        while position < high:
            end = _f32(whole + 1)
            box.append(
                (
                    (whole + size_in) % size_in,
                    _f32(high - position if high < end else end - position),
                )
            )
            whole += 1
            position = _f32(whole)
        boxes.append(box)
    most = max(len(box) for box in boxes)
    index = np.zeros((size_out, most), np.int64)
    part = np.zeros((size_out, most), _f32)
    for i, box in enumerate(boxes):
        for s, (pixel, covered) in enumerate(box):
            index[i, s], part[i, s] = pixel, covered
    return index, part


# -- the 3D builds' images ------------------------------------------------------------------


def _read_at(memory: np.ndarray, offsets: np.ndarray, dtype: np.dtype) -> np.ndarray:
    """The elements of ``dtype`` at byte ``offsets`` of flat memory (any alignment), zeros
    past its end."""
    spread = offsets[..., None] + np.arange(dtype.itemsize)
    return np.ascontiguousarray(_take(memory, spread)).view(dtype)[..., 0]


def _grid3(depth: int, height: int, width: int, steps: tuple[int, int, int]) -> np.ndarray:
    d, h, w = np.ogrid[:depth, :height, :width]
    return d * steps[0] + h * steps[1] + w * steps[2]


def _starts_3d(
    width: int, height: int, depth: int, pixel: int, row: int, image: int, packed: bool
) -> tuple[np.ndarray, tuple[int, ...]]:
    """Where halveImage3D (``packed``: halveImagePackedPixel3D) starts each output pixel in
    the bytes of its input, stepping as libGLU's pointer steps (its pads computed as if no
    row were padded, its packed slices stepping two images a pixel), and the offsets of
    the pixels it averages from there: (depth, height, width) starts, pixels of ``pixel``
    bytes, rows ``row`` and images ``image`` bytes apart."""
    hw, hh, hd = width // 2, height // 2, depth // 2
    row_pad = row - width * pixel
    if width == 1 and height == 1:  # a column
        step = 2 * image if packed else pixel + row
        return _grid3(hd, 1, 1, (step, 0, 0)), (0, image)
    if height == 1:  # a horizontal slice
        steps = (
            (2 * image * hw, 0, 2 * image)
            if packed
            else (hw * 2 * pixel + row_pad + row, 0, 2 * pixel)
        )
        return _grid3(hd, 1, hw, steps), (0, pixel, image, image + pixel)
    if width == 1:  # a vertical slice
        if packed:
            steps = (2 * image * hh, 2 * image, 0)
        else:
            line = pixel + row_pad + row
            steps = (hh * line + image - width * height * pixel + image, line, 0)
        return _grid3(hd, hh, 1, steps), (0, row, image, image + row)
    line = hw * 2 * pixel + row_pad + row
    image_step = hh * line + image + (0 if packed else image - width * height * pixel)
    box = (0, pixel, row, row + pixel)
    return _grid3(hd, hh, hw, (image_step, line, 2 * pixel)), (*box, *(image + o for o in box))


@np.errstate(over="ignore", invalid="ignore")
def halve_3d(
    memory: np.ndarray,
    fmt: int,
    kind: int,
    size: tuple[int, int, int],
    row: int,
    image: int,
    swapped: bool,
) -> np.ndarray:
    """The next level of a 3D image of ``size`` (width, height, depth) from flat memory
    (rows ``row``, images ``image`` bytes apart), as gluBuild3DMipmapLevelsCore halves it:
    of one slice, the 2D halving (``halve``); else each output pixel the mean of the 8 (of
    a side of 1: 4, of a column: 2) it covers, summed in double, divided, and truncated into
    the type (packed pixels: in float, shoved); ``swapped``: libGLU's swap, which on x86
    converts a float's word by value. The output's elements, tight."""
    width, height, depth = size
    dtype, group = element_type(kind), group_elements(fmt, kind)
    if depth == 1:
        elements = _elements(memory, 0, dtype)
        flat = TypedImage(elements, kind, group, width, height, row)
        return halve(flat, swapped)
    packed = kind in PACKED_TYPES
    starts, taps = _starts_3d(width, height, depth, dtype.itemsize * group, row, image, packed)
    if packed:
        total = _f32(0)
        for tap in taps:
            total = total + _extract(_read_at(memory, starts + tap, dtype), kind)
        return _shove(total / _f32(len(taps)), kind).reshape(-1)
    starts = starts[..., None] + np.arange(group) * dtype.itemsize
    total = 0.0
    for tap in taps:
        if swapped and kind == E.GL_FLOAT:  # (GLfloat) of the word
            values = _read_at(memory, starts + tap, np.dtype(np.uint32)).astype(_f32)
        else:
            values = _read_at(memory, starts + tap, dtype)
        total = total + values.astype(np.float64)
    mean = total / float(len(taps))
    if kind == E.GL_FLOAT:
        return mean.astype(_f32).reshape(-1)
    return _c_truncate(mean, dtype).reshape(-1)


def scale16_3d(image: np.ndarray, width: int, height: int, depth: int) -> np.ndarray:
    """scaleInternal3D: libGLU's (depth, height, width, components) 16-bit image scaled to
    ``width`` x ``height`` x ``depth`` as ``scale16`` scales one (no halving shortcut): each
    box summed in float over the input pixels it covers, slices outermost, each weighted by
    x part * y part * z part."""
    depth_in, height_in, width_in = image.shape[:3]
    z_index, z_part = _steps(depth_in, depth)
    y_index, y_part = _steps(height_in, height)
    x_index, x_part = _steps(width_in, width)
    values = image.astype(_f32)
    total = np.zeros((depth, height, width, image.shape[3]), _f32)
    volume = np.zeros((depth, height, width), _f32)
    for a in range(z_index.shape[1]):
        for b in range(y_index.shape[1]):
            for c in range(x_index.shape[1]):
                part = (x_part[None, None, :, c] * y_part[None, :, b, None]) * z_part[
                    :, a, None, None
                ]
                volume = volume + part
                pixels = values[
                    z_index[:, a, None, None], y_index[None, :, b, None], x_index[None, None, :, c]
                ]
                total = total + pixels * part[..., None]
    mean = (total.astype(np.float64) + 0.5) / volume.astype(np.float64)[..., None]
    return _c_truncate(mean, np.dtype(np.uint16))

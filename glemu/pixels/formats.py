"""GL pixel formats and types, the internal formats of GL 1.1, and the storage llvmpipe gives
each (Mesa 22.3, ``st_format.c``: the first format of each list the driver supports).

A *component kind* names how a value is encoded: ``"u8"``, ``"s8"``, ``"u16"``, ``"s16"``,
``"u32"``, ``"s32"``, ``"f32"`` for GL's array types (the integer ones normalized), and
``("unorm", bits)`` for a field of a packed type or of a packed storage format.
"""

from __future__ import annotations

from typing import NamedTuple

from ..core import enums as E

# Swizzle entries past the components: a constant 0 or 1 (Mesa's MESA_FORMAT_SWIZZLE_ZERO/ONE).
ZERO, ONE = 4, 5

# Each client format: the component each of R, G, B, A takes (Mesa's array-format swizzles).
FORMAT_SWIZZLES: dict[int, tuple[int, int, int, int]] = {
    E.GL_RED: (0, ZERO, ZERO, ONE),
    E.GL_GREEN: (ZERO, 0, ZERO, ONE),
    E.GL_BLUE: (ZERO, ZERO, 0, ONE),
    E.GL_ALPHA: (ZERO, ZERO, ZERO, 0),
    E.GL_RGB: (0, 1, 2, ONE),
    E.GL_BGR: (2, 1, 0, ONE),
    E.GL_RGBA: (0, 1, 2, 3),
    E.GL_BGRA: (2, 1, 0, 3),
    E.GL_LUMINANCE: (0, 0, 0, ONE),
    E.GL_LUMINANCE_ALPHA: (0, 0, 0, 1),
}
FORMAT_COMPONENTS = {
    **{fmt: max(c for c in swizzle if c < ZERO) + 1 for fmt, swizzle in FORMAT_SWIZZLES.items()},
    E.GL_COLOR_INDEX: 1,
    E.GL_STENCIL_INDEX: 1,
    E.GL_DEPTH_COMPONENT: 1,
}

# GL's array types: their component kind.
ARRAY_TYPES = {
    E.GL_UNSIGNED_BYTE: "u8",
    E.GL_BYTE: "s8",
    E.GL_UNSIGNED_SHORT: "u16",
    E.GL_SHORT: "s16",
    E.GL_UNSIGNED_INT: "u32",
    E.GL_INT: "s32",
    E.GL_FLOAT: "f32",
}


class PackedType(NamedTuple):
    """A packed pixel type (GL 2.1 table 3.8): its word size in bits, the width of each
    component in the format's order, whether the first component is in the low bits
    (``_REV``), and the formats it may be used with."""

    word_bits: int
    widths: tuple[int, ...]
    reversed: bool
    formats: frozenset[int]

    def shifts(self) -> tuple[int, ...]:
        """Each component's lowest bit in the word."""
        if self.reversed:
            return tuple(sum(self.widths[:i]) for i in range(len(self.widths)))
        return tuple(self.word_bits - sum(self.widths[: i + 1]) for i in range(len(self.widths)))


_RGB = frozenset({E.GL_RGB})
_RGBA = frozenset({E.GL_RGBA, E.GL_BGRA})
PACKED_TYPES: dict[int, PackedType] = {
    E.GL_UNSIGNED_BYTE_3_3_2: PackedType(8, (3, 3, 2), False, _RGB),
    E.GL_UNSIGNED_BYTE_2_3_3_REV: PackedType(8, (3, 3, 2), True, _RGB),
    E.GL_UNSIGNED_SHORT_5_6_5: PackedType(16, (5, 6, 5), False, _RGB),
    E.GL_UNSIGNED_SHORT_5_6_5_REV: PackedType(16, (5, 6, 5), True, _RGB),
    E.GL_UNSIGNED_SHORT_4_4_4_4: PackedType(16, (4, 4, 4, 4), False, _RGBA),
    E.GL_UNSIGNED_SHORT_4_4_4_4_REV: PackedType(16, (4, 4, 4, 4), True, _RGBA),
    E.GL_UNSIGNED_SHORT_5_5_5_1: PackedType(16, (5, 5, 5, 1), False, _RGBA),
    E.GL_UNSIGNED_SHORT_1_5_5_5_REV: PackedType(16, (5, 5, 5, 1), True, _RGBA),
    E.GL_UNSIGNED_INT_8_8_8_8: PackedType(32, (8, 8, 8, 8), False, _RGBA),
    E.GL_UNSIGNED_INT_8_8_8_8_REV: PackedType(32, (8, 8, 8, 8), True, _RGBA),
    E.GL_UNSIGNED_INT_10_10_10_2: PackedType(32, (10, 10, 10, 2), False, _RGBA),
    E.GL_UNSIGNED_INT_2_10_10_10_REV: PackedType(32, (10, 10, 10, 2), True, _RGBA),
}

# Mesa's formats and types beyond GL 1.2 that glTexImage accepts (GL_RG, integer formats,
# GL_HALF_FLOAT, ...) are GL_INVALID_ENUM here: glemu is GL 1.x.
_TYPES = frozenset({*ARRAY_TYPES, *PACKED_TYPES, E.GL_BITMAP})
_INDEX_FORMATS = frozenset({E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX})


def bytes_per_pixel(fmt: int, kind: int) -> int:
    """The bytes of one pixel (GL_BITMAP's are bits: 0 here)."""
    if kind == E.GL_BITMAP:
        return 0
    packed = PACKED_TYPES.get(kind)
    if packed is not None:
        return packed.word_bits // 8
    return FORMAT_COMPONENTS[fmt] * int(ARRAY_TYPES[kind][1:]) // 8


# _mesa_bytes_per_pixel's formats of GL 1.x (its _mesa_components_in_format: GL_INTENSITY
# among them) and the formats it sizes each packed type for (GL_BGR with the 5-6-5 and
# 3-3-2 types, GL_RGB with the 32-bit ones, which glTexImage's checks refuse).
_SIZED_FORMATS = frozenset(
    {
        E.GL_COLOR_INDEX, E.GL_STENCIL_INDEX, E.GL_DEPTH_COMPONENT, E.GL_RED, E.GL_GREEN,
        E.GL_BLUE, E.GL_ALPHA, E.GL_LUMINANCE, E.GL_INTENSITY, E.GL_LUMINANCE_ALPHA,
        E.GL_RGB, E.GL_BGR, E.GL_RGBA, E.GL_BGRA,
    }
)  # fmt: skip
_RGB_BGR, _RGBA_BGRA = frozenset({E.GL_RGB, E.GL_BGR}), frozenset({E.GL_RGBA, E.GL_BGRA})
_SIZED_PACKED = {
    **dict.fromkeys(
        (E.GL_UNSIGNED_BYTE_3_3_2, E.GL_UNSIGNED_BYTE_2_3_3_REV, E.GL_UNSIGNED_SHORT_5_6_5,
         E.GL_UNSIGNED_SHORT_5_6_5_REV), _RGB_BGR,
    ),
    **dict.fromkeys(
        (E.GL_UNSIGNED_SHORT_4_4_4_4, E.GL_UNSIGNED_SHORT_4_4_4_4_REV,
         E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV), _RGBA_BGRA,
    ),
    **dict.fromkeys(
        (E.GL_UNSIGNED_INT_8_8_8_8, E.GL_UNSIGNED_INT_8_8_8_8_REV,
         E.GL_UNSIGNED_INT_10_10_10_2, E.GL_UNSIGNED_INT_2_10_10_10_REV),
        _RGBA_BGRA | {E.GL_RGB},
    ),
}  # fmt: skip


def mesa_sizes(fmt: int, kind: int) -> bool:
    """Whether Mesa's ``_mesa_bytes_per_pixel`` gives ``fmt``/``kind`` pixels a size (what
    a display list's copy of an image is made by), looser than ``format_type_error``."""
    if fmt not in _SIZED_FORMATS:
        return False
    packed = _SIZED_PACKED.get(kind)
    if packed is not None:
        return fmt in packed
    return kind == E.GL_BITMAP or kind in _TYPES


def format_type_error(fmt: int, kind: int) -> int:
    """Mesa's ``_mesa_error_check_format_and_type`` for GL 1.x's formats and types (what
    glTexImage, glDrawPixels and glReadPixels check first), or GL_NO_ERROR: a packed type
    with a format it does not take is GL_INVALID_OPERATION (an unknown format included);
    an unknown format or type, or GL_BITMAP with a non-index format, GL_INVALID_ENUM."""
    packed = PACKED_TYPES.get(kind)
    if packed is not None and fmt not in packed.formats:
        return E.GL_INVALID_OPERATION
    if kind not in _TYPES or fmt not in FORMAT_COMPONENTS:
        return E.GL_INVALID_ENUM
    if kind == E.GL_BITMAP and fmt not in _INDEX_FORMATS:
        return E.GL_INVALID_ENUM
    return E.GL_NO_ERROR


def teximage_format_error(internal_base: int, fmt: int, kind: int) -> int:
    """The error Mesa's glTexImage/glTexSubImage gives a client format and type for a
    texture of base format ``internal_base`` (measured, Mesa 22.3), or GL_NO_ERROR:
    ``format_type_error``'s, then GL_INVALID_OPERATION for data whose kind (color, color
    index, depth, stencil) the texture cannot take."""
    error = format_type_error(fmt, kind)
    if error != E.GL_NO_ERROR:
        return error
    depth_texture = internal_base == E.GL_DEPTH_COMPONENT
    if fmt == E.GL_STENCIL_INDEX or (fmt == E.GL_DEPTH_COMPONENT) != depth_texture:
        return E.GL_INVALID_OPERATION
    if fmt == E.GL_COLOR_INDEX and depth_texture:
        return E.GL_INVALID_OPERATION
    return E.GL_NO_ERROR


# -- storage formats --------------------------------------------------------------------


class StorageFormat(NamedTuple):
    """A format llvmpipe stores texels in: the base format it holds, the kind of each of its
    channels (RGBA formats have four, X channels included; L, A and I one; LA two) and
    whether an X channel stands in for alpha."""

    name: str
    base: int
    kinds: tuple
    padded: bool = False

    @property
    def bits(self) -> int:
        """The widest channel's bits."""
        return max(k[1] if isinstance(k, tuple) else int(k[1:]) for k in self.kinds)

    @property
    def texel_bytes(self) -> int:
        """The bytes of one texel (gallium's block size)."""
        return sum(k[1] if isinstance(k, tuple) else int(k[1:]) for k in self.kinds) // 8

    @property
    def array(self) -> bool:
        """An array format (whole bytes per channel), as Mesa's conversions tell them."""
        return all(isinstance(k, str) for k in self.kinds)


def _unorm(*bits: int) -> tuple:
    return tuple(("unorm", b) for b in bits)


def _formats(*formats: StorageFormat) -> dict[str, StorageFormat]:
    return {f.name: f for f in formats}


_L, _A, _LA, _I = E.GL_LUMINANCE, E.GL_ALPHA, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY
_D = E.GL_DEPTH_COMPONENT
STORAGE = _formats(
    StorageFormat("R8G8B8A8_UNORM", E.GL_RGBA, ("u8",) * 4),
    StorageFormat("R8G8B8X8_UNORM", E.GL_RGB, ("u8",) * 4, True),
    StorageFormat("R16G16B16A16_UNORM", E.GL_RGBA, ("u16",) * 4),
    StorageFormat("R16G16B16X16_UNORM", E.GL_RGB, ("u16",) * 4, True),
    StorageFormat("L8_UNORM", _L, ("u8",)),
    StorageFormat("A8_UNORM", _A, ("u8",)),
    StorageFormat("I8_UNORM", _I, ("u8",)),
    StorageFormat("L8A8_UNORM", _LA, ("u8", "u8")),
    StorageFormat("L16_UNORM", _L, ("u16",)),
    StorageFormat("A16_UNORM", _A, ("u16",)),
    StorageFormat("I16_UNORM", _I, ("u16",)),
    StorageFormat("L16A16_UNORM", _LA, ("u16", "u16")),
    StorageFormat("L4A4_UNORM", _LA, _unorm(4, 4)),
    StorageFormat("B4G4R4A4_UNORM", E.GL_RGBA, _unorm(4, 4, 4, 4)),
    StorageFormat("B4G4R4X4_UNORM", E.GL_RGB, _unorm(4, 4, 4, 4), True),
    StorageFormat("B5G5R5A1_UNORM", E.GL_RGBA, _unorm(5, 5, 5, 1)),
    StorageFormat("B5G5R5X1_UNORM", E.GL_RGB, _unorm(5, 5, 5, 1), True),
    StorageFormat("B5G6R5_UNORM", E.GL_RGB, _unorm(5, 6, 5)),
    StorageFormat("B2G3R3_UNORM", E.GL_RGB, _unorm(3, 3, 2)),
    StorageFormat("R10G10B10A2_UNORM", E.GL_RGBA, _unorm(10, 10, 10, 2)),
    StorageFormat("R10G10B10X2_UNORM", E.GL_RGB, _unorm(10, 10, 10, 2), True),
    # Depth textures' (glemu.pixels.depth): their codes in the first channel.
    StorageFormat("Z16_UNORM", E.GL_DEPTH_COMPONENT, ("u16",)),
    StorageFormat("Z24X8_UNORM", E.GL_DEPTH_COMPONENT, _unorm(24, 8), True),
    StorageFormat("Z32_UNORM", E.GL_DEPTH_COMPONENT, ("u32",)),
)

# Each internal format of GL 1.1, and the depth formats of GL 1.4: its base format and the
# storage format_map's list gives it on llvmpipe (the *_SIZE queries of every one measured).
_INTERNAL: dict[int, tuple[int, str]] = {
    **dict.fromkeys((1, _L, E.GL_LUMINANCE4, E.GL_LUMINANCE8), (_L, "L8_UNORM")),
    **dict.fromkeys((E.GL_LUMINANCE12, E.GL_LUMINANCE16), (_L, "L16_UNORM")),
    **dict.fromkeys((_A, E.GL_ALPHA4, E.GL_ALPHA8), (_A, "A8_UNORM")),
    **dict.fromkeys((E.GL_ALPHA12, E.GL_ALPHA16), (_A, "A16_UNORM")),
    **dict.fromkeys((_I, E.GL_INTENSITY4, E.GL_INTENSITY8), (_I, "I8_UNORM")),
    **dict.fromkeys((E.GL_INTENSITY12, E.GL_INTENSITY16), (_I, "I16_UNORM")),
    **dict.fromkeys((2, _LA, E.GL_LUMINANCE6_ALPHA2, E.GL_LUMINANCE8_ALPHA8), (_LA, "L8A8_UNORM")),
    E.GL_LUMINANCE4_ALPHA4: (_LA, "L4A4_UNORM"),
    **dict.fromkeys(
        (E.GL_LUMINANCE12_ALPHA4, E.GL_LUMINANCE12_ALPHA12, E.GL_LUMINANCE16_ALPHA16),
        (_LA, "L16A16_UNORM"),
    ),
    **dict.fromkeys((3, E.GL_RGB, E.GL_RGB8), (E.GL_RGB, "R8G8B8X8_UNORM")),
    E.GL_R3_G3_B2: (E.GL_RGB, "B2G3R3_UNORM"),
    E.GL_RGB4: (E.GL_RGB, "B4G4R4X4_UNORM"),
    E.GL_RGB5: (E.GL_RGB, "B5G5R5X1_UNORM"),
    E.GL_RGB10: (E.GL_RGB, "R10G10B10X2_UNORM"),
    **dict.fromkeys((E.GL_RGB12, E.GL_RGB16), (E.GL_RGB, "R16G16B16X16_UNORM")),
    **dict.fromkeys((4, E.GL_RGBA, E.GL_RGBA8), (E.GL_RGBA, "R8G8B8A8_UNORM")),
    **dict.fromkeys((E.GL_RGBA2, E.GL_RGBA4), (E.GL_RGBA, "B4G4R4A4_UNORM")),
    E.GL_RGB5_A1: (E.GL_RGBA, "B5G5R5A1_UNORM"),
    E.GL_RGB10_A2: (E.GL_RGBA, "R10G10B10A2_UNORM"),
    **dict.fromkeys((E.GL_RGBA12, E.GL_RGBA16), (E.GL_RGBA, "R16G16B16A16_UNORM")),
    **dict.fromkeys((_D, E.GL_DEPTH_COMPONENT24), (_D, "Z24X8_UNORM")),
    E.GL_DEPTH_COMPONENT16: (_D, "Z16_UNORM"),
    E.GL_DEPTH_COMPONENT32: (_D, "Z32_UNORM"),
}
INTERNAL_FORMATS = frozenset(_INTERNAL)
COLOR_INTERNAL_FORMATS = frozenset(i for i, (base, _) in _INTERNAL.items() if base != _D)

# st_ChooseTextureFormat: an unsized internal format takes the storage that matches the
# client's format and (unsigned) type exactly, when llvmpipe samples one and its base is
# the internal format (measured: GL_RGBA with GL_UNSIGNED_SHORT data is stored in 16 bits,
# GL_RGB with GL_UNSIGNED_SHORT_5_6_5 in 5/6/5, GL_DEPTH_COMPONENT with GL_UNSIGNED_SHORT
# in 16 bits; not under GL_UNPACK_SWAP_BYTES).
_UNSIZED = frozenset({_L, _A, _LA, _I, E.GL_RGB, E.GL_RGBA, _D})
_MATCHING: dict[tuple[int, int], str] = {
    (_D, E.GL_UNSIGNED_SHORT): "Z16_UNORM",
    (_D, E.GL_UNSIGNED_INT): "Z32_UNORM",
    (E.GL_RGBA, E.GL_UNSIGNED_SHORT): "R16G16B16A16_UNORM",
    (_L, E.GL_UNSIGNED_SHORT): "L16_UNORM",
    (_A, E.GL_UNSIGNED_SHORT): "A16_UNORM",
    (_LA, E.GL_UNSIGNED_SHORT): "L16A16_UNORM",
    **dict.fromkeys(
        ((E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5), (E.GL_RGB, E.GL_UNSIGNED_SHORT_5_6_5_REV)),
        "B5G6R5_UNORM",
    ),
    **dict.fromkeys(
        ((E.GL_RGB, E.GL_UNSIGNED_BYTE_3_3_2), (E.GL_RGB, E.GL_UNSIGNED_BYTE_2_3_3_REV)),
        "B2G3R3_UNORM",
    ),
    **{
        (fmt, kind): name
        for fmt in (E.GL_RGBA, E.GL_BGRA)
        for kind, name in (
            (E.GL_UNSIGNED_SHORT_4_4_4_4, "B4G4R4A4_UNORM"),
            (E.GL_UNSIGNED_SHORT_4_4_4_4_REV, "B4G4R4A4_UNORM"),
            (E.GL_UNSIGNED_SHORT_1_5_5_5_REV, "B5G5R5A1_UNORM"),
            (E.GL_UNSIGNED_INT_10_10_10_2, "R10G10B10A2_UNORM"),
            (E.GL_UNSIGNED_INT_2_10_10_10_REV, "R10G10B10A2_UNORM"),
        )
    },
}
# ... and two types pick a sized format for GL_RGB and GL_RGBA whatever the format.
_TYPE_SIZED = {
    (E.GL_UNSIGNED_INT_2_10_10_10_REV, E.GL_RGB): E.GL_RGB10,
    (E.GL_UNSIGNED_INT_2_10_10_10_REV, E.GL_RGBA): E.GL_RGB10_A2,
    (E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_RGB): E.GL_RGB5,
    (E.GL_UNSIGNED_SHORT_5_5_5_1, E.GL_RGBA): E.GL_RGB5_A1,
}


def internal_base(internal: int) -> int | None:
    """The base format of a GL 1.1 internal format (1, 2, 3, 4 included), None for another."""
    entry = _INTERNAL.get(internal)
    return None if entry is None else entry[0]


def choose_storage(internal: int, fmt: int, kind: int, swap_bytes: bool) -> StorageFormat:
    """The storage llvmpipe gives a glTexImage of ``internal`` from ``fmt``/``kind`` data."""
    internal = _TYPE_SIZED.get((kind, internal), internal)
    if internal in _UNSIZED and not swap_bytes:
        name = _MATCHING.get((fmt, kind))
        if name is not None and STORAGE[name].base == internal:
            return STORAGE[name]
    return STORAGE[_INTERNAL[internal][1]]


# GL_TEXTURE_{RED,GREEN,BLUE,ALPHA,LUMINANCE,INTENSITY}_SIZE: the storage's channel bits,
# in the channels its base format has.
SIZE_QUERIES = (
    E.GL_TEXTURE_RED_SIZE,
    E.GL_TEXTURE_GREEN_SIZE,
    E.GL_TEXTURE_BLUE_SIZE,
    E.GL_TEXTURE_ALPHA_SIZE,
    E.GL_TEXTURE_LUMINANCE_SIZE,
    E.GL_TEXTURE_INTENSITY_SIZE,
)
# Which query each channel of a storage of each base answers.
_CHANNEL_QUERIES = {
    E.GL_RGBA: (0, 1, 2, 3),
    E.GL_RGB: (0, 1, 2),
    _L: (4,),
    _A: (3,),
    _I: (5,),
    _LA: (4, 3),
    _D: (),  # GL_TEXTURE_DEPTH_SIZE instead (``depth_size``)
}


def depth_size(storage: StorageFormat) -> int:
    """GL_TEXTURE_DEPTH_SIZE of a level in ``storage``: its depth bits, 0 for a color one."""
    return storage.bits if storage.base == _D else 0


def channel_sizes(storage: StorageFormat) -> tuple[int, ...]:
    """The six *_SIZE values of a level in ``storage`` (SIZE_QUERIES' order)."""
    sizes = [0] * 6
    for query, kind in zip(_CHANNEL_QUERIES[storage.base], storage.kinds, strict=False):
        sizes[query] = kind[1] if isinstance(kind, tuple) else int(kind[1:])
    return tuple(sizes)

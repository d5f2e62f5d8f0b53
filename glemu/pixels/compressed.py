"""Compressed texture images (GL 1.3, EXT_texture_compression_s3tc, EXT_texture_compression_latc,
ETC2 RGB8, RGBA8 and punch-through alpha) as Mesa 22.3 llvmpipe keeps them: the client's 4 x 4
blocks as given (``CompressedLevel.blocks``, what glGetCompressedTexImage returns) and their
texels decoded once, as llvmpipe's sampler decodes them (``lp_bld_format_s3tc.c``; ETC2, which
llvmpipe does not sample, as the state tracker decodes it on upload, ``texcompress_etc.c``),
into the storage codes the sampler reads.

Decoding, measured on OSMesa (random blocks, NEAREST and GL_CLAMP draws and glGetTexImage):
the 4-color palette is ``c0 + floor(85 * (c1 - c0) / 256)`` and ``c0 + floor(85 * (c1 - c0) /
128)`` (``lp_build_lerp23``), not the 2/3-1/3 of the specification; the 3-color one's middle
entry rounds up (``pavgb``); DXT5/LATC interpolation weights are ``(2331 * k) >> 6`` (7
steps) and ``(3264 * k) >> 6`` (5 steps) over 256. glGetTexImage reads the same texels but
for LATC2, which Mesa reads back through ``util_format``'s exact-division decoder.

Uncompressed data stored into a compressed format (glTexImage with GL_COMPRESSED_RGB & co. or
a specific format, glTexSubImage, the copies, GL_GENERATE_MIPMAP's levels) is encoded as
Mesa's texstore encodes it: the libtxc_dxtn encoder of ``util/format/texcompress_s3tc_tmp.h``
and the RGTC one of ``util/texcompress_rgtc_tmp.h`` (``encode_blocks``), byte for byte for
images 4 or more texels wide (narrower ones: ``narrow-image-compressed-from-memory-past-it``).
"""

from __future__ import annotations

from typing import NamedTuple

import numba
import numpy as np

from ..core import enums as E
from . import convert
from .formats import FORMAT_SWIZZLES, PACKED_TYPES, STORAGE, StorageFormat
from .teximage import StoredLevel, get_values

# The extensions' enums (glemu's enums are GL 1.5's).
GL_RGB_S3TC, GL_RGB4_S3TC, GL_RGBA_S3TC, GL_RGBA4_S3TC = 0x83A0, 0x83A1, 0x83A2, 0x83A3
DXT1, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
_LATC1, _LATC2 = 0x8C70, 0x8C72  # GL_COMPRESSED_LUMINANCE(_ALPHA)_LATC1/2_EXT
ETC2_RGB8, ETC2_RGBA8, ETC2_PUNCH = 0x9274, 0x9278, 0x9276  # GL_COMPRESSED_RGB8_ETC2 & co.


class CompressedFormat(NamedTuple):
    """A compressed format: its GL enum (what GL_TEXTURE_INTERNAL_FORMAT reports), bytes per
    4 x 4 block, base format, the storage its decoded texels are kept in, the six *_SIZE
    values Mesa reports (``formats.SIZE_QUERIES``' order) and its block layout: ``dxt1``
    (a color block), ``dxt1a`` (one whose 3-color mode's black is transparent), ``dxt3`` (an
    explicit 4-bit alpha block, then a color block), ``dxt5`` (an interpolated alpha block,
    then a color block), ``latc1`` and ``latc2`` (one or two interpolated 8-bit channels)."""

    enum: int
    block_bytes: int
    base: int
    storage: StorageFormat
    sizes: tuple[int, ...]
    layout: str


FORMATS: dict[int, CompressedFormat] = {
    f.enum: f
    for f in (
        CompressedFormat(
            DXT1, 8, E.GL_RGB, STORAGE["R8G8B8X8_UNORM"],
            (4, 4, 4, 0, 0, 0), "dxt1",
        ),
        CompressedFormat(
            DXT1_RGBA, 8, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"],
            (4, 4, 4, 4, 0, 0), "dxt1a",
        ),
        CompressedFormat(
            DXT3, 16, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"],
            (4, 4, 4, 4, 0, 0), "dxt3",
        ),
        CompressedFormat(
            DXT5, 16, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"],
            (4, 4, 4, 4, 0, 0), "dxt5",
        ),
        CompressedFormat(
            _LATC1, 8, E.GL_LUMINANCE, STORAGE["L8_UNORM"], (0, 0, 0, 0, 8, 0), "latc1"
        ),
        CompressedFormat(
            _LATC2, 16, E.GL_LUMINANCE_ALPHA, STORAGE["L8A8_UNORM"], (0, 0, 0, 8, 8, 0),
            "latc2",
        ),
        CompressedFormat(
            ETC2_RGB8, 8, E.GL_RGB, STORAGE["R8G8B8X8_UNORM"], (8, 8, 8, 0, 0, 0), "etc2",
        ),
        CompressedFormat(
            ETC2_RGBA8, 16, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"], (8, 8, 8, 8, 0, 0),
            "etc2_eac",
        ),
        CompressedFormat(
            ETC2_PUNCH, 8, E.GL_RGBA, STORAGE["R8G8B8A8_UNORM"], (8, 8, 8, 1, 0, 0),
            "etc2_punch",
        ),
    )
}  # fmt: skip

# GL_S3_s3tc's internal formats: names of DXT1 and DXT3 (st_format.c's lists).
ALIASES = {
    GL_RGB_S3TC: DXT1,
    GL_RGB4_S3TC: DXT1,
    GL_RGBA_S3TC: DXT3,
    GL_RGBA4_S3TC: DXT3,
}

# The generic compressed internal formats: the format llvmpipe takes for each (st_format.c:
# the first of its list the driver samples; measured), or for A and I, which have no
# compressed format, the uncompressed one (then GL_TEXTURE_INTERNAL_FORMAT reports the base
# format, texparam.c). On 1D targets every one is its base format (st_ChooseTextureFormat).
GENERIC: dict[int, tuple[int, int]] = {
    E.GL_COMPRESSED_RGB: (E.GL_RGB, DXT1),
    E.GL_COMPRESSED_RGBA: (E.GL_RGBA, DXT5),
    E.GL_COMPRESSED_LUMINANCE: (E.GL_LUMINANCE, _LATC1),
    E.GL_COMPRESSED_LUMINANCE_ALPHA: (E.GL_LUMINANCE_ALPHA, _LATC2),
    E.GL_COMPRESSED_ALPHA: (E.GL_ALPHA, E.GL_ALPHA),
    E.GL_COMPRESSED_INTENSITY: (E.GL_INTENSITY, E.GL_INTENSITY),
}

# GL_COMPRESSED_TEXTURE_FORMATS, llvmpipe's list as it is (measured): FXT1 RGB and RGBA,
# DXT1 RGB, DXT3, DXT5, then ETC2 RGB8, RGBA8, R11, RG11, signed R11, signed RG11 and
# RGB8 with punch-through alpha. glemu takes all but FXT1 and the R11/RG11 ones (GL 3.0's
# red and red-green base formats), which are GL_INVALID_ENUM (ARCHITECTURE.md, "Not built
# yet").
LISTED = (
    0x86B0, 0x86B1, DXT1, DXT3, DXT5, 0x9274, 0x9278, 0x9270, 0x9272, 0x9271, 0x9273, 0x9276,
)  # fmt: skip


def compressed_format(internal: int) -> CompressedFormat | None:
    """The compressed format an internal format names (an alias included), else None."""
    return FORMATS.get(ALIASES.get(internal, internal))


def blocks_across(width: int, height: int) -> tuple[int, int]:
    return (width + 3) // 4, (height + 3) // 4


def image_size(fmt: CompressedFormat, width: int, height: int) -> int:
    """The bytes of a width x height image (Mesa's _mesa_format_image_size)."""
    across, down = blocks_across(width, height)
    return across * down * fmt.block_bytes


# -- decoding ---------------------------------------------------------------------------


def _expand_565(c: np.ndarray) -> np.ndarray:
    r = ((c >> 8) & 0xF8) | ((c >> 13) & 7)
    g = ((c >> 3) & 0xFC) | ((c >> 9) & 3)
    b = ((c << 3) & 0xF8) | ((c >> 2) & 7)
    return np.stack([r, g, b], -1)


def _words(blocks: np.ndarray, start: int, count: int) -> np.ndarray:
    """Little-endian words of ``count`` bytes from byte ``start`` of each block (int64)."""
    b = blocks[:, start : start + count].astype(np.int64)
    return sum(b[:, k] << (8 * k) for k in range(count))


def _color_texels(blocks: np.ndarray, layout: str) -> np.ndarray:
    """(blocks, 16, 4) RGBA of the color half of DXT blocks (lp_build_lerp23's palette)."""
    c0, c1 = _words(blocks, 0, 2), _words(blocks, 2, 2)
    e0, e1 = _expand_565(c0), _expand_565(c1)
    delta = e1 - e0
    four = c0 > c1 if layout in ("dxt1", "dxt1a") else np.ones(len(blocks), bool)
    palette = np.zeros((len(blocks), 4, 4), np.int64)
    palette[..., 3] = 255
    palette[:, 0, :3], palette[:, 1, :3] = e0, e1
    palette[:, 2, :3] = np.where(four[:, None], e0 + (85 * delta >> 8), (e0 + e1 + 1) >> 1)
    palette[:, 3, :3] = np.where(four[:, None], e0 + (85 * delta >> 7), 0)
    if layout == "dxt1a":
        palette[:, 3, 3] = np.where(four, 255, 0)
    codes = (_words(blocks, 4, 4)[:, None] >> (2 * np.arange(16))) & 3
    return np.take_along_axis(palette, codes[:, :, None], 1)


def _channel_texels(blocks: np.ndarray, start: int, exact: bool) -> np.ndarray:
    """(blocks, 16) values of the interpolated 8-bit channel at byte ``start`` (DXT5's alpha,
    LATC's L and A): llvmpipe's weights, or util_format's exact division (``exact``)."""
    a0 = blocks[:, start : start + 1].astype(np.int64)
    a1 = blocks[:, start + 1 : start + 2].astype(np.int64)
    code = (_words(blocks, start + 2, 6)[:, None] >> (3 * np.arange(16))) & 7
    seven = a0 > a1
    if exact:
        interp = np.where(
            seven,
            (a0 * (8 - code) + a1 * (code - 1)) // 7,
            (a0 * (6 - code) + a1 * (code - 1)) // 5,
        )
    else:
        weight = np.where(seven, (2331 * (code - 1)) >> 6, (3264 * (code - 1)) >> 6)
        interp = a0 + ((a1 - a0) * weight >> 8)
    value = np.where(code > 1, interp, np.where(code == 0, a0, a1))
    value = np.where(~seven & (code == 6), 0, value)
    return np.where(~seven & (code == 7), 255, value)


def _block_texels(fmt: CompressedFormat, blocks: np.ndarray, exact: bool) -> np.ndarray:
    """(blocks, 16, channels) storage codes of whole blocks, texels in row order."""
    if fmt.layout.startswith("etc2"):
        rgba = np.zeros((len(blocks), 16, 4), np.int64)
        _etc2_blocks(np.ascontiguousarray(blocks), _ETC2_LAYOUTS[fmt.layout], rgba)
        return rgba
    if fmt.layout.startswith("dxt"):
        rgba = _color_texels(blocks[:, -8:], fmt.layout)
        if fmt.layout == "dxt3":
            rgba[..., 3] = ((_words(blocks, 0, 8)[:, None] >> (4 * np.arange(16))) & 15) * 17
        elif fmt.layout == "dxt5":
            rgba[..., 3] = _channel_texels(blocks, 0, False)
        return rgba
    return np.stack(
        [_channel_texels(blocks, 8 * k, exact) for k in range(fmt.block_bytes // 8)], -1
    )


def decode(
    fmt: CompressedFormat, blocks: np.ndarray, width: int, height: int, exact: bool = False
) -> np.ndarray:
    """The (height, width, channels) int64 codes of an image's flat block bytes."""
    across, down = blocks_across(width, height)
    texels = _block_texels(fmt, blocks.reshape(across * down, fmt.block_bytes), exact)
    channels = texels.shape[-1]
    image = texels.reshape(down, across, 4, 4, channels).transpose(0, 2, 1, 3, 4)
    return image.reshape(down * 4, across * 4, channels)[:height, :width].copy()


class CompressedLevel(StoredLevel):
    """A compressed texture image: a StoredLevel of the decoded texels that also keeps the
    format and the image's block bytes (flat uint8, row of blocks after row). ``internal``
    is the internal format as the program named it (a generic one, an alias, or the
    format's enum), which completeness and glCompressedTexSubImage compare, as Mesa's
    InternalFormat; GL_TEXTURE_INTERNAL_FORMAT reports the format's enum (``reported``)."""

    format: CompressedFormat
    blocks: np.ndarray

    def __new__(
        cls, fmt: CompressedFormat, width: int, height: int, blocks: np.ndarray,
        given: int | None = None,
    ) -> CompressedLevel:  # fmt: skip
        codes = _sampled_codes(fmt, blocks, width, height)
        level = super().__new__(cls, given or fmt.enum, fmt.base, fmt.storage, codes)
        level.format = fmt
        level.blocks = blocks
        return level

    @classmethod
    def proxy(
        cls, fmt: CompressedFormat, width: int, height: int, given: int | None = None
    ) -> CompressedLevel:
        """What a proxy records: sizes and format, no texels (``teximage.proxy_level``)."""
        channels = len(fmt.storage.kinds)
        codes = np.broadcast_to(np.zeros(1, np.int64), (height, width, channels))
        level = StoredLevel.__new__(cls, given or fmt.enum, fmt.base, fmt.storage, codes)
        level.format = fmt
        level.blocks = np.zeros(0, np.uint8)
        return level

    def sizes(self) -> tuple[int, ...]:
        return self.format.sizes

    def image_size(self) -> int:
        return self.blocks.size

    def eight_bit(self) -> np.ndarray:
        """The (height, width, channels) 8-bit image glGetTexImage gives of the level in its
        base format (GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA), which Mesa's
        mipmap generation filters (``generate_mipmap_compressed``)."""
        if self.format.layout == "latc2":
            return decode(self.format, self.blocks, self.width, self.height, exact=True)
        return self.codes[..., :3] if self.base == E.GL_RGB else self.codes

    def read_back(self) -> StoredLevel:
        """The texels glGetTexImage reads: the sampler's (DXT1's as RGBA8 data: Mesa decodes
        into an RGBA8 image, so a 10-bit type gets its 8 bits replicated), but LATC2's, which
        Mesa decodes in software (``get_tex_rgba_compressed``: util_format's exact-division
        decoder) into an RGBA float image (L, 0, 0, A) that it then converts as float data
        (measured: its floats are c / 255, not the c * (1 / 255) of an 8-bit storage)."""
        if self.format.layout == "dxt1":  # read from RGBA8, as Mesa's blit decodes into it
            return StoredLevel(self.internal, self.base, STORAGE["R8G8B8A8_UNORM"], self.codes)
        if self.format.layout != "latc2":
            return self
        la = decode(self.format, self.blocks, self.width, self.height, exact=True)
        rgba = np.zeros((self.height, self.width, 4), np.float32)
        rgba[..., 0], rgba[..., 3] = la[..., 0], la[..., 1]
        return StoredLevel(self.internal, E.GL_RGBA, _FLOAT_RGBA, rgba / np.float32(255))

    def _region(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """The (rows, columns, bytes) view of the blocks of a region at (x, y), both
        multiples of 4 (its sizes too, or reaching the image's edge)."""
        across = blocks_across(self.width, self.height)[0]
        sub_across, sub_down = blocks_across(width, height)
        mine = self.blocks.reshape(-1, across, self.format.block_bytes)
        return mine[y // 4 : y // 4 + sub_down, x // 4 : x // 4 + sub_across]

    def region_blocks(self, x: int, y: int, width: int, height: int) -> np.ndarray:
        """A copy of the region's block bytes, flat."""
        return self._region(x, y, width, height).reshape(-1).copy()

    def write_blocks(self, x: int, y: int, width: int, height: int, data: np.ndarray) -> None:
        """glCompressedTexSubImage: the flat block bytes of a region put in, decoded."""
        region = self._region(x, y, width, height)
        region[...] = data.reshape(region.shape)
        self.codes[...] = _sampled_codes(self.format, self.blocks, self.width, self.height)


def blit_words(level: CompressedLevel, fmt: int, kind: int) -> np.ndarray | None:
    """glGetTexImage of a level Mesa reads back by a blit (all but LATC2) into a packed
    type: the texels (as ``get_values`` reads them in GL_RGBA) written as llvmpipe writes
    a render target of the type's fields (``convert.render_target_codes``: 8 bits to 5
    truncated, measured), then packed; None for another type."""
    packed = PACKED_TYPES.get(kind)
    if packed is None or level.format.layout == "latc2":
        return None
    rgba = get_values(level.read_back(), E.GL_RGBA, E.GL_UNSIGNED_BYTE).astype(np.int64)
    swizzle = FORMAT_SWIZZLES[fmt]
    order = [swizzle.index(i) for i in range(len(packed.widths))]
    colors = rgba[..., order]
    kinds = tuple(("unorm", w) for w in packed.widths)
    if max(packed.widths) > 8:  # a 16-bit blend takes the sampler's floats
        colors = convert.to_float(colors, "u8")
    codes = convert.render_target_codes(colors, kinds)
    word = np.zeros(codes.shape[:2], np.int64)
    for j, shift in enumerate(packed.shifts()):
        word |= codes[..., j] << shift
    return word.astype(f"u{packed.word_bits // 8}")


def reported(level: StoredLevel) -> int:
    """GL_TEXTURE_INTERNAL_FORMAT (texparam.c): a compressed level's format, the base format
    of a generic one stored uncompressed, else the internal format as given."""
    if isinstance(level, CompressedLevel):
        return level.format.enum
    generic = GENERIC.get(level.internal)
    return level.internal if generic is None else generic[0]


def next_level(level: CompressedLevel, image: np.ndarray) -> tuple[CompressedLevel, np.ndarray]:
    """GL_GENERATE_MIPMAP's next level of a compressed one, as Mesa's
    ``generate_mipmap_compressed`` makes it: the 8-bit ``image`` of the level before
    (``eight_bit``, then each filtered one) box-filtered with truncation (``do_row``:
    ``(a + b + c + d) / 4``; one row or column of a side that stays 1), then encoded. The
    level and the filtered image, which the level after it is made of."""
    height, width = image.shape[:2]
    rows = np.arange(max(height // 2, 1)) * (2 if height > 1 else 1)
    columns = np.arange(max(width // 2, 1)) * (2 if width > 1 else 1)
    below = rows + (1 if height > 1 else 0)
    right = columns + (1 if width > 1 else 0)
    wide = image.astype(np.int64)
    total = (
        wide[rows][:, columns] + wide[rows][:, right] + wide[below][:, columns]
        + wide[below][:, right]
    )  # fmt: skip
    filtered = total // 4
    fmt = level.format
    if not encodable(fmt):  # (Mesa fails, GL_OUT_OF_MEMORY; its blocks are undefined)
        blocks = np.zeros(image_size(fmt, filtered.shape[1], filtered.shape[0]), np.uint8)
    else:
        blocks = encode_blocks(fmt, filtered)
    return CompressedLevel(fmt, filtered.shape[1], filtered.shape[0], blocks, level.internal), (
        filtered
    )


def inside(level: StoredLevel, x: int, y: int, width: int, height: int) -> bool:
    """Whether a sub-image lies within the level (Mesa's error_check_subtexture_dimensions)."""
    return x >= 0 and y >= 0 and x + width <= level.width and y + height <= level.height


def misaligned(level: StoredLevel, x: int, y: int, width: int, height: int) -> bool:
    """Whether a sub-image of a compressed level leaves the 4 x 4 blocks' grid: an offset
    not a multiple of 4, or a size not one that does not reach the level's edge
    (GL_INVALID_OPERATION in Mesa); never for an uncompressed level."""
    if not isinstance(level, CompressedLevel):
        return False
    if x % 4 or y % 4:
        return True
    return (width % 4 != 0 and x + width != level.width) or (
        height % 4 != 0 and y + height != level.height
    )


# The RGBA float image Mesa's software glGetTexImage decompresses into.
_FLOAT_RGBA = StorageFormat("R32G32B32A32_FLOAT", E.GL_RGBA, ("f32",) * 4)

# The uncompressed internal format Mesa's texstore converts client data into before it
# encodes it (RGB_UNORM8, RGBA8, R8 for L, RG8 for LA: the base format's 8-bit storage).
EIGHT_BIT = {
    E.GL_RGB: E.GL_RGB8,
    E.GL_RGBA: E.GL_RGBA8,
    E.GL_LUMINANCE: E.GL_LUMINANCE8,
    E.GL_LUMINANCE_ALPHA: E.GL_LUMINANCE8_ALPHA8,
}


# The storage of the generic formats llvmpipe stores uncompressed: A8 and I8 (st_format.c
# lists GL_COMPRESSED_ALPHA and _INTENSITY with the 8-bit sized formats).
_UNCOMPRESSED = {E.GL_ALPHA: E.GL_ALPHA8, E.GL_INTENSITY: E.GL_INTENSITY8}


def upload_format(internal: int, dims: int) -> tuple[int, CompressedFormat | None] | None:
    """What a glTexImage or glCopyTexImage of ``internal`` stores: (the internal format
    whose storage an uncompressed image takes, None) or (the format's enum, the compressed
    format), or None when ``internal`` names no compressed format (generic or specific).
    On a 1D target a generic format is its base format, unsized (st_ChooseTextureFormat);
    on a 3D one too, where Mesa compresses each slice (not built: glemu's compressed levels
    are 2D; ARCHITECTURE.md, "Not built yet")."""
    generic = GENERIC.get(internal)
    if generic is not None:
        base, chosen = generic
        fmt = FORMATS.get(chosen)
        if dims != 2:
            return base, None
        return (_UNCOMPRESSED[base], None) if fmt is None else (fmt.enum, fmt)
    fmt = compressed_format(internal)
    return None if fmt is None else (fmt.enum, fmt)


def encoded_level(
    fmt: CompressedFormat, eight_bit: StoredLevel, given: int | None = None,
    memory: np.ndarray | None = None,
) -> CompressedLevel:  # fmt: skip
    """The compressed level Mesa stores of an image converted into ``EIGHT_BIT[fmt.base]``
    (``given``: the internal format named; ``memory``: see ``encode_blocks``)."""
    codes = eight_bit.codes[..., :3] if fmt.base == E.GL_RGB else eight_bit.codes
    blocks = encode_blocks(fmt, codes, memory)
    return CompressedLevel(fmt, eight_bit.width, eight_bit.height, blocks, given)


def _sampled_codes(fmt: CompressedFormat, blocks: np.ndarray, width: int, height: int):
    codes = decode(fmt, blocks, width, height)
    if fmt.storage.padded:
        codes[..., 3] = 255
    return codes


# -- encoding (Mesa's texstore of compressed formats) -------------------------------------


@numba.njit(cache=True)
def _div(a: int, b: int) -> int:
    """C's integer division (toward zero)."""
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b > 0) else -q


@numba.njit(cache=True)
def _key565(c: np.ndarray) -> int:
    return (c[0] & 0xF8) << 8 | (c[1] & 0xFC) << 3 | c[2] >> 3


@numba.njit(cache=True)
def _nearest(src: np.ndarray, cv: np.ndarray, count: int) -> tuple:
    """The first of ``count`` palette colors nearest a pixel by libtxc_dxtn's weighted
    distance (red 4, green 16, blue 1), its error and its per-channel differences."""
    best, enc = 0xFFFFFFFF, 0
    dr = dg = db = 0
    for c in range(count):
        r, g, b = src[0] - cv[c, 0], src[1] - cv[c, 1], src[2] - cv[c, 2]
        error = r * r * 4 + g * g * 16 + b * b
        if error < best:
            best, enc, dr, dg, db = error, c, r, g, b
    return enc, best, dr, dg, db


@numba.njit(cache=True)
def _base_color_search(src: np.ndarray, best: np.ndarray, nx: int, ny: int) -> None:
    """libtxc_dxtn's fancybasecolorsearch: move the two base colors by the block's mean
    error toward each, then apart if they would encode alike."""
    test = np.empty((2, 3), np.int64)
    first = 0 if _key565(best[0]) < _key565(best[1]) else 1
    test[0], test[1] = best[first], best[1 - first]
    cv = np.empty((4, 3), np.int64)
    for i in range(3):
        cv[0, i], cv[1, i] = test[0, i], test[1, i]
        cv[2, i] = (test[0, i] * 2 + test[1, i]) // 3
        cv[3, i] = (test[0, i] + test[1, i] * 2) // 3
    lin = np.zeros((2, 3), np.int64)
    counts = np.zeros(2, np.int64)
    shares = ((3, 0), (0, 3), (2, 1), (1, 2))  # each palette entry's weight of each base
    for j in range(ny):
        for i in range(nx):
            enc, _, dr, dg, db = _nearest(src[j, i], cv, 4)
            for k in range(2):
                share = shares[enc][k]
                lin[k, 0] += share * dr
                lin[k, 1] += share * dg
                lin[k, 2] += share * db
                counts[k] += share
    for k in range(2):
        counts[k] = max(counts[k], 1)
        for i in range(3):
            test[k, i] = min(max(test[k, i] + _div(lin[k, i], counts[k]), 0), 255)
    if (
        abs(test[0, 0] - test[1, 0]) < 8
        and abs(test[0, 1] - test[1, 1]) < 4
        and abs(test[0, 2] - test[1, 2]) < 8
    ):
        dred = abs(test[0, 0] - test[1, 0])
        dgreen = 2 * abs(test[0, 1] - test[1, 1])
        dblue = abs(test[0, 2] - test[1, 2])
        largest = max(dred, dgreen, dblue)
        if largest > 0:
            factor = 2 if largest > 4 else (3 if largest > 2 else 4)
            hi, lo = (1, 0) if test[1, 1] >= test[0, 1] else (0, 1)
            test[hi, 1] = min(test[hi, 1] + factor * dgreen, 255)
            # (libtxc_dxtn compares the high color's red with the low one's green here)
            k = hi if test[hi, 0] - test[lo, 1] > 0 else lo
            test[k, 0] = min(test[k, 0] + factor * dred, 255)
            k = hi if test[hi, 2] - test[lo, 2] > 0 else lo
            test[k, 2] = min(test[k, 2] + factor * dblue, 255)
    # (libtxc_dxtn's second key shifts the whole of the other color's bits by 3)
    other = ((test[1, 0] & 0xF8) << 8 | (test[1, 1] & 0xFC) << 3 | test[1, 2]) >> 3
    first = 0 if _key565(test[0]) < other else 1
    best[0], best[1] = test[first], test[1 - first]


@numba.njit(cache=True)
def _store_color_block(
    out: np.ndarray, src: np.ndarray, best: np.ndarray, nx: int, ny: int, kind: int, alpha: bool
) -> None:
    """libtxc_dxtn's storedxtencodedblock: the 4-color encoding, or for DXT1 the 3-color
    one when it errs less (always when a pixel is transparent). ``kind``: 0 DXT1 RGB, 1 DXT1
    RGBA, 2 DXT3/5."""
    masks = (0xF8, 0xFC, 0xF8)
    for k in range(2):
        for i in range(3):
            best[k, i] &= masks[i]
    color0, color1 = _key565(best[0]), _key565(best[1])
    if color0 < color1:
        color0, color1 = color1, color0
        swap = best[0].copy()
        best[0] = best[1]
        best[1] = swap
    cv = np.empty((4, 3), np.int64)
    for i in range(3):
        cv[0, i], cv[1, i] = best[0, i], best[1, i]
        cv[2, i] = (best[0, i] * 2 + best[1, i]) // 3
        cv[3, i] = (best[0, i] + best[1, i] * 2) // 3
    error, bits = 0, 0
    for j in range(ny):
        for i in range(nx):
            enc, pixel_error, _, _, _ = _nearest(src[j, i], cv, 4)
            error += pixel_error
            bits |= enc << (2 * (j * 4 + i))
    error2, bits2 = 0xFFFFFFFF, 0
    if kind < 2:
        for i in range(3):
            cv[2, i] = (best[0, i] + best[1, i]) // 2
            cv[3, i] = 0
        error2 = 0
        for j in range(ny):
            for i in range(nx):
                if kind == 1 and src[j, i, 3] <= 127:
                    enc, pixel_error = 3, 0
                else:
                    enc, pixel_error, _, _, _ = _nearest(src[j, i], cv, 3)
                    enc = enc if enc > 1 else enc ^ 1
                error2 += pixel_error
                bits2 |= enc << (2 * (j * 4 + i))
    if error > error2 or alpha:
        color0, color1, bits = color1, color0, bits2
    out[0], out[1], out[2], out[3] = color0 & 0xFF, color0 >> 8, color1 & 0xFF, color1 >> 8
    for k in range(4):
        out[4 + k] = (bits >> (8 * k)) & 0xFF


@numba.njit(cache=True)
def _color_block(out: np.ndarray, src: np.ndarray, nx: int, ny: int, kind: int) -> None:
    """libtxc_dxtn's encodedxtcolorblockfaster: the darkest and brightest pixels (by the
    weighted length) as base colors, improved, then encoded."""
    low = high = src[0, 0, 0] ** 2 * 4 + src[0, 0, 1] ** 2 * 16 + src[0, 0, 2] ** 2
    best = np.empty((2, 3), np.int64)
    best[0], best[1] = src[0, 0, :3], src[0, 0, :3]
    alpha = False
    for j in range(ny):
        for i in range(nx):
            if kind != 1 or src[j, i, 3] > 127:
                value = src[j, i, 0] ** 2 * 4 + src[j, i, 1] ** 2 * 16 + src[j, i, 2] ** 2
                if value > high:
                    high = value
                    best[1] = src[j, i, :3]
                elif value < low:
                    low = value
                    best[0] = src[j, i, :3]
            else:
                alpha = True
    _base_color_search(src, best, nx, ny)
    _store_color_block(out, src, best, nx, ny, kind, alpha)


@numba.njit(cache=True)
def _channel_block(out: np.ndarray, values: np.ndarray, nx: int, ny: int, rgtc: bool) -> None:
    """DXT5's alpha block (libtxc_dxtn's encodedxt5alpha) or an RGTC/LATC channel
    (encode_rgtc_ubyte, which also takes the shortcut for one value): the best of three
    encodings by squared error. ``values``: the block's 4 x 4 channel."""
    base0, base1 = 255, 0
    has_min = has_max = False
    for j in range(ny):
        for i in range(nx):
            v = values[j, i]
            if v == 0:
                has_min = True
            elif v == 255:
                has_max = True
            else:
                base1, base0 = max(base1, v), min(base0, v)
    single = base0 > base1 and not (has_min and has_max)
    if single or (rgtc and base0 == base1 and not has_min and not has_max):
        out[0] = values[0, 0]  # out[1] is left as it was (Mesa: the texture's memory)
        out[2:8] = 0
        return
    use0 = 0 if has_min else base0
    use1 = 255 if has_max else base1
    cuts = np.empty(7, np.int64)
    for k in range(7):
        cuts[k] = (use0 * (2 * k + 1) + use1 * (14 - (2 * k + 1))) // 14
    enc1 = np.zeros(16, np.int64)
    enc2 = np.zeros(16, np.int64)
    enc3 = np.zeros(16, np.int64)
    error1, error2, error3 = 0, 0xFFFFFFFF, 0xFFFFFFFF
    order1 = (0, 2, 3, 4, 5, 6, 7)
    for j in range(ny):
        for i in range(nx):
            v = values[j, i]
            enc, target = 1, use0
            for k in range(7):
                if v > cuts[k]:
                    enc = order1[k]
                    target = use1 if k == 0 else (use1 * (7 - k) + use0 * k) // 7
                    break
            enc1[4 * j + i] = enc
            error1 += (v - target) ** 2
    test0, test1 = 0, 0
    if error1 >= 32:
        error2 = _five_step(values, nx, ny, base0, base1, enc2, True)
        if error2 > 96 and error1 > 96:
            test0, test1 = 255, 0
            spread = _div(base1 - base0, 28)
            for j in range(ny):
                for i in range(nx):
                    v = values[j, i]
                    if v > test1 and v < 255 - spread:
                        test1 = v
                    if v < test0 and v > spread:
                        test0 = v
            if test1 <= test0:
                test0, test1 = 1, 254
            for k in range(5):
                cuts[k] = _div(test0 * (10 - (2 * k + 1)) + test1 * (2 * k + 1), 10)
            lin0 = lin1 = 0
            n0 = n1 = 0
            for j in range(ny):
                for i in range(nx):
                    v = values[j, i]
                    if v <= test0 // 2 or v > (255 + test1) // 2:
                        continue
                    if v <= cuts[0]:
                        lin0 += v - test0
                        n0 += 1
                        continue
                    placed = False
                    for k in range(1, 5):
                        if v <= cuts[k]:
                            step = v - (test0 * (5 - k) + test1 * k) // 5
                            lin0 += step
                            lin1 += step
                            n0 += 1
                            n1 += 1
                            placed = True
                            break
                    if not placed:
                        lin1 += v - test1
                        n1 += 1
            test0 = max(test0 + _div(lin0, max(n0, 1)), 0)
            test1 = min(test1 + _div(lin1, max(n1, 1)), 255)
            error3 = _five_step(values, nx, ny, test0, test1, enc3, False)
    if error1 <= error2 and error1 <= error3:
        _write_channel(out, use1, use0, enc1)
    elif error2 <= error3:
        _write_channel(out, base0, base1, enc2)
    else:
        _write_channel(out, test0 & 0xFF, test1 & 0xFF, enc3)


@numba.njit(cache=True)
def _five_step(
    values: np.ndarray, nx: int, ny: int, low: int, high: int, enc: np.ndarray, exact_ends: bool
) -> int:
    """The 5-step encoding between ``low`` and ``high`` (with codes 6 and 7 for 0 and 255:
    for the values 0 and 255 themselves when ``exact_ends``, else for those nearer them than
    to the range) and its squared error."""
    cuts = np.empty(5, np.int64)
    for k in range(5):
        cuts[k] = _div(low * (10 - (2 * k + 1)) + high * (2 * k + 1), 10)
    error = 0
    for j in range(ny):
        for i in range(nx):
            v = values[j, i]
            if (v == 0) if exact_ends else (v <= low // 2):
                code, distance = 6, 0 if exact_ends else v
            elif (v == 255) if exact_ends else (v > _div(255 + high, 2)):
                code, distance = 7, 0 if exact_ends else 255 - v
            elif v <= cuts[0]:
                code, distance = 0, v - low
            else:
                code, distance = 1, v - high
                for k in range(1, 5):
                    if v <= cuts[k]:
                        code, distance = k + 1, v - _div(low * (5 - k) + high * k, 5)
                        break
            enc[4 * j + i] = code
            error += distance * distance
    return error


@numba.njit(cache=True)
def _write_channel(out: np.ndarray, first: int, second: int, enc: np.ndarray) -> None:
    out[0], out[1] = first, second
    for half in range(2):
        e = enc[8 * half : 8 * half + 8]
        o = 2 + 3 * half
        out[o] = (e[0] | e[1] << 3 | (e[2] & 3) << 6) & 0xFF
        out[o + 1] = (e[2] >> 2 | e[3] << 1 | e[4] << 4 | (e[5] & 1) << 7) & 0xFF
        out[o + 2] = (e[5] >> 1 | e[6] << 2 | e[7] << 5) & 0xFF


@numba.njit(cache=True)
def _encode(image: np.ndarray, layout: int, block_bytes: int, out: np.ndarray) -> None:
    """Every block of ``image`` (height, width, channels int64) into ``out``. ``layout``: 0
    DXT1 RGB, 1 DXT1 RGBA, 2 DXT3, 3 DXT5, 4 LATC1, 5 LATC2. The pixels of a block past the
    image's edge keep the previous block's (Mesa's encoders reuse one 4 x 4 array)."""
    height, width, channels = image.shape
    src = np.zeros((4, 4, 4), np.int64)
    n = 0
    for y in range(0, height, 4):
        ny = min(4, height - y)
        for x in range(0, width, 4):
            nx = min(4, width - x)
            for j in range(ny):
                for i in range(nx):
                    for c in range(channels):
                        src[j, i, c] = image[y + j, x + i, c]
            block = out[n * block_bytes : (n + 1) * block_bytes]
            if layout <= 1:
                _color_block(block, src, nx, ny, layout)
            elif layout == 2:
                for k in range(8):
                    j, i = k // 2, 2 * (k % 2)
                    block[k] = (src[j, i, 3] >> 4) | (src[j, i + 1, 3] & 0xF0)
                _color_block(block[8:], src, nx, ny, 2)
            elif layout == 3:
                _channel_block(block, src[:, :, 3].copy(), nx, ny, False)
                _color_block(block[8:], src, nx, ny, 2)
            else:
                for c in range(channels):
                    _channel_block(block[8 * c : 8 * c + 8], src[:, :, c].copy(), nx, ny, True)
            n += 1


_LAYOUTS = {"dxt1": 0, "dxt1a": 1, "dxt3": 2, "dxt5": 3, "latc1": 4, "latc2": 5}


def encode_blocks(
    fmt: CompressedFormat, codes: np.ndarray, memory: np.ndarray | None = None
) -> np.ndarray:
    """The flat block bytes Mesa's encoder makes of 8-bit codes (height, width, channels:
    RGB or RGBA for DXT, L or LA for LATC), written over ``memory``, the bytes there
    before (a sub-image's: a channel of one value keeps its second byte), else zeros."""
    height, width = codes.shape[:2]
    out = np.zeros(image_size(fmt, width, height), np.uint8) if memory is None else memory.copy()
    if out.size:
        _encode(np.ascontiguousarray(codes, np.int64), _LAYOUTS[fmt.layout], fmt.block_bytes, out)
    return out


# -- ETC2 (decoded once on upload, as Mesa's state tracker emulates it on llvmpipe) -------

_ETC1_MODIFIERS = np.array(
    [[2, 8, -2, -8], [5, 17, -5, -17], [9, 29, -9, -29], [13, 42, -13, -42],
     [18, 60, -18, -60], [24, 80, -24, -80], [33, 106, -33, -106], [47, 183, -47, -183]],
    np.int64,
)  # fmt: skip
_NON_OPAQUE_MODIFIERS = _ETC1_MODIFIERS * np.array([0, 1, 0, 1], np.int64)
_ETC2_DISTANCES = np.array([3, 6, 11, 16, 23, 32, 41, 64], np.int64)
_ALPHA_MODIFIERS = np.array(
    [[-3, -6, -9, -15, 2, 5, 8, 14], [-3, -7, -10, -13, 2, 6, 9, 12],
     [-2, -5, -8, -13, 1, 4, 7, 12], [-2, -4, -6, -13, 1, 3, 5, 12],
     [-3, -6, -8, -12, 2, 5, 7, 11], [-3, -7, -9, -11, 2, 6, 8, 10],
     [-4, -7, -8, -11, 3, 6, 7, 10], [-3, -5, -8, -11, 2, 4, 7, 10],
     [-2, -6, -8, -10, 1, 5, 7, 9], [-2, -5, -8, -10, 1, 4, 7, 9],
     [-2, -4, -8, -10, 1, 3, 7, 9], [-2, -5, -7, -10, 1, 4, 6, 9],
     [-3, -4, -7, -10, 2, 3, 6, 9], [-1, -2, -3, -10, 0, 1, 2, 9],
     [-4, -6, -8, -9, 3, 5, 7, 8], [-3, -5, -7, -9, 2, 4, 6, 8]],
    np.int64,
)  # fmt: skip
_DIFFERENCES = np.array([0, 1, 2, 3, -4, -3, -2, -1], np.int64)


@numba.njit(cache=True)
def _clamp8(x: int) -> int:
    return min(max(x, 0), 255)


@numba.njit(cache=True)
def _extend4(x: int) -> int:
    return (x << 4) | x


@numba.njit(cache=True)
def _etc2_colors(src: np.ndarray, punch: bool, out: np.ndarray) -> None:
    """One ETC2 RGB block's 16 texels (texel (x, y) at 4y + x) as Mesa's
    ``etc2_rgb8_parse_block`` and ``etc2_rgb8_fetch_texel`` make them; ``punch``: the
    punch-through alpha format (alpha 0 or 255 into ``out[:, 3]``)."""
    s = src.astype(np.int64)
    red = (s[0] >> 3) + _DIFFERENCES[s[0] & 7]
    green = (s[1] >> 3) + _DIFFERENCES[s[1] & 7]
    blue = (s[2] >> 3) + _DIFFERENCES[s[2] & 7]
    opaque = (s[3] & 2) != 0 if punch else True
    differential = (s[3] & 2) != 0
    indices = (s[4] << 24) | (s[5] << 16) | (s[6] << 8) | s[7]
    base = np.zeros((3, 3), np.int64)
    paint = np.zeros((4, 3), np.int64)
    mode = 0  # 0 individual or differential, 1 T or H, 2 planar
    if not differential and not punch:  # individual
        for i in range(3):
            base[0, i] = (s[i] & 0xF0) | (s[i] >> 4)
            base[1, i] = _extend4(s[i] & 0xF)
    elif red < 0 or red > 31:  # T
        mode = 1
        base[0, 0] = _extend4((((s[0] >> 3) & 3) << 2) | (s[0] & 3))
        base[0, 1], base[0, 2] = _extend4(s[1] >> 4), _extend4(s[1] & 0xF)
        base[1, 0], base[1, 1] = _extend4(s[2] >> 4), _extend4(s[2] & 0xF)
        base[1, 2] = _extend4(s[3] >> 4)
        distance = _ETC2_DISTANCES[(((s[3] >> 2) & 3) << 1) | (s[3] & 1)]
        for i in range(3):
            paint[0, i] = base[0, i]
            paint[1, i] = _clamp8(base[1, i] + distance)
            paint[2, i] = base[1, i]
            paint[3, i] = _clamp8(base[1, i] - distance)
    elif green < 0 or green > 31:  # H
        mode = 1
        base[0, 0] = _extend4((s[0] >> 3) & 0xF)
        base[0, 1] = _extend4(((s[0] & 7) << 1) | ((s[1] >> 4) & 1))
        base[0, 2] = _extend4((s[1] & 8) | ((s[1] & 3) << 1) | ((s[2] >> 7) & 1))
        base[1, 0] = _extend4((s[2] >> 3) & 0xF)
        base[1, 1] = _extend4(((s[2] & 7) << 1) | ((s[3] >> 7) & 1))
        base[1, 2] = _extend4((s[3] >> 3) & 0xF)
        first = (base[0, 0] << 16) + (base[0, 1] << 8) + base[0, 2]
        second = (base[1, 0] << 16) + (base[1, 1] << 8) + base[1, 2]
        distance = _ETC2_DISTANCES[(s[3] & 4) | ((s[3] & 1) << 1) | int(first >= second)]
        for i in range(3):
            paint[0, i] = _clamp8(base[0, i] + distance)
            paint[1, i] = _clamp8(base[0, i] - distance)
            paint[2, i] = _clamp8(base[1, i] + distance)
            paint[3, i] = _clamp8(base[1, i] - distance)
    elif blue < 0 or blue > 31:  # planar
        mode = 2
        opaque = True
        six = (s[0] >> 1) & 0x3F
        base[0, 0] = (six << 2) | (six >> 4)
        seven = ((s[0] & 1) << 6) | ((s[1] >> 1) & 0x3F)
        base[0, 1] = (seven << 1) | (seven >> 6)
        six = ((s[1] & 1) << 5) | (s[2] & 0x18) | ((s[2] & 3) << 1) | ((s[3] >> 7) & 1)
        base[0, 2] = (six << 2) | (six >> 4)
        six = ((s[3] & 0x7C) >> 1) | (s[3] & 1)
        base[1, 0] = (six << 2) | (six >> 4)
        seven = (s[4] >> 1) & 0x7F
        base[1, 1] = (seven << 1) | (seven >> 6)
        six = ((s[4] & 1) << 5) | ((s[5] >> 3) & 0x1F)
        base[1, 2] = (six << 2) | (six >> 4)
        six = ((s[5] & 7) << 3) | ((s[6] >> 5) & 7)
        base[2, 0] = (six << 2) | (six >> 4)
        seven = ((s[6] & 0x1F) << 2) | ((s[7] >> 6) & 3)
        base[2, 1] = (seven << 1) | (seven >> 6)
        six = s[7] & 0x3F
        base[2, 2] = (six << 2) | (six >> 4)
    else:  # differential
        for i in range(3):
            base[0, i] = (s[i] & 0xF8) | (s[i] >> 5)
            five = ((s[i] >> 3) + _DIFFERENCES[s[i] & 7]) & 0xFF
            base[1, i] = ((five << 3) | (five >> 2)) & 0xFF
    tables = _ETC1_MODIFIERS if opaque else _NON_OPAQUE_MODIFIERS
    flipped = (s[3] & 1) != 0
    for y in range(4):
        for x in range(4):
            t = 4 * y + x
            bit = y + x * 4
            idx = ((indices >> (15 + bit)) & 2) | ((indices >> bit) & 1)
            out[t, 3] = 255
            if mode == 2:
                for i in range(3):
                    out[t, i] = _clamp8(
                        (x * (base[1, i] - base[0, i]) + y * (base[2, i] - base[0, i])
                         + 4 * base[0, i] + 2) >> 2
                    )  # fmt: skip
                continue
            if punch and not opaque and idx == 2:
                out[t, 0] = out[t, 1] = out[t, 2] = out[t, 3] = 0
                continue
            if mode == 1:
                for i in range(3):
                    out[t, i] = paint[idx, i]
                continue
            half = int(y >= 2) if flipped else int(x >= 2)
            table = (s[3] >> 5) & 7 if half == 0 else (s[3] >> 2) & 7
            for i in range(3):
                out[t, i] = _clamp8(base[half, i] + tables[table, idx])


@numba.njit(cache=True)
def _etc2_alpha(src: np.ndarray, out: np.ndarray) -> None:
    """An EAC alpha block into ``out[:, 3]`` (``etc2_alpha8_fetch_texel``)."""
    s = src.astype(np.int64)
    word = 0
    for k in range(2, 8):
        word = (word << 8) | s[k]
    for y in range(4):
        for x in range(4):
            idx = (word >> (((3 - y) + (3 - x) * 4) * 3)) & 7
            out[4 * y + x, 3] = _clamp8(s[0] + _ALPHA_MODIFIERS[s[1] & 0xF, idx] * (s[1] >> 4))


@numba.njit(cache=True)
def _etc2_blocks(blocks: np.ndarray, layout: int, out: np.ndarray) -> None:
    """Every block's texels: ``layout`` 0 RGB8, 1 RGBA8 (EAC alpha, then the colors), 2 RGB8
    with punch-through alpha."""
    for b in range(blocks.shape[0]):
        if layout == 1:
            _etc2_colors(blocks[b, 8:], False, out[b])
            _etc2_alpha(blocks[b, :8], out[b])
        else:
            _etc2_colors(blocks[b], layout == 2, out[b])


_ETC2_LAYOUTS = {"etc2": 0, "etc2_eac": 1, "etc2_punch": 2}


def encodable(fmt: CompressedFormat) -> bool:
    """Whether Mesa compresses uncompressed data into the format (not ETC2:
    ``_mesa_format_no_online_compression``, GL_INVALID_OPERATION)."""
    return not fmt.layout.startswith("etc2")


def encodable_level(level: StoredLevel) -> bool:
    """Whether glTexSubImage and glCopyTexSubImage may store into the level (not into an
    ETC2 one: GL_INVALID_OPERATION, after the sub-image's bounds and alignment)."""
    return not isinstance(level, CompressedLevel) or encodable(level.format)

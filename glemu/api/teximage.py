"""Texture images (GL 2.1 sections 3.8.1-3.8.3, 6.1.4): glTexImage1D/2D/3D and their
proxies, glTexSubImage1D/2D/3D, glCopyTexImage1D/2D, glCopyTexSubImage1D/2D/3D,
glGetTexImage and glGetTexLevelParameter, with Mesa 22.3's checks in its order
(``teximage.c``: ``texture_error_check``, then the size). The texels are stored as
llvmpipe stores them (``pixels.teximage``); a border is stripped, as Mesa's state tracker
does.

Measured on OSMesa: a size beyond the level's limit is GL_INVALID_VALUE, or for a proxy an
empty proxy level; an unknown internal format GL_INVALID_VALUE for glTexImage, but
GL_INVALID_ENUM for glCopyTexImage; a sub-image of a level never specified
GL_INVALID_OPERATION. An empty level reads back width 0 and internal format GL_RGBA. A
texture llvmpipe could not allocate (``_fits``: more than 2 GiB with every level) is
GL_OUT_OF_MEMORY, or an empty proxy level.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context, current_context
from ..core.dirty import Dirty
from ..core.textures import TextureObject
from ..framebuffer.buffers import read_rectangle
from ..pixels import compressed, formats, mipmap, teximage, transfer, unpack
from ..pixels.depth import client_values, copied_codes, scaled_copied_codes, texel_floats
from ..pixels.formats import SIZE_QUERIES
from .buffers import client_bytes as output_bytes
from .command import gl_command
from .image_data import client_bytes
from .lighting import int_query
from .textures import bound_texture

PROXIES = {
    E.GL_PROXY_TEXTURE_1D: E.GL_TEXTURE_1D,
    E.GL_PROXY_TEXTURE_2D: E.GL_TEXTURE_2D,
    E.GL_PROXY_TEXTURE_3D: E.GL_TEXTURE_3D,
    E.GL_PROXY_TEXTURE_CUBE_MAP: E.GL_TEXTURE_CUBE_MAP,
}
# The image targets by dimensions: a cube map's are its faces (GL_TEXTURE_CUBE_MAP names
# none).
_DIMENSIONS = {
    E.GL_TEXTURE_1D: 1,
    E.GL_TEXTURE_2D: 2,
    E.GL_TEXTURE_3D: 3,
    E.GL_TEXTURE_CUBE_MAP: 2,
    **dict.fromkeys(S.CUBE_FACES, 2),
}
_SQUARE = frozenset({*S.CUBE_FACES, E.GL_PROXY_TEXTURE_CUBE_MAP})
# llvmpipe's largest resource (LP_MAX_TEXTURE_SIZE), its rows' alignment (a cache line) and
# its levels' (64 bytes).
_LARGEST_RESOURCE = 2 << 30
_ROW_ALIGNMENT = _LEVEL_ALIGNMENT = 64
# glCopyTexImage takes the named internal formats only, not GL 1.0's component counts
# (GL 2.1 section 3.8.2; Mesa: GL_INVALID_ENUM).
_COPY_REFUSED = frozenset({1, 2, 3, 4})


def image_dimensions(target: int) -> int | None:
    """The dimensions of the images ``target`` names (a cube map's face: 2), or None where
    it names none (GL_TEXTURE_CUBE_MAP, a proxy, any other enum)."""
    return None if target == E.GL_TEXTURE_CUBE_MAP else _DIMENSIONS.get(target)


def image_target(ctx: Context, target: int, dims: int, proxies: bool) -> Any:
    """The object a command of ``dims`` dimensions names by ``target`` (its proxy object
    for a proxy target, when ``proxies``; a cube map's face for a face), or None with
    GL_INVALID_ENUM."""
    if proxies and target in PROXIES and _DIMENSIONS[PROXIES[target]] == dims:
        return ctx.proxy_textures[target]
    if image_dimensions(target) != dims:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    return _target_object(ctx, target)


def _target_object(ctx: Context, target: int) -> Any:
    """The bound object of an image target: for a cube map face, that face."""
    if target in S.CUBE_FACES:
        return bound_texture(ctx, E.GL_TEXTURE_CUBE_MAP).face(target - S.CUBE_FACES[0])
    return bound_texture(ctx, target)


def level_in_range(ctx: Context, level: int, dims: int = 2) -> bool:
    """Whether ``level`` is one of the target's (12 for 3D textures, else 15); if not,
    GL_INVALID_VALUE."""
    if not 0 <= level < (S.MAX_3D_TEXTURE_LEVELS if dims == 3 else S.MAX_TEXTURE_LEVELS):
        ctx.set_error(E.GL_INVALID_VALUE)
        return False
    return True


def size_legal(level: int, sides: tuple[int, ...], border: int, target: int = 0) -> bool:
    """Mesa's _mesa_legal_texture_dimensions: each side within 2 border and the level's
    largest size plus 2 border (non-power-of-two sizes allowed); a cube map's square."""
    largest = (S.MAX_3D_TEXTURE_SIZE if len(sides) == 3 else S.MAX_TEXTURE_SIZE) >> level
    if target in _SQUARE and sides[0] != sides[-1]:
        return False
    return all(2 * border <= side <= largest + 2 * border for side in sides)


def _fits(storage: formats.StorageFormat, sides: tuple[int, ...]) -> bool:
    """Whether llvmpipe can make the texture a level of these sides would be the base of
    (st_TestProxyTexImage: every level down to 1, as the proxy's minification filter
    mipmaps; llvmpipe_can_create_resource): its rows aligned to 4 texels and a cache line,
    but for 1D images its images to 4 rows, its levels to 64 bytes, 2 GiB at most."""
    if min(sides) == 0:
        return True
    width, height, depth = (*sides, 1, 1)[:3]
    total = 0
    for level in range(max(sides).bit_length()):
        w, h, d = (max(side >> level, 1) for side in (width, height, depth))
        row = -(-(-(-w // 4) * 4 * storage.texel_bytes) // _ROW_ALIGNMENT) * _ROW_ALIGNMENT
        rows = h if len(sides) == 1 else -(-h // 4) * 4
        total += -(-(row * rows * d) // _LEVEL_ALIGNMENT) * _LEVEL_ALIGNMENT
    return total <= _LARGEST_RESOURCE


def set_level(texture: TextureObject, level: int, image: teximage.StoredLevel | None) -> None:
    texture.levels[level] = image
    level_changed(texture, level)


def level_changed(texture: TextureObject, level: int) -> None:
    """Level ``level``'s texels were given: with GL_GENERATE_MIPMAP, a base level below
    GL_TEXTURE_MAX_LEVEL makes the levels after it, each of the one before, down to 1 x 1
    or the maximum level (Mesa's check_gen_mipmap, st_generate_mipmap)."""
    image = texture.levels[level]
    generate = texture.generate_mipmap and level == texture.base_level
    if generate and level < texture.max_level and image is not None and image.width > 0:
        last = level + max(image.width, image.height, image.depth).bit_length() - 1
        packed = isinstance(image, compressed.CompressedLevel)
        filtered = image.eight_bit() if packed else None
        for k in range(level + 1, min(last, texture.max_level, S.MAX_TEXTURE_LEVELS - 1) + 1):
            if packed:
                image, filtered = compressed.next_level(image, filtered)
            else:
                image = mipmap.next_level(image)
            texture.levels[k] = image
    texture.changed()


def _tex_image(
    ctx: Context, dims: int, target: int, level: int, internal: int, width: int, height: int,
    depth: int, border: int, fmt: int, kind: int, data: np.ndarray | None, store: dict,
) -> None:  # fmt: skip
    texture = image_target(ctx, target, dims, proxies=True)
    if texture is None or not level_in_range(ctx, level, dims):
        return
    if border not in (0, 1) or width < 0 or height < 0 or depth < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    # Mesa's order: the format and type, then the internal format, then their agreement,
    # then a compressed format's target and border.
    upload = compressed.upload_format(internal, dims)
    packed = None if upload is None else upload[1]
    base = formats.internal_base(internal if upload is None else upload[0])
    base = packed.base if packed is not None else base
    error = formats.format_type_error(fmt, kind)
    if error == E.GL_NO_ERROR and base is None:
        error = E.GL_INVALID_VALUE
    if error == E.GL_NO_ERROR:
        error = formats.teximage_format_error(base, fmt, kind)
    if error == E.GL_NO_ERROR and base == E.GL_DEPTH_COMPONENT and dims == 3:
        error = E.GL_INVALID_OPERATION  # (_mesa_legal_texture_base_format_for_target)
    if error == E.GL_NO_ERROR and packed is not None and internal not in compressed.GENERIC:
        if dims != 2:  # no compressed 1D textures, nor (Mesa 22.3) 3D ones
            error = E.GL_INVALID_ENUM
        elif border != 0 or not compressed.encodable(packed):
            error = E.GL_INVALID_OPERATION
    if error != E.GL_NO_ERROR:
        ctx.set_error(error)
        return
    proxy = target in PROXIES
    sides = (width, height, depth)[:dims]
    legal = size_legal(level, sides, border, target)
    if packed is not None:
        storage = packed.storage
    else:
        stored = internal if upload is None else upload[0]
        swap = bool(store[E.GL_UNPACK_SWAP_BYTES])
        storage = formats.choose_storage(stored, fmt, kind, swap)
    fits = not legal or _fits(storage, sides)
    if not (legal and fits):
        if proxy:
            set_level(texture, level, None)
        else:
            ctx.set_error(E.GL_INVALID_VALUE if not legal else E.GL_OUT_OF_MEMORY)
        return
    if proxy:  # sizes and formats only, border included (Mesa strips real images' only)
        if packed is not None:
            image = compressed.CompressedLevel.proxy(packed, width, height, internal)
        else:
            image = teximage.proxy_level(internal, base, storage, sides, border)
        set_level(texture, level, image)
        return
    width, height, depth, store = teximage.strip_border(width, height, depth, border, store)
    given = internal
    if upload is not None and packed is None:
        internal = upload[0]  # a generic format stored uncompressed
    if packed is not None:
        image = _compressed_upload(ctx, packed, given, width, height, fmt, kind, data, store)
    else:
        slices = depth if dims == 3 else None
        image = teximage.store_image(
            internal, base, width, height, fmt, kind, data, store, _transfer(ctx),
            _index_rgba(ctx), slices, _depth_transfer(ctx),
        )._replace(internal=given)  # fmt: skip
    set_level(texture, level, image)


def _compressed_upload(
    ctx: Context, packed: compressed.CompressedFormat, given: int, width: int, height: int,
    fmt: int, kind: int, data: np.ndarray | None, store: dict, memory: np.ndarray | None = None,
) -> compressed.CompressedLevel:  # fmt: skip
    """The level (of the internal format ``given``) of client data Mesa compresses:
    converted into the base format's 8-bit storage (as any upload is), then encoded
    (``compressed.encoded_level``, over a sub-image's ``memory``). No data: zero blocks
    (Mesa's are its allocator's)."""
    if data is None:
        blocks = np.zeros(compressed.image_size(packed, width, height), np.uint8)
        return compressed.CompressedLevel(packed, width, height, blocks, given)
    eight_bit = teximage.store_image(
        compressed.EIGHT_BIT[packed.base], packed.base, width, height, fmt, kind, data, store,
        _transfer(ctx), _index_rgba(ctx),
    )  # fmt: skip
    return compressed.encoded_level(packed, eight_bit, given, memory)


def _transfer(ctx: Context) -> teximage.RgbaOps | None:
    """The pixel transfer operations an upload goes through, when any is on (Mesa's
    ``_mesa_texstore_needs_transfer_ops`` for color textures: the only ones glemu has)."""
    mode = ctx.pixel_mode
    if not mode.transfer_ops:
        return None
    return functools.partial(transfer.rgba_transfer_cpu, mode, ctx.pixel_maps)


def _depth_transfer(ctx: Context) -> tuple[float, float]:
    """GL_DEPTH_SCALE and GL_DEPTH_BIAS, which a depth texture's upload goes through."""
    return ctx.pixel_mode.depth_scale, ctx.pixel_mode.depth_bias


def _index_rgba(ctx: Context) -> teximage.IndexOps:
    """How color index data is made RGBA under the context's pixel transfer state and maps."""
    return functools.partial(transfer.texture_index_rgba, ctx.pixel_mode, ctx.pixel_maps)


# The unpack state a display list executes its images under (Mesa's ctx->DefaultPacking).
_LIST_UNPACK = {
    E.GL_UNPACK_ALIGNMENT: 1,
    E.GL_UNPACK_ROW_LENGTH: 0,
    E.GL_UNPACK_SKIP_ROWS: 0,
    E.GL_UNPACK_SKIP_PIXELS: 0,
    E.GL_UNPACK_SWAP_BYTES: 0,
    E.GL_UNPACK_LSB_FIRST: 0,
    E.GL_UNPACK_IMAGE_HEIGHT: 0,
    E.GL_UNPACK_SKIP_IMAGES: 0,
}


def _image_convert(dims: int, width_at: int):
    """The arguments of an image command as it is called (its width the ``width_at``-th):
    the client's bytes and the GL_UNPACK_* state. Compiled into a list, as Mesa's
    ``save_TexImage*`` keeps it, the image is a copy of its rows packed one after the other
    (``unpack.list_copy``; a 3D image's slices one after the other), executed under the
    default unpack state: GL unpacks the image when the command is compiled
    (GL_COMPILE_AND_EXECUTE executes that copy too, where Mesa executes the client's
    image: the same texels, but for GL_COLOR_INDEX data). A 3D image of no slices but
    rows, of a format and type ``_mesa_bytes_per_pixel`` sizes, is GL_OUT_OF_MEMORY there
    (``unpack_image``: ``_mesa_unpack_image`` gives it nothing to keep; measured); a proxy's
    is executed, not compiled."""

    def convert(*args: Any) -> tuple:
        *head, fmt, kind, pixels = args
        data = client_bytes(pixels, kind)
        ctx = current_context()
        store = dict(ctx.pixel_store.values)
        width, height = head[width_at], head[width_at + 1] if dims > 1 else 1
        depth = head[width_at + 2] if dims == 3 else 1
        if ctx.compiling is not None and data is not None:
            error = formats.format_type_error(fmt, kind)
            if error == E.GL_NO_ERROR and min(width, height, depth) > 0:
                slices = unpack.image_slices(data, width, height, depth, fmt, kind, store, "UNPACK")
                if dims < 3:
                    slices = [(data, store)]
                data = np.concatenate(
                    [unpack.list_copy(part, width, height, fmt, kind, values)
                     for part, values in slices]
                )  # fmt: skip
                store = {**store, **_LIST_UNPACK}
            else:
                unpacked = formats.mesa_sizes(fmt, kind) and min(width, height) > 0
                if unpacked and depth <= 0 and head[0] not in PROXIES:
                    ctx.set_error(E.GL_OUT_OF_MEMORY)
                data = None  # nothing kept (Mesa's unpack_image: the command's error stays)
        return (dims, *head, fmt, kind, data, store)

    return convert


def _not_proxy(values: tuple) -> bool:
    """Whether a glTexImage is compiled into a list: a proxy's is executed at once (as
    Mesa's save_TexImage executes it)."""
    return values[1] not in PROXIES


glTexImage1D = gl_command(
    "glTexImage1D", "enum int int sizei int enum enum pointer", convert=_image_convert(1, 3),
    compiled=_not_proxy, dirties=Dirty.TEXTURE,
)(lambda ctx, dims, target, level, internal, width, border, fmt, kind, data, store: _tex_image(
    ctx, dims, target, level, internal, width, 1, 1, border, fmt, kind, data, store
))  # fmt: skip
glTexImage2D = gl_command(
    "glTexImage2D", "enum int int sizei sizei int enum enum pointer", convert=_image_convert(2, 3),
    compiled=_not_proxy, dirties=Dirty.TEXTURE,
)(lambda ctx, dims, target, level, internal, width, height, *rest: _tex_image(
    ctx, dims, target, level, internal, width, height, 1, *rest
))  # fmt: skip
glTexImage3D = gl_command(
    "glTexImage3D", "enum int int sizei sizei sizei int enum enum pointer",
    convert=_image_convert(3, 3), compiled=_not_proxy, dirties=Dirty.TEXTURE,
)(_tex_image)  # fmt: skip


def _existing_level(
    ctx: Context, target: int, level: int, dims: int, sizes: tuple[int, ...] = ()
) -> tuple[TextureObject, teximage.StoredLevel] | None:
    """The defined image a sub-image command names, or None with its error; ``sizes``
    negative is GL_INVALID_VALUE before a missing level (glTexSubImage's order in Mesa)."""
    texture = image_target(ctx, target, dims, proxies=False)
    if texture is None or not level_in_range(ctx, level, dims):
        return None
    if min(sizes, default=0) < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return None
    image = texture.levels[level]
    if image is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return None
    return texture, image


def _inside(
    image: teximage.StoredLevel, x: int, y: int, width: int, height: int, z: int = 0,
    depth: int = 1,
) -> bool:  # fmt: skip
    return (
        min(width, height, depth, x, y, z) >= 0
        and x + width <= image.width
        and y + height <= image.height
        and z + depth <= image.depth
    )


def _tex_sub_image(
    ctx: Context, dims: int, target: int, level: int, x: int, y: int, z: int, width: int,
    height: int, depth: int, fmt: int, kind: int, data: np.ndarray | None, store: dict,
) -> None:  # fmt: skip
    found = _existing_level(ctx, target, level, dims, (width, height, depth))
    if found is None:
        return
    texture, image = found
    error = formats.teximage_format_error(image.base, fmt, kind)
    if error != E.GL_NO_ERROR:
        ctx.set_error(error)
        return
    if not _inside(image, x, y, width, height, z, depth):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if compressed.misaligned(image, x, y, width, height) or not compressed.encodable_level(image):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if isinstance(image, compressed.CompressedLevel):
        if data is not None and width and height:
            memory = image.region_blocks(x, y, width, height)
            sub = _compressed_upload(
                ctx, image.format, image.internal, width, height, fmt, kind, data, store, memory,
            )  # fmt: skip
            image.write_blocks(x, y, width, height, sub.blocks)
            level_changed(texture, level)
        return
    teximage.store_subimage(
        image, x, y, width, height, fmt, kind, data, store, _transfer(ctx),
        _index_rgba(ctx), z, depth, _depth_transfer(ctx),
    )  # fmt: skip
    level_changed(texture, level)


glTexSubImage1D = gl_command(
    "glTexSubImage1D", "enum int int sizei enum enum pointer", convert=_image_convert(1, 3),
    dirties=Dirty.TEXTURE,
)(lambda ctx, dims, target, level, x, width, fmt, kind, data, store: _tex_sub_image(
    ctx, dims, target, level, x, 0, 0, width, 1, 1, fmt, kind, data, store
))  # fmt: skip
glTexSubImage2D = gl_command(
    "glTexSubImage2D", "enum int int int sizei sizei enum enum pointer",
    convert=_image_convert(2, 4), dirties=Dirty.TEXTURE,
)(lambda ctx, dims, target, level, x, y, width, height, *rest: _tex_sub_image(
    ctx, dims, target, level, x, y, 0, width, height, 1, *rest
))  # fmt: skip
glTexSubImage3D = gl_command(
    "glTexSubImage3D", "enum int int int int sizei sizei sizei enum enum pointer",
    convert=_image_convert(3, 5), dirties=Dirty.TEXTURE,
)(_tex_sub_image)  # fmt: skip


def _framebuffer_rgba(ctx: Context, x: int, y: int, width: int, height: int) -> np.ndarray:
    """The read buffer's pixels of a window rectangle, (height, width, 4) uint8, the
    bottom row first; outside the window zeros (undefined in GL)."""
    source = ctx.read_color()
    if source is None:
        return np.zeros((height, width, 4), np.uint8)
    return read_rectangle(source, x, y, width, height)


def _copy_source_missing(ctx: Context, base: int) -> bool:
    """Whether the buffer a copy into a texture of ``base`` reads is missing: the depth
    buffer for a depth texture, else the read color buffer (GL_NONE: Mesa 22.3 crashes)."""
    if base == E.GL_DEPTH_COMPONENT:
        return not ctx.has_depth_buffer
    return ctx.pixel_mode.read_buffer == E.GL_NONE


def _copy_into(
    ctx: Context, image: teximage.StoredLevel, x0: int, y0: int, x: int, y: int,
    width: int, height: int,
) -> None:  # fmt: skip
    """The framebuffer rectangle at (x, y) stored into ``image`` at (x0, y0): a depth
    texture's from the depth buffer (``copied_codes``; ``scaled_copied_codes`` under
    GL_DEPTH_SCALE or GL_DEPTH_BIAS), a color one's from the read buffer
    (``teximage.copy_image``)."""
    if image.depth_bits:
        z24 = read_rectangle(ctx.framebuffer.depth, x, y, width, height)
        scale, bias = _depth_transfer(ctx)
        if scale == 1.0 and bias == 0.0:
            codes = copied_codes(z24, image.depth_bits)
        else:  # (Mesa's software copy, in integers)
            codes = scaled_copied_codes(z24, image.depth_bits, scale, bias)
        image.codes[y0 : y0 + height, x0 : x0 + width, 0] = codes
        return
    pixels = _framebuffer_rgba(ctx, x, y, width, height)
    teximage.copy_image(image, x0, y0, pixels, _transfer(ctx))


def _copy_tex_image(
    ctx: Context, dims: int, target: int, level: int, internal: int, x: int, y: int,
    width: int, height: int, border: int,
) -> None:  # fmt: skip
    texture = image_target(ctx, target, dims, proxies=False)
    if texture is None or not level_in_range(ctx, level):
        return
    # Mesa's order: the border, the internal format, then the sizes.
    if border not in (0, 1):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    upload = compressed.upload_format(internal, dims)
    packed = None if upload is None else upload[1]
    base = formats.internal_base(internal if upload is None else upload[0])
    base = packed.base if packed is not None else base
    if base is None or internal in _COPY_REFUSED:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if packed is not None and internal not in compressed.GENERIC:
        if dims == 1:  # no compressed 1D textures
            ctx.set_error(E.GL_INVALID_ENUM)
            return
        if border != 0 or not compressed.encodable(packed):
            ctx.set_error(E.GL_INVALID_OPERATION)
            return
    if _copy_source_missing(ctx, base):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if not size_legal(level, (width, height)[:dims], border, target):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    inner = (width - 2 * border, height - 2 * border if dims == 2 else 1)
    stored = compressed.EIGHT_BIT[base] if packed is not None else internal
    if upload is not None and packed is None:
        stored = upload[0]  # a generic format stored uncompressed
    # (no client format and type: an unsized depth format takes Mesa's default, 24 bits)
    fmt = E.GL_DEPTH_COMPONENT if base == E.GL_DEPTH_COMPONENT else E.GL_RGBA
    image = teximage.store_image(stored, base, *inner, fmt, E.GL_NONE, None, ctx.pixel_store.values)
    _copy_into(ctx, image, 0, 0, x + border, y + border if dims == 2 else y, *inner)
    if packed is not None:  # Mesa's fallback copy: the pixels stored as a glTexSubImage
        image = compressed.encoded_level(packed, image, internal)
    set_level(texture, level, image._replace(internal=internal) if packed is None else image)


glCopyTexImage1D = gl_command(
    "glCopyTexImage1D", "enum int enum int int sizei int", dirties=Dirty.TEXTURE
)(lambda ctx, target, level, internal, x, y, width, border: _copy_tex_image(
    ctx, 1, target, level, internal, x, y, width, 1, border
))  # fmt: skip
glCopyTexImage2D = gl_command(
    "glCopyTexImage2D", "enum int enum int int sizei sizei int", dirties=Dirty.TEXTURE
)(lambda ctx, *args: _copy_tex_image(ctx, 2, *args))  # fmt: skip


def _copy_tex_sub_image(
    ctx: Context, dims: int, target: int, level: int, xoffset: int, yoffset: int,
    zoffset: int, x: int, y: int, width: int, height: int,
) -> None:  # fmt: skip
    found = _existing_level(ctx, target, level, dims)
    if found is None:
        return
    texture, image = found
    if not _inside(image, xoffset, yoffset, width, height, zoffset):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    misaligned = compressed.misaligned(image, xoffset, yoffset, width, height)
    if misaligned or not compressed.encodable_level(image):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if _copy_source_missing(ctx, image.base):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if isinstance(image, compressed.CompressedLevel):
        pixels = _framebuffer_rgba(ctx, x, y, width, height)
        if width and height:
            base = image.base
            eight_bit = teximage.store_image(
                compressed.EIGHT_BIT[base], base, width, height, E.GL_RGBA,
                E.GL_UNSIGNED_BYTE, None, ctx.pixel_store.values,
            )  # fmt: skip
            teximage.copy_image(eight_bit, 0, 0, pixels, _transfer(ctx))
            memory = image.region_blocks(xoffset, yoffset, width, height)
            sub = compressed.encoded_level(image.format, eight_bit, memory=memory)
            image.write_blocks(xoffset, yoffset, width, height, sub.blocks)
    else:
        into = image.slice(zoffset) if image.three_d else image
        _copy_into(ctx, into, xoffset, yoffset, x, y, width, height)
    level_changed(texture, level)


glCopyTexSubImage1D = gl_command(
    "glCopyTexSubImage1D", "enum int int int int sizei", dirties=Dirty.TEXTURE
)(lambda ctx, target, level, xoffset, x, y, width: _copy_tex_sub_image(
    ctx, 1, target, level, xoffset, 0, 0, x, y, width, 1
))  # fmt: skip
glCopyTexSubImage2D = gl_command(
    "glCopyTexSubImage2D", "enum int int int int int sizei sizei", dirties=Dirty.TEXTURE
)(lambda ctx, target, level, xoffset, yoffset, *rest: _copy_tex_sub_image(
    ctx, 2, target, level, xoffset, yoffset, 0, *rest
))  # fmt: skip
glCopyTexSubImage3D = gl_command(
    "glCopyTexSubImage3D", "enum int int int int int int sizei sizei", dirties=Dirty.TEXTURE
)(lambda ctx, *args: _copy_tex_sub_image(ctx, 3, *args))  # fmt: skip


# -- queries ------------------------------------------------------------------------------

_THREE_D = (E.GL_TEXTURE_3D, E.GL_PROXY_TEXTURE_3D)
_LEVEL_PARAMETERS = frozenset(
    {
        E.GL_TEXTURE_WIDTH,
        E.GL_TEXTURE_HEIGHT,
        E.GL_TEXTURE_DEPTH,
        E.GL_TEXTURE_BORDER,
        E.GL_TEXTURE_INTERNAL_FORMAT,
        E.GL_TEXTURE_DEPTH_SIZE,
        E.GL_TEXTURE_COMPRESSED,
        E.GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
        *SIZE_QUERIES,
    }
)


def level_parameter(ctx: Context, target: int, level: int, pname: int) -> tuple | None:
    """glGetTexLevelParameter's value, or None with its error."""
    texture = None
    if target in PROXIES:
        texture = ctx.proxy_textures[target]
    elif target in _DIMENSIONS and target != E.GL_TEXTURE_CUBE_MAP:
        texture = _target_object(ctx, target)
    else:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    if not level_in_range(ctx, level, 3 if target in _THREE_D else 2):
        return None
    if pname not in _LEVEL_PARAMETERS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    image = texture.levels[level]
    if pname == E.GL_TEXTURE_INTERNAL_FORMAT:
        return (E.GL_RGBA if image is None else compressed.reported(image),)
    packed = isinstance(image, compressed.CompressedLevel)
    if pname == E.GL_TEXTURE_COMPRESSED_IMAGE_SIZE:  # (measured: an empty level's too)
        if not packed or target in PROXIES:
            ctx.set_error(E.GL_INVALID_OPERATION)
            return None
        return (image.image_size(),)
    if image is None:
        return (0,)
    if pname == E.GL_TEXTURE_COMPRESSED:
        return (int(packed),)
    if pname in SIZE_QUERIES:
        return (image.sizes()[SIZE_QUERIES.index(pname)],)
    if pname == E.GL_TEXTURE_DEPTH_SIZE:
        return (formats.depth_size(image.storage),)
    return (
        {
            E.GL_TEXTURE_WIDTH: image.width,
            E.GL_TEXTURE_HEIGHT: image.height,
            E.GL_TEXTURE_DEPTH: image.depth,
            E.GL_TEXTURE_BORDER: image.border,
        }.get(pname, 0),
    )


def _level_query(target: int, level: int, pname: int, _output: Any = None) -> tuple:
    return target, level, pname


@gl_command(
    "glGetTexLevelParameteriv", "enum int enum out", convert=_level_query, compiled=False,
    output=lambda *_: np.zeros(1, np.int32), dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_level_parameteriv(
    ctx: Context, target: int, level: int, pname: int
) -> np.ndarray | None:
    return int_query(level_parameter(ctx, target, level, pname), False)


@gl_command(
    "glGetTexLevelParameterfv", "enum int enum out", convert=_level_query, compiled=False,
    output=lambda *_: np.zeros(1, np.float32), dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_level_parameterfv(
    ctx: Context, target: int, level: int, pname: int
) -> np.ndarray | None:
    values = level_parameter(ctx, target, level, pname)
    return None if values is None else np.array(values, np.float32)


def _depth_values(ctx: Context, image: teximage.StoredLevel, kind: int) -> np.ndarray:
    """A depth texture's texels as glGetTexImage gives them in a client type: its codes
    as they are into the type of their width (Mesa's memcpy: GL_UNSIGNED_SHORT of 16 bits,
    GL_UNSIGNED_INT of 32; not under GL_PACK_SWAP_BYTES), else as floats, scaled and biased,
    then converted (``_mesa_pack_depth_span``)."""
    bits, codes = image.depth_bits, np.ascontiguousarray(image.codes[..., 0])
    swap = ctx.pixel_store.values[E.GL_PACK_SWAP_BYTES]
    if not swap and (bits, kind) in ((16, E.GL_UNSIGNED_SHORT), (32, E.GL_UNSIGNED_INT)):
        return codes.astype(np.uint16 if bits == 16 else np.uint32)
    return client_values(transfer.depth_scale_bias(ctx.pixel_mode, texel_floats(codes, bits)), kind)


@gl_command(
    "glGetTexImage", "enum int enum enum void*",  # PyOpenGL's wrapper calls it through ctypes
    convert=lambda target, level, fmt, kind, array: (target, level, fmt, kind, output_bytes(array)),
    compiled=False, dirties=Dirty.NONE,
)  # fmt: skip
def get_tex_image(
    ctx: Context, target: int, level: int, fmt: int, kind: int, target_bytes: np.ndarray
) -> None:
    """The level's texels into the client memory ``target_bytes`` under GL_PACK_*."""
    if target not in _DIMENSIONS or target == E.GL_TEXTURE_CUBE_MAP:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if not level_in_range(ctx, level, _DIMENSIONS[target]):
        return
    # Mesa checks the format and type before it looks for the level (texgetimage.c).
    error = formats.format_type_error(fmt, kind)
    if error != E.GL_NO_ERROR:
        ctx.set_error(error)
        return
    image = _target_object(ctx, target).levels[level]
    if image is None or 0 in (image.width, image.height, image.depth):
        return  # nothing to read: no error for the format (getteximage_error_check)
    error = formats.teximage_format_error(image.base, fmt, kind)
    if error != E.GL_NO_ERROR:
        ctx.set_error(error)
        return
    words = _depth_values(ctx, image, kind) if image.depth_bits else None
    if isinstance(image, compressed.CompressedLevel):
        words = compressed.blit_words(image, fmt, kind)
        image = image.read_back()
    teximage.get_image(image, fmt, kind, target_bytes, ctx.pixel_store.values, words)

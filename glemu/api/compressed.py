"""Compressed texture images (GL 2.1 section 3.8.3): glCompressedTexImage1D/2D/3D,
glCompressedTexSubImage1D/2D/3D and glGetCompressedTexImage, with Mesa 22.3's checks in its
order (``teximage.c``: ``compressed_texture_error_check``, ``compressed_subtexture_error_check``;
``texgetimage.c``: ``getcompressedteximage_error_check``); the formats are
``pixels.compressed``'s. Mesa compresses no 1D texture: glCompressedTexImage1D and
glCompressedTexSubImage1D are always GL_INVALID_ENUM; and no 3D texture given compressed:
glCompressedTexImage3D is GL_INVALID_ENUM, glCompressedTexSubImage3D GL_INVALID_OPERATION
on GL_TEXTURE_3D. Cube map faces are 2D images as GL_TEXTURE_2D's are.

PyOpenGL 4.0 (``GL/images.py: compressedImageFunction``) drops the ``imageSize`` argument and
passes the byte count of ``data`` (``ArrayDatatype.arrayByteCount``: a list has none, its
TypeError; None is a NULL pointer of 0 bytes), with the sizes and offsets given as floats
rounded to ints; its glGetCompressedTexImage writes into the array given (else one it makes
of GL_TEXTURE_COMPRESSED_IMAGE_SIZE bytes) and returns None.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..pixels import compressed
from .buffers import client_bytes as output_bytes
from .command import gl_command
from .teximage import (
    PROXIES,
    image_dimensions,
    image_target,
    level_changed,
    level_in_range,
    set_level,
    size_legal,
)


def _data(data: Any) -> tuple[int, np.ndarray | None]:
    """The image size PyOpenGL computes for ``data`` and its bytes (None: NULL)."""
    if data is None:
        return 0, None
    if isinstance(data, str):
        data = data.encode("utf-8")
    if isinstance(data, bytes | bytearray | memoryview | ctypes.Array):
        raw = np.frombuffer(data, np.uint8).copy()
    elif isinstance(data, np.ndarray):
        raw = np.ascontiguousarray(data).reshape(-1).view(np.uint8).copy()
    else:
        raise TypeError("this type has no size")  # arrayByteCount of a list or a number
    return raw.size, raw


def _image_convert(*args: Any) -> tuple:
    *head, data = args
    return (*head, *_data(data))


def _passed(*args: Any) -> tuple:
    """What PyOpenGL's wrapper passes the C function: the data's size before the data."""
    *head, data = args
    return (*head, _data(data)[0], data)


def _compressed_image(
    ctx: Context, target: int, level: int, internal: int, width: int, height: int,
    border: int, size: int, data: np.ndarray | None,
) -> None:  # fmt: skip
    texture = image_target(ctx, target, 2, proxies=True)
    if texture is None:
        return
    fmt = compressed.compressed_format(internal)
    if fmt is None:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if not level_in_range(ctx, level):
        return
    if border != 0:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if size != compressed.image_size(fmt, max(width, 0), max(height, 0)) or min(width, height) < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    proxy = target in PROXIES
    if not size_legal(level, (width, height), 0, target):
        if proxy:
            set_level(texture, level, None)
        else:
            ctx.set_error(E.GL_INVALID_VALUE)
        return
    if proxy:
        image = compressed.CompressedLevel.proxy(fmt, width, height, internal)
    else:
        blocks = np.zeros(size, np.uint8) if data is None else data[:size]
        image = compressed.CompressedLevel(fmt, width, height, blocks, internal)
    set_level(texture, level, image)
    if not proxy:
        _generation_failed(ctx, texture, level)


def _generation_failed(ctx: Context, texture: Any, level: int) -> None:
    """Mesa cannot make GL_GENERATE_MIPMAP's levels of an ETC2 image (it does not compress
    into ETC2): GL_OUT_OF_MEMORY, the levels made of undefined blocks (measured; glemu's are
    zero)."""
    image = texture.levels[level]
    generate = texture.generate_mipmap and level == texture.base_level
    if generate and level < texture.max_level and not compressed.encodable(image.format):
        if image.width > 0:
            ctx.set_error(E.GL_OUT_OF_MEMORY)


def _not_proxy(values: tuple) -> bool:
    """A proxy's glCompressedTexImage is executed at once, as Mesa's save_ function does."""
    return values[0] not in PROXIES


glCompressedTexImage2D = gl_command(
    "glCompressedTexImage2D", "enum int enum sizei sizei int pointer", convert=_image_convert,
    passed=_passed, compiled=_not_proxy, dirties=Dirty.TEXTURE,
)(_compressed_image)  # fmt: skip


@gl_command(
    "glCompressedTexImage1D", "enum int enum sizei int pointer", convert=_image_convert,
    passed=_passed, compiled=_not_proxy, dirties=Dirty.TEXTURE,
)  # fmt: skip
def compressed_tex_image_1d(ctx: Context, *args: Any) -> None:
    """Mesa compresses no 1D texture (``_mesa_target_can_be_compressed``)."""
    ctx.set_error(E.GL_INVALID_ENUM)


def _compressed_sub_image(
    ctx: Context, target: int, level: int, x: int, y: int, width: int, height: int,
    internal: int, size: int, data: np.ndarray | None,
) -> None:  # fmt: skip
    texture = image_target(ctx, target, 2, proxies=False)  # (a cube map's face)
    if texture is None:
        return
    fmt = compressed.compressed_format(internal)
    if fmt is None:
        generic = internal in compressed.GENERIC
        ctx.set_error(E.GL_INVALID_ENUM if generic else E.GL_INVALID_OPERATION)
        return
    if not level_in_range(ctx, level):
        return
    if size != compressed.image_size(fmt, max(width, 0), max(height, 0)):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    image = texture.levels[level]
    if image is None or image.internal != internal:  # (Mesa: the format as named)
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if min(width, height) < 0 or not compressed.inside(image, x, y, width, height):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if compressed.misaligned(image, x, y, width, height):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if data is not None and width and height:
        image.write_blocks(x, y, width, height, data[:size])
        level_changed(texture, level)
        _generation_failed(ctx, texture, level)


glCompressedTexSubImage2D = gl_command(
    "glCompressedTexSubImage2D", "enum int int int sizei sizei enum pointer",
    convert=_image_convert, passed=_passed, dirties=Dirty.TEXTURE,
)(_compressed_sub_image)  # fmt: skip


@gl_command(
    "glCompressedTexSubImage1D", "enum int int sizei enum pointer", convert=_image_convert,
    passed=_passed, dirties=Dirty.TEXTURE,
)  # fmt: skip
def compressed_tex_sub_image_1d(ctx: Context, *args: Any) -> None:
    """Mesa has no compressed 1D texture (``compressed_subtexture_target_check``)."""
    ctx.set_error(E.GL_INVALID_ENUM)


@gl_command(
    "glCompressedTexImage3D", "enum int enum sizei sizei sizei int pointer",
    convert=_image_convert, passed=_passed, compiled=_not_proxy, dirties=Dirty.TEXTURE,
)  # fmt: skip
def compressed_tex_image_3d(ctx: Context, *args: Any) -> None:
    """Mesa 22.3 takes no compressed 3D image (``_mesa_target_can_be_compressed``; only
    a 2D array, a GL 3.0 target, could be), whatever the arguments."""
    ctx.set_error(E.GL_INVALID_ENUM)


@gl_command(
    "glCompressedTexSubImage3D", "enum int int int int sizei sizei sizei enum pointer",
    convert=_image_convert, passed=_passed, dirties=Dirty.TEXTURE,
)  # fmt: skip
def compressed_tex_sub_image_3d(ctx: Context, target: int, *args: Any) -> None:
    """Mesa's ``compressed_subtexture_target_check``: no format is compressed in 3D
    (GL_INVALID_OPERATION, before any other check), another target GL_INVALID_ENUM."""
    ctx.set_error(E.GL_INVALID_OPERATION if target == E.GL_TEXTURE_3D else E.GL_INVALID_ENUM)


@gl_command(
    "glGetCompressedTexImage", "enum int void*",  # PyOpenGL's raw function, through ctypes
    convert=lambda target, level, img: (target, level, None if img is None else output_bytes(img)),
    compiled=False, dirties=Dirty.NONE,
)  # fmt: skip
def get_compressed_tex_image(
    ctx: Context, target: int, level: int, target_bytes: np.ndarray | None
) -> None:
    """The level's block bytes into the client memory ``target_bytes``."""
    dims = image_dimensions(target)
    if dims is None:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if not level_in_range(ctx, level, dims):
        return
    image = image_target(ctx, target, dims, proxies=False).levels[level]
    if image is None:
        # Mesa checks the call's sizes, a missing level's 0 x 0 x 0: a 1D image's height
        # and a 2D one's depth must be 1, a 3D one's or a face's pass (then nothing).
        if target in (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D):
            ctx.set_error(E.GL_INVALID_VALUE)
        return
    if not isinstance(image, compressed.CompressedLevel):
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if target_bytes is not None:
        count = min(image.blocks.size, target_bytes.size)
        target_bytes[:count] = image.blocks[:count]

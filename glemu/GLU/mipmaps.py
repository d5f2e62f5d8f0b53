"""gluScaleImage and the mipmap builds (gluBuild1DMipmaps, gluBuild2DMipmaps,
gluBuild3DMipmaps and their *Levels forms) as SGI libGLU 9.0 makes them
(``src/libutil/mipmap.c``).

Each is a function of a GL namespace of C entry points (``glemu.GLU`` passes glemu's, the
image uploads without the pack state PyOpenGL's wrappers set) and makes the calls libGLU
makes, in its order: it reads the pixel store state, sizes the texture with proxy textures
(``closest_fit``), sets the unpack state its own images need, uploads each level, and puts
the unpack state back. The image arithmetic is ``images``'. Where libGLU uploads an image
that Mesa reads past (a level's rows not padded to GL_UNPACK_ALIGNMENT: the first level it
computes is uploaded as it is; a packed type's 1D levels, which it filters as one
component; every computed 3D level), the same bytes are uploaded here, and Mesa's reads
past them read zeros.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

import numpy as np

from ..core import enums as E
from ..pixels.formats import FORMAT_COMPONENTS
from ..pixels.unpack import image_slices, layout
from . import images
from .constants import (
    GLU_INVALID_ENUM,
    GLU_INVALID_OPERATION,
    GLU_INVALID_VALUE,
    GLU_OUT_OF_MEMORY,
)

Levels = tuple[int, int, int]  # the *Levels forms' level, base and max

# retrieveStoreModes: the pixel store values libGLU reads.
_STORE = tuple(
    getattr(E, f"GL_{direction}_{name}")
    for direction in ("UNPACK", "PACK")
    for name in ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "LSB_FIRST", "SWAP_BYTES")
)
# retrieveStoreModes3D's, besides.
_STORE_3D = tuple(
    getattr(E, f"GL_{direction}_{name}")
    for direction in ("UNPACK", "PACK")
    for name in ("SKIP_IMAGES", "IMAGE_HEIGHT")
)
_ALIGNMENTS = (E.GL_UNPACK_ALIGNMENT, E.GL_PACK_ALIGNMENT)
# What libGLU restores after a build, in its order.
_RESTORED = (
    E.GL_UNPACK_ALIGNMENT,
    E.GL_UNPACK_SKIP_ROWS,
    E.GL_UNPACK_SKIP_PIXELS,
    E.GL_UNPACK_ROW_LENGTH,
    E.GL_UNPACK_SWAP_BYTES,
)
# closestFit's proxy for each 2D target (every other target is taken as a 1D one).
_PROXIES_2D = {
    E.GL_TEXTURE_2D: E.GL_PROXY_TEXTURE_2D,
    E.GL_PROXY_TEXTURE_2D: E.GL_PROXY_TEXTURE_2D,
    **dict.fromkeys(
        range(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X, E.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z + 1),
        E.GL_PROXY_TEXTURE_CUBE_MAP,
    ),
}
_LARGEST = 2**31 - 1  # libGLU sizes its buffers in a GLint


def _queried(value: Any, default: int) -> int:
    """A query's value, or ``default`` when it gave none: when the query failed (inside
    glBegin/glEnd, say, where libGLU goes on with memory the query never wrote, or crashes
    on glGetString's NULL), glemu goes on with GL's initial values, and the uploads fail
    as the GL calls there do."""
    return default if value is None else int(value)


def pixel_store(gl: Any, three_d: bool = False) -> dict[int, int]:
    """The pixel store values libGLU reads (retrieveStoreModes; ``three_d``:
    retrieveStoreModes3D, the image height and skipped images too)."""
    return {
        pname: _queried(gl.glGetIntegerv(pname), 4 if pname in _ALIGNMENTS else 0)
        for pname in _STORE + (_STORE_3D if three_d else ())
    }


def _restore(gl: Any, store: Mapping[int, int]) -> None:
    for pname in _RESTORED:
        gl.glPixelStorei(pname, store[pname])
    if E.GL_UNPACK_IMAGE_HEIGHT in store:  # a 3D build's
        gl.glPixelStorei(E.GL_UNPACK_SKIP_IMAGES, store[E.GL_UNPACK_SKIP_IMAGES])
        gl.glPixelStorei(E.GL_UNPACK_IMAGE_HEIGHT, store[E.GL_UNPACK_IMAGE_HEIGHT])


def _unpack_16bit(gl: Any) -> None:
    """The unpack state of libGLU's own 16-bit images (rows of whole shorts)."""
    gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 2)
    for pname in (E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_ROW_LENGTH):
        gl.glPixelStorei(pname, 0)
    gl.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)


def _log2(value: int) -> int:
    """computeLog: the exact log2 of a power of two, -1 for any other value."""
    return value.bit_length() - 1 if value > 0 and value & (value - 1) == 0 else -1


def _nearest_power(value: int) -> int:
    """nearestPower: the power of two next to ``value`` by its two top bits: 2^k for values
    in [2^k, 1.5 * 2^k), else 2^(k+1)."""
    top = value.bit_length() - 1
    return 1 << (top + 1) if top > 0 and value >> (top - 1) == 3 else 1 << top


def _gl_version(gl: Any) -> float:
    """strtod of GL_VERSION: the number it starts with (0 if none)."""
    match = re.match(rb"\s*(\d+(\.\d*)?|\.\d+)", gl.glGetString(E.GL_VERSION) or b"")
    return float(match.group(1)) if match else 0.0


def closest_fit(
    gl: Any, target: int, width: int, height: int, internal: int, fmt: int, kind: int
) -> tuple[int, int]:
    """closestFit: the nearest power-of-two size, halved until a proxy texture of its level
    1 (and so, libGLU assumes, all its levels) fits: PROXY_TEXTURE_2D for a 2D target,
    PROXY_TEXTURE_CUBE_MAP for a cube face, PROXY_TEXTURE_1D for any other target. When even 1 x 1
    does not fit, or before GL 1.1, the nearest powers clamped to GL_MAX_TEXTURE_SIZE."""
    if _gl_version(gl) >= 1.1:
        fit_width, fit_height = _nearest_power(width), _nearest_power(height)
        while True:
            level_width = fit_width >> 1 if fit_width > 1 else fit_width
            level_height = fit_height >> 1 if fit_height > 1 else fit_height
            if target in _PROXIES_2D:
                proxy = _PROXIES_2D[target]
                gl.glTexImage2D(proxy, 1, internal, level_width, level_height, 0, fmt, kind, None)
            else:
                proxy = E.GL_PROXY_TEXTURE_1D
                gl.glTexImage1D(proxy, 1, internal, level_width, 0, fmt, kind, None)
            if _queried(gl.glGetTexLevelParameteriv(proxy, 1, E.GL_TEXTURE_WIDTH), 0):
                return fit_width, fit_height
            if fit_width == 1 and fit_height == 1:
                break
            fit_width, fit_height = level_width, level_height
    fit_width, fit_height = _nearest_power(width), _nearest_power(height)
    largest = _queried(gl.glGetIntegerv(E.GL_MAX_TEXTURE_SIZE), max(fit_width, fit_height))
    return min(fit_width, largest), min(fit_height, largest)


def check_arguments(fmt: int, kind: int) -> int:
    """checkMipmapArgs: GLU_INVALID_ENUM for a format or type of neither GL 1.2's (or
    GL_STENCIL_INDEX), GLU_INVALID_OPERATION for a packed type with a format it does not
    pack, else 0."""
    if fmt not in images.FORMATS or kind not in images.TYPES or fmt == E.GL_STENCIL_INDEX:
        return GLU_INVALID_ENUM
    if not images.format_takes(fmt, kind):
        return GLU_INVALID_OPERATION
    return 0


def _legal_levels(levels: Levels, last: int) -> bool:
    """isLegalLevels: 0 <= base, level <= base <= max <= the last level there is."""
    level, base, top = levels
    return 0 <= base and level <= base <= top <= last


# -- gluScaleImage -------------------------------------------------------------------------


def scale_image(
    gl: Any,
    fmt: int,
    width_in: int,
    height_in: int,
    type_in: int,
    data_in: np.ndarray | None,
    width_out: int,
    height_out: int,
    type_out: int,
    data_out: np.ndarray | None,
) -> int:
    """gluScaleImage: the client image ``data_in`` (read under GL_UNPACK_*) scaled into
    ``data_out`` (written under GL_PACK_*) through libGLU's 16-bit image; 0 (also for an
    empty image, which changes nothing) or a GLU error code. Client memory is flat uint8
    (None: none; nothing is read from or written into it)."""
    if 0 in (width_in, height_in, width_out, height_out):
        return 0
    if min(width_in, height_in, width_out, height_out) < 0:
        return GLU_INVALID_VALUE
    if fmt not in images.FORMATS or not {type_in, type_out} <= images.TYPES:
        return GLU_INVALID_ENUM
    if not (images.format_takes(fmt, type_in) and images.format_takes(fmt, type_out)):
        return GLU_INVALID_OPERATION
    sizes = ((width_in, height_in), (width_out, height_out))
    if any(images.image_bytes(w, h, fmt, E.GL_UNSIGNED_SHORT) > _LARGEST for w, h in sizes):
        return GLU_OUT_OF_MEMORY
    if data_out is not None and not data_out.flags.writeable:
        raise TypeError("gluScaleImage: dataout is read-only memory (give an array to write)")
    store = pixel_store(gl)
    image = images.read_image16(data_in, width_in, height_in, fmt, type_in, store)
    scaled = images.scale16(image, width_out, height_out)
    if data_out is not None:
        images.write_image16(scaled, fmt, type_out, store, data_out)
    return 0


# -- the builds -----------------------------------------------------------------------------


def build(
    gl: Any,
    target: int,
    internal: int,
    size: tuple[int, ...],
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    levels: Levels | None = None,
) -> int:
    """gluBuild1DMipmaps or gluBuild2DMipmaps (``size``: the width, or width and height;
    ``levels`` None: the size from ``closest_fit``, every level), or their *Levels forms
    (``levels``: the image's level number and the range uploaded; the larger side's log2
    gives the last level, so it must be a power of two, the other side is taken as it is);
    0 or a GLU error code."""
    error = check_arguments(fmt, kind)
    if error:
        return error
    if min(size) < 1:
        return GLU_INVALID_VALUE
    if levels is None:
        width, height = (*size, 1)[:2]  # a 1D image is fitted as one row
        fit = closest_fit(gl, target, width, height, internal, fmt, kind)[: len(size)]
        levels = (0, 0, max(_log2(side) for side in fit))
    else:
        fit = size
        if not _legal_levels(levels, max(_log2(side) for side in size) + levels[0]):
            return GLU_INVALID_VALUE
    if len(size) == 1:
        return _build_1d(gl, target, internal, size[0], fit[0], fmt, kind, levels, data)
    if kind == E.GL_BITMAP:
        return _build_2d_bitmap(gl, target, internal, *size, fmt, kind, data)
    return _build_2d(gl, target, internal, size, fit, fmt, kind, levels, data)


def _build_1d(
    gl: Any,
    target: int,
    internal: int,
    width: int,
    fit: int,
    fmt: int,
    kind: int,
    levels: Levels,
    data: np.ndarray | None,
) -> int:
    """gluBuild1DMipmapLevelsCore: the levels from the 16-bit image, each scaled by
    ``images.scale16`` from the one before, uploaded as GL_UNSIGNED_SHORT. libGLU filters
    as many shorts per pixel as the type has elements: one for a packed type, whose image
    has 3 or 4 (its levels keep the rest of the buffer they are computed into)."""
    first_level, base, top = levels
    last = _log2(fit) + first_level
    store = pixel_store(gl)
    if images.image_bytes(width, 1, fmt, E.GL_UNSIGNED_SHORT) > _LARGEST:
        return GLU_OUT_OF_MEMORY
    image = images.read_image16(data, width, 1, fmt, kind, store).reshape(-1)
    filtered = images.group_elements(fmt, kind)
    _unpack_16bit(gl)
    spare = None  # libGLU's second buffer, made at the first scaling (malloc'd: zeros here)
    image_width, level_width = width, fit
    for level in range(first_level, last + 1):
        if image_width != level_width:
            if spare is None:
                spare = np.zeros(level_width * FORMAT_COMPONENTS[fmt], np.uint16)
            pixels = image[: image_width * filtered].reshape(1, image_width, filtered)
            scaled = images.scale16(pixels, level_width, 1).reshape(-1)
            spare[: scaled.size] = scaled
            image, spare, image_width = spare, image, level_width
        if base <= level <= top:
            gl.glTexImage1D(
                target, level, internal, image_width, 0, fmt, E.GL_UNSIGNED_SHORT, image.tobytes()
            )
        level_width = max(level_width // 2, 1)
    _restore(gl, store)
    return 0


def _build_2d(
    gl: Any,
    target: int,
    internal: int,
    size: tuple[int, int],
    fit: tuple[int, int],
    fmt: int,
    kind: int,
    levels: Levels,
    data: np.ndarray | None,
) -> int:
    """gluBuild2DMipmapLevelsCore: the levels in the client's own type. An image of the
    fitted size is uploaded from the client's memory (under its row length, alignment and
    byte order) and halved from it; any other is box-filtered to the fitted size first.
    Then each level is the one before halved, uploaded with rows padded to the client's
    alignment (but not the first computed one: libGLU uploads it unpadded)."""
    first_level, base, top = levels
    (width, height), (level_width, level_height) = size, fit
    last = max(_log2(level_width), _log2(level_height)) + first_level
    store = pixel_store(gl)
    source, first, swapped = images.client_image(data, width, height, fmt, kind, store)
    for pname in (E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_ROW_LENGTH):
        gl.glPixelStorei(pname, 0)
    computed = first_level  # the level of the first image computed
    if size == fit:
        if base <= first_level <= top:
            gl.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, store[E.GL_UNPACK_ROW_LENGTH])
            client = b"" if data is None else data[first:].tobytes()
            gl.glTexImage2D(target, first_level, internal, width, height, 0, fmt, kind, client)
        gl.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 0)
        if last == 0:
            _restore(gl, store)
            return 0
        elements = images.halve(source, swapped)
        level_width, level_height = max(width // 2, 1), max(height // 2, 1)
        computed += 1
    else:
        elements = images.box_scale(source, level_width, level_height)
    row_bytes = level_width * source.group * elements.itemsize
    image = images.TypedImage(elements, kind, source.group, level_width, level_height, row_bytes)
    gl.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
    if base <= computed <= top:
        gl.glTexImage2D(
            target, computed, internal, level_width, level_height, 0, fmt, kind, elements.tobytes()
        )
    alignment = store[E.GL_UNPACK_ALIGNMENT]
    for level in range(computed + 1, last + 1):
        image = _halved(image)
        if base <= level <= top:
            pixels = _padded_rows(image, alignment)
            gl.glTexImage2D(
                target, level, internal, image.width, image.height, 0, fmt, kind, pixels
            )
    _restore(gl, store)
    return 0


def _halved(image: images.TypedImage) -> images.TypedImage:
    """The next level: the image halved, its rows' bytes halved with its width as libGLU
    keeps them (truncated: a level of odd width is then read with rows of the wrong
    length)."""
    width, height, row_bytes = image.width, image.height, image.row_bytes
    if width > 1:
        width, row_bytes = width // 2, row_bytes // 2
    return image._replace(
        elements=images.halve(image),
        width=width,
        height=max(height // 2, 1),
        row_bytes=row_bytes,
    )


def _padded_rows(image: images.TypedImage, alignment: int) -> bytes:
    """A level's bytes as libGLU uploads them: as they are when its rows fill whole units
    of the alignment, else each row copied (row_bytes apart) into rows padded to it."""
    compact = image.elements.view(np.uint8)
    if image.row_bytes % alignment == 0:
        return compact.tobytes()
    stride = image.row_bytes + alignment - image.row_bytes % alignment
    padded = np.zeros(stride * image.height, np.uint8)
    for row in range(image.height):
        part = compact[row * image.row_bytes : (row + 1) * image.row_bytes]
        padded[row * stride : row * stride + part.size] = part
    return padded.tobytes()


def _build_2d_bitmap(
    gl: Any,
    target: int,
    internal: int,
    width: int,
    height: int,
    fmt: int,
    kind: int,
    data: np.ndarray | None,
) -> int:
    """bitmapBuild2DMipmaps, libGLU's build for GL_BITMAP data (the *Levels forms' level
    range ignored): the size from ``closest_fit`` and every level from 0, each scaled by
    ``images.scale16`` from the 16-bit image, uploaded as GL_UNSIGNED_SHORT."""
    store = pixel_store(gl)
    level_width, level_height = closest_fit(gl, target, width, height, internal, fmt, kind)
    last = max(_log2(level_width), _log2(level_height))
    if images.image_bytes(width, height, fmt, E.GL_UNSIGNED_SHORT) > _LARGEST:
        return GLU_OUT_OF_MEMORY
    image = images.read_image16(data, width, height, fmt, kind, store)
    _unpack_16bit(gl)
    for level in range(last + 1):
        if image.shape[:2] != (level_height, level_width):
            image = images.scale16(image, level_width, level_height)
        gl.glTexImage2D(
            target,
            level,
            internal,
            level_width,
            level_height,
            0,
            fmt,
            E.GL_UNSIGNED_SHORT,
            image.tobytes(),
        )
        level_width, level_height = max(level_width // 2, 1), max(level_height // 2, 1)
    _restore(gl, store)
    return 0


# -- the 3D builds --------------------------------------------------------------------------


def closest_fit_3d(
    gl: Any, size: tuple[int, int, int], internal: int, fmt: int, kind: int
) -> tuple[int, int, int]:
    """closestFit3D: the nearest power-of-two sizes, halved until a PROXY_TEXTURE_3D of
    their level 1 fits (whatever the GL version); 1 x 1 x 1 when even that does not."""
    fit = tuple(_nearest_power(side) for side in size)
    while True:
        one = tuple(side >> 1 if side > 1 else side for side in fit)
        gl.glTexImage3D(E.GL_PROXY_TEXTURE_3D, 1, internal, *one, 0, fmt, kind, None)
        if _queried(gl.glGetTexLevelParameteriv(E.GL_PROXY_TEXTURE_3D, 1, E.GL_TEXTURE_WIDTH), 0):
            return fit
        if fit == (1, 1, 1):
            return fit
        fit = one


def build_3d(
    gl: Any,
    target: int,
    internal: int,
    size: tuple[int, int, int],
    fmt: int,
    kind: int,
    data: np.ndarray | None,
    levels: Levels | None = None,
) -> int:
    """gluBuild3DMipmaps (``levels`` None: the size from ``closest_fit_3d``, every level)
    or gluBuild3DMipmapLevels (``levels``: the image's level number and the range
    uploaded; the largest side's log2 gives the last level); 0 or a GLU error code."""
    error = check_arguments(fmt, kind)
    if error:
        return error
    if min(size) < 1:
        return GLU_INVALID_VALUE
    if kind == E.GL_BITMAP:
        return GLU_INVALID_ENUM
    if levels is None:
        fit = closest_fit_3d(gl, size, internal, fmt, kind)
        levels = (0, 0, max(_log2(side) for side in fit))
    else:
        fit = size
        if not _legal_levels(levels, max(_log2(side) for side in size) + levels[0]):
            return GLU_INVALID_VALUE
    return _build_3d(gl, target, internal, size, fit, fmt, kind, levels, data)


def _build_3d(
    gl: Any,
    target: int,
    internal: int,
    size: tuple[int, int, int],
    fit: tuple[int, int, int],
    fmt: int,
    kind: int,
    levels: Levels,
    data: np.ndarray | None,
) -> int:
    """gluBuild3DMipmapLevelsCore: the levels in the client's own type. The client's image
    is addressed by its unpack state (its first pixel past the skips, rows ROW_LENGTH
    apart, images IMAGE_HEIGHT rows apart), but uploaded, when of the fitted size, with
    the skips, row length and image height set to 0 (GL then reads it with rows of its
    width); any other size is scaled to the fitted one first (``_scaled_3d``). Each level
    is then the one before halved (``images.halve_3d``), uploaded as it is under the
    client's alignment, with libGLU's row and image sizes: the image size is not halved
    along with the rows once the height is 1."""
    first_level, base, top = levels
    last = max(_log2(side) for side in fit) + first_level
    store = pixel_store(gl, three_d=True)
    item = images.element_type(kind).itemsize
    pixel = item * images.group_elements(fmt, kind)
    first, row = layout(store, "UNPACK", size[0], pixel)
    image = (store[E.GL_UNPACK_IMAGE_HEIGHT] or size[1]) * row
    first += store[E.GL_UNPACK_SKIP_IMAGES] * image
    client = np.zeros(0, np.uint8) if data is None else data[first:]
    swapped = bool(store[E.GL_UNPACK_SWAP_BYTES]) and item > 1
    for pname in (E.GL_UNPACK_SKIP_ROWS, E.GL_UNPACK_SKIP_PIXELS, E.GL_UNPACK_ROW_LENGTH):
        gl.glPixelStorei(pname, 0)
    gl.glPixelStorei(E.GL_UNPACK_SKIP_IMAGES, 0)
    gl.glPixelStorei(E.GL_UNPACK_IMAGE_HEIGHT, 0)
    level = first_level
    if size == fit:
        if base <= level <= top:
            gl.glTexImage3D(target, level, internal, *size, 0, fmt, kind, client.tobytes())
        if last == 0:
            _restore(gl, store)
            return 0
        source = images.halve_3d(client, fmt, kind, size, row, image, swapped).view(np.uint8)
        fit = tuple(max(side // 2, 1) for side in size)
        level += 1
    else:
        source = _scaled_3d(gl, client, size, fit, fmt, kind)
    row = fit[0] * pixel
    image = row * fit[1]
    gl.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
    if base <= level <= top:
        gl.glTexImage3D(target, level, internal, *fit, 0, fmt, kind, source.tobytes())
    width, height, depth = fit
    for computed in range(level + 1, last + 1):
        halved = images.halve_3d(source, fmt, kind, (width, height, depth), row, image, False)
        source = halved.view(np.uint8)
        if width > 1:
            width, row = width // 2, row // 2
        if height > 1:
            height, image = height // 2, row * (height // 2)
        depth = max(depth // 2, 1)
        if base <= computed <= top:
            gl.glTexImage3D(
                target, computed, internal, width, height, depth, 0, fmt, kind, source.tobytes()
            )
    _restore(gl, store)
    return 0


def _scaled_3d(
    gl: Any,
    client: np.ndarray,
    size: tuple[int, int, int],
    fit: tuple[int, int, int],
    fmt: int,
    kind: int,
) -> np.ndarray:
    """gluScaleImage3D as the build calls it: the client's image (from its first pixel,
    under the unpack state the build has just set: no skips, rows of its width) read into
    libGLU's 16-bit image slice by slice, scaled (``images.scale16_3d``) and written in
    the client's type under the client's GL_PACK_* state into a buffer of the fitted
    image's bytes (what lies past them, where the pack state pads rows, is lost)."""
    store = pixel_store(gl, three_d=True)
    slices = image_slices(client, *size, fmt, kind, store, "UNPACK")
    before = np.stack(
        [images.read_image16(part, *size[:2], fmt, kind, values) for part, values in slices]
    )
    after = images.scale16_3d(before, *fit)
    pixel = images.element_type(kind).itemsize * images.group_elements(fmt, kind)
    first, row = layout(store, "PACK", fit[0], pixel)
    stride = (store[E.GL_PACK_IMAGE_HEIGHT] or fit[1]) * row
    needed = first + (store[E.GL_PACK_SKIP_IMAGES] + fit[2]) * stride + row
    memory = np.zeros(max(needed, 0), np.uint8)
    for z, (part, values) in enumerate(image_slices(memory, *fit, fmt, kind, store, "PACK")):
        images.write_image16(after[z], fmt, kind, values, part)
    return memory[: pixel * fit[0] * fit[1] * fit[2]]

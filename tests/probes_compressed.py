"""Probes of compressed textures, run on glemu and on Mesa (tests/test_textures_against_mesa.py):
the formats listed, the generic formats' choices and encodings, S3TC and LATC blocks decoded
(glGetTexImage), glGetCompressedTexImage, sub-images, errors and display lists. Each takes the
GL namespace and returns its observations."""

from __future__ import annotations

import hashlib

import numpy as np
from probes_state import _attempt

DXT1, DXT1_RGBA, DXT3, DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
LATC1, LATC2 = 0x8C70, 0x8C72
ETC2_RGB8, ETC2_RGBA8, ETC2_PUNCH = 0x9274, 0x9278, 0x9276
BLOCK_BYTES = {
    DXT1: 8, DXT1_RGBA: 8, DXT3: 16, DXT5: 16, LATC1: 8, LATC2: 16,
    ETC2_RGB8: 8, ETC2_RGBA8: 16, ETC2_PUNCH: 8,
}  # fmt: skip
GENERIC = [
    "GL_COMPRESSED_RGB",
    "GL_COMPRESSED_RGBA",
    "GL_COMPRESSED_ALPHA",
    "GL_COMPRESSED_LUMINANCE",
    "GL_COMPRESSED_LUMINANCE_ALPHA",
    "GL_COMPRESSED_INTENSITY",
]
SIZES = ["RED", "GREEN", "BLUE", "ALPHA", "LUMINANCE", "INTENSITY"]


def _digest(array) -> str:
    return hashlib.sha1(np.ascontiguousarray(array).tobytes()).hexdigest()


def _level(gl, target=None, level=0):
    """The level's queries, its compressed bytes and its RGBA texels."""
    target = target or gl.GL_TEXTURE_2D
    query = lambda p: int(gl.glGetTexLevelParameteriv(target, level, p))  # noqa: E731
    out = {
        "compressed": query(gl.GL_TEXTURE_COMPRESSED),
        "internal": query(gl.GL_TEXTURE_INTERNAL_FORMAT),
        "width": query(gl.GL_TEXTURE_WIDTH),
        "height": query(gl.GL_TEXTURE_HEIGHT),
        "sizes": [query(getattr(gl, f"GL_TEXTURE_{c}_SIZE")) for c in SIZES],
    }
    if out["compressed"]:
        size = query(gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE)
        blocks = np.zeros(size, np.uint8)
        out["returned"] = gl.glGetCompressedTexImage(target, level, blocks)
        if out["width"] % 4 == 0 and out["height"] % 4 == 0:  # (past the edge: undefined)
            out["blocks"] = _digest(blocks)
    depth = query(gl.GL_TEXTURE_DEPTH)  # (a 3D image's slices are read too)
    texels = np.zeros((depth, out["height"], out["width"], 4), np.uint8)
    gl.glGetTexImage(target, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
    out["texels"] = texels.tolist() if texels.size <= 64 else _digest(texels)
    out["error"] = gl.glGetError()
    return out


def _image(width, height, seed, channels=4):
    rng = np.random.default_rng(seed)
    smooth = np.linspace(0, 255, width * height * channels).reshape(height, width, channels)
    noise = rng.integers(-40, 40, (height, width, channels))
    image = np.clip(smooth + noise, 0, 255).astype(np.uint8)
    image[: height // 2, : width // 2, -1] = 255  # opaque, transparent and in-between alphas
    image[height // 2 :, width // 2 :, -1] = (
        rng.integers(0, 2, (height - height // 2, width - width // 2)) * 255
    )
    return image


def listed_formats(gl):
    """GL_NUM_COMPRESSED_TEXTURE_FORMATS and GL_COMPRESSED_TEXTURE_FORMATS."""
    count = int(gl.glGetIntegerv(gl.GL_NUM_COMPRESSED_TEXTURE_FORMATS))
    return count, np.asarray(gl.glGetIntegerv(gl.GL_COMPRESSED_TEXTURE_FORMATS)).tolist()


def generic_formats(gl):
    """The generic formats under each hint: the format chosen and, for the compressed ones,
    Mesa's encoding of random and smooth images (sizes 16, 6 x 6, 2 x 1), from RGBA, RGB,
    luminance and float data."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    out = [int(gl.glGetIntegerv(gl.GL_TEXTURE_COMPRESSION_HINT))]
    for hint in ("GL_NICEST", "GL_FASTEST", "GL_DONT_CARE"):
        gl.glHint(gl.GL_TEXTURE_COMPRESSION_HINT, getattr(gl, hint))
        out.append(int(gl.glGetIntegerv(gl.GL_TEXTURE_COMPRESSION_HINT)))
        for name in GENERIC:
            for seed, (w, h) in enumerate(((16, 16), (6, 6), (2, 1), (32, 8))):
                image = _image(w, h, seed)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, name), w, h, 0, gl.GL_RGBA,
                                gl.GL_UNSIGNED_BYTE, image)  # fmt: skip
                out.append((name, w, h, _level(gl)))
    for fmt, kind, data in (
        (gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(16, 16, 7, 3)),
        (gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, _image(16, 16, 8, 1)),
        (gl.GL_RGBA, gl.GL_FLOAT, _image(16, 16, 9).astype(np.float32) / 255),
        (gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_BYTE, _image(16, 16, 10, 2)),
    ):
        for name in GENERIC:
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, name), 16, 16, 0, fmt, kind, data)
            out.append((name, int(fmt), _level(gl)))
    # 1D textures are never compressed
    for name in GENERIC:
        gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, getattr(gl, name), 8, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, _image(8, 1, 3))  # fmt: skip
        out.append((name, "1D", _level(gl, gl.GL_TEXTURE_1D)))
    return out


def specific_formats(gl):
    """Random blocks of each format through glCompressedTexImage2D (sizes 16 x 16, 5 x 7
    and 1 x 1), read back; uncompressed data uploaded into each; sub-images of both kinds."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    rng = np.random.default_rng(3)
    out = []
    for fmt, block in BLOCK_BYTES.items():
        for w, h in ((16, 16), (5, 7), (1, 1)):
            blocks = rng.integers(0, 256, ((w + 3) // 4) * ((h + 3) // 4) * block, np.uint8)
            out.append(_attempt(gl, gl.glCompressedTexImage2D, gl.GL_TEXTURE_2D, 0, fmt, w, h,
                                0, blocks))  # fmt: skip
            out.append((fmt, w, h, _level(gl)))
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 16, 16, 0, bytes(16 * block))
        sub = rng.integers(0, 256, 2 * block, np.uint8)
        out.append(_attempt(gl, gl.glCompressedTexSubImage2D, gl.GL_TEXTURE_2D, 0, 4, 8, 8, 4,
                            fmt, sub))  # fmt: skip
        out.append(_level(gl))
        out.append(_attempt(gl, gl.glTexSubImage2D, gl.GL_TEXTURE_2D, 0, 8, 0, 8, 4, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, _image(8, 4, 5)))  # fmt: skip
        out.append(_level(gl))
        upload = (gl.glTexImage2D, gl.GL_TEXTURE_2D, 0, fmt, 12, 8, 0, gl.GL_RGBA)
        outcome = _attempt(gl, *upload, gl.GL_UNSIGNED_BYTE, _image(12, 8, 6))
        out.append((fmt, "uploaded", outcome, _level(gl)))
    for alias in (0x83A0, 0x83A1, 0x83A2, 0x83A3):  # GL_S3_s3tc's
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, alias, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        _image(8, 8, 4))  # fmt: skip
        out.append((alias, _level(gl), gl.glGetError()))
        out.append(_attempt(gl, gl.glCompressedTexImage2D, gl.GL_TEXTURE_2D, 0, alias, 4, 4, 0,
                            bytes(16)))  # fmt: skip
    return out


def compressed_errors(gl):
    """Each failing call's error and the level after it."""
    t2 = gl.GL_TEXTURE_2D
    gl.glBindTexture(t2, 1)
    gl.glCompressedTexImage2D(t2, 0, DXT1, 8, 8, 0, bytes(32))

    def state():
        return _level(gl)

    calls = [
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 8, 8, 0, bytes(31)),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 8, 8, 1, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 0, gl.GL_RGBA, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 0, gl.GL_COMPRESSED_RGB, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, -1, DXT1, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 20, DXT1, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 0, 0x1234, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, gl.GL_TEXTURE_1D, 0, DXT1, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, -4, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 8192, 4, 0, bytes(8 * 2048)),
        (gl.glCompressedTexImage1D, gl.GL_TEXTURE_1D, 0, DXT1, 8, 0, bytes(16)),
        (gl.glCompressedTexImage1D, t2, 0, DXT1, 8, 0, bytes(16)),
        (gl.glCompressedTexSubImage1D, gl.GL_TEXTURE_1D, 0, 0, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 2, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 3, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 4, 4, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 4, 4, 8, 4, DXT1, bytes(16)),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4, 4, DXT1, bytes(9)),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4, 4, DXT5, bytes(16)),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4, 4, gl.GL_COMPRESSED_RGB, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4, 4, gl.GL_RGBA, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 3, 0, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, -1, 0, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, -4, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, gl.GL_TEXTURE_1D, 0, 0, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, t2, 0, 4.0, 4.4, 4.0, 3.6, DXT1, bytes(8)),
        (gl.glTexSubImage2D, t2, 0, 2, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64)),
        (gl.glTexSubImage2D, t2, 0, 0, 0, 4, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(32)),
        (gl.glTexSubImage2D, t2, 0, 4, 6, 4, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(32)),
        (gl.glTexImage2D, t2, 0, DXT1, 8, 8, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(400)),
        (
            gl.glTexImage1D,
            gl.GL_TEXTURE_1D,
            0,
            DXT1,
            8,
            0,
            gl.GL_RGBA,
            gl.GL_UNSIGNED_BYTE,
            bytes(32),
        ),
        (gl.glGetCompressedTexImage, t2, 1, np.zeros(8, np.uint8)),
        (gl.glGetCompressedTexImage, t2, -1, np.zeros(8, np.uint8)),
        (gl.glGetCompressedTexImage, gl.GL_PROXY_TEXTURE_2D, 0, np.zeros(8, np.uint8)),
        (gl.glGetTexLevelParameteriv, t2, 1, gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE),
        (gl.glCompressedTexImage2D, gl.GL_PROXY_TEXTURE_2D, 0, DXT5, 8, 8, 0, bytes(64)),
        (gl.glGetTexLevelParameteriv, gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_TEXTURE_COMPRESSED),
        (gl.glGetTexLevelParameteriv, gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_TEXTURE_INTERNAL_FORMAT),
        (
            gl.glGetTexLevelParameteriv,
            gl.GL_PROXY_TEXTURE_2D,
            0,
            gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE,
        ),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 8, 8, 0, None),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 0, 0, 0, None),
    ]
    out = [(f.__name__, _attempt(gl, f, *args), gl.glGetError(), state()) for f, *args in calls]
    gl.glTexImage2D(t2, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))
    out.append(_attempt(gl, gl.glGetCompressedTexImage, t2, 0, np.zeros(8, np.uint8)))
    out.append(_attempt(gl, gl.glGetTexLevelParameteriv, t2, 0,
                        gl.GL_TEXTURE_COMPRESSED_IMAGE_SIZE))  # fmt: skip
    out.append(_attempt(gl, gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4, 4, DXT1, bytes(8)))
    return out


def compressed_in_lists(gl):
    """glCompressedTexImage2D and glCompressedTexSubImage2D compiled into a list (the data
    kept as it was when compiled), a proxy's executed at once; GL_COMPILE_AND_EXECUTE."""
    t2 = gl.GL_TEXTURE_2D
    gl.glBindTexture(t2, 1)
    data = np.random.default_rng(5).integers(0, 256, 64, np.uint8)
    first = gl.glGenLists(2)
    gl.glNewList(first, gl.GL_COMPILE)
    gl.glCompressedTexImage2D(t2, 0, DXT5, 8, 8, 0, data)
    gl.glCompressedTexSubImage2D(t2, 0, 4, 4, 4, 4, DXT5, data[:16])
    gl.glCompressedTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, DXT1, 8, 8, 0, bytes(32))
    gl.glCompressedTexImage2D(t2, 1, DXT5, 8, 8, 0, bytes(3))
    gl.glEndList()
    out = [gl.glGetError(), _level(gl)]
    proxy = int(gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH))
    data[:] = 0
    out += [proxy, _attempt(gl, gl.glCallList, first), _level(gl)]
    gl.glNewList(first + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glCompressedTexImage2D(t2, 0, DXT1, 4, 4, 0, bytes(range(8)))
    gl.glEndList()
    out += [_level(gl)]
    return out


def _outcome(gl, function, *args):
    """A call's GL error, or the type of what it raised (PyOpenGL's own checks)."""
    try:
        function(*args)
        return gl.glGetError()
    except gl.GLError as error:
        return ("GLError", error.err)
    except Exception as error:  # noqa: BLE001 - the exception's type is the observation
        return type(error).__name__


def derived_levels(gl):
    """GL_GENERATE_MIPMAP of compressed levels (from uncompressed data and from blocks),
    glCopyTexImage2D into compressed and generic formats and glCopyTexSubImage2D into a
    compressed level, the unpack state (ignored by compressed uploads), sub-images of
    levels named by a generic format or a GL_S3_s3tc alias, and completeness across levels
    of one format named two ways."""
    image = _image(16, 16, 11)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_COMPRESSED_RGBA, 16, 16, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, image)  # fmt: skip
    out = [[_level(gl, level=k) for k in range(5)]]
    blocks = np.random.default_rng(12).integers(0, 256, 16 * 6, np.uint8)
    # (LATC2's levels of 3 x 2 texels and less: Mesa's vary from run to run,
    # narrow-image-compressed-from-memory-past-it)
    for fmt, levels in ((DXT1, 4), (LATC2, 2)):
        size = 8 if fmt == DXT1 else 16
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 12, 8, 0, blocks[: 6 * size])
        out.append([_level(gl, level=k) for k in range(levels)])
        gl.glCompressedTexSubImage2D(gl.GL_TEXTURE_2D, 0, 4, 4, 4, 4, fmt, blocks[:size])
        out.append([_level(gl, level=k) for k in range(levels)])
    # ETC2: Mesa cannot generate its levels (GL_OUT_OF_MEMORY; their blocks undefined)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, 1)
    etc2 = (gl.glCompressedTexImage2D, gl.GL_TEXTURE_2D, 0, ETC2_RGBA8, 8, 8, 0, blocks[:64])
    out.append(_outcome(gl, *etc2))
    out.append(_outcome(gl, gl.glCompressedTexSubImage2D, gl.GL_TEXTURE_2D, 0, 4, 4, 4, 4,
                        ETC2_RGBA8, blocks[:16]))  # fmt: skip
    for k in (1, 2):
        query = (gl.glGetTexLevelParameteriv, gl.GL_TEXTURE_2D, k)
        out.append([int(query[0](*query[1:], p)) for p in (gl.GL_TEXTURE_WIDTH,
                    gl.GL_TEXTURE_COMPRESSED, gl.GL_TEXTURE_INTERNAL_FORMAT)])  # fmt: skip
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)  # (a new level over one of the same size and
    # format may take its memory, where Mesa's encoders leave bytes unwritten)
    gl.glClearColor(0.2, 0.5, 0.7, 0.9)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor4f(0.9, 0.1, 0.4, 0.3)
    gl.glRectf(-1, -1, 0, 0.5)
    for internal in (gl.GL_COMPRESSED_RGB, DXT1, DXT5, gl.GL_COMPRESSED_ALPHA, LATC1, LATC2,
                     ETC2_RGB8):  # fmt: skip
        outcome = _outcome(gl, gl.glCopyTexImage2D, gl.GL_TEXTURE_2D, 0, internal, 2, 3, 12, 8, 0)
        out.append((int(internal), outcome, _level(gl)))
    out.append(_outcome(gl, gl.glCopyTexSubImage2D, gl.GL_TEXTURE_2D, 0, 4, 4, 1, 1, 8, 4))
    out.append(_level(gl))
    out.append(_outcome(gl, gl.glCopyTexSubImage2D, gl.GL_TEXTURE_2D, 0, 2, 0, 0, 0, 4, 4))
    for pname, value in ((gl.GL_UNPACK_ROW_LENGTH, 12), (gl.GL_UNPACK_SKIP_PIXELS, 3),
                         (gl.GL_UNPACK_SKIP_ROWS, 2), (gl.GL_UNPACK_ALIGNMENT, 8)):  # fmt: skip
        gl.glPixelStorei(pname, value)
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT1, 8, 8, 0, bytes(range(32)))
    out.append(_level(gl))
    for pname, value in ((gl.GL_UNPACK_ROW_LENGTH, 0), (gl.GL_UNPACK_SKIP_PIXELS, 0),
                         (gl.GL_UNPACK_SKIP_ROWS, 0), (gl.GL_UNPACK_ALIGNMENT, 4)):  # fmt: skip
        gl.glPixelStorei(pname, value)
    for internal in (gl.GL_COMPRESSED_RGB, 0x83A0):
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        image[:8, :8].copy())  # fmt: skip
        for fmt in (DXT1, internal):
            sub = (gl.glCompressedTexSubImage2D, gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, fmt, bytes(8))
            out.append((int(internal), int(fmt), _outcome(gl, *sub)))
        out.append(_outcome(gl, gl.glTexSubImage2D, gl.GL_TEXTURE_2D, 0, 4, 4, 4, 4, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, image[:4, :4].copy()))  # fmt: skip
        out.append(_level(gl))
    # levels of DXT5 named GL_COMPRESSED_RGBA and DXT5: incomplete, as Mesa compares names
    gl.glBindTexture(gl.GL_TEXTURE_2D, 5)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_COMPRESSED_RGBA, 4, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, image[:4, :4].copy())  # fmt: skip
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 1, DXT5, 2, 2, 0, bytes(16))
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 2, DXT5, 1, 1, 0, bytes(16))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor3f(0.25, 0.5, 0.75)
    gl.glRectf(-1, -1, 1, 1)
    pixel = gl.glReadPixels(8, 8, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    out.append(np.frombuffer(pixel, np.uint8).tolist())
    return out


def read_back(gl):
    """glGetTexImage of each format's blocks in several formats and types (LATC2's floats
    are Mesa's software decoder's)."""
    out = []
    values = np.array([3, 6, 7, 12, 13, 24, 25, 31, 48, 121, 200, 254, 0, 255, 99, 180], np.uint8)
    rng = np.random.default_rng(13)
    for fmt, size in BLOCK_BYTES.items():
        blocks = rng.integers(0, 256, (16, size), np.uint8)
        blocks[:8, 0] = values[:8]  # single-valued blocks (every code 0)
        blocks[:8, 2:8] = 0
        gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 16, 16, 0, blocks.reshape(-1))
        for client, kind, dtype in (
            (gl.GL_RGBA, gl.GL_FLOAT, np.float32),
            (gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT, np.float32),
            (gl.GL_ALPHA, gl.GL_UNSIGNED_SHORT, np.uint16),
            (gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, np.uint16),
            (gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, np.uint8),
            (gl.GL_LUMINANCE, gl.GL_BYTE, np.int8),
        ):
            texels = np.zeros(16 * 16 * 4, dtype)
            gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, client, kind, texels)
            out.append((fmt, int(client), int(kind), _digest(texels), gl.glGetError()))
    return out


def pyopengl_conventions(gl):
    """What PyOpenGL's wrappers take: bytes, str, numpy arrays of any type, floats for
    sizes, extra arguments; a list has no byte count, too few arguments; glGetCompressedTexImage
    returns None, and takes no list."""
    t2 = gl.GL_TEXTURE_2D
    gl.glBindTexture(t2, 1)
    calls = [
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0, [0] * 8),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4.4, 3.6, 0, bytes(range(8))),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0, bytes(8), 99),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0, np.arange(4, dtype=np.uint16)),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0, "abcdefgh"),
        (gl.glCompressedTexImage2D, t2, 0, DXT1, 4, 4, 0, bytearray(range(8, 16))),
        (gl.glCompressedTexSubImage2D, t2, 0, 0, 0, 4.2, 4, DXT1, bytes(8)),
        (gl.glGetCompressedTexImage, t2, 0),
        (gl.glGetCompressedTexImage, t2, 0, [0] * 8),
    ]
    out = []
    for function, *args in calls:
        out.append((function.__name__, _outcome(gl, function, *args), _level(gl)))
    out.append(gl.glGetCompressedTexImage(t2, 0))
    return out


def palette_example(gl):
    """The DXT5 block of conformance/mesa_deviations.toml's s3tc-palette-approximated: color0
    0xF81F, color1 0x07E0, every texel code 2; alpha0 200, alpha1 10, every code 4."""
    alpha = bytes([200, 10]) + sum(4 << (3 * i) for i in range(16)).to_bytes(6, "little")
    color = bytes([0x1F, 0xF8, 0xE0, 0x07]) + sum(2 << (2 * i) for i in range(16)).to_bytes(
        4, "little"
    )
    gl.glCompressedTexImage2D(gl.GL_TEXTURE_2D, 0, DXT5, 4, 4, 0, alpha + color)
    texels = np.zeros(64, np.uint8)
    gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
    return texels[:4].tolist()


def cube_and_3d_forms(gl):
    """Compressed cube map faces (each face's image and sub-image, glGetCompressedTexImage
    of a face), and the 3D forms Mesa 22.3 refuses: glCompressedTexImage3D on every target,
    glCompressedTexSubImage3D, glTexImage3D of a compressed format, glGetCompressedTexImage
    of 3D levels, missing and uncompressed."""
    cube, t3 = gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_3D
    faces = [gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k for k in range(6)]
    gl.glBindTexture(cube, gl.glGenTextures(1))
    out = []
    for k, face in enumerate(faces):
        blocks = _image(8, 8, 20 + k)[:2].reshape(-1)[:32]  # (any 32 bytes are 4 blocks)
        out.append(_attempt(gl, gl.glCompressedTexImage2D, face, 0, DXT1, 8, 8, 0, blocks))
    out.append(_attempt(gl, gl.glCompressedTexSubImage2D, faces[4], 0, 4, 0, 4, 4, DXT1,
                        bytes(range(8))))  # fmt: skip
    out += [_level(gl, face) for face in faces]
    calls = [
        (gl.glCompressedTexImage2D, cube, 0, DXT1, 8, 8, 0, bytes(32)),
        (gl.glCompressedTexImage2D, faces[0], 0, DXT1, 8, 4, 0, bytes(16)),
        (gl.glCompressedTexImage2D, gl.GL_PROXY_TEXTURE_CUBE_MAP, 0, DXT5, 8, 8, 0, bytes(64)),
        (gl.glGetTexLevelParameteriv, gl.GL_PROXY_TEXTURE_CUBE_MAP, 0, gl.GL_TEXTURE_COMPRESSED),
        (gl.glCompressedTexSubImage2D, cube, 0, 0, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, faces[1], 1, 0, 0, 4, 4, DXT1, bytes(8)),
        (gl.glCompressedTexSubImage2D, faces[1], 0, 0, 0, 4, 4, DXT5, bytes(16)),
        (gl.glGetCompressedTexImage, cube, 0, np.zeros(32, np.uint8)),
        (gl.glGetCompressedTexImage, faces[2], 1, np.zeros(32, np.uint8)),
    ]
    for target in (t3, gl.GL_PROXY_TEXTURE_3D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D, cube, 0x1234):
        calls.append((gl.glCompressedTexImage3D, target, 0, DXT1, 4, 4, 2, 0, bytes(16)))
    calls.append((gl.glCompressedTexImage3D, t3, 99, 0x1234, -1, 4, 1, 5, bytes(8)))
    gl.glBindTexture(t3, gl.glGenTextures(1))
    calls.append((gl.glGetCompressedTexImage, t3, 0, np.zeros(32, np.uint8)))
    calls.append((gl.glTexImage3D, t3, 0, gl.GL_RGBA, 4, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                  bytes(128)))  # fmt: skip
    calls.append((gl.glGetCompressedTexImage, t3, 0, np.zeros(32, np.uint8)))
    calls.append((gl.glGetCompressedTexImage, t3, 1, np.zeros(32, np.uint8)))
    for target in (t3, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D, faces[0], gl.GL_PROXY_TEXTURE_3D):
        calls.append((gl.glCompressedTexSubImage3D, target, 0, 0, 0, 0, 4, 4, 1, DXT1, bytes(8)))
    for fmt in (gl.GL_RGBA, 0x1234, LATC1):
        calls.append((gl.glCompressedTexSubImage3D, t3, 0, 0, 0, 0, 4, 4, 1, fmt, bytes(8)))
    calls.append((gl.glCompressedTexSubImage3D, t3, 99, 0, 0, 0, -4, 4, 1, DXT1, bytes(7)))
    image = bytes(range(128))
    for internal in (DXT1, DXT3, DXT5, LATC1, LATC2):
        calls.append((gl.glTexImage3D, t3, 0, internal, 4, 4, 2, 0, gl.GL_RGBA,
                      gl.GL_UNSIGNED_BYTE, image))  # fmt: skip
    calls.append(
        (gl.glTexImage3D, t3, 99, DXT1, 4, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    )
    calls.append(
        (gl.glTexImage3D, t3, 0, DXT1, -4, 4, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    )
    calls.append((gl.glTexImage3D, t3, 0, DXT1, 4, 4, 2, 0, 0x1234, gl.GL_UNSIGNED_BYTE, image))
    calls.append((gl.glTexImage3D, gl.GL_PROXY_TEXTURE_3D, 0, DXT1, 4, 4, 2, 0, gl.GL_RGBA,
                  gl.GL_UNSIGNED_BYTE, None))  # fmt: skip
    calls.append((gl.glGetTexLevelParameteriv, gl.GL_PROXY_TEXTURE_3D, 0, gl.GL_TEXTURE_WIDTH))
    for function, *args in calls:
        out.append((function.__name__, _attempt(gl, function, *args), gl.glGetError()))
    out.append(_level(gl, t3))
    return out

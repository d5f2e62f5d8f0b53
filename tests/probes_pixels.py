"""Texture image probes run on Mesa (``MesaRenderer.run_each``): glTexImage2D /
glTexSubImage2D from given bytes under given unpack state, then what Mesa reports and packs
back. They call the GL entry points of ``OpenGL.raw`` (no PyOpenGL pack-state side effects,
no array conversion) with the exact bytes given; glemu's side is computed by the test from
the same inputs with ``glemu.pixels``."""

from __future__ import annotations

import ctypes

SIZE_QUERIES = (0x805C, 0x805D, 0x805E, 0x805F, 0x8060, 0x8061)  # GL_TEXTURE_*_SIZE
_UNPACK = (0x0CF5, 0x0CF2, 0x0CF3, 0x0CF4, 0x0CF0)  # alignment, row length, skip rows/pixels, swap
_PACK = (0x0D05, 0x0D02, 0x0D03, 0x0D04, 0x0D00)
SENTINEL = 0xA5


def _raw():
    from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_1

    return GL_1_0, GL_1_1


def _buffer(data):
    return None if data is None else ctypes.create_string_buffer(bytes(data), len(data))


def _store(gl10, names, values):
    for name, value in zip(names, values, strict=True):
        gl10.glPixelStorei(name, value)


def _level_state(gl10, gl11):
    out = ctypes.c_int()
    answers = []
    for pname in (0x1000, 0x1001, 0x1003, 0x1005, *SIZE_QUERIES):  # width, height, format, border
        gl10.glGetTexLevelParameteriv(0x0DE1, 0, pname, ctypes.byref(out))
        answers.append(out.value)
    return answers


def tex_images(gl, cases):
    """For each case (internal, width, height, border, format, type, data, unpack, subs,
    reads): glTexImage2D, then each sub-image (x, y, w, h, format, type, data, unpack), then
    [error, level state, each read (format, type, pack, size) as bytes packed over a
    SENTINEL-filled buffer]."""
    gl10, gl11 = _raw()
    results = []
    for internal, width, height, border, fmt, kind, data, unpack, subs, reads in cases:
        gl10.glGetError()
        _store(gl10, _UNPACK, unpack)
        gl10.glTexImage2D(0x0DE1, 0, internal, width, height, border, fmt, kind, _buffer(data))
        errors = [gl10.glGetError()]
        for x, y, w, h, sub_fmt, sub_kind, sub_data, sub_unpack in subs:
            _store(gl10, _UNPACK, sub_unpack)
            gl11.glTexSubImage2D(0x0DE1, 0, x, y, w, h, sub_fmt, sub_kind, _buffer(sub_data))
            errors.append(gl10.glGetError())
        packed = []
        for read_fmt, read_kind, pack, size in reads:
            _store(gl10, _PACK, pack)
            target = ctypes.create_string_buffer(bytes([SENTINEL]) * size, size)
            gl10.glGetTexImage(0x0DE1, 0, read_fmt, read_kind, target)
            packed.append((gl10.glGetError(), target.raw))
        results.append([errors, _level_state(gl10, gl11), packed])
    return results


def tex_image_errors(gl, cases):
    """The error of each glTexImage2D (internal, width, height, border, format, type) of
    NULL data."""
    gl10, _ = _raw()
    errors = []
    for internal, width, height, border, fmt, kind in cases:
        gl10.glGetError()
        try:
            gl10.glTexImage2D(0x0DE1, 0, internal, width, height, border, fmt, kind, None)
        except Exception as exc:  # noqa: BLE001 - PyOpenGL's error checking raises it
            errors.append(exc.err)
            continue
        errors.append(gl10.glGetError())
    return errors


def pyopengl_uploads(gl, cases):
    """Each (pixels, type, width, height) uploaded through PyOpenGL's own glTexImage2D into a
    GL_RGBA8 texture as GL_RGBA data (unpack alignment 1; more bytes than it has are read
    past it, so the cases give enough), read back as GL_RGBA/GL_UNSIGNED_BYTE bytes."""
    gl10, _ = _raw()
    out = []
    for pixels, kind, width, height in cases:
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        try:
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, 0, gl.GL_RGBA8, width, height, 0, gl.GL_RGBA, kind, pixels
            )
        except Exception as exc:  # noqa: BLE001 - the kind of failure is the observation
            out.append(type(exc).__name__)
            continue
        gl10.glPixelStorei(0x0D05, 1)
        target = ctypes.create_string_buffer(width * height * 4)
        gl10.glGetTexImage(0x0DE1, 0, 0x1908, 0x1401, target)
        out.append(target.raw)
    return out

"""Probes of depth textures, run on glemu and on Mesa (tests/test_textures_against_mesa.py): the
storage each internal format and client type gets, every client type stored and read back
(GL_DEPTH_SCALE and GL_DEPTH_BIAS, byte swapping), copies from the depth buffer, sub-images,
errors, generated mipmaps and PyOpenGL's forms of the data. Each takes the GL namespace and
returns its observations."""

from __future__ import annotations

import numpy as np
from probes_state import _attempt

INTERNAL = [
    "GL_DEPTH_COMPONENT",
    "GL_DEPTH_COMPONENT16",
    "GL_DEPTH_COMPONENT24",
    "GL_DEPTH_COMPONENT32",
]
TYPES = {
    "GL_UNSIGNED_BYTE": np.uint8,
    "GL_BYTE": np.int8,
    "GL_UNSIGNED_SHORT": np.uint16,
    "GL_SHORT": np.int16,
    "GL_UNSIGNED_INT": np.uint32,
    "GL_INT": np.int32,
    "GL_FLOAT": np.float32,
}


def _values(dtype, seed=5):
    """16 values of a type: its extremes, zero, a middle and random ones."""
    rng = np.random.default_rng(seed)
    if dtype == np.float32:
        return np.array([0, 1, 0.5, -0.25, 1.5, 1e-7, 0.99999, 0.333, *rng.random(8)], np.float32)
    info = np.iinfo(dtype)
    fixed = [info.min, info.max, 0, 1, info.max // 2, info.max // 2 + 1, info.max - 1]
    return np.array([*fixed, *rng.integers(info.min, info.max, 9, endpoint=True)], dtype)


def _read_back(gl, target=None, size=(4, 4)):
    """The level in every client type, with glGetTexImage's error if any."""
    target = target or gl.GL_TEXTURE_2D
    out = {}
    for name, dtype in TYPES.items():
        values = np.zeros(size[0] * size[1], dtype)
        outcome = _attempt(
            gl, gl.glGetTexImage, target, 0, gl.GL_DEPTH_COMPONENT, getattr(gl, name), values
        )
        out[name] = values.tolist() if outcome[0] == "ok" else outcome
    return out


def _level(gl, target=None):
    target = target or gl.GL_TEXTURE_2D
    query = lambda p: int(gl.glGetTexLevelParameteriv(target, 0, p))  # noqa: E731
    return [
        query(gl.GL_TEXTURE_INTERNAL_FORMAT),
        query(gl.GL_TEXTURE_DEPTH_SIZE),
        query(gl.GL_TEXTURE_RED_SIZE),
        query(gl.GL_TEXTURE_LUMINANCE_SIZE),
        query(gl.GL_TEXTURE_INTENSITY_SIZE),
    ]


def uploads(gl):
    """Every internal format from every client type: its storage and its texels read back
    in every type."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    out = {}
    for internal in INTERNAL:
        for name, dtype in TYPES.items():
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 4, 4, 0, gl.GL_DEPTH_COMPONENT,
                getattr(gl, name), _values(dtype),
            )  # fmt: skip
            out[f"{internal} {name}"] = [_level(gl), _read_back(gl), gl.glGetError()]
    return out


def transfer_and_swapping(gl):
    """Uploads and read-backs under GL_DEPTH_SCALE and GL_DEPTH_BIAS, and with the bytes
    swapped both ways."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    out = {}
    for case in ("scaled", "swapped"):
        if case == "scaled":
            gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
            gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.3)
        else:
            gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
            gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
            gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 1)
            gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 1)
        for internal in INTERNAL:
            for name in ("GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT", "GL_FLOAT", "GL_SHORT"):
                gl.glTexImage2D(
                    gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 4, 4, 0,
                    gl.GL_DEPTH_COMPONENT, getattr(gl, name), _values(TYPES[name], 9),
                )  # fmt: skip
                out[f"{case} {internal} {name}"] = [_level(gl), _read_back(gl)]
    return out


def copies(gl):
    """glCopyTexImage2D and glCopyTexSubImage2D from a depth buffer of varied depths into
    each depth format, glCopyTexImage1D, and a copy under GL_DEPTH_SCALE and GL_DEPTH_BIAS."""
    gl.glClearDepth(0.3)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y, z in ((-1, -1, -0.9), (1, -1, 0.37), (1, 1, 0.99), (-1, -1, -0.2), (1, 1, 0.1)):
        gl.glVertex3f(x, y, z)
    gl.glVertex3f(-1, 1, 0.6)
    gl.glEnd()
    out = {}
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    for internal in INTERNAL:
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 2, 3, 12, 10, 0)
        out[f"image {internal}"] = [_level(gl), _read_back(gl, size=(12, 10))]
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 2, 9, 1, 6, 5)
        out[f"sub {internal}"] = _read_back(gl, size=(12, 10))
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 8, 8, 0, gl.GL_DEPTH_COMPONENT,
        gl.GL_UNSIGNED_BYTE, None,
    )  # fmt: skip
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, 8, 8)
    out["into an upload's storage"] = [_level(gl), _read_back(gl, size=(8, 8))]
    gl.glBindTexture(gl.GL_TEXTURE_1D, gl.glGenTextures(1))
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_DEPTH_COMPONENT16, 1, 7, 14, 0)
    out["1D"] = [_level(gl, gl.GL_TEXTURE_1D), _read_back(gl, gl.GL_TEXTURE_1D, (1, 14))]
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
    for internal in INTERNAL:
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 2, 3, 12, 10, 0)
        out[f"scaled {internal}"] = _read_back(gl, size=(12, 10))
    return out


def sub_images_and_errors(gl):
    """glTexSubImage2D into depth storage, and what Mesa refuses: depth data for a color
    texture and color data for a depth one (either way), a 3D depth texture, a depth
    texture read back as color, depth parameters' bad values; proxies and the queries."""
    out = {}
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 4, 4, 0, gl.GL_DEPTH_COMPONENT,
        gl.GL_FLOAT, np.full(16, 0.25, np.float32),
    )  # fmt: skip
    gl.glTexSubImage2D(
        gl.GL_TEXTURE_2D, 0, 1, 1, 2, 3, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT,
        np.array([0, 1000, 65535, 30000, 7, 12345], np.uint16),
    )  # fmt: skip
    out["sub"] = _read_back(gl)
    out["sub color data"] = _attempt(
        gl, gl.glTexSubImage2D, gl.GL_TEXTURE_2D, 0, 0, 0, 1, 1, gl.GL_RGBA,
        gl.GL_UNSIGNED_BYTE, np.zeros(4, np.uint8),
    )  # fmt: skip
    out["read as color"] = _attempt(
        gl, gl.glGetTexImage, gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
        np.zeros(64, np.uint8),
    )  # fmt: skip
    out["color data"] = _attempt(
        gl, gl.glTexImage2D, gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 4, 4, 0, gl.GL_RGBA,
        gl.GL_UNSIGNED_BYTE, None,
    )  # fmt: skip
    out["depth data"] = _attempt(
        gl, gl.glTexImage2D, gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_DEPTH_COMPONENT,
        gl.GL_FLOAT, None,
    )  # fmt: skip
    out["level kept"] = _level(gl)
    gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
    out["3D"] = _attempt(
        gl, gl.glTexImage3D, gl.GL_TEXTURE_3D, 0, gl.GL_DEPTH_COMPONENT16, 2, 2, 2, 0,
        gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, None,
    )  # fmt: skip
    out["proxy"] = _attempt(
        gl, gl.glTexImage2D, gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT32, 64, 32, 0,
        gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT, None,
    )  # fmt: skip
    out["proxy level"] = _level(gl, gl.GL_PROXY_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    out["color level"] = _level(gl)
    out["color copied into depth"] = _attempt(
        gl, gl.glCopyTexSubImage2D, gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2
    )
    for pname, value in (
        ("GL_DEPTH_TEXTURE_MODE", "GL_RGBA"),
        ("GL_DEPTH_TEXTURE_MODE", "GL_INTENSITY"),
        ("GL_TEXTURE_COMPARE_MODE", "GL_LEQUAL"),
        ("GL_TEXTURE_COMPARE_MODE", "GL_COMPARE_R_TO_TEXTURE"),
        ("GL_TEXTURE_COMPARE_FUNC", "GL_COMPARE_R_TO_TEXTURE"),
        ("GL_TEXTURE_COMPARE_FUNC", "GL_GEQUAL"),
    ):
        outcome = _attempt(
            gl, gl.glTexParameteri, gl.GL_TEXTURE_2D, getattr(gl, pname), getattr(gl, value)
        )
        got = int(gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, getattr(gl, pname)))
        out[f"{pname} {value}"] = [outcome, got]
    return out


def generated_mipmaps(gl):
    """GL_GENERATE_MIPMAP of each depth format: every level of the chain read back as
    floats (not the earlier image's levels past it, which Mesa leaves in storage it no
    longer has). Power-of-two sizes: an NPOT level is one code off here and there
    (generated-mipmap-16-bit-npot-tie)."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    rng = np.random.default_rng(12)
    out = {}
    for internal in INTERNAL:
        for width, height in ((8, 8), (16, 2), (1, 4)):
            depths = rng.random(width * height).astype(np.float32)
            gl.glTexImage2D(
                gl.GL_TEXTURE_2D, 0, getattr(gl, internal), width, height, 0,
                gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, depths,
            )  # fmt: skip
            levels = []
            for level in range(max(width, height).bit_length()):
                size = [
                    int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, level, p))
                    for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT)
                ]
                values = np.zeros(size[0] * size[1], np.float32)
                gl.glGetTexImage(
                    gl.GL_TEXTURE_2D, level, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, values
                )
                levels.append([size, values.tolist()])
            out[f"{internal} {width}x{height}"] = levels
    return out


def pyopengl_forms(gl):
    """Depth data as PyOpenGL takes it (a list, nested lists, bytes, float64 arrays), and
    glGetTexImage's returned array of a depth texture."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    out = {}
    for name, kind, data in (
        ("list", gl.GL_FLOAT, [0.1, 0.2, 0.3, 0.9]),
        ("nested", gl.GL_FLOAT, [[0.5, 0.25], [1.0, 0.0]]),
        ("bytes", gl.GL_UNSIGNED_SHORT, np.array([1000, 2000, 65535, 7], np.uint16).tobytes()),
        ("float64", gl.GL_FLOAT, np.array([0.3, 0.6, 0.9, 0.1])),
    ):
        gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, 2, 2, 0, gl.GL_DEPTH_COMPONENT, kind,
            data,
        )  # fmt: skip
        returned = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT)
        out[name] = [np.asarray(returned).tolist(), list(np.shape(returned)), gl.glGetError()]
    return out

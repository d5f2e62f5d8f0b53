"""Probes of GLU's image scaling and mipmap builds, run on glemu.GLU and on libGLU 9.0 with
Mesa (tests/test_glu_mipmaps.py). Each takes the GL namespace and one case (a dict of GL
names and numbers, the same on both sides) and returns what the GLU function returned, the
GL error it left, the pixel store state after it, and what it made: the bytes it wrote
(gluScaleImage) or every texture level's size, internal format and texels (the builds)."""

from __future__ import annotations

import ctypes

import numpy as np

# The pixel store values GLU reads and sets, as glGetIntegerv returns them after a call.
STORE = [
    f"GL_{direction}_{name}"
    for direction in ("UNPACK", "PACK")
    for name in ("ALIGNMENT", "ROW_LENGTH", "SKIP_ROWS", "SKIP_PIXELS", "LSB_FIRST", "SWAP_BYTES")
    + ("SKIP_IMAGES", "IMAGE_HEIGHT")
]
_PACK_DEFAULTS = {"GL_PACK_ROW_LENGTH": 0, "GL_PACK_SKIP_ROWS": 0, "GL_PACK_SKIP_PIXELS": 0}
_PACK_DEFAULTS.update(GL_PACK_SKIP_IMAGES=0, GL_PACK_IMAGE_HEIGHT=0)
SENTINEL = 0xA5  # what gluScaleImage's output memory holds where nothing is written
_SPECIALS = np.array([0.0, 1.0, 0.5, -0.0, np.nan, np.inf, -np.inf, 2.0, -1.0, 1e10, 3e-40])


def _glu(gl):
    if gl.__name__.startswith("glemu"):
        import glemu.GLU as glu
    else:
        from OpenGL import GLU as glu
    return glu


DTYPES = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16}
DTYPES.update(GL_SHORT=np.int16, GL_UNSIGNED_INT=np.uint32, GL_INT=np.int32, GL_FLOAT=np.float32)


def client_data(type_name: str, size: int, seed: int, specials=False, values=None) -> np.ndarray:
    """``size`` bytes of client memory: the ``values`` given (of the type, the rest zeros),
    else random bytes, or for GL_FLOAT random floats in [-0.25, 1.25] (with ``specials``,
    one in eight of them NaN, infinities, 0, -0, 1e10, a denormal, ...)."""
    if values is not None:
        data = np.zeros(size, np.uint8)
        given = np.array(values, DTYPES[type_name]).view(np.uint8)
        data[: given.size] = given
        return data
    rng = np.random.default_rng(seed)
    if type_name != "GL_FLOAT":
        return rng.integers(0, 256, size, np.uint8)
    values = rng.uniform(-0.25, 1.25, size // 4).astype(np.float32)
    if specials:
        where = rng.random(values.size) < 1 / 8
        values[where] = rng.choice(_SPECIALS, int(where.sum())).astype(np.float32)
    return values.view(np.uint8)


def _set_store(gl, store: dict) -> None:
    for name, value in store.items():
        gl.glPixelStorei(getattr(gl, name), value)


def _store(gl) -> list[int]:
    return [int(gl.glGetIntegerv(getattr(gl, name))) for name in STORE]


def scale(gl, case: dict):
    """gluScaleImage of a random image under the case's pixel store: (result, GL error,
    the output memory's bytes, the pixel store after)."""
    glu = _glu(gl)
    data = client_data(case["type_in"], case["bytes_in"], case["seed"], case.get("specials", False))
    out = np.full(case["bytes_out"], SENTINEL, np.uint8)
    _set_store(gl, case.get("store", {}))
    result = glu.gluScaleImage(
        getattr(gl, case["format"]),
        case["width_in"],
        case["height_in"],
        getattr(gl, case["type_in"]),
        data,
        case["width_out"],
        case["height_out"],
        getattr(gl, case["type_out"]),
        out,
    )
    return int(result), int(gl.glGetError()), out.tobytes(), _store(gl)


_LEVEL_QUERIES = (
    "GL_TEXTURE_WIDTH",
    "GL_TEXTURE_HEIGHT",
    "GL_TEXTURE_INTERNAL_FORMAT",
    "GL_TEXTURE_RED_SIZE",
    "GL_TEXTURE_ALPHA_SIZE",
    "GL_TEXTURE_LUMINANCE_SIZE",
    "GL_TEXTURE_INTENSITY_SIZE",
    "GL_TEXTURE_DEPTH",
)


def _texels(gl, target, level) -> list[int]:
    """A level's texels as RGBA unsigned shorts (every storage's full precision)."""
    pixels = gl.glGetTexImage(target, level, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT)
    if isinstance(pixels, bytes):
        return np.frombuffer(pixels, np.uint16).tolist()
    return np.asarray(pixels, np.uint16).reshape(-1).tolist()


def _levels(gl, target) -> list:
    """Each level's parameters, and the texels of those that have an image."""
    levels = []
    # 0 to 14: GL_MAX_TEXTURE_SIZE is 2^14; 3D: 0 to 11, GL_MAX_3D_TEXTURE_SIZE 2^11
    for level in range(12 if target == gl.GL_TEXTURE_3D else 15):
        values = [
            int(gl.glGetTexLevelParameteriv(target, level, getattr(gl, name)))
            for name in _LEVEL_QUERIES
        ]
        levels.append((values, _texels(gl, target, level) if values[0] else None))
    return levels


def build(gl, case: dict):
    """A gluBuild*Mipmap* call on a new texture bound to the case's target (the data random,
    the pixel store the case's): (result, GL error, the pixel store after, the levels of
    the texture bound to ``readback`` (the target, unless the call named another))."""
    glu = _glu(gl)
    bound = getattr(gl, case.get("bind", case["target"]))
    gl.glBindTexture(bound, int(gl.glGenTextures(1)))
    data = client_data(
        case["type"], case["bytes"], case["seed"], case.get("specials"), case.get("values")
    )
    _set_store(gl, case.get("store", {}))
    sizes = (case["width"],) + ((case["height"],) if "1D" not in case["function"] else ())
    sizes += (case["depth"],) if "3D" in case["function"] else ()
    levels = tuple(case["levels"]) if "Levels" in case["function"] else ()
    result = getattr(glu, case["function"])(
        getattr(gl, case["target"]),
        getattr(gl, case["internal"]) if isinstance(case["internal"], str) else case["internal"],
        *sizes,
        getattr(gl, case["format"]),
        getattr(gl, case["type"]),
        *levels,
        data,
    )
    error = int(gl.glGetError())
    store = _store(gl)
    _set_store(gl, _PACK_DEFAULTS)  # for reading the levels back into arrays of their size
    return int(result), error, store, _levels(gl, bound)


def _outcome(call):
    try:
        result = call()
    except Exception as exc:  # what PyOpenGL's ctypes layer raises, by its type
        return ("raise", type(exc).__name__)
    return ("ok", result, type(result).__name__)


def conventions(gl):
    """The GLU functions called as PyOpenGL 4.0 calls libGLU's: which arguments ctypes
    takes (numpy integers, client memory of any type) and refuses, and what comes back."""
    glu = _glu(gl)
    image = np.arange(48, dtype=np.uint8)
    out = np.zeros(64, np.uint8)
    rgb, ubyte, t2 = gl.GL_RGB, gl.GL_UNSIGNED_BYTE, gl.GL_TEXTURE_2D
    scale_args = (rgb, 4, 4, ubyte, image, 2, 2, ubyte, out)
    build_args = (t2, 3, 4, 4, rgb, ubyte, image)
    calls = {
        "scale": lambda: glu.gluScaleImage(*scale_args),
        "scale, numpy integers": lambda: glu.gluScaleImage(
            np.uint32(rgb), np.int32(4), np.int64(4), ubyte, image, 2, 2, ubyte, out
        ),
        "scale, a float size": lambda: glu.gluScaleImage(
            rgb, 4.0, 4, ubyte, image, 2, 2, ubyte, out
        ),
        "scale, too few": lambda: glu.gluScaleImage(*scale_args[:8]),
        "scale, an extra int": lambda: glu.gluScaleImage(*scale_args, 7),
        "scale, a list": lambda: glu.gluScaleImage(rgb, 4, 4, ubyte, [0] * 48, 2, 2, ubyte, out),
        "scale, float32 memory": lambda: glu.gluScaleImage(
            rgb, 4, 4, ubyte, image.view(np.float32), 2, 2, ubyte, out
        ),
        "scale, bytes in, a ctypes array out": lambda: glu.gluScaleImage(
            rgb, 4, 4, ubyte, image.tobytes(), 2, 2, ubyte, (ctypes.c_ubyte * 64)()
        ),
        "build": lambda: glu.gluBuild2DMipmaps(*build_args),
        "build, bytes": lambda: glu.gluBuild2DMipmaps(t2, 3, 4, 4, rgb, ubyte, image.tobytes()),
        "build, an int for data": lambda: glu.gluBuild2DMipmaps(t2, 3, 4, 4, rgb, ubyte, 5),
        "build, too few": lambda: glu.gluBuild2DMipmaps(*build_args[:6]),
        "build 1D, a float level": lambda: glu.gluBuild1DMipmapLevels(
            gl.GL_TEXTURE_1D, 3, 4, rgb, ubyte, 0.0, 0, 2, image
        ),
    }
    return [(label, _outcome(call), out.tobytes()) for label, call in calls.items()]

"""Probes of texture state, run on glemu and on Mesa (tests/test_textures_against_mesa.py):
objects, parameters, the environment, texgen, images and their errors, queries and
GL_TEXTURE_BIT. Each takes the GL namespace and returns its observations."""

from __future__ import annotations

import hashlib

import numpy as np
from probes_state import _attempt, _each_attempt, _type_name


def _shown(gl, function, *args):
    """A call's outcome with its value's type and shape (PyOpenGL's return conventions)."""
    status, value = _attempt(gl, function, *args)
    if isinstance(value, bytes):
        value = hashlib.sha1(value).hexdigest()
    return status, value, _type_name(value), getattr(value, "shape", None)


def texture_objects(gl):
    """Names, binding, deletion, residency and priorities, in PyOpenGL's forms."""
    t2 = gl.GL_TEXTURE_2D
    calls = [
        (gl.glGenTextures, 1),
        (gl.glGenTextures, 3),
        (gl.glGenTextures, 0),
        (gl.glIsTexture, 1),
        (gl.glBindTexture, t2, 1),
        (gl.glIsTexture, 1),
        (gl.glBindTexture, gl.GL_TEXTURE_1D, 1),
        (gl.glBindTexture, gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1),
        (gl.glBindTexture, t2, 99),
        (gl.glGenTextures, 1),
        (gl.glAreTexturesResident, [1, 99]),
        (gl.glAreTexturesResident, [1, 50]),
        (gl.glAreTexturesResident, 2, [1, 99]),
        (gl.glDeleteTextures, [99]),
        (gl.glDeleteTextures, 1, [1]),
        (gl.glGetIntegerv, gl.GL_TEXTURE_BINDING_2D),
        (gl.glGenTextures, 2),
        (gl.glPrioritizeTextures, 2, [2, 3], [0.5, 2.0]),
        (gl.glBindTexture, t2, 3),
        (gl.glGetTexParameterfv, t2, gl.GL_TEXTURE_PRIORITY),
        (gl.glGetTexParameteriv, t2, gl.GL_TEXTURE_PRIORITY),
        (gl.glGetIntegerv, gl.GL_TEXTURE_BINDING_1D),
        (gl.glGetIntegerv, gl.GL_MAX_TEXTURE_SIZE),
        (gl.glGetFloatv, gl.GL_MAX_TEXTURE_LOD_BIAS),
    ]
    return [(function.__name__, _shown(gl, function, *args)) for function, *args in calls]


_PARAMETERS = [
    "GL_TEXTURE_MIN_FILTER",
    "GL_TEXTURE_MAG_FILTER",
    "GL_TEXTURE_WRAP_S",
    "GL_TEXTURE_WRAP_T",
    "GL_TEXTURE_WRAP_R",
    "GL_TEXTURE_BORDER_COLOR",
    "GL_TEXTURE_MIN_LOD",
    "GL_TEXTURE_MAX_LOD",
    "GL_TEXTURE_BASE_LEVEL",
    "GL_TEXTURE_MAX_LEVEL",
    "GL_TEXTURE_PRIORITY",
    "GL_TEXTURE_LOD_BIAS",
    "GL_GENERATE_MIPMAP",
    "GL_TEXTURE_RESIDENT",
    "GL_DEPTH_TEXTURE_MODE",
    "GL_TEXTURE_COMPARE_MODE",
    "GL_TEXTURE_COMPARE_FUNC",
]


def texture_parameters(gl):
    """glTexParameter in every form, bad values (the error, the state unchanged), the
    float and integer queries, and GL_TEXTURE_BIT's restoring of the bound object's."""
    t2 = gl.GL_TEXTURE_2D

    def state():
        return [
            (
                name,
                _shown(gl, gl.glGetTexParameterfv, t2, getattr(gl, name)),
                _shown(gl, gl.glGetTexParameteriv, t2, getattr(gl, name)),
            )
            for name in _PARAMETERS
        ]

    gl.glBindTexture(t2, 5)
    out = [state()]
    calls = [
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_MIN_FILTER, 9728.7),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_BORDER),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_WRAP_T, gl.GL_MIRRORED_REPEAT),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_WRAP_S, gl.GL_LINEAR),
        (gl.glTexParameterfv, t2, gl.GL_TEXTURE_BORDER_COLOR, (2.0, -1.0, 0.5, 0.25)),
        (gl.glTexParameteriv, t2, gl.GL_TEXTURE_BORDER_COLOR, (2**30, -5, 2**31 - 1, 0)),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_MIN_LOD, -2.7),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_MAX_LOD, 3.5),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_BASE_LEVEL, 2),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_BASE_LEVEL, -1),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_MAX_LEVEL, 5.5),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_PRIORITY, 1.5),
        (gl.glTexParameterf, t2, gl.GL_TEXTURE_LOD_BIAS, 2.5),
        (gl.glTexParameteri, t2, gl.GL_GENERATE_MIPMAP, 3),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_GREATER),
        (gl.glTexParameteri, t2, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_ALPHA),
        (gl.glTexParameteri, t2, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD),
        (gl.glTexParameteri, gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        (gl.glTexParameter, t2, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST),
        (gl.glTexParameter, t2, gl.GL_TEXTURE_MIN_LOD, 1.25),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(t2, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(t2, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT)
    gl.glBindTexture(t2, 6)
    gl.glTexParameteri(t2, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    out.append(state())
    gl.glPopAttrib()
    out.append((_shown(gl, gl.glGetIntegerv, gl.GL_TEXTURE_BINDING_2D), state()))
    return out


_ENV = [
    ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE"),
    ("GL_TEXTURE_ENV", "GL_TEXTURE_ENV_COLOR"),
    ("GL_TEXTURE_ENV", "GL_COMBINE_RGB"),
    ("GL_TEXTURE_ENV", "GL_COMBINE_ALPHA"),
    ("GL_TEXTURE_ENV", "GL_SOURCE1_RGB"),
    ("GL_TEXTURE_ENV", "GL_OPERAND2_ALPHA"),
    ("GL_TEXTURE_ENV", "GL_RGB_SCALE"),
    ("GL_TEXTURE_FILTER_CONTROL", "GL_TEXTURE_LOD_BIAS"),
]


def texture_environment(gl):
    """glTexEnv in every form, its errors and queries, and GL_TEXTURE_BIT."""

    def state():
        return [
            (
                pname,
                _shown(gl, gl.glGetTexEnvfv, getattr(gl, target), getattr(gl, pname)),
                _shown(gl, gl.glGetTexEnviv, getattr(gl, target), getattr(gl, pname)),
            )
            for target, pname in _ENV
        ]

    env, mode = gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE
    out = [state()]
    calls = [
        (gl.glTexEnvi, env, mode, gl.GL_REPLACE),
        (gl.glTexEnvf, env, mode, 7681.6),
        (gl.glTexEnvi, env, mode, gl.GL_COMBINE),
        (gl.glTexEnvi, env, mode, gl.GL_LINEAR),
        (gl.glTexEnvfv, env, gl.GL_TEXTURE_ENV_COLOR, (2.0, -1.0, 0.5, 0.3)),
        (gl.glTexEnviv, env, gl.GL_TEXTURE_ENV_COLOR, (2**30, -5, 2**31 - 1, 0)),
        (gl.glTexEnvi, env, gl.GL_COMBINE_RGB, gl.GL_DOT3_RGB),
        (gl.glTexEnvi, env, gl.GL_COMBINE_ALPHA, gl.GL_DOT3_RGB),
        (gl.glTexEnvi, env, gl.GL_SOURCE1_RGB, gl.GL_CONSTANT),
        (gl.glTexEnvi, env, gl.GL_OPERAND2_ALPHA, gl.GL_SRC_COLOR),
        (gl.glTexEnvf, env, gl.GL_RGB_SCALE, 2.0),
        (gl.glTexEnvf, env, gl.GL_RGB_SCALE, 2.5),
        (gl.glTexEnvf, gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 1.25),
        (gl.glTexEnvi, env, gl.GL_TEXTURE_LOD_BIAS, 1),
        (gl.glTexEnvi, gl.GL_TEXTURE_2D, mode, gl.GL_ADD),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexEnvi(env, mode, gl.GL_DECAL)
    gl.glTexEnvi(env, gl.GL_COMBINE_RGB, gl.GL_ADD)
    gl.glPopAttrib()
    out.append(state())
    return out


def texgen(gl):
    """glTexGen in every form, its errors, the eye plane taken through the inverse
    modelview, the queries in every type, and GL_TEXTURE_BIT."""
    coords = ("GL_S", "GL_T", "GL_R", "GL_Q")
    pnames = ("GL_TEXTURE_GEN_MODE", "GL_OBJECT_PLANE", "GL_EYE_PLANE")

    def state():
        return [
            (
                c,
                p,
                _shown(gl, gl.glGetTexGenfv, getattr(gl, c), getattr(gl, p)),
                _shown(gl, gl.glGetTexGeniv, getattr(gl, c), getattr(gl, p)),
                _shown(gl, gl.glGetTexGendv, getattr(gl, c), getattr(gl, p)),
            )
            for c in coords
            for p in pnames
        ]

    out = [state()]
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    calls = [
        (gl.glTexGeni, gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR),
        (gl.glTexGenf, gl.GL_T, gl.GL_TEXTURE_GEN_MODE, 9217.6),
        (gl.glTexGeni, gl.GL_Q, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
        (gl.glTexGeni, gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP),
        (gl.glTexGeni, gl.GL_R, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP),
        (gl.glTexGeni, gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP),
        (gl.glTexGenf, gl.GL_S, gl.GL_OBJECT_PLANE, 3.0),
        (gl.glTexGenfv, gl.GL_T, gl.GL_EYE_PLANE, (1.0, 2.0, 3.0, 4.0)),
        (gl.glTexGendv, gl.GL_Q, gl.GL_OBJECT_PLANE, (0.5, 0.25, 0.0, 1.0)),
        (gl.glTexGeniv, gl.GL_R, gl.GL_EYE_PLANE, (1, 0, 2, 0)),
        (gl.glTexGeni, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR),
        (gl.glTexGeni, gl.GL_S, gl.GL_TEXTURE_ENV_MODE, gl.GL_OBJECT_LINEAR),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glPopAttrib()
    out.append((bool(gl.glIsEnabled(gl.GL_TEXTURE_GEN_S)), state()))
    return out


def _image(seed, height, width, components):
    return np.random.default_rng(seed).integers(0, 256, (height, width, components), np.uint8)


def _level_queries(gl, target, level, pnames):
    return [_shown(gl, gl.glGetTexLevelParameteriv, target, level, getattr(gl, p)) for p in pnames]


def teximage_errors(gl):
    """glTexImage, glTexSubImage and glCopyTexImage's errors, in Mesa's order, and what
    proxies and the level queries then say."""
    t2, rgba, ubyte = gl.GL_TEXTURE_2D, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE
    data = _image(1, 4, 4, 4)
    proxy = gl.GL_PROXY_TEXTURE_2D

    def levels(target, level):
        pnames = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT",
                  "GL_TEXTURE_BORDER", "GL_TEXTURE_RED_SIZE", "GL_TEXTURE_ALPHA_SIZE",
                  "GL_TEXTURE_LUMINANCE_SIZE")  # fmt: skip
        return _level_queries(gl, target, level, pnames)

    calls = [
        (gl.glTexImage2D, t2, 0, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, gl.GL_TEXTURE_1D, 0, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, -1, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 15, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 14, rgba, 1, 1, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 14, rgba, 2, 1, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, 4, 4, 2, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, 1, 4, 1, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, -1, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, 0x1234, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, 5, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, 4, 4, 0, 0x1234, ubyte, data),
        (gl.glTexImage2D, t2, 0, 0x1234, 4, 4, 0, 0x1234, ubyte, data),
        (gl.glTexImage2D, t2, -1, 0x1234, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, -1, 4, 3, rgba, ubyte, data),
        (gl.glTexImage2D, t2, 0, rgba, 16385, 1, 0, rgba, ubyte, None),
        (gl.glTexImage2D, t2, 1, rgba, 8193, 1, 0, rgba, ubyte, None),
        (gl.glTexImage2D, t2, 0, rgba, 4, 4, 0, rgba, gl.GL_UNSIGNED_SHORT_5_6_5, data),
        (gl.glTexImage2D, t2, 0, rgba, 3, 5, 0, rgba, ubyte, data),
        (gl.glTexImage2D, proxy, 0, rgba, 16385, 1, 0, rgba, ubyte, None),
        (gl.glTexImage2D, proxy, 0, gl.GL_RGB5, 16384, 16, 0, rgba, ubyte, None),
        (gl.glTexImage2D, proxy, 0, rgba, 4, 4, 2, rgba, ubyte, None),
        (gl.glTexImage2D, t2, 0, rgba, 6, 6, 1, rgba, ubyte, _image(2, 6, 6, 4)),
        (gl.glTexImage1D, gl.GL_TEXTURE_1D, 0, rgba, 4, 0, rgba, ubyte, data),
        (gl.glTexSubImage2D, t2, 0, 3, 3, 4, 4, rgba, ubyte, data),
        (gl.glTexSubImage2D, t2, 0, -2, 0, 2, 2, rgba, ubyte, data),
        (gl.glTexSubImage2D, t2, 2, 0, 0, 1, 1, rgba, ubyte, data),
        (gl.glCopyTexImage2D, t2, 0, gl.GL_RGB, 0, 0, 8, 8, 0),
        (gl.glCopyTexSubImage2D, t2, 0, 1, 1, 0, 0, 4, 4),
        (gl.glCopyTexImage2D, t2, 0, 5, 0, 0, 8, 8, 0),
        (gl.glCopyTexImage2D, t2, 0, gl.GL_RGB, 0, 0, 8, 8, 2),
        (gl.glGetTexLevelParameteriv, t2, 15, gl.GL_TEXTURE_WIDTH),
        (gl.glGetTexLevelParameteriv, t2, 0, gl.GL_TEXTURE_MIN_FILTER),
    ]
    return [
        (function.__name__, _attempt(gl, function, *args)[0], _attempt(gl, gl.glGetError)[1])
        + (tuple(levels(proxy, 0)) + tuple(levels(t2, 0)) + tuple(levels(t2, 3)),)
        for function, *args in calls
    ]


def teximage_contents(gl):
    """What glGetTexImage reads back after glTexImage, glTexSubImage from floats,
    glCopyTexImage of a rectangle partly outside the window and glCopyTexSubImage."""
    t2 = gl.GL_TEXTURE_2D
    gl.glBindTexture(t2, 7)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(t2, 0, gl.GL_RGB, 3, 5, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(3, 5, 3, 3))
    out = [
        _shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE),
        _shown(gl, gl.glGetTexImage, t2, 0, gl.GL_LUMINANCE, gl.GL_FLOAT),
    ]
    half = np.full((2, 2, 4), 0.5, np.float32)
    gl.glTexSubImage2D(t2, 0, 1, 1, 2, 2, gl.GL_RGBA, gl.GL_FLOAT, half)
    out.append(_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glCopyTexImage2D(t2, 1, gl.GL_LUMINANCE_ALPHA, 14, 14, 4, 4, 0)
    out.append(_shown(gl, gl.glGetTexImage, t2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    gl.glCopyTexSubImage2D(t2, 0, 0, 0, 0, 0, 2, 2)
    out.append(_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    out.append(_shown(gl, gl.glGetTexLevelParameterfv, t2, 0, gl.GL_TEXTURE_WIDTH))
    return out


def teximage_in_lists(gl):
    """glTexImage and glTexSubImage compiled into a list unpack their data as they are
    compiled (the unpack state then, the client's bytes then); a proxy glTexImage is
    executed at once instead."""
    t2 = gl.GL_TEXTURE_2D
    data = _image(4, 3, 3, 4)
    gl.glBindTexture(t2, 5)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, 8, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, None)  # fmt: skip
    gl.glTexImage2D(t2, 0, gl.GL_RGBA, 2, 3, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexSubImage2D(t2, 0, 1, 1, 1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glEndList()
    out = [
        _shown(gl, gl.glGetTexLevelParameteriv, gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH),
        _shown(gl, gl.glGetTexLevelParameteriv, t2, 0, gl.GL_TEXTURE_WIDTH),
    ]
    data[:] = 1
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glCallList(1)
    out.append(_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    return out


def generated_mipmaps(gl):
    """GL_GENERATE_MIPMAP: the levels made from a base level given by glTexImage2D, by
    glTexSubImage2D and by glCopyTexImage2D, of square, NPOT and thin sizes and of every
    kind of storage (8 bits, 4-4-4-4, 4-4, 5-5-5-1, 5-6-5, 3-3-2, 10-10-10-2, 16 bits); a
    base level at GL_TEXTURE_MAX_LEVEL makes none, a level above the base changes only
    itself."""
    t2 = gl.GL_TEXTURE_2D
    rng = np.random.default_rng(11)
    cases = [
        (8, 8, gl.GL_RGBA), (5, 3, gl.GL_RGB), (13, 6, gl.GL_LUMINANCE), (7, 5, gl.GL_ALPHA),
        (6, 9, gl.GL_LUMINANCE_ALPHA), (9, 4, gl.GL_INTENSITY), (16, 1, gl.GL_RGBA),
        (8, 8, gl.GL_RGB5), (8, 6, gl.GL_RGBA4), (8, 8, gl.GL_RGB5_A1),
        (6, 6, gl.GL_LUMINANCE4_ALPHA4), (8, 8, gl.GL_RGBA16), (5, 5, gl.GL_LUMINANCE16),
        (16, 16, gl.GL_R3_G3_B2), (7, 10, gl.GL_R3_G3_B2), (16, 16, gl.GL_RGB10_A2),
        (9, 6, gl.GL_RGB10_A2), (12, 12, gl.GL_RGB10), (16, 8, gl.GL_RGBA2),
        (10, 10, gl.GL_RGB4), (16, 4, gl.GL_RGB12),
    ]  # fmt: skip
    out = []

    def levels():
        for level in range(6):
            out.append(_shown(gl, gl.glGetTexLevelParameteriv, t2, level, gl.GL_TEXTURE_WIDTH))
            out.append(_shown(gl, gl.glGetTexImage, t2, level, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT))

    for name, (width, height, internal) in enumerate(cases, start=1):
        image = rng.integers(0, 256, (height, width, 4), dtype=np.uint8)
        gl.glBindTexture(t2, name)
        gl.glTexParameteri(t2, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        gl.glTexImage2D(t2, 0, internal, width, height, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
        levels()
    packed = [
        (gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, np.uint16),  # stored as 5-6-5
        (gl.GL_RGB, gl.GL_UNSIGNED_BYTE_3_3_2, np.uint8),  # as 3-3-2
    ]
    for name, (fmt, kind, dtype) in enumerate(packed, start=len(cases) + 1):
        words = rng.integers(0, np.iinfo(dtype).max + 1, (11, 14), dtype=dtype)
        gl.glBindTexture(t2, name)
        gl.glTexParameteri(t2, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glTexImage2D(t2, 0, fmt, 14, 11, 0, fmt, kind, words)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
        levels()
    gl.glBindTexture(t2, 1)  # a sub-image of the base level makes the levels again
    patch = rng.integers(0, 256, (3, 2, 4), dtype=np.uint8)
    gl.glTexSubImage2D(t2, 0, 1, 2, 2, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)
    levels()
    gl.glTexSubImage2D(t2, 1, 0, 0, 2, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)  # not the base
    levels()
    gl.glClearColor(0.3, 0.6, 0.1, 0.9)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glCopyTexImage2D(t2, 0, gl.GL_RGBA, 2, 3, 8, 4, 0)
    levels()
    gl.glBindTexture(t2, 40)
    gl.glTexParameteri(t2, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(t2, gl.GL_TEXTURE_MAX_LEVEL, 0)
    gl.glTexImage2D(t2, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image[:4, :4])
    levels()
    return out


def teximage_in_lists_unpacked(gl):
    """glTexImage and glTexSubImage compiled into a list keep the pixels of the call as the
    unpack state of the compile reads them: the array changed after glEndList, or the
    unpack state, changes nothing that the list gives."""
    t2 = gl.GL_TEXTURE_2D
    gl.glBindTexture(t2, 3)
    pixels = _image(5, 4, 4, 4)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glTexImage2D(t2, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)
    gl.glEndList()
    patch = _image(6, 2, 2, 4)
    gl.glNewList(2, gl.GL_COMPILE)
    gl.glTexSubImage2D(t2, 0, 1, 1, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)
    gl.glEndList()
    pixels[:] = 0
    patch[:] = 255
    gl.glCallList(1)
    out = [_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)]
    gl.glCallList(2)
    out.append(_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    # Unpacked as at compile time: an odd-width RGB image, its rows a byte apart, called
    # under other unpack state; a 1D subimage likewise.
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glTexImage2D(t2, 0, gl.GL_RGB, 3, 3, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(7, 3, 3, 3))
    gl.glTexImage1D(
        gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 5, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(8, 1, 5, 3)
    )
    gl.glTexSubImage1D(
        gl.GL_TEXTURE_1D, 0, 1, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _image(9, 1, 4, 3)
    )
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    gl.glCallList(3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)
    out.append(_shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE))
    out.append(_shown(gl, gl.glGetTexImage, gl.GL_TEXTURE_1D, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE))
    return out


def border_color_in_lists(gl):
    """glTexParameteriv's border color compiled into a list: Mesa keeps the first value only,
    as a float by value (then clamped); called at once, each value is scaled as an integer
    color."""
    import numpy as np

    out = []
    for mode in (gl.GL_COMPILE_AND_EXECUTE, gl.GL_COMPILE):
        for values in ([0, 1, 0, 0], [2147483647, 1073741824, -5, 7], [3, 0, 0, 0]):
            gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.5,) * 4)
            gl.glNewList(1, mode)
            gl.glTexParameteriv(
                gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, np.array(values, np.int32)
            )
            gl.glEndList()
            compiled = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
            gl.glCallList(1)
            called = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
            out.append([values, [repr(float(v)) for v in (*compiled, *called)]])
    gl.glTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, np.array([0, 1, 0, 0]))
    at_once = gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR)
    out.append([repr(float(v)) for v in at_once])
    return out


def _index_data(seed, count, kind):
    """``count`` color indices of a GL type as client bytes: small and large, negative for
    the signed types, fractional and negative floats."""
    rng = np.random.default_rng(seed)
    if kind == "GL_FLOAT":
        return rng.uniform(-3.0, 40.0, count).astype(np.float32).tobytes()
    if kind == "GL_BITMAP":
        return rng.integers(0, 256, -(-count // 8) + 4, dtype=np.uint8).tobytes()
    dtype = {"GL_UNSIGNED_BYTE": np.uint8, "GL_BYTE": np.int8, "GL_UNSIGNED_SHORT": np.uint16,
             "GL_SHORT": np.int16, "GL_UNSIGNED_INT": np.uint32,
             "GL_INT": np.int32}[kind]  # fmt: skip
    info = np.iinfo(dtype)
    small = rng.integers(max(info.min, -20), 40, count)
    large = rng.integers(info.min, info.max, count, dtype=np.int64, endpoint=True)
    return np.where(rng.random(count) < 0.7, small, large).astype(dtype).tobytes()


def color_index_images(gl, compiled=False):
    """glTexImage2D of GL_COLOR_INDEX data of every type into several internal formats,
    through the I_TO_R/G/B/A maps (of different sizes), under INDEX_SHIFT and INDEX_OFFSET,
    with MAP_COLOR and a scale on (which index data skips), under unpack alignments, row
    lengths, skips, LSB first and swap bytes, then glTexSubImage2D of it; the storage's red
    size and what glGetTexImage reads back. ``compiled``: each image command compiled into
    a list and called under another unpack state."""
    t2, ci = gl.GL_TEXTURE_2D, gl.GL_COLOR_INDEX
    maps = [("GL_PIXEL_MAP_I_TO_R", 8), ("GL_PIXEL_MAP_I_TO_G", 16), ("GL_PIXEL_MAP_I_TO_B", 4),
            ("GL_PIXEL_MAP_I_TO_A", 2)]  # fmt: skip
    rng = np.random.default_rng(21)
    for name, size in maps:
        gl.glPixelMapfv(getattr(gl, name), size, rng.uniform(-0.2, 1.2, size).astype(np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, np.array([0.0, 0.0], np.float32))
    types = ["GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_SHORT", "GL_UNSIGNED_INT",
             "GL_INT", "GL_FLOAT", "GL_BITMAP"]  # fmt: skip
    internals = ["GL_RGBA", "GL_RGB5_A1", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGBA16"]
    transfers = [(0, 0, False), (2, 3, False), (-1, 5, True), (33, -2, False), (-40, 1, False)]
    # alignment, row length, skip pixels, skip rows, LSB first, swap bytes: Mesa reads its
    # RGBA image of the indices under them too, each within that image (past it lies
    # uninitialized memory)
    stores = [(4, 0, 0, 0, False, False), (1, 3, 1, 1, False, True), (8, 2, 1, 0, True, False)]
    if compiled:  # (a list keeps a tight copy: nothing is read past it)
        stores += [(2, 7, 3, 2, True, True), (4, 6, 9, 0, False, False)]
    out = []
    name = 1

    def transfer(shift, offset, map_color):
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, shift)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, offset)
        gl.glPixelTransferi(gl.GL_MAP_COLOR, map_color)
        gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5 if map_color else 1.0)

    def read():  # with no transfer operation (glGetTexImage has them too)
        transfer(0, 0, False)
        red_size = gl.glGetTexLevelParameteriv(t2, 0, gl.GL_TEXTURE_RED_SIZE)
        return red_size, _shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT)

    def unpack(alignment, row_length, skip_pixels, skip_rows, lsb, swap):
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, alignment)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, row_length)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, skip_pixels)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, skip_rows)
        gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, lsb)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, swap)

    def upload(ops, command, *args):
        if compiled:
            gl.glNewList(1, gl.GL_COMPILE)
            command(*args)
            gl.glEndList()
            unpack(*stores[2])
        transfer(*ops)
        if compiled:
            gl.glCallList(1)
        else:
            command(*args)
        return gl.glGetError(), read()

    for kind in types:
        for internal in internals:
            for ops in transfers:
                for store in stores:
                    unpack(*store)
                    gl.glBindTexture(t2, name)
                    first = upload(ops, gl.glTexImage2D, t2, 0, getattr(gl, internal), 5, 3, 0,
                                   ci, getattr(gl, kind), _index_data(name, 200, kind))  # fmt: skip
                    unpack(*stores[-1 if compiled else 2])
                    sub = _index_data(name + 1000, 100, kind)
                    second = upload(ops, gl.glTexSubImage2D, t2, 0, 1, 1, 3, 2, ci,
                                    getattr(gl, kind), sub)  # fmt: skip
                    out.append((kind, internal, *ops, *store, first, second))
                    name += 1
    return out


def color_index_images_in_lists(gl):
    """``color_index_images`` compiled into lists: Mesa keeps a tightly packed copy of each
    image and executes it under the default unpack state."""
    return color_index_images(gl, compiled=True)


def swapped_images_in_lists(gl):
    """Images of 2- and 4-byte components under GL_UNPACK_SWAP_BYTES with skips and a row
    length, compiled into a list and called under the default unpack state: Mesa's list
    keeps the rows swapped one by one (where glTexImage itself reads a swapped copy made
    without the skips), and a 5-6-5 upload is then stored as 5-6-5 (called under swap
    bytes, it would not be)."""
    t2 = gl.GL_TEXTURE_2D
    rng = np.random.default_rng(23)
    data = rng.integers(0, 256, 400, dtype=np.uint8).tobytes()
    cases = [
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT),
        (gl.GL_RGB16, gl.GL_RGB, gl.GL_UNSIGNED_INT),
        (gl.GL_RGB, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5),
        (gl.GL_RGBA, gl.GL_BGRA, gl.GL_UNSIGNED_INT_2_10_10_10_REV),
        (gl.GL_LUMINANCE_ALPHA, gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT),
    ]
    out = []
    for name, (internal, fmt, kind) in enumerate(cases, start=1):
        gl.glBindTexture(t2, name)
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 1)
        gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 6)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
        gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
        gl.glNewList(1, gl.GL_COMPILE)
        gl.glTexImage2D(t2, 0, internal, 4, 3, 0, fmt, kind, data)
        gl.glTexSubImage2D(t2, 0, 1, 1, 2, 2, fmt, kind, data[37:])
        gl.glEndList()
        for pname in ("SWAP_BYTES", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS"):
            gl.glPixelStorei(getattr(gl, f"GL_UNPACK_{pname}"), 0)
        gl.glCallList(1)
        red_size = gl.glGetTexLevelParameteriv(t2, 0, gl.GL_TEXTURE_RED_SIZE)
        out.append((red_size, _shown(gl, gl.glGetTexImage, t2, 0, gl.GL_RGBA, gl.GL_FLOAT)))
    return out


def copied_images(gl):
    """glCopyTexImage2D, glCopyTexSubImage2D and glCopyTexImage1D of random framebuffer
    pixels into every internal format, read back as floats (exact codes); then, under a
    red scale and blue bias (Mesa's fallback copy), one-row copies (a taller one reads
    memory before its image in Mesa: copy-texture-with-transfer-rows)."""
    from glemu.pixels import formats

    rng = np.random.default_rng(4)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glDrawPixels(16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _image(4, 16, 16, 4))
    internals = [i for i in sorted(formats.COLOR_INTERNAL_FORMATS) if i not in (1, 2, 3, 4)]
    out = []

    def read(target):
        return np.asarray(gl.glGetTexImage(target, 0, gl.GL_RGBA, gl.GL_FLOAT)).tobytes()

    for name, internal in enumerate(internals, start=1):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 1, 2, 7, 5, 0)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 1, 9, 9, 3, 3)
        out.append((internal, read(gl.GL_TEXTURE_2D)))
        gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, internal, 3, 4, 9, 0)
        out.append((internal, read(gl.GL_TEXTURE_1D)))
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.6)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, float(rng.uniform(0.1, 0.3)))
    for name, internal in enumerate(internals, start=100):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 5, 6, 9, 1, 0)
        out.append((internal, read(gl.GL_TEXTURE_2D)))
        gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, internal, 3, 4, 9, 0)
        gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 2, 11, 12, 5)
        out.append((internal, read(gl.GL_TEXTURE_1D)))
    return out


def images_1d(gl):
    """glTexImage1D and glTexSubImage1D from every format and type into several internal
    formats under an alignment, skipped pixels and skipped rows (which Mesa skips for 1D
    images too), read back as floats."""
    from glemu.pixels import formats

    rng = np.random.default_rng(3)
    pairs = [(f, t) for f in formats.FORMAT_SWIZZLES for t in formats.ARRAY_TYPES]
    pairs += [(f, t) for t, p in formats.PACKED_TYPES.items() for f in sorted(p.formats)]
    internals = [gl.GL_RGBA, gl.GL_RGB5_A1, gl.GL_LUMINANCE_ALPHA, gl.GL_RGBA16, gl.GL_R3_G3_B2]
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 1)
    out = []
    for internal in internals:
        for fmt, kind in pairs:
            data = rng.integers(0, 256, 64 * formats.bytes_per_pixel(fmt, kind), dtype=np.uint8)
            gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, internal, 9, 0, fmt, kind, data.tobytes())
            gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 2, 3, fmt, kind, data[5:].tobytes())
            texels = gl.glGetTexImage(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, gl.GL_FLOAT)
            out.append((int(internal), fmt, kind, np.asarray(texels).tobytes()))
    return out


def generated_mipmaps_1d(gl):
    """GL_GENERATE_MIPMAP of 1D textures, square and NPOT widths, 8-bit and packed storages
    and 16 bits (whose NPOT levels are left out: one tie in them rounds the other way in
    Mesa, glemu-bug generated-mipmap-16-bit-npot-tie)."""
    rng = np.random.default_rng(8)
    internals = [gl.GL_RGBA, gl.GL_R3_G3_B2, gl.GL_RGB5_A1, gl.GL_RGB10_A2, gl.GL_LUMINANCE4_ALPHA4]
    cases = [(internal, width) for internal in internals for width in (16, 13, 2)]
    cases += [(gl.GL_RGBA16, 16), (gl.GL_LUMINANCE16, 8)]
    out = []
    for name, (internal, width) in enumerate(cases, start=1):
        gl.glBindTexture(gl.GL_TEXTURE_1D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        image = rng.integers(0, 256, width * 4, dtype=np.uint8)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, internal, width, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        image)  # fmt: skip
        for level in range(width.bit_length()):
            texels = gl.glGetTexImage(gl.GL_TEXTURE_1D, level, gl.GL_RGBA, gl.GL_FLOAT)
            out.append((int(internal), width, level, np.asarray(texels).tobytes()))
    return out


def _image3(seed, depth, height, width, components):
    shape = (depth, height, width, components)
    return np.random.default_rng(seed).integers(0, 256, shape, np.uint8)


def texture_3d_state(gl):
    """GL_TEXTURE_3D's binding, enable, wrap r and limits, through GL_TEXTURE_BIT and
    GL_ENABLE_BIT."""
    t3 = gl.GL_TEXTURE_3D
    queries = (
        "GL_TEXTURE_BINDING_3D", "GL_TEXTURE_3D", "GL_MAX_3D_TEXTURE_SIZE",
        "GL_UNPACK_IMAGE_HEIGHT", "GL_UNPACK_SKIP_IMAGES", "GL_PACK_IMAGE_HEIGHT",
        "GL_PACK_SKIP_IMAGES",
    )  # fmt: skip

    def state():
        return [_shown(gl, gl.glGetIntegerv, getattr(gl, name)) for name in queries] + [
            _shown(gl, gl.glIsEnabled, t3),
            _shown(gl, gl.glGetTexParameteriv, t3, gl.GL_TEXTURE_WRAP_R),
            _shown(gl, gl.glGetTexParameterfv, t3, gl.GL_TEXTURE_MIN_FILTER),
        ]

    calls = [
        (gl.glBindTexture, t3, 4),
        (gl.glBindTexture, gl.GL_TEXTURE_2D, 4),
        (gl.glTexParameteri, t3, gl.GL_TEXTURE_WRAP_R, gl.GL_CLAMP),
        (gl.glTexParameteri, t3, gl.GL_TEXTURE_WRAP_R, gl.GL_LINEAR),
        (gl.glEnable, t3),
        (gl.glPixelStorei, gl.GL_UNPACK_IMAGE_HEIGHT, 3),
        (gl.glPixelStorei, gl.GL_UNPACK_SKIP_IMAGES, 2),
        (gl.glPixelStorei, gl.GL_UNPACK_SKIP_IMAGES, -1),
        (gl.glPixelStoref, gl.GL_PACK_IMAGE_HEIGHT, 5.0),
        (gl.glPixelStorei, gl.GL_PACK_SKIP_IMAGES, 1),
        (gl.glPushAttrib, gl.GL_TEXTURE_BIT | gl.GL_ENABLE_BIT),
        (gl.glBindTexture, t3, 6),
        (gl.glDisable, t3),
        (gl.glTexParameteri, t3, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
        (gl.glPopAttrib,),
        (gl.glDeleteTextures, [4]),
    ]
    return [state()] + _each_attempt(gl, calls, state)


def teximage_3d_errors(gl):
    """glTexImage3D, glTexSubImage3D and glCopyTexSubImage3D's errors, proxies, the level
    limits and the level queries after each."""
    t3, rgba, ubyte = gl.GL_TEXTURE_3D, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE
    proxy = gl.GL_PROXY_TEXTURE_3D
    data = _image3(1, 4, 4, 4, 4)

    def levels(target, level):
        pnames = ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_DEPTH",
                  "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER",
                  "GL_TEXTURE_RED_SIZE")  # fmt: skip
        return _level_queries(gl, target, level, pnames)

    calls = [
        (gl.glTexImage3D, t3, 0, rgba, 4, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage3D, gl.GL_TEXTURE_2D, 0, rgba, 4, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, t3, 0, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, -1, rgba, 4, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 11, rgba, 1, 1, 1, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 11, rgba, 1, 1, 2, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 12, rgba, 1, 1, 1, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 0, rgba, 4, 4, -1, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 0, rgba, 4, 4, 4, 2, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 0, 0x1234, 4, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 0, rgba, 4, 4, 4, 0, 0x1234, ubyte, data),
        (gl.glTexImage3D, t3, 0, rgba, 2049, 1, 1, 0, rgba, ubyte, None),
        (gl.glTexImage3D, t3, 0, rgba, 1, 1, 2049, 0, rgba, ubyte, None),
        (gl.glTexImage3D, t3, 0, rgba, 4, 4, 0, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, rgba, 2049, 1, 1, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, rgba, 2048, 2048, 2, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, rgba, 1024, 1024, 1024, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, gl.GL_RGBA16, 512, 512, 512, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, gl.GL_LUMINANCE8, 1024, 1024, 1024, 0, rgba, ubyte, None),
        (gl.glTexImage3D, proxy, 0, rgba, 6, 6, 6, 1, rgba, ubyte, None),
        (gl.glTexImage3D, t3, 0, rgba, 3, 5, 2, 0, rgba, ubyte, data),
        (gl.glTexImage3D, t3, 0, rgba, 6, 6, 6, 1, rgba, ubyte, _image3(2, 6, 6, 6, 4)),
        (gl.glTexSubImage3D, t3, 0, 1, 1, 1, 2, 2, 2, rgba, ubyte, data),
        (gl.glTexSubImage3D, t3, 0, 1, 1, 3, 2, 2, 2, rgba, ubyte, data),
        (gl.glTexSubImage3D, t3, 0, 0, 0, -1, 1, 1, 1, rgba, ubyte, data),
        (gl.glTexSubImage3D, t3, 0, 0, 0, 0, 1, 1, -1, rgba, ubyte, data),
        (gl.glTexSubImage3D, t3, 1, 0, 0, 0, 1, 1, 1, rgba, ubyte, data),
        (gl.glTexSubImage3D, gl.GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, rgba, ubyte, data),
        (gl.glCopyTexSubImage3D, t3, 0, 0, 0, 3, 0, 0, 4, 4),
        (gl.glCopyTexSubImage3D, t3, 0, 0, 0, 4, 0, 0, 4, 4),
        (gl.glCopyTexSubImage3D, t3, 0, 2, 2, 0, 0, 0, 4, 4),
        (gl.glCopyTexSubImage3D, t3, 3, 0, 0, 0, 0, 0, 1, 1),
        (gl.glCopyTexSubImage3D, gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 4, 4),
        (gl.glGetTexLevelParameteriv, t3, 12, gl.GL_TEXTURE_WIDTH),
        (gl.glGetTexLevelParameteriv, t3, 11, gl.GL_TEXTURE_WIDTH),
        (gl.glGetTexImage, t3, 12, rgba, ubyte),
        (gl.glGetTexImage, proxy, 0, rgba, ubyte),
    ]
    return [
        (function.__name__, _attempt(gl, function, *args), _attempt(gl, gl.glGetError)[1])
        + (tuple(levels(proxy, 0)) + tuple(levels(t3, 0)) + tuple(levels(t3, 1)),)
        for function, *args in calls
    ]


def teximage_3d_contents(gl):
    """3D images under the unpack and pack image state (IMAGE_HEIGHT, SKIP_IMAGES, with
    rows, skips and alignment), sub-images, copies into slices, other formats and a
    display list's copy, read back by glGetTexImage."""
    t3, ubyte = gl.GL_TEXTURE_3D, gl.GL_UNSIGNED_BYTE
    gl.glBindTexture(t3, 3)
    data = _image3(5, 6, 5, 5, 4)
    out = []
    store = gl.glPixelStorei
    gl.glTexImage3D(t3, 0, gl.GL_RGBA, 3, 2, 3, 0, gl.GL_RGBA, ubyte, data)
    out.append(_shown(gl, gl.glGetTexImage, t3, 0, gl.GL_RGBA, ubyte))
    store(gl.GL_UNPACK_IMAGE_HEIGHT, 4)
    store(gl.GL_UNPACK_SKIP_IMAGES, 1)
    store(gl.GL_UNPACK_SKIP_ROWS, 1)
    store(gl.GL_UNPACK_SKIP_PIXELS, 1)
    store(gl.GL_UNPACK_ROW_LENGTH, 5)
    gl.glTexImage3D(t3, 0, gl.GL_RGB, 3, 2, 3, 0, gl.GL_RGBA, ubyte, data)
    out.append(_shown(gl, gl.glGetTexImage, t3, 0, gl.GL_RGBA, ubyte))
    store(gl.GL_UNPACK_ALIGNMENT, 8)
    store(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glTexSubImage3D(t3, 0, 1, 0, 1, 2, 2, 2, gl.GL_RGB, ubyte, data)
    out.append(_shown(gl, gl.glGetTexImage, t3, 0, gl.GL_RGBA, ubyte))
    # swapped: each slice's copy from its start, read without skips (Mesa's copy has none)
    for name, value in (("SWAP_BYTES", 1), ("SKIP_ROWS", 0), ("SKIP_PIXELS", 0),
                        ("SKIP_IMAGES", 0), ("IMAGE_HEIGHT", 3)):  # fmt: skip
        store(getattr(gl, f"GL_UNPACK_{name}"), value)
    gl.glTexImage3D(t3, 1, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, data)
    out.append(_shown(gl, gl.glGetTexImage, t3, 1, gl.GL_RGBA, gl.GL_FLOAT))
    for name, value in (("SWAP_BYTES", 0), ("ALIGNMENT", 4), ("SKIP_ROWS", 0),
                        ("SKIP_PIXELS", 0), ("SKIP_IMAGES", 0), ("IMAGE_HEIGHT", 0)):  # fmt: skip
        store(getattr(gl, f"GL_UNPACK_{name}"), value)
    gl.glTexImage3D(t3, 2, gl.GL_LUMINANCE_ALPHA, 2, 1, 3, 0, gl.GL_RGBA, ubyte, data)
    out.append(_shown(gl, gl.glGetTexImage, t3, 2, gl.GL_RGBA, ubyte))
    out.append(_shown(gl, gl.glGetTexImage, t3, 2, gl.GL_LUMINANCE, gl.GL_FLOAT))
    gl.glTexImage3D(t3, 3, gl.GL_RGB5, 2, 2, 2, 0, gl.GL_RGBA, gl.GL_FLOAT, data / 255.0)
    out.append(_shown(gl, gl.glGetTexImage, t3, 3, gl.GL_RGBA, ubyte))
    # the pack image state (into an array of our own, larger than the image)
    target = np.full(400, 7, np.uint8)
    store(gl.GL_PACK_IMAGE_HEIGHT, 3)
    store(gl.GL_PACK_SKIP_IMAGES, 1)
    store(gl.GL_PACK_ALIGNMENT, 2)
    gl.glGetTexImage(t3, 0, gl.GL_RGB, ubyte, target)
    out.append(target.tolist())
    store(gl.GL_PACK_IMAGE_HEIGHT, 0)
    store(gl.GL_PACK_SKIP_IMAGES, 0)
    store(gl.GL_PACK_ALIGNMENT, 4)
    # copies into slices
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glCopyTexSubImage3D(t3, 0, 1, 0, 2, 13, 14, 2, 2)
    out.append(_shown(gl, gl.glGetTexImage, t3, 0, gl.GL_RGBA, ubyte))
    # compiled: the image unpacked when compiled
    store(gl.GL_UNPACK_IMAGE_HEIGHT, 3)
    store(gl.GL_UNPACK_SKIP_IMAGES, 1)
    store(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glTexImage3D(t3, 0, gl.GL_RGBA, 2, 2, 2, 0, gl.GL_RGBA, ubyte, data)
    gl.glTexSubImage3D(t3, 0, 1, 1, 1, 1, 1, 1, gl.GL_RGBA, ubyte, data[1:])
    gl.glEndList()
    store(gl.GL_UNPACK_IMAGE_HEIGHT, 0)
    store(gl.GL_UNPACK_SKIP_IMAGES, 0)
    gl.glCallList(1)
    out.append(_shown(gl, gl.glGetTexImage, t3, 0, gl.GL_RGBA, ubyte))
    out.append(_shown(gl, gl.glGetTexImagef, t3, 0, gl.GL_RGBA))
    out.append(_shown(gl, gl.glGetTexLevelParameterfv, t3, 0, gl.GL_TEXTURE_DEPTH))
    # PyOpenGL's typed forms: the sizes from the array's shape (width, height, depth)
    gl.glTexImage3Dub(t3, 4, gl.GL_RGBA, 0, gl.GL_RGBA, np.ascontiguousarray(data[:3, :2, :1]))
    gl.glTexSubImage3Df(t3, 4, 1, 0, 0, gl.GL_RGB, np.full((2, 1, 1, 3), 0.5, np.float32))
    out.append(_shown(gl, gl.glGetTexImage, t3, 4, gl.GL_RGBA, ubyte))
    out += [_shown(gl, gl.glGetTexLevelParameteriv, t3, 4, getattr(gl, f"GL_TEXTURE_{side}"))
            for side in ("WIDTH", "HEIGHT", "DEPTH")]  # fmt: skip
    return out


def generated_mipmaps_3d(gl):
    """GL_GENERATE_MIPMAP of 3D textures: each level's slices blends of the two slices of
    the level before that their r falls between, of cubes, NPOT and thin boxes, 8-bit,
    packed and 16-bit storages."""
    t3 = gl.GL_TEXTURE_3D
    rng = np.random.default_rng(12)
    cases = [
        (4, 4, 4, gl.GL_RGBA), (5, 3, 6, gl.GL_RGB), (2, 2, 7, gl.GL_LUMINANCE),
        (8, 2, 3, gl.GL_RGB5), (4, 4, 5, gl.GL_RGBA16), (1, 1, 9, gl.GL_ALPHA),
    ]  # fmt: skip
    out = []
    for name, (width, height, depth, internal) in enumerate(cases, start=1):
        image = rng.integers(0, 256, (depth, height, width, 4), dtype=np.uint8)
        gl.glBindTexture(t3, name)
        gl.glTexParameteri(t3, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        gl.glTexImage3D(
            t3, 0, internal, width, height, depth, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
        )
        for level in range(5):
            out.append(_shown(gl, gl.glGetTexLevelParameteriv, t3, level, gl.GL_TEXTURE_DEPTH))
            out.append(_shown(gl, gl.glGetTexImage, t3, level, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT))
    return out


def cube_map_images(gl):
    """Cube maps: the binding and enable, each face's images, sub-images, copies and
    readback, the square rule, the proxy, level queries of faces, and the errors of
    GL_TEXTURE_CUBE_MAP where a face is wanted."""
    cube, rgba, ubyte = gl.GL_TEXTURE_CUBE_MAP, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE
    px, nz = gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X, gl.GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
    proxy = gl.GL_PROXY_TEXTURE_CUBE_MAP
    data = _image(7, 4, 4, 4)

    def state():
        return [
            _shown(gl, gl.glGetIntegerv, gl.GL_TEXTURE_BINDING_CUBE_MAP),
            _shown(gl, gl.glGetIntegerv, gl.GL_MAX_CUBE_MAP_TEXTURE_SIZE),
            _shown(gl, gl.glIsEnabled, cube),
            _shown(gl, gl.glGetTexParameteriv, cube, gl.GL_TEXTURE_WRAP_S),
            *_level_queries(gl, px + 2, 0, ("GL_TEXTURE_WIDTH", "GL_TEXTURE_INTERNAL_FORMAT")),
            *_level_queries(gl, proxy, 0, ("GL_TEXTURE_WIDTH", "GL_TEXTURE_BORDER")),
        ]

    calls = [
        (gl.glBindTexture, cube, 3),
        (gl.glBindTexture, gl.GL_TEXTURE_2D, 3),
        (gl.glBindTexture, px, 3),
        (gl.glEnable, cube),
        (gl.glTexParameteri, cube, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE),
        (gl.glTexParameteri, px, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE),
        (gl.glTexImage2D, cube, 0, rgba, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, px + 2, 0, rgba, 4, 2, 0, rgba, ubyte, data),
        (gl.glTexImage2D, px + 2, 0, gl.GL_RGB5, 4, 4, 0, rgba, ubyte, data),
        (gl.glTexImage2D, nz, 1, rgba, 2, 2, 0, rgba, ubyte, data),
        (gl.glTexImage2D, proxy, 0, rgba, 8, 4, 0, rgba, ubyte, None),
        (gl.glTexImage2D, proxy, 0, rgba, 8, 8, 1, rgba, ubyte, None),
        (gl.glTexImage2D, proxy, 0, rgba, 16385, 16385, 0, rgba, ubyte, None),
        (gl.glTexImage1D, px, 0, rgba, 4, 0, rgba, ubyte, data),
        (gl.glTexImage3D, px, 0, rgba, 4, 4, 4, 0, rgba, ubyte, None),
        (gl.glTexSubImage2D, px + 2, 0, 1, 1, 2, 2, rgba, ubyte, data),
        (gl.glTexSubImage2D, px + 3, 0, 1, 1, 2, 2, rgba, ubyte, data),
        (gl.glTexSubImage2D, cube, 0, 1, 1, 2, 2, rgba, ubyte, data),
        (gl.glCopyTexImage2D, px + 4, 0, gl.GL_RGB, 2, 3, 4, 4, 0),
        (gl.glCopyTexImage2D, px + 4, 0, gl.GL_RGB, 2, 3, 4, 2, 0),
        (gl.glCopyTexSubImage2D, px + 4, 0, 1, 0, 0, 0, 2, 2),
        (gl.glCopyTexImage2D, cube, 0, gl.GL_RGB, 2, 3, 4, 4, 0),
        (gl.glGetTexImage, px + 2, 0, rgba, ubyte),
        (gl.glGetTexImage, px + 4, 0, rgba, ubyte),
        (gl.glGetTexImage, cube, 0, rgba, ubyte),
        (gl.glGetTexLevelParameteriv, cube, 0, gl.GL_TEXTURE_WIDTH),
        (gl.glPushAttrib, gl.GL_TEXTURE_BIT | gl.GL_ENABLE_BIT),
        (gl.glBindTexture, cube, 5),
        (gl.glDisable, cube),
        (gl.glPopAttrib,),
    ]
    gl.glClearColor(0.3, 0.6, 0.9, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    return [state()] + _each_attempt(gl, calls, state)

"""Probes of the pixel transfer state, the pixel maps, the color index calls and the pixel
transfer of glReadPixels and glTexImage: call sequences run on glemu and on Mesa (through
PyOpenGL, ``MesaRenderer.run``) whose observations must agree."""

from __future__ import annotations

import numpy as np
from probes_state import _attempt, _compiled_then_called, _distinct_pixels, _each_attempt, _get_all

TRANSFER_PNAMES = [
    *(f"GL_{c}_{v}" for c in ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH") for v in ("SCALE", "BIAS")),
    "GL_INDEX_SHIFT",
    "GL_INDEX_OFFSET",
    "GL_MAP_COLOR",
    "GL_MAP_STENCIL",
    "GL_ZOOM_X",
    "GL_ZOOM_Y",
    "GL_MAX_PIXEL_MAP_TABLE",
    "GL_READ_BUFFER",
]
MAPS = ("I_TO_I", "S_TO_S", "I_TO_R", "I_TO_G", "I_TO_B", "I_TO_A", "R_TO_R", "G_TO_G")
MAPS += ("B_TO_B", "A_TO_A")
SIZE_PNAMES = [f"GL_PIXEL_MAP_{m}_SIZE" for m in MAPS]
INDEX_PNAMES = [
    "GL_CURRENT_INDEX",
    "GL_INDEX_WRITEMASK",
    "GL_INDEX_CLEAR_VALUE",
    "GL_INDEX_MODE",
    "GL_INDEX_BITS",
    "GL_INDEX_LOGIC_OP",
    "GL_INDEX_ARRAY",
    "GL_INDEX_ARRAY_TYPE",
    "GL_INDEX_ARRAY_STRIDE",
]


def _transfer_state(gl):
    return [(name, _get_all(gl, getattr(gl, name))) for name in TRANSFER_PNAMES]


def _try(gl, function, *args):
    """``_attempt``, and the type of another exception (PyOpenGL's KeyError, ...)."""
    try:
        return _attempt(gl, function, *args)
    except Exception as error:  # noqa: BLE001 - the kind of failure is the observation
        return ("raised", type(error).__name__)


def _maps(gl):
    """Every map through the three glGetPixelMap forms, and the sizes."""
    out = [[gl.glGetIntegerv(getattr(gl, name)) for name in SIZE_PNAMES]]
    for name in MAPS:
        pixel_map = getattr(gl, f"GL_PIXEL_MAP_{name}")
        out.append(
            [
                _try(gl, getter, pixel_map)
                for getter in (gl.glGetPixelMapfv, gl.glGetPixelMapuiv, gl.glGetPixelMapusv)
            ]
        )
    return out


def pixel_transfer_state(gl):
    """glPixelTransfer{f,i} and glPixelZoom: every value, conversions, a bad pname (the
    state unchanged), GL_PIXEL_MODE_BIT, inside glBegin/glEnd, display lists."""

    def state():
        return _transfer_state(gl)

    out = [state()]
    calls = [
        (gl.glPixelTransferf, gl.GL_RED_SCALE, 2.5),
        (gl.glPixelTransferi, gl.GL_GREEN_SCALE, -3),
        (gl.glPixelTransferf, gl.GL_BLUE_SCALE, 0.1),
        (gl.glPixelTransferf, gl.GL_ALPHA_SCALE, 1e30),
        (gl.glPixelTransferf, gl.GL_RED_BIAS, -0.25),
        (gl.glPixelTransferi, gl.GL_GREEN_BIAS, 7),
        (gl.glPixelTransferf, gl.GL_BLUE_BIAS, 1.0 / 3.0),
        (gl.glPixelTransferf, gl.GL_ALPHA_BIAS, 0.5),
        (gl.glPixelTransferf, gl.GL_DEPTH_SCALE, 0.5),
        (gl.glPixelTransferf, gl.GL_DEPTH_BIAS, -0.125),
        (gl.glPixelTransferf, gl.GL_INDEX_SHIFT, 2.7),
        (gl.glPixelTransferf, gl.GL_INDEX_OFFSET, -2.7),
        (gl.glPixelTransferf, gl.GL_INDEX_SHIFT, 1e10),
        (gl.glPixelTransferi, gl.GL_INDEX_SHIFT, -3),
        (gl.glPixelTransferi, gl.GL_INDEX_OFFSET, 2**31 - 1),
        (gl.glPixelTransferf, gl.GL_MAP_COLOR, 0.5),
        (gl.glPixelTransferi, gl.GL_MAP_STENCIL, 2),
        (gl.glPixelTransferi, gl.GL_MAP_STENCIL, 0),
        (gl.glPixelTransferf, gl.GL_ZOOM_X, 2.0),
        (gl.glPixelTransferi, gl.GL_RGBA, 1),
        (gl.glPixelZoom, -1.5, 0.0),
        (gl.glPixelZoom, 3, 1e-3),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glPushAttrib(gl.GL_PIXEL_MODE_BIT)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 9.0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 4)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelZoom(1.0, 1.0)
    gl.glReadBuffer(gl.GL_BACK)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 2, [0.5, 0.25])  # not pushed
    out.append(state())
    gl.glPopAttrib()
    out += [state(), _maps(gl)]
    gl.glBegin(gl.GL_POINTS)
    out.append(_attempt(gl, gl.glPixelTransferf, gl.GL_RED_SCALE, 4.0))
    out.append(_attempt(gl, gl.glPixelZoom, 2.0, 2.0))
    out += [_attempt(gl, gl.glEnd), state()]
    listed = [
        (gl.glPixelTransferf, gl.GL_BLUE_BIAS, 0.75),
        (gl.glPixelTransferi, gl.GL_INDEX_SHIFT, 5),
        (gl.glPixelZoom, 4.0, -4.0),
    ]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


def pixel_map_state(gl):
    """glPixelMap{fv,uiv,usv}: the errors and their order, the stored values of every map
    (clamps, S_TO_S rounding), glGetPixelMap's conversions and PyOpenGL's forms, display
    lists (glGetPixelMap executed at once), inside glBegin/glEnd."""
    out = [_maps(gl)]
    fv, uiv, usv = gl.glPixelMapfv, gl.glPixelMapuiv, gl.glPixelMapusv
    calls = [
        (fv, 0x1234, 0, [0.5]),  # the size first
        (fv, 0x1234, 3, [0.5, 0.5, 0.5]),
        (fv, gl.GL_PIXEL_MAP_R_TO_R, 0, [0.5]),
        (fv, gl.GL_PIXEL_MAP_R_TO_R, 257, [0.5] * 257),
        (fv, gl.GL_PIXEL_MAP_R_TO_R, -1, [0.5]),
        (fv, gl.GL_PIXEL_MAP_G_TO_G, 3, [0.5, 0.5, 0.5]),  # not a power of two
        (fv, gl.GL_PIXEL_MAP_I_TO_I, 3, [1.5, -7.25, 300.0]),  # I_TO_I: any size
        (fv, gl.GL_PIXEL_MAP_S_TO_S, 4, [2.5, -2.5, 3.49, 300.7]),
        (fv, gl.GL_PIXEL_MAP_I_TO_R, 2, [-0.5, 1.5]),
        (fv, gl.GL_PIXEL_MAP_I_TO_G, 4, [0.0, 0.3, 0.7, 1.0]),
        (fv, gl.GL_PIXEL_MAP_R_TO_R, 8, [k / 7.0 for k in range(8)]),
        (fv, gl.GL_PIXEL_MAP_A_TO_A, 256, [k / 300.0 for k in range(256)]),
        (uiv, gl.GL_PIXEL_MAP_B_TO_B, 2, [2**31, 2**32 - 1]),
        (uiv, gl.GL_PIXEL_MAP_S_TO_S, 2, [3, 2**32 - 1]),
        (uiv, gl.GL_PIXEL_MAP_I_TO_B, 3, [1, 2, 3]),
        (usv, gl.GL_PIXEL_MAP_I_TO_A, 2, [65535, 12345]),
        (usv, gl.GL_PIXEL_MAP_I_TO_I, 1, [40000]),
        (usv, gl.GL_PIXEL_MAP_G_TO_G, 1, [1]),
    ]
    out += _each_attempt(gl, calls, lambda: _maps(gl))
    out.append(_try(gl, gl.glGetPixelMapfv, 0x1234))  # PyOpenGL cannot size it
    out.append(gl.glGetError())
    gl.glBegin(gl.GL_POINTS)
    out.append(_attempt(gl, fv, gl.GL_PIXEL_MAP_R_TO_R, 1, [0.5]))
    out += [_attempt(gl, gl.glEnd), _maps(gl)]
    first = gl.glGenLists(1)
    gl.glNewList(first, gl.GL_COMPILE)
    fv(gl.GL_PIXEL_MAP_R_TO_R, 2, [0.125, 0.875])
    uiv(gl.GL_PIXEL_MAP_I_TO_I, 2, [7, 9])
    usv(gl.GL_PIXEL_MAP_A_TO_A, 1, [32768])
    fv(gl.GL_PIXEL_MAP_G_TO_G, 3, [0.5, 0.5, 0.5])
    inside = _maps(gl)  # executed at once
    gl.glEndList()
    out += [inside, gl.glGetError()]
    gl.glCallList(first)
    out += [gl.glGetError(), _maps(gl)]
    return out


def index_state(gl):
    """The color index calls of an RGBA context: glIndex's forms and conversions (inside
    glBegin/glEnd and display lists too), glIndexMask, glClearIndex, glIndexPointer and
    GL_INDEX_ARRAY, GL_CURRENT_BIT and GL_COLOR_BUFFER_BIT."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in INDEX_PNAMES]

    out = [state()]
    calls = [
        (gl.glIndexf, 3.5),
        (gl.glIndexd, 1.0 / 3.0),
        (gl.glIndexi, -7),
        (gl.glIndexs, 300),
        (gl.glIndexub, 255),
        (gl.glIndexfv, [2.25]),
        (gl.glIndexdv, [-0.5]),
        (gl.glIndexiv, [9]),
        (gl.glIndexsv, [-4]),
        (gl.glIndexubv, [17]),
        (gl.glIndexMask, 0x0F),
        (gl.glIndexMask, 0xFFFFFFFF),
        (gl.glClearIndex, 2.7),
        (gl.glClearIndex, -1.0),
        (gl.glClearIndex, 5.0),
        (gl.glEnable, gl.GL_INDEX_LOGIC_OP),
        (gl.glIndexPointer, gl.GL_SHORT, 4, np.array([1, 2, 3], np.int16)),
        (gl.glIndexPointer, gl.GL_UNSIGNED_SHORT, 0, np.array([1, 2, 3], np.uint16)),
        (gl.glIndexPointer, gl.GL_DOUBLE, 8, np.array([1.0, 2.0])),
        (gl.glEnableClientState, gl.GL_INDEX_ARRAY),
    ]
    out += _each_attempt(gl, calls, state)
    indices = np.array([5.0, 6.0, 7.0], np.float32)
    positions = np.array([0.0, 0.0, 0.5, 0.0, 0.0, 0.5], np.float32)
    gl.glIndexPointer(gl.GL_FLOAT, 0, indices)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)  # no effect on the index
    out.append(state())
    gl.glArrayElement(2)  # sets it
    out.append(state())
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_INDEX_ARRAY)
    gl.glBegin(gl.GL_POINTS)
    out.append(_attempt(gl, gl.glIndexf, 11.0))
    gl.glVertex2f(0.0, 0.0)
    gl.glIndexi(12)
    out.append(_attempt(gl, gl.glIndexMask, 3))
    out.append(_attempt(gl, gl.glClearIndex, 3.0))
    out += [_attempt(gl, gl.glEnd), state()]
    gl.glPushAttrib(gl.GL_CURRENT_BIT | gl.GL_COLOR_BUFFER_BIT)
    gl.glIndexf(99.0)
    gl.glIndexMask(0x55)
    gl.glClearIndex(8.0)
    out.append(state())
    gl.glPopAttrib()
    out.append(state())
    listed = [(gl.glIndexf, 21.0), (gl.glIndexMask, 0xAA), (gl.glClearIndex, 2.0)]
    out += _compiled_then_called(gl, listed, state)
    primitives = [
        (gl.glBegin, gl.GL_POINTS),
        (gl.glIndexf, 31.0),
        (gl.glVertex2f, 0.0, 0.0),
        (gl.glIndexf, 32.0),  # after the last vertex
        (gl.glEnd,),
    ]
    out += _compiled_then_called(gl, primitives, state)
    gl.glNewList(7, gl.GL_COMPILE_AND_EXECUTE)
    gl.glClearIndex(3.0)
    gl.glIndexd(41.5)
    gl.glEndList()
    out += [state(), gl.glGetError()]
    gl.glCallList(7)
    out += [state(), gl.glGetError()]
    return out


def read_pixels_transfer(gl):
    """glReadPixels through the transfer operations: scale, bias and MAP_COLOR on every
    color format (luminance's R + G + B included) and several types, depth scale and bias,
    the stencil's shift, offset and S_TO_S map, and GL_COLOR_INDEX's error."""
    _distinct_pixels(gl)
    gl.glClearStencil(0)
    gl.glClearDepth(0.375)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    out = []
    colors = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_RED", "GL_ALPHA", "GL_LUMINANCE")
    colors += ("GL_LUMINANCE_ALPHA",)
    kinds = ("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_INT")
    kinds += ("GL_UNSIGNED_INT", "GL_SHORT")

    packed = [
        ("GL_RGB", "GL_UNSIGNED_BYTE_3_3_2"),
        ("GL_RGB", "GL_UNSIGNED_BYTE_2_3_3_REV"),
        ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5"),
        ("GL_RGB", "GL_UNSIGNED_SHORT_5_6_5_REV"),
        ("GL_RGBA", "GL_UNSIGNED_SHORT_4_4_4_4"),
        ("GL_BGRA", "GL_UNSIGNED_SHORT_4_4_4_4_REV"),
        ("GL_RGBA", "GL_UNSIGNED_SHORT_5_5_5_1"),
        ("GL_BGRA", "GL_UNSIGNED_SHORT_1_5_5_5_REV"),
        ("GL_RGBA", "GL_UNSIGNED_INT_8_8_8_8"),
        ("GL_BGRA", "GL_UNSIGNED_INT_8_8_8_8_REV"),
        ("GL_RGBA", "GL_UNSIGNED_INT_10_10_10_2"),
        ("GL_BGRA", "GL_UNSIGNED_INT_2_10_10_10_REV"),
    ]

    def reads():
        plain = [
            gl.glReadPixels(0, 0, 16, 4, getattr(gl, fmt), getattr(gl, kind))
            for fmt in colors
            for kind in kinds
        ]
        tight = [
            gl.glReadPixels(0, 0, 16, 4, getattr(gl, fmt), getattr(gl, kind))
            for fmt, kind in packed
        ]
        return plain + tight

    out.append(reads())  # no transfer (luminance is read through float)
    for pname, value in (
        ("GL_RED_SCALE", 2.0),
        ("GL_GREEN_BIAS", -0.5),
        ("GL_BLUE_SCALE", 0.3),
        ("GL_BLUE_BIAS", 0.1),
        ("GL_ALPHA_SCALE", -1.0),
        ("GL_ALPHA_BIAS", 1.25),
    ):
        gl.glPixelTransferf(getattr(gl, pname), value)
        out.append(reads())
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 2, [0.2, 0.8])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_B_TO_B, 8, [k / 7.0 for k in range(8)][::-1])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 256, [((k * 37) % 256) / 255.0 for k in range(256)])
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    out.append(reads())
    for pname, value in (("GL_RED_SCALE", 1.0), ("GL_GREEN_BIAS", 0.0), ("GL_BLUE_SCALE", 1.0)):
        gl.glPixelTransferf(getattr(gl, pname), value)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, 0.0)
    out.append(reads())  # the map alone
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
    out.append(reads())  # the index shift alone: through float all the same
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
    out.append(_attempt(gl, gl.glReadPixels, 0, 0, 2, 2, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE))
    out.append(_attempt(gl, gl.glReadPixels, 0, 0, 2, 2, gl.GL_COLOR_INDEX, gl.GL_FLOAT))
    # A packed type of another format: GL's error, or PyOpenGL's own for too few components.
    out.append(_attempt(gl, gl.glReadPixels, 0, 0, 2, 2, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_4_4_4_4))
    try:
        gl.glReadPixels(0, 0, 2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5)
    except ValueError:
        out.append("ValueError")
    depth_kinds = kinds

    def depths():
        return [
            gl.glReadPixels(0, 0, 2, 1, gl.GL_DEPTH_COMPONENT, getattr(gl, k)) for k in depth_kinds
        ]

    out.append(depths())
    for scale, bias in ((2.0, 0.0), (0.5, 0.125), (1.0, -0.5), (-1.0, 0.7), (3.0, 0.01)):
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, scale)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, bias)
        out.append(depths())
    # Stencil: values 0..15 in a row, read through shift, offset and map.
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    for i in range(16):
        gl.glStencilFunc(gl.GL_ALWAYS, i * 17, 0xFF)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(i + 0.5, 0.5)
        gl.glEnd()
    stencil_kinds = ("GL_UNSIGNED_BYTE", "GL_BYTE", "GL_UNSIGNED_SHORT", "GL_INT", "GL_FLOAT")

    def stencils():
        return [
            gl.glReadPixels(0, 0, 16, 1, gl.GL_STENCIL_INDEX, getattr(gl, k)) for k in stencil_kinds
        ]

    out.append(stencils())
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_S_TO_S, 8, [5.0, -1.0, 300.0, 2.5, 7.4, 255.0, 0.0, 1e10])
    for shift, offset, mapped in ((1, 0, 0), (0, 3, 0), (-2, 0, 0), (3, -100, 0), (0, 0, 1)):
        gl.glPixelTransferi(gl.GL_INDEX_SHIFT, shift)
        gl.glPixelTransferi(gl.GL_INDEX_OFFSET, offset)
        gl.glPixelTransferi(gl.GL_MAP_STENCIL, mapped)
        out.append(stencils())
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 2)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1000)
    out.append(stencils())
    out.append(gl.glGetError())
    return out


def tex_image_transfer(gl):
    """glTexImage2D and glTexSubImage2D under scale, bias and MAP_COLOR, for several
    internal formats and client formats and types, read back by glGetTexImage."""
    texels = np.array([(i * 37 + 11) % 256 for i in range(4 * 4 * 4)], np.uint8)
    floats = np.array([((i * 7) % 23) / 19.0 - 0.1 for i in range(64)], np.float32)
    half = np.array([0.5, 0.2, 0.9, 0.1, 1.0, 0.0, 0.4, 0.6], np.float32)
    cases = []
    for internal in ("GL_RGBA8", "GL_RGB8", "GL_RGBA4", "GL_LUMINANCE8", "GL_ALPHA8"):
        for fmt, kind in (
            ("GL_RGBA", "GL_UNSIGNED_BYTE"),
            ("GL_RGB", "GL_UNSIGNED_BYTE"),
            ("GL_RGBA", "GL_FLOAT"),
            ("GL_LUMINANCE", "GL_UNSIGNED_BYTE"),
        ):
            cases.append((internal, fmt, kind))
    cases += [("GL_RGB5_A1", "GL_BGRA", "GL_UNSIGNED_BYTE"), ("GL_RGBA16", "GL_RGBA", "GL_FLOAT")]
    cases += [("GL_LUMINANCE8_ALPHA8", "GL_LUMINANCE_ALPHA", "GL_UNSIGNED_BYTE")]
    cases += [("GL_INTENSITY8", "GL_RGBA", "GL_UNSIGNED_BYTE")]

    def uploads():
        results = []
        for internal, fmt, kind in cases:
            data = floats if kind == "GL_FLOAT" else texels
            args = (gl.GL_TEXTURE_2D, 0, getattr(gl, internal), 4, 4, 0)
            gl.glTexImage2D(*args, getattr(gl, fmt), getattr(gl, kind), data)
            full = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
            gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 1, gl.GL_RGBA, gl.GL_FLOAT, half)
            sub = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_FLOAT)
            results.append((internal, fmt, kind, gl.glGetError(), full, sub))
        return results

    out = [uploads()]
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, -0.25)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 0.5)
    out.append(uploads())
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.9, 0.1, 0.6, 0.3])
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 2, [0.25, 1.0])
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    out.append(uploads())
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 1.0)
    out.append(uploads())
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 3)
    out.append(uploads())  # the index offset alone: through float all the same
    return out


def draw_pixels(gl, fmt, settings, data):
    """Mesa alone (glemu's glDrawPixels is built elsewhere): ``settings`` (command name and
    arguments: glPixelTransfer, glPixelMap) applied, then a 16 x 16 glDrawPixels of
    ``data`` (of format ``fmt``, GL_UNSIGNED_BYTE) at window (0, 0), read back as
    RGBA bytes. Each case's bytes differ: Mesa caches DrawPixels textures by their bytes,
    not by the transfer state."""
    for name, *args in settings:
        getattr(gl, name)(*(getattr(gl, a) if isinstance(a, str) else a for a in args))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glWindowPos2i(0, 0)
    pixels = np.frombuffer(data, np.uint8)
    gl.glDrawPixels(16, 16, getattr(gl, fmt), gl.GL_UNSIGNED_BYTE, pixels)
    return [gl.glGetError(), gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)]

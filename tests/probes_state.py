"""Probes: call sequences run on glemu and on Mesa whose observations (errors raised, values
queried, types returned) must agree. Each probe takes the GL namespace and returns a list."""

from __future__ import annotations

import importlib.metadata
import math


def _attempt(gl, function, *args):
    """('ok', result) or ('error', code): PyOpenGL raises GLError after a failing call."""
    try:
        result = function(*args)
        kept = (type(None), bool, int, float, str, bytes, list, tuple)
        return ("ok", result if isinstance(result, kept) or hasattr(result, "dtype") else "-")
    except gl.GLError as error:
        return ("error", error.err)


def _type_name(value):
    return type(value).__name__ + "/" + str(getattr(value, "dtype", ""))


def _get_all(gl, pname):
    """The value through all four glGet forms, with their types and shapes."""
    out = []
    for getter in (gl.glGetBooleanv, gl.glGetIntegerv, gl.glGetFloatv, gl.glGetDoublev):
        status, value = _attempt(gl, getter, pname)
        out.append((status, value, _type_name(value), getattr(value, "shape", None)))
    return out


INITIAL_PNAMES = [
    "GL_CURRENT_COLOR",
    "GL_CURRENT_NORMAL",
    "GL_CURRENT_TEXTURE_COORDS",
    "GL_EDGE_FLAG",
    "GL_MATRIX_MODE",
    "GL_MODELVIEW_MATRIX",
    "GL_PROJECTION_MATRIX",
    "GL_TEXTURE_MATRIX",
    "GL_MODELVIEW_STACK_DEPTH",
    "GL_PROJECTION_STACK_DEPTH",
    "GL_TEXTURE_STACK_DEPTH",
    "GL_MAX_MODELVIEW_STACK_DEPTH",
    "GL_MAX_PROJECTION_STACK_DEPTH",
    "GL_MAX_TEXTURE_STACK_DEPTH",
    "GL_VIEWPORT",
    "GL_DEPTH_RANGE",
    "GL_MAX_VIEWPORT_DIMS",
    "GL_CULL_FACE_MODE",
    "GL_FRONT_FACE",
    "GL_SHADE_MODEL",
    "GL_DEPTH_FUNC",
    "GL_DEPTH_WRITEMASK",
    "GL_DEPTH_CLEAR_VALUE",
    "GL_COLOR_CLEAR_VALUE",
    "GL_COLOR_WRITEMASK",
    "GL_STENCIL_CLEAR_VALUE",
    "GL_LIST_BASE",
    "GL_LIST_INDEX",
    "GL_LIST_MODE",
    "GL_MAX_LIST_NESTING",
    "GL_RED_BITS",
    "GL_GREEN_BITS",
    "GL_BLUE_BITS",
    "GL_ALPHA_BITS",
    "GL_DEPTH_BITS",
    "GL_STENCIL_BITS",
    "GL_SUBPIXEL_BITS",
    "GL_RGBA_MODE",
    "GL_INDEX_MODE",
    "GL_DOUBLEBUFFER",
    "GL_STEREO",
    "GL_DRAW_BUFFER",
    "GL_READ_BUFFER",
    "GL_PACK_ALIGNMENT",
    "GL_UNPACK_ALIGNMENT",
    "GL_PACK_ROW_LENGTH",
    "GL_PACK_SKIP_ROWS",
    "GL_PERSPECTIVE_CORRECTION_HINT",
    "GL_FOG_HINT",
    "GL_LINE_SMOOTH_HINT",
    "GL_VERTEX_ARRAY",
    "GL_COLOR_ARRAY",
    "GL_NORMAL_ARRAY",
    "GL_TEXTURE_COORD_ARRAY",
    "GL_EDGE_FLAG_ARRAY",
    "GL_VERTEX_ARRAY_SIZE",
    "GL_VERTEX_ARRAY_TYPE",
    "GL_VERTEX_ARRAY_STRIDE",
    "GL_COLOR_ARRAY_SIZE",
    "GL_COLOR_ARRAY_TYPE",
    "GL_NORMAL_ARRAY_TYPE",
    "GL_TEXTURE_COORD_ARRAY_SIZE",
    "GL_EDGE_FLAG_ARRAY_STRIDE",
    "GL_DEPTH_TEST",
    "GL_CULL_FACE",
    "GL_DITHER",
    "GL_LIGHTING",
    "GL_NORMALIZE",
    "GL_MULTISAMPLE",
    "GL_TEXTURE_2D",
    "GL_CLIP_PLANE0",
    "GL_LIGHT0",
    "GL_TRANSPOSE_MODELVIEW_MATRIX",
    "GL_TRANSPOSE_PROJECTION_MATRIX",
    "GL_TRANSPOSE_TEXTURE_MATRIX",
    "GL_MAX_ELEMENTS_VERTICES",
    "GL_MAX_ELEMENTS_INDICES",
    "GL_AUX_BUFFERS",
    "GL_SAMPLES",
    "GL_SAMPLE_BUFFERS",
    "GL_PACK_IMAGE_HEIGHT",
    "GL_PACK_SKIP_IMAGES",
    "GL_UNPACK_IMAGE_HEIGHT",
    "GL_UNPACK_SKIP_IMAGES",
    "GL_INDEX_WRITEMASK",
    "GL_STENCIL_WRITEMASK",
    "GL_GENERATE_MIPMAP_HINT",
    "GL_TEXTURE_COMPRESSION_HINT",
]


def initial_state(gl):
    return [(name, _get_all(gl, getattr(gl, name))) for name in INITIAL_PNAMES]


def transforms_and_stacks(gl):
    out = []

    def matrices():
        out.append(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
        out.append(gl.glGetFloatv(gl.GL_PROJECTION_MATRIX))
        out.append(gl.glGetDoublev(gl.GL_TRANSPOSE_MODELVIEW_MATRIX))
        out.append(gl.glGetFloatv(gl.GL_TRANSPOSE_PROJECTION_MATRIX))
        out.append(gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH))

    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(1, 2, 3)
    gl.glRotatef(30, 1, 1, 0)
    gl.glScaled(2, 0.5, -1)
    matrices()
    gl.glPushMatrix()
    gl.glRotated(-77.5, 0.2, -0.3, 0.9)
    gl.glMultMatrixf([1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1])
    matrices()
    gl.glPopMatrix()
    matrices()
    gl.glLoadMatrixd([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1])
    gl.glRotatef(45, 0, 0, 0)  # zero axis
    matrices()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -0.75, 0.75, 1, 100)
    matrices()
    gl.glLoadIdentity()
    gl.glOrtho(-2, 3, -1, 5, -10, 10)
    matrices()
    out.append(gl.glGetIntegerv(gl.GL_MODELVIEW_MATRIX))  # matrices read as integers
    return out


def stack_overflow_and_underflow(gl):
    out = []
    for mode in ("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"):
        gl.glMatrixMode(getattr(gl, mode))
        out.append(_attempt(gl, gl.glPopMatrix))
        pushes = [_attempt(gl, gl.glPushMatrix)[0] for _ in range(40)]
        out.append((mode, pushes.count("ok"), pushes.count("error")))
        out.append(_attempt(gl, gl.glPushMatrix))
        out.append(gl.glGetIntegerv(getattr(gl, f"{mode}_STACK_DEPTH")))
    return out


def invalid_arguments(gl):
    """Bad enums and values: the error, and the state left unchanged."""
    out = []
    cases = [
        (gl.glMatrixMode, gl.GL_COLOR),
        (gl.glEnable, gl.GL_VERTEX_ARRAY),
        (gl.glEnable, 0x1234),
        (gl.glDisable, gl.GL_TRIANGLES),
        (gl.glIsEnabled, 0x1234),
        (gl.glCullFace, gl.GL_CW),
        (gl.glFrontFace, gl.GL_BACK),
        (gl.glShadeModel, gl.GL_FILL),
        (gl.glDepthFunc, gl.GL_ADD),
        (gl.glGetString, gl.GL_TRIANGLES),
        (gl.glClear, 0x00000001),
        (gl.glHint, gl.GL_FOG_HINT, gl.GL_FLOAT),
        (gl.glHint, gl.GL_TRIANGLES, gl.GL_NICEST),
        (gl.glPixelStorei, gl.GL_PACK_ALIGNMENT, 3),
        (gl.glPixelStorei, 0x1234, 1),
        (gl.glFrustum, -1, 1, -1, 1, 0, 10),
        (gl.glFrustum, -1, 1, -1, 1, -1, 10),
        (gl.glFrustum, 1, 1, -1, 1, 1, 10),
        (gl.glFrustum, -1, 1, -1, 1, 2, 2),
        (gl.glOrtho, 0, 0, -1, 1, -1, 1),
        (gl.glOrtho, -1, 1, -1, 1, 3, 3),
        (gl.glViewport, 0, 0, -1, 10),
        (gl.glNewList, 0, gl.GL_COMPILE),
        (gl.glNewList, 1, gl.GL_TRIANGLES),
        (gl.glEndList,),
        (gl.glGenLists, -1),
        (gl.glDeleteLists, 1, -1),
        (gl.glEnableClientState, gl.GL_LIGHTING),
        (gl.glVertexPointer, 1, gl.GL_FLOAT, 0, [0.0] * 8),
        (gl.glVertexPointer, 3, gl.GL_UNSIGNED_BYTE, 0, [0] * 8),
        (gl.glColorPointer, 2, gl.GL_FLOAT, 0, [0.0] * 8),
        (gl.glNormalPointer, gl.GL_UNSIGNED_BYTE, 0, [0] * 8),
        (gl.glDrawArrays, gl.GL_TRIANGLES, 0, -1),
        (gl.glDrawArrays, 0x1234, 0, 3),
    ]
    for function, *args in cases:
        out.append((function.__name__, _attempt(gl, function, *args)))
    for name in (
        "GL_MATRIX_MODE",
        "GL_CULL_FACE_MODE",
        "GL_FRONT_FACE",
        "GL_SHADE_MODEL",
        "GL_DEPTH_FUNC",
        "GL_VIEWPORT",
        "GL_PACK_ALIGNMENT",
        "GL_FOG_HINT",
        "GL_PROJECTION_MATRIX",
        "GL_VERTEX_ARRAY_SIZE",
        "GL_VERTEX_ARRAY_TYPE",
    ):
        out.append((name, gl.glGetDoublev(getattr(gl, name))))
    out.append(gl.glGetError())
    return out


def failed_begin_stops_pyopengl_checks(gl):
    """PyOpenGL stops raising from a glBegin call to the next glEnd call, even when glBegin
    itself failed: errors then wait in the flag."""
    out = [_attempt(gl, gl.glBegin, gl.GL_LINE)]
    out.append(_attempt(gl, gl.glMatrixMode, gl.GL_COLOR))
    out.append(_attempt(gl, gl.glEnd))  # raises the first error waiting: glBegin's
    out.append(_attempt(gl, gl.glMatrixMode, gl.GL_COLOR))
    out.append(gl.glGetError())
    return out


def begin_end_errors(gl):
    """Commands not allowed between glBegin and glEnd: the error waits for glEnd, where
    PyOpenGL checks it; the command had no effect."""
    out = []
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glColor3f(0.5, 0.25, 1.0)  # allowed
    out.append(_attempt(gl, gl.glEnd))
    out.append(gl.glGetIntegerv(gl.GL_MATRIX_MODE))
    out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
    out.append(_attempt(gl, gl.glEnd))  # glEnd without glBegin
    gl.glBegin(gl.GL_QUADS)
    gl.glTranslatef(1, 0, 0)
    gl.glViewport(0, 0, 1, 1)
    gl.glNewList(5, gl.GL_COMPILE)
    out.append(_attempt(gl, gl.glEnd))
    out.append(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX))
    out.append(gl.glGetIntegerv(gl.GL_VIEWPORT))
    out.append(gl.glIsList(5))
    out.append(gl.glGetError())
    return out


def display_list_state(gl):
    out = []
    first = gl.glGenLists(3)
    out.append(first)
    out.append([gl.glIsList(first + i) for i in range(4)])
    gl.glNewList(first, gl.GL_COMPILE)
    out.append(gl.glGetIntegerv(gl.GL_LIST_INDEX))
    out.append(gl.glGetIntegerv(gl.GL_LIST_MODE))
    out.append(_attempt(gl, gl.glNewList, first + 1, gl.GL_COMPILE))
    gl.glColor3f(0.25, 0.5, 0.75)  # compiled, not executed
    gl.glMatrixMode(gl.GL_TEXTURE)
    out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
    out.append(gl.glGetIntegerv(gl.GL_MATRIX_MODE))
    gl.glEndList()
    out.append(gl.glGetIntegerv(gl.GL_LIST_INDEX))
    gl.glCallList(first)
    out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
    out.append(gl.glGetIntegerv(gl.GL_MATRIX_MODE))
    gl.glNewList(first + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    out.append(gl.glGetFloatv(gl.GL_CURRENT_COLOR))
    out.append(gl.glGetIntegerv(gl.GL_LIST_MODE))
    gl.glEndList()
    gl.glDeleteLists(first, 2)
    out.append([gl.glIsList(first + i) for i in range(4)])
    out.append(gl.glGenLists(2))
    out.append(gl.glGenLists(0))
    gl.glListBase(7)
    out.append(gl.glGetIntegerv(gl.GL_LIST_BASE))
    out.append(gl.glGetError())
    return out


def current_value_conversions(gl):
    """Integer color and normal forms are normalized by the spec's formulas."""
    out = []
    forms = [
        (gl.glColor3ub, (255, 128, 0)),
        (gl.glColor4ub, (1, 2, 254, 127)),
        (gl.glColor3b, (127, -128, 0)),
        (gl.glColor4s, (32767, -32768, 100, 0)),
        (gl.glColor3i, (2147483647, 0, -2147483648)),
        (gl.glColor3us, (65535, 32768, 1)),
        (gl.glColor4ui, (4294967295, 0, 2147483648, 1)),
        (gl.glColor3fv, ([0.5, 2.0, -1.0],)),
        (gl.glColor4dv, ((0.1, 0.2, 0.3, 0.4),)),
    ]
    for function, args in forms:
        function(*args)
        out.append((function.__name__, gl.glGetFloatv(gl.GL_CURRENT_COLOR)))
        out.append(gl.glGetIntegerv(gl.GL_CURRENT_COLOR))
    for function, args in [
        (gl.glNormal3b, (127, -128, 0)),
        (gl.glNormal3s, (1000, -1, 0)),
        (gl.glNormal3i, (0, 2147483647, -5)),
        (gl.glNormal3f, (3.0, 4.0, 5.0)),
        (gl.glNormal3dv, ([0.25, -0.5, 9.0],)),
    ]:
        function(*args)
        out.append((function.__name__, gl.glGetFloatv(gl.GL_CURRENT_NORMAL)))
    for function, args in [
        (gl.glTexCoord1f, (0.5,)),
        (gl.glTexCoord2i, (3, -4)),
        (gl.glTexCoord3sv, ([1, 2, 3],)),
        (gl.glTexCoord4d, (0.1, 0.2, 0.3, 0.4)),
    ]:
        function(*args)
        out.append((function.__name__, gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS)))
    gl.glEdgeFlag(gl.GL_FALSE)
    out.append(gl.glGetBooleanv(gl.GL_EDGE_FLAG))
    return out


def clamped_values(gl):
    out = []
    gl.glClearColor(-0.5, 0.25, 1.5, 2.0)
    out.append(gl.glGetFloatv(gl.GL_COLOR_CLEAR_VALUE))
    gl.glClearDepth(3.0)
    out.append(gl.glGetDoublev(gl.GL_DEPTH_CLEAR_VALUE))
    gl.glDepthRange(-1.0, 0.5)
    out.append(gl.glGetDoublev(gl.GL_DEPTH_RANGE))
    out.append(gl.glGetIntegerv(gl.GL_DEPTH_RANGE))
    gl.glViewport(-100000, 5, 100000, 7)
    out.append(gl.glGetIntegerv(gl.GL_VIEWPORT))
    gl.glViewport(3, 100000, 20000, 0)
    out.append(gl.glGetIntegerv(gl.GL_VIEWPORT))
    gl.glColorMask(1, 0, 5, 0)
    out.append(gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK))
    gl.glDepthMask(7)
    out.append(gl.glGetBooleanv(gl.GL_DEPTH_WRITEMASK))
    return out


def read_pixels_forms(gl):
    """glReadPixels' return types and layouts for each format and type, and alignments."""
    out = []
    gl.glViewport(0, 0, 5, 3)
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClearDepth(0.3)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.5, 0.0, 0.25)
    gl.glVertex3f(-1, -1, 0.5)
    gl.glVertex3f(1, -1, 0.5)
    gl.glVertex3f(-1, 1, -0.5)
    gl.glEnd()
    for fmt in ("GL_RGB", "GL_RGBA", "GL_RED", "GL_ALPHA", "GL_BGRA", "GL_DEPTH_COMPONENT"):
        for kind in (
            "GL_UNSIGNED_BYTE",
            "GL_FLOAT",
            "GL_UNSIGNED_SHORT",
            "GL_UNSIGNED_INT",
            "GL_BYTE",
            "GL_INT",
        ):
            value = gl.glReadPixels(0, 0, 5, 3, getattr(gl, fmt), getattr(gl, kind))
            out.append((fmt, kind, _type_name(value), getattr(value, "shape", None), value))
    out.append(gl.glGetIntegerv(gl.GL_PACK_ALIGNMENT))  # PyOpenGL leaves it at 1
    out.append(gl.glReadPixels(-2, 1, 9, 4, gl.GL_RGB, gl.GL_UNSIGNED_BYTE))  # off the edges
    out.append(gl.glReadPixels(4, 2, 0, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE))
    return out


def math_check(gl):
    """Rotation about an axis that is not a unit vector, read back as doubles."""
    gl.glRotatef(33.3, 3, 4, 12)
    return [gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), math.pi > 3]


def read_pixels_conversions(gl):
    """Depth and color values converted to every component type."""
    out = []
    kinds = (
        "GL_UNSIGNED_BYTE",
        "GL_BYTE",
        "GL_UNSIGNED_SHORT",
        "GL_SHORT",
        "GL_UNSIGNED_INT",
        "GL_INT",
        "GL_FLOAT",
    )
    for depth in (0.0, 0.3, 0.5, 0.123456, 0.999, 1.0):
        gl.glClearDepth(depth)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        for kind in kinds:
            value = gl.glReadPixels(0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, getattr(gl, kind))
            out.append((depth, kind, value))
    for level in (0, 1, 51, 127, 128, 200, 254, 255):
        gl.glClearColor(level / 255.0, 1.0 - level / 255.0, 0.5, 0.25)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for kind in kinds:
            out.append((level, kind, gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, getattr(gl, kind))))
    return out


def _distinct_pixels(gl):
    """Each pixel of the 16 x 16 window a color of its own: one point per pixel."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 16, 0, 16, -1, 1)
    gl.glBegin(gl.GL_POINTS)
    for i in range(16):
        for j in range(16):
            gl.glColor4ub(i * 16 + 1, j * 16 + 2, (i * 7 + j * 3) % 256, 255 - i - j)
            gl.glVertex2f(i + 0.5, j + 0.5)
    gl.glEnd()


# (skip pixels, skip rows, row length, alignment) of the GL_PACK_* state.
PACK_LAYOUTS = [
    (0, 0, 0, 4),
    (1, 0, 0, 4),
    (0, 2, 0, 4),
    (3, 1, 0, 1),
    (0, 0, 7, 4),
    (2, 3, 5, 8),
    (1, 1, 9, 2),
    (0, 0, 1, 4),  # rows shorter than the rectangle: they overlap
    (2, 1, 2, 1),
]


def _set_pack(gl, layout):
    for name, value in zip(
        ("GL_PACK_SKIP_PIXELS", "GL_PACK_SKIP_ROWS", "GL_PACK_ROW_LENGTH", "GL_PACK_ALIGNMENT"),
        layout,
        strict=True,
    ):
        gl.glPixelStorei(getattr(gl, name), value)


def read_pixels_pack_layout(gl):
    """glReadPixels into an array under GL_PACK_SKIP_PIXELS, _SKIP_ROWS, _ROW_LENGTH and
    _ALIGNMENT, the rectangle inside the window and across its edges, and under
    GL_PACK_SWAP_BYTES: which elements are written, and with what."""
    import numpy as np

    _distinct_pixels(gl)
    out = []
    kinds = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16, "GL_FLOAT": np.float32}
    for layout in PACK_LAYOUTS:
        _set_pack(gl, layout)
        for fmt, kind in (
            ("GL_RGB", "GL_UNSIGNED_BYTE"),
            ("GL_RGBA", "GL_UNSIGNED_BYTE"),
            ("GL_RED", "GL_UNSIGNED_BYTE"),
            ("GL_BGRA", "GL_UNSIGNED_SHORT"),
            ("GL_DEPTH_COMPONENT", "GL_FLOAT"),
        ):
            for rect in ((2, 3, 3, 2), (14, -1, 4, 3), (5, 5, 1, 1)):
                array = np.full(700, 77, kinds[kind])
                gl.glReadPixels(*rect, getattr(gl, fmt), getattr(gl, kind), array)
                out.append((layout, fmt, kind, rect, array.tolist()))
    gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 1)  # each component's bytes reversed
    for kind, dtype in kinds.items():
        array = np.full(700, 77, dtype)
        gl.glReadPixels(2, 3, 3, 2, gl.GL_RGBA, getattr(gl, kind), array)
        out.append(("GL_PACK_SWAP_BYTES", kind, array.tolist()))
    return out


def read_pixels_pack_layout_owned(gl):
    """PyOpenGL's glReadPixels with no array: it sizes its array from the rectangle alone
    and sets GL_PACK_ALIGNMENT to 1 (and GL_PACK_SWAP_BYTES, _LSB_FIRST to 0) first, so
    the skips and row length place the pixels inside it. Only layouts that keep every
    written byte inside PyOpenGL's array are measured: Mesa would write past its end."""
    _distinct_pixels(gl)
    out = []
    for layout in ((0, 0, 1, 4), (1, 0, 1, 4), (0, 1, 1, 1), (1, 0, 2, 4), (0, 0, 2, 4)):
        _set_pack(gl, layout)
        gl.glPixelStorei(gl.GL_PACK_SWAP_BYTES, 1)
        gl.glPixelStorei(gl.GL_PACK_LSB_FIRST, 1)
        value = gl.glReadPixels(2, 3, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        out.append((layout, _type_name(value), value))
        value = gl.glReadPixels(2, 3, 3, 2, gl.GL_RGB, gl.GL_FLOAT)
        out.append((layout, _type_name(value), getattr(value, "shape", None), value))
        value = gl.glReadPixelsub(2, 3, 3, 2, gl.GL_RGBA)
        out.append((layout, _type_name(value), getattr(value, "shape", None), value))
        for name in ("GL_PACK_ALIGNMENT", "GL_PACK_SWAP_BYTES", "GL_PACK_LSB_FIRST"):
            out.append((name, gl.glGetIntegerv(getattr(gl, name))))
    return out


def image_pixel_store_and_hints(gl):
    """The 3D-image pixel-store values and the GL 1.4 / 1.3 hints: set, refused, pushed and
    popped, and reset by PyOpenGL's own glReadPixels."""
    out = []
    names = (
        "GL_PACK_IMAGE_HEIGHT",
        "GL_PACK_SKIP_IMAGES",
        "GL_UNPACK_IMAGE_HEIGHT",
        "GL_UNPACK_SKIP_IMAGES",
    )
    for value, name in enumerate(names, start=3):
        gl.glPixelStorei(getattr(gl, name), value)
        out.append(_attempt(gl, gl.glPixelStorei, getattr(gl, name), -1))
        gl.glPixelStoref(getattr(gl, name), value + 0.6)
    out.append([_get_all(gl, getattr(gl, name)) for name in names])
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    for name in names:
        gl.glPixelStorei(getattr(gl, name), 1)
    gl.glPopClientAttrib()
    out.append([gl.glGetIntegerv(getattr(gl, name)) for name in names])
    gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    out.append([gl.glGetIntegerv(getattr(gl, name)) for name in names])
    for name in ("GL_GENERATE_MIPMAP_HINT", "GL_TEXTURE_COMPRESSION_HINT"):
        gl.glHint(getattr(gl, name), gl.GL_NICEST)
        out.append(_attempt(gl, gl.glHint, getattr(gl, name), gl.GL_RGBA))
        out.append(_get_all(gl, getattr(gl, name)))
    # (Mesa's glPopAttrib does not restore GL_GENERATE_MIPMAP_HINT: MESA_DEVIATIONS.md)
    gl.glPushAttrib(gl.GL_HINT_BIT)
    gl.glHint(gl.GL_TEXTURE_COMPRESSION_HINT, gl.GL_FASTEST)
    gl.glPopAttrib()
    out.append(_get_all(gl, gl.GL_TEXTURE_COMPRESSION_HINT))
    return out


def _each_attempt(gl, calls, state):
    """Each (function, *args) of ``calls`` attempted in turn, with the state after it."""
    return [
        (function.__name__, _attempt(gl, function, *args), state()) for function, *args in calls
    ]


def _compiled_then_called(gl, calls, state):
    """The state after ``calls`` are compiled into a list (none executed), then after the
    list is called."""
    first = gl.glGenLists(1)
    gl.glNewList(first, gl.GL_COMPILE)
    for function, *args in calls:
        function(*args)
    gl.glEndList()
    compiled = state()
    gl.glCallList(first)
    return [compiled, state()]


FRAGMENT_OP_PNAMES = [
    "GL_ALPHA_TEST",
    "GL_ALPHA_TEST_FUNC",
    "GL_ALPHA_TEST_REF",
    "GL_BLEND",
    "GL_BLEND_SRC",
    "GL_BLEND_DST",
    "GL_BLEND_SRC_RGB",
    "GL_BLEND_DST_RGB",
    "GL_BLEND_SRC_ALPHA",
    "GL_BLEND_DST_ALPHA",
    "GL_BLEND_EQUATION",
    "GL_BLEND_COLOR",
    "GL_COLOR_LOGIC_OP",
    "GL_LOGIC_OP_MODE",
]


def fragment_op_state(gl):
    """The alpha test's, blending's and the logic op's state: initial values, every query
    form, bad arguments (the error, the state unchanged), glPushAttrib groups and display
    lists."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in FRAGMENT_OP_PNAMES]

    out = [state()]
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GEQUAL, 0.3)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(
        gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_SRC_ALPHA_SATURATE
    )
    gl.glBlendEquation(gl.GL_FUNC_REVERSE_SUBTRACT)
    gl.glBlendColor(0.25, -0.5, 1.5, 0.75)  # clamped as set
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    out.append(state())
    cases = [
        (gl.glAlphaFunc, gl.GL_ADD, 0.5),
        (gl.glAlphaFunc, gl.GL_LESS, 2.0),  # clamped to 1
        (gl.glAlphaFunc, gl.GL_LESS, -1.0),  # clamped to 0
        (gl.glBlendFunc, gl.GL_SRC_ALPHA, gl.GL_TRIANGLES),
        (gl.glBlendFunc, gl.GL_FUNC_ADD, gl.GL_ONE),
        (gl.glBlendFunc, gl.GL_SRC_COLOR, gl.GL_DST_COLOR),
        (gl.glBlendFunc, gl.GL_ONE, gl.GL_SRC_ALPHA_SATURATE),
        (gl.glBlendFuncSeparate, gl.GL_ONE, gl.GL_ONE, gl.GL_ONE, 0x1234),
        (gl.glBlendEquation, gl.GL_ONE),
        (gl.glBlendEquation, gl.GL_MAX),
        (gl.glLogicOp, gl.GL_SET + 1),
        (gl.glLogicOp, gl.GL_CLEAR - 1),
        (gl.glLogicOp, gl.GL_NAND),
    ]
    out += _each_attempt(gl, cases, state)
    gl.glPushAttrib(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glBlendColor(0.1, 0.2, 0.3, 0.4)
    gl.glAlphaFunc(gl.GL_NEVER, 0.9)
    gl.glLogicOp(gl.GL_COPY)
    out.append(state())
    gl.glPopAttrib()
    out.append(state())
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glBlendEquation(gl.GL_MIN)
    gl.glPopAttrib()  # the enables back, the equation kept
    out.append(state())
    listed = [
        (gl.glBlendFunc, gl.GL_DST_COLOR, gl.GL_ZERO),
        (gl.glAlphaFunc, gl.GL_NOTEQUAL, 0.5),
        (gl.glLogicOp, gl.GL_OR),
        (gl.glBlendColor, 0.5, 0.5, 0.5, 0.5),
        (gl.glBlendEquation, gl.GL_FUNC_SUBTRACT),
    ]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


STENCIL_PNAMES = [
    "GL_STENCIL_TEST",
    "GL_STENCIL_FUNC",
    "GL_STENCIL_REF",
    "GL_STENCIL_VALUE_MASK",
    "GL_STENCIL_FAIL",
    "GL_STENCIL_PASS_DEPTH_FAIL",
    "GL_STENCIL_PASS_DEPTH_PASS",
    "GL_STENCIL_WRITEMASK",
    "GL_STENCIL_CLEAR_VALUE",
    "GL_STENCIL_BITS",
]


def stencil_state(gl):
    """The stencil test's state: initial values, every query form, references and masks
    beyond the buffer's 8 bits, bad arguments, glPushAttrib and display lists, and what
    glClear writes under the write mask."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in STENCIL_PNAMES]

    def stencil_pixels():
        return gl.glReadPixels(0, 0, 4, 1, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)

    out = [state()]
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_GEQUAL, 300, 0x1F3)  # ref beyond 255, mask beyond 8 bits
    gl.glStencilOp(gl.GL_INCR_WRAP, gl.GL_DECR_WRAP, gl.GL_INVERT)
    gl.glStencilMask(0x3C5)
    out.append(state())
    gl.glStencilFunc(gl.GL_LESS, -5, 0xFFFFFFFF)
    out.append(state())
    cases = [
        (gl.glStencilFunc, gl.GL_ADD, 1, 1),
        (gl.glStencilFunc, gl.GL_NEVER, 7, 0x0F),
        (gl.glStencilOp, gl.GL_KEEP, gl.GL_ZERO, gl.GL_ADD),
        (gl.glStencilOp, gl.GL_INCR, gl.GL_TRIANGLES, gl.GL_KEEP),
        (gl.glStencilOp, gl.GL_REPLACE, gl.GL_DECR, gl.GL_INCR),
        (gl.glStencilMask, 0),
        (gl.glStencilMask, 0xA5),
    ]
    out += _each_attempt(gl, cases, state)
    gl.glClearStencil(0x1FF)
    out.append(state())
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)  # through the write mask 0xA5 over 0
    out.append(stencil_pixels())
    gl.glStencilMask(0xFF)
    gl.glClearStencil(0x5A)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    out.append(stencil_pixels())
    gl.glClearStencil(200)  # beyond a signed byte
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    for kind in (
        "UNSIGNED_BYTE",
        "BYTE",
        "UNSIGNED_SHORT",
        "SHORT",
        "UNSIGNED_INT",
        "INT",
        "FLOAT",
    ):
        pixels = gl.glReadPixels(0, 0, 2, 1, gl.GL_STENCIL_INDEX, getattr(gl, f"GL_{kind}"))
        out.append(
            (kind, _type_name(pixels), pixels.tolist() if hasattr(pixels, "tolist") else pixels)
        )
    gl.glPushAttrib(gl.GL_STENCIL_BUFFER_BIT)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 3, 0x0F)
    gl.glStencilOp(gl.GL_ZERO, gl.GL_ZERO, gl.GL_ZERO)
    gl.glStencilMask(0x11)
    gl.glClearStencil(9)
    out.append(state())
    gl.glPopAttrib()
    out.append(state())
    listed = [
        (gl.glStencilFunc, gl.GL_NOTEQUAL, 2, 0x33),
        (gl.glStencilOp, gl.GL_DECR, gl.GL_INCR, gl.GL_REPLACE),
        (gl.glStencilMask, 0x0F),
        (gl.glClearStencil, 4),
    ]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


FOG_PNAMES = [
    "GL_FOG",
    "GL_FOG_MODE",
    "GL_FOG_DENSITY",
    "GL_FOG_START",
    "GL_FOG_END",
    "GL_FOG_INDEX",
    "GL_FOG_COLOR",
    "GL_FOG_COORD_SRC",
    "GL_FOG_HINT",
]


def fog_state(gl):
    """Fog's state through every form of glFog, bad arguments (the error, the state
    unchanged), glPushAttrib(GL_FOG_BIT) and display lists."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in FOG_PNAMES]

    out = [state()]
    calls = [
        (gl.glFogi, gl.GL_FOG_MODE, gl.GL_LINEAR),
        (gl.glFogf, gl.GL_FOG_MODE, float(gl.GL_EXP2)),
        (gl.glFogfv, gl.GL_FOG_MODE, [float(gl.GL_EXP)]),
        (gl.glFogiv, gl.GL_FOG_MODE, [gl.GL_EXP2]),
        (gl.glFogi, gl.GL_FOG_MODE, gl.GL_ADD),
        (gl.glFogf, gl.GL_FOG_DENSITY, 0.35),
        (gl.glFogf, gl.GL_FOG_DENSITY, -0.5),
        (gl.glFogi, gl.GL_FOG_DENSITY, 3),
        (gl.glFogf, gl.GL_FOG_START, -2.5),
        (gl.glFogi, gl.GL_FOG_END, 7),
        (gl.glFogfv, gl.GL_FOG_END, [12.5]),
        (gl.glFogf, gl.GL_FOG_INDEX, 4.5),
        (gl.glFogfv, gl.GL_FOG_COLOR, [0.25, 1.5, -0.5, 0.75]),
        (gl.glFogiv, gl.GL_FOG_COLOR, [2**30, -(2**31), 2**31 - 1, 0]),
        (gl.glFogf, gl.GL_FOG_COLOR, 0.5),
        (gl.glFogi, gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD),
        (gl.glFogi, gl.GL_FOG_COORD_SRC, gl.GL_LINEAR),
        (gl.glFogf, gl.GL_LINEAR, 1.0),
        (gl.glHint, gl.GL_FOG_HINT, gl.GL_NICEST),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glEnable(gl.GL_FOG)
    gl.glPushAttrib(gl.GL_FOG_BIT)
    gl.glDisable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogfv(gl.GL_FOG_COLOR, [0.1, 0.2, 0.3, 0.4])
    gl.glFogf(gl.GL_FOG_START, 1.0)
    out.append(state())
    gl.glPopAttrib()
    out.append(state())
    listed = [
        (gl.glFogi, gl.GL_FOG_MODE, gl.GL_LINEAR),
        (gl.glFogf, gl.GL_FOG_END, 3.0),
        (gl.glFogfv, gl.GL_FOG_COLOR, [0.5, 0.5, 0.5, 0.5]),
    ]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


COLOR_SUM_PNAMES = [
    "GL_COLOR_SUM",
    "GL_CURRENT_SECONDARY_COLOR",
    "GL_SECONDARY_COLOR_ARRAY",
    "GL_SECONDARY_COLOR_ARRAY_SIZE",
    "GL_SECONDARY_COLOR_ARRAY_TYPE",
    "GL_SECONDARY_COLOR_ARRAY_STRIDE",
]
if importlib.metadata.version("PyOpenGL").startswith("3."):
    # PyOpenGL 3.1 sizes its glGet output 1, and Mesa writes 4 values past it (the heap
    # corrupted, the process aborted at exit); 4.0 sizes it 4.
    COLOR_SUM_PNAMES.remove("GL_CURRENT_SECONDARY_COLOR")


def color_sum_state(gl):
    """The secondary color through typed forms of glSecondaryColor3 (normalized, beyond
    [0, 1]), glSecondaryColorPointer's good and bad arguments, the push/pop groups (Mesa
    restores GL_COLOR_SUM with none) and display lists."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in COLOR_SUM_PNAMES]

    out = [state()]
    calls = [
        (gl.glSecondaryColor3f, 0.25, 1.5, -0.5),
        (gl.glSecondaryColor3ub, 255, 128, 0),
        (gl.glSecondaryColor3b, -128, 127, 0),
        (gl.glSecondaryColor3us, 65535, 0, 32768),
        (gl.glSecondaryColor3iv, [2**31 - 1, -(2**31), 0]),
        (gl.glSecondaryColor3dv, [0.5, 0.25, 2.0]),
        (gl.glSecondaryColorPointer, 4, gl.GL_SHORT, 8, None),
        (gl.glSecondaryColorPointer, 3, gl.GL_UNSIGNED_INT, 0, None),
        (gl.glSecondaryColorPointer, 2, gl.GL_FLOAT, 0, None),
        (gl.glSecondaryColorPointer, 3, gl.GL_2_BYTES, 0, None),
    ]
    out += _each_attempt(gl, calls, state)
    for bit in ("GL_FOG_BIT", "GL_ENABLE_BIT", "GL_CURRENT_BIT", "GL_ALL_ATTRIB_BITS"):
        gl.glDisable(gl.GL_COLOR_SUM)
        gl.glPushAttrib(getattr(gl, bit))
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glSecondaryColor3f(0.75, 0.5, 0.25)
        gl.glPopAttrib()
        out.append((bit, state()))
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
    gl.glSecondaryColorPointer(3, gl.GL_BYTE, 12, None)
    out.append(state())
    gl.glPopClientAttrib()
    out.append(state())
    listed = [(gl.glSecondaryColor3f, 0.1, 0.2, 0.3), (gl.glDisable, gl.GL_COLOR_SUM)]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


BUFFER_PNAMES = [
    "GL_DRAW_BUFFER",
    "GL_READ_BUFFER",
    "GL_DOUBLEBUFFER",
    "GL_ACCUM_RED_BITS",
    "GL_ACCUM_ALPHA_BITS",
    "GL_ACCUM_CLEAR_VALUE",
]


def buffers_and_accum_state(gl):
    """glDrawBuffer and glReadBuffer of every name (a single-buffered context: GL_BACK is
    its one buffer), glClearAccum's clamping, glAccum without an accumulation buffer,
    reading from GL_NONE, the attribute bits and display lists."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in BUFFER_PNAMES]

    names = [
        "GL_NONE", "GL_FRONT_LEFT", "GL_FRONT_RIGHT", "GL_BACK_LEFT", "GL_BACK_RIGHT",
        "GL_FRONT", "GL_BACK", "GL_LEFT", "GL_RIGHT", "GL_FRONT_AND_BACK", "GL_AUX0",
        "GL_AUX3", "GL_TEXTURE_2D", "GL_ZERO",
    ]  # fmt: skip
    out = [state()]
    calls = [(f, getattr(gl, n)) for n in names for f in (gl.glDrawBuffer, gl.glReadBuffer)]
    calls += [
        (gl.glDrawBuffer, 0x8CE0),  # GL_COLOR_ATTACHMENT0
        (gl.glClearAccum, 0.25, -0.5, 2.0, -3.0),
        (gl.glAccum, gl.GL_LOAD, 1.0),
        (gl.glAccum, gl.GL_ADD, 0.5),
        (gl.glAccum, gl.GL_ZERO, 1.0),
        (gl.glAccum, gl.GL_BLEND, 1.0),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glReadBuffer(gl.GL_NONE)
    out.append(_attempt(gl, gl.glReadPixels, 0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))
    out.append(_attempt(gl, gl.glReadPixels, 0, 0, 1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT))
    gl.glReadBuffer(gl.GL_FRONT)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)  # no buffer: nothing, no error
    out.append(gl.glGetError())
    for bit in ("GL_COLOR_BUFFER_BIT", "GL_PIXEL_MODE_BIT", "GL_ACCUM_BUFFER_BIT"):
        gl.glPushAttrib(getattr(gl, bit))
        gl.glDrawBuffer(gl.GL_NONE)
        gl.glReadBuffer(gl.GL_BACK)
        gl.glClearAccum(0.5, 0.5, 0.5, 0.5)
        gl.glPopAttrib()
        out.append((bit, state()))
    listed = [(gl.glDrawBuffer, gl.GL_BACK), (gl.glReadBuffer, gl.GL_NONE)]
    listed.append((gl.glClearAccum, 0.1, 0.2, 0.3, 0.4))
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out


POINT_PNAMES = [
    "GL_POINT_SIZE",
    "GL_POINT_SIZE_MIN",
    "GL_POINT_SIZE_MAX",
    "GL_POINT_FADE_THRESHOLD_SIZE",
    "GL_POINT_DISTANCE_ATTENUATION",
    "GL_POINT_SMOOTH",
    "GL_POINT_SMOOTH_HINT",
    "GL_LINE_SMOOTH",
    "GL_LINE_SMOOTH_HINT",
    "GL_POLYGON_SMOOTH",
    "GL_MULTISAMPLE",
    "GL_DITHER",
    "GL_SAMPLE_BUFFERS",
    "GL_SAMPLES",
    "GL_SAMPLE_COVERAGE_VALUE",
    "GL_SAMPLE_COVERAGE_INVERT",
]


def point_parameter_state(gl):
    """glPointParameter's four forms (the scalar ones on the attenuation), bad values and
    names, the smooth capabilities and hints, glSampleCoverage and the multisample state,
    the attribute bits and display lists."""

    def state():
        return [(name, _get_all(gl, getattr(gl, name))) for name in POINT_PNAMES]

    out = [state()]
    calls = [
        (gl.glPointParameterf, gl.GL_POINT_SIZE_MIN, 2.0),
        (gl.glPointParameterf, gl.GL_POINT_SIZE_MIN, -1.0),
        (gl.glPointParameterf, gl.GL_POINT_SIZE_MAX, 300.0),
        (gl.glPointParameteri, gl.GL_POINT_SIZE_MAX, -2),
        (gl.glPointParameterf, gl.GL_POINT_FADE_THRESHOLD_SIZE, 3.5),
        (gl.glPointParameteri, gl.GL_POINT_FADE_THRESHOLD_SIZE, -3),
        (gl.glPointParameterf, gl.GL_POINT_DISTANCE_ATTENUATION, 0.5),
        (gl.glPointParameterfv, gl.GL_POINT_DISTANCE_ATTENUATION, (0.5, 0.25, 0.125)),
        (gl.glPointParameteriv, gl.GL_POINT_DISTANCE_ATTENUATION, (-1, 2, 3)),
        (gl.glPointParameteri, gl.GL_POINT_DISTANCE_ATTENUATION, 4),
        (gl.glPointParameterfv, gl.GL_POINT_SIZE_MIN, (1.5,)),
        (gl.glPointParameteriv, gl.GL_POINT_SIZE_MAX, (7,)),
        (gl.glPointParameterf, gl.GL_POINT_SIZE, 2.0),
        (gl.glEnable, gl.GL_POINT_SMOOTH),
        (gl.glEnable, gl.GL_LINE_SMOOTH),
        (gl.glEnable, gl.GL_POLYGON_SMOOTH),
        (gl.glHint, gl.GL_POINT_SMOOTH_HINT, gl.GL_NICEST),
        (gl.glHint, gl.GL_LINE_SMOOTH_HINT, gl.GL_FASTEST),
        (gl.glDisable, gl.GL_MULTISAMPLE),
        (gl.glDisable, gl.GL_DITHER),
        (gl.glSampleCoverage, 1.5, gl.GL_TRUE),
        (gl.glSampleCoverage, -0.5, 5),
        (gl.glSampleCoverage, 0.25, 0),
    ]
    out += _each_attempt(gl, calls, state)
    gl.glPushAttrib(gl.GL_MULTISAMPLE_BIT)
    gl.glSampleCoverage(0.75, 1)
    gl.glEnable(gl.GL_MULTISAMPLE)
    gl.glPopAttrib()
    out.append(state())
    gl.glPushAttrib(gl.GL_POINT_BIT)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, 5.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (2.0, 0.0, 0.0))
    gl.glDisable(gl.GL_POINT_SMOOTH)
    gl.glPopAttrib()
    out.append(state())
    listed = [
        (gl.glPointParameterf, gl.GL_POINT_SIZE_MAX, 11.0),
        (gl.glPointParameterfv, gl.GL_POINT_DISTANCE_ATTENUATION, (1.0, 0.5, 0.0)),
        (gl.glSampleCoverage, 0.5, 1),
    ]
    out += _compiled_then_called(gl, listed, state)
    out.append(gl.glGetError())
    return out

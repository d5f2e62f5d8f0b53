"""API behaviour the differential tester found glemu getting wrong (the glemu-bug entries of
conformance/mesa_deviations.toml, fixed), compared with Mesa: images by
glemu.reference.compare's rule, errors and queries value by value. The scene and probe
functions are in this module, so that the Mesa worker runs the same code
(``mesa.render("test_api_against_mesa:...")``)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, assert_same_observations, run_glemu

# -- edge flags: a GLboolean byte other than 1 is not an edge --------------------------------

_EDGE_BYTES = (0, 1, 2, 255, 3)
_TRIANGLE = ((-0.8, -0.8), (0.8, -0.8), (0.0, 0.8))


def _edge_flag_triangles(gl, arrays: bool) -> None:
    """Triangles in GL_LINE mode, one per edge-flag byte at its first vertex (the other two
    1), given by glEdgeFlag or by an edge-flag array: a hidden edge is missing."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    for i, byte in enumerate(_EDGE_BYTES):
        gl.glLoadIdentity()
        gl.glTranslatef(-0.8 + 0.4 * i, 0, 0)
        gl.glScalef(0.18, 0.9, 1)
        if arrays:
            # The typed form passes bytes (PyOpenGL's glEdgeFlagPointer makes GLushorts).
            gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array(_TRIANGLE, np.float32))
            gl.glEdgeFlagPointerb(np.array([byte, 1, 1], np.uint8))
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
            gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
            gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
        else:
            gl.glBegin(gl.GL_TRIANGLES)
            for flag, vertex in zip((byte, 1, 1), _TRIANGLE, strict=True):
                gl.glEdgeFlag(flag)
                gl.glVertex2f(*vertex)
            gl.glEnd()


def edge_flag_bytes_immediate(gl) -> None:
    _edge_flag_triangles(gl, arrays=False)


def edge_flag_bytes_from_arrays(gl) -> None:
    _edge_flag_triangles(gl, arrays=True)


def edge_flag_bytes_read_back(gl) -> list:
    """GL_EDGE_FLAG after glEdgeFlag, glEdgeFlagv and glArrayElement of each byte."""
    results = []
    for byte in _EDGE_BYTES:
        gl.glEdgeFlag(byte)
        results.append(bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)))
        gl.glEdgeFlagv(np.array([byte], np.uint8))
        results.append(bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)))
        gl.glEdgeFlagPointerb(np.array([byte], np.uint8))
        gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        gl.glArrayElement(0)
        gl.glDisableClientState(gl.GL_EDGE_FLAG_ARRAY)
        results.append(bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)))
        results.append(gl.glGetError())
    return results


# -- glArrayElement converts as the immediate-mode call it stands for ----------------------


def array_element_conversions(gl) -> list:
    """GL_CURRENT_COLOR and GL_CURRENT_NORMAL after glArrayElement of integer and float
    arrays: read as integers, which show the float32 rounding of the normalization."""
    kinds = {
        gl.GL_BYTE: np.int8,
        gl.GL_UNSIGNED_BYTE: np.uint8,
        gl.GL_SHORT: np.int16,
        gl.GL_UNSIGNED_SHORT: np.uint16,
        gl.GL_INT: np.int32,
        gl.GL_UNSIGNED_INT: np.uint32,
        gl.GL_FLOAT: np.float32,
        gl.GL_DOUBLE: np.float64,
    }
    results = []
    for kind, dtype in kinds.items():
        info = np.iinfo(dtype) if np.dtype(dtype).kind in "iu" else None
        raw = [info.min, info.max, 2, 3, 5, 7] if info else [0.25, -0.5, 1.5, 0.1, 0.3, 0.7]
        data = np.array(raw, dtype)
        gl.glColorPointer(3, kind, 0, data)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        if kind not in (gl.GL_UNSIGNED_BYTE, gl.GL_UNSIGNED_SHORT, gl.GL_UNSIGNED_INT):
            gl.glNormalPointer(kind, 0, data)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        for element in (0, 1):
            gl.glArrayElement(element)
            results.append(
                (
                    int(kind),
                    element,
                    [int(v) for v in gl.glGetIntegerv(gl.GL_CURRENT_COLOR)],
                    [int(v) for v in gl.glGetIntegerv(gl.GL_CURRENT_NORMAL)],
                    [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_NORMAL)],
                )
            )
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    return results


def compiled_draws_set_current_values(gl) -> list:
    """The current color, normal and edge flag after glDrawArrays/glDrawElements drawn at
    once, compiled and called, and compiled and executed: executed as it is compiled, a
    draw leaves the last element's values (Mesa runs it as glArrayElement calls); drawn at
    once or called from the list, it leaves them as they were."""
    vertices = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.float32)
    colors = np.array([[10, 20, 30, 40], [50, 60, 70, 80], [90, 128, 200, 255], [1, 2, 3, 4]])
    normals = np.array([[0, 0, 1], [0.5, 0.25, 0.125], [0.1, 0.2, 0.3], [1, 0, 0]], np.float32)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, colors.astype(np.uint8))
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    gl.glEdgeFlagPointerb(np.array([1, 0, 1, 0], np.uint8))
    for array in (gl.GL_VERTEX_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY):
        gl.glEnableClientState(array)

    def read() -> list:
        return [
            [int(v) for v in gl.glGetIntegerv(gl.GL_CURRENT_COLOR)],
            [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_NORMAL)],
            bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)),
        ]

    draws = [
        lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3),
        lambda: gl.glDrawElements(gl.GL_POINTS, 2, gl.GL_UNSIGNED_INT, np.array([3, 1], np.uint32)),
        lambda: gl.glDrawArrays(gl.GL_POINTS, 0, 0),
        lambda: gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 3),  # closed by its first vertex
    ]
    results = []
    for edge_array in (False, True):
        if edge_array:
            gl.glEnableClientState(gl.GL_EDGE_FLAG_ARRAY)
        for draw in draws:
            for mode in (None, gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE):
                gl.glColor4f(0.5, 0.5, 0.5, 0.5)
                gl.glNormal3f(0, 1, 0)
                gl.glEdgeFlag(gl.GL_TRUE)
                if mode is None:
                    draw()
                    results.append(read())
                    continue
                gl.glNewList(7, mode)
                draw()
                gl.glEndList()
                results.append(read())
                gl.glCallList(7)
                results.append(read())
    return results


# -- draw errors while compiling: recorded into the list ---------------------------------

_BAD_DRAWS = [
    ("glDrawArrays", (0x0010, 0, 3)),  # a bad mode
    ("glDrawArrays", (0x0004, 0, -1)),  # a negative count
    ("glDrawArrays", (0x0010, 0, -1)),  # both: the mode first while compiling
    ("glDrawElements", (0x0010, 3, 0x1405)),
    ("glDrawElements", (0x0004, -1, 0x1405)),
    ("glDrawElements", (0x0004, 3, 0x1406)),  # GL_FLOAT indices: GL_INVALID_VALUE compiled
    ("glDrawElements", (0x0010, -1, 0x1406)),
    ("glDrawElements", (0x0004, -1, 0x1406)),
]


def _attempt(gl, function, *args):
    """None, or the error code PyOpenGL raised after the call."""
    try:
        function(*args)
    except gl.GLError as error:
        return error.err
    return None


def draw_errors_while_compiling(gl) -> list:
    """The error of each bad draw: compiled alone, in a list with a command after it, and
    outside a list; at the call, at glEndList and when the list is called."""
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.zeros(16, np.float32))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    indices = np.zeros(4, np.uint32)
    results = []
    for name, args in _BAD_DRAWS:
        draw = getattr(gl, name)
        full = args + (indices,) if name == "glDrawElements" else args
        for mode in (gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE):
            gl.glNewList(5, mode)
            at_call = _attempt(gl, draw, *full)
            gl.glLineWidth(3.0)  # still compiled after the error
            at_end = _attempt(gl, gl.glEndList)
            gl.glLineWidth(1.0)
            called = _attempt(gl, gl.glCallList, 5)
            width = float(gl.glGetFloatv(gl.GL_LINE_WIDTH))
            results.append((name, args, int(mode), at_call, at_end, called, width))
        results.append((name, args, _attempt(gl, draw, *full)))
    return results


# -- primitives in a GL_COMPILE_AND_EXECUTE list: executed when vbo_save flushes them ------

_COLOR, _WIDTH, _EDGE = 0x0B00, 0x0B21, 0x0B43  # GL_CURRENT_COLOR, GL_LINE_WIDTH, GL_EDGE_FLAG
_RED = ("glColor3f", (1, 0, 0))
_PRIMITIVE_CASES = {
    "a query inside": [("glBegin", (0,)), ("glGetFloatv", (_WIDTH,)), ("glEnd", ())],
    "a query after": [("glBegin", (0,)), _RED, ("glVertex2f", (0, 0)), ("glEnd", ())]
    + [("glGetFloatv", (_COLOR,))],
    "a command after": [("glBegin", (0,)), _RED, ("glVertex2f", (0, 0)), ("glEnd", ())]
    + [("glLineWidth", (2,)), ("glGetFloatv", (_COLOR,))],
    "no vertex": [("glBegin", (0,)), _RED, ("glEdgeFlag", (0,)), ("glEnd", ())],
    "a command inside": [("glBegin", (0,)), ("glLineWidth", (3,)), ("glEnd", ())],
    "glBegin inside": [("glBegin", (0,)), ("glBegin", (0,)), ("glEnd", ()), ("glEnd", ())],
    "a bad glMaterial inside": [("glBegin", (9,)), ("glMaterialf", (0, 0x1600, 0.0))]
    + [("glEnd", ())],
    "a bad mode": [("glBegin", (0x20,)), ("glVertex2f", (0, 0)), ("glEnd", ())],
    "glEnd alone": [("glEnd", ())],
    # vbo_save replays the values with the vertices: a color after the last vertex is not
    # current after the primitive, but reaches the next primitive's vertex.
    "a color after the last vertex": [("glBegin", (0,)), ("glColor3f", (0, 0, 1))]
    + [("glVertex2f", (0, 0)), _RED, ("glEnd", ())],
    "a color in a primitive without vertex, then a primitive": [("glBegin", (0,)), _RED]
    + [("glEnd", ()), ("glBegin", (0,)), ("glVertex2f", (1, 0)), ("glEnd", ())],
    "a color after the last vertex, then a primitive": [("glBegin", (0,)), ("glColor3f", (0, 0, 1))]
    + [("glVertex2f", (0, 0)), _RED, ("glEnd", ()), ("glBegin", (0,)), ("glVertex2f", (1, 0))]
    + [("glEnd", ())],
    "two primitives": [("glBegin", (1,)), ("glVertex2f", (0, 0)), ("glVertex2f", (1, 0))]
    + [("glEnd", ()), _RED, ("glGetFloatv", (_COLOR,)), ("glBegin", (0,)), ("glEnd", ())],
}


def compile_and_execute_primitives(gl) -> list:
    """Each case compiled into a GL_COMPILE_AND_EXECUTE list and then called: the error
    after every call, queries, and the current color, edge flag and line width after
    glEndList and after glCallList."""
    results = []
    for name, steps in _PRIMITIVE_CASES.items():
        gl.glColor3f(1, 1, 1)
        gl.glEdgeFlag(1)
        gl.glLineWidth(1)
        gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
        for command, args in steps:
            value = getattr(gl, command)(*args)
            value = None if value is None else [float(v) for v in np.reshape(value, -1)]
            results.append((name, command, value, int(gl.glGetError())))
        gl.glEndList()
        # Calling a list whose primitive has no vertex gives Mesa's garbage current values
        # (list-primitive-without-vertex-current-color in mesa_deviations.toml).
        for step in ("glEndList",) if name == "no vertex" else ("glEndList", "glCallList"):
            if step == "glCallList":
                gl.glCallList(1)
            state = [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)]
            state += [float(gl.glGetFloatv(_EDGE)), float(gl.glGetFloatv(_WIDTH))]
            results.append((name, step, int(gl.glGetError()), state))
    return results


# -- matrices: Mesa's flags decide the product, its analysis the inverse -------------------

_INF = float("inf")


def _named(values) -> list:
    """Floats as numbers, non-finite ones by name (NaN is equal to nothing)."""
    return [v if np.isfinite(v) else repr(float(v)) for v in np.asarray(values).reshape(-1)]


def _draw_nothing(gl) -> None:
    """A draw: Mesa validates its state, which analyses the matrices."""
    gl.glBegin(gl.GL_POINTS)
    gl.glEnd()


def _after(gl, setup, mode=None) -> list:
    gl.glMatrixMode(mode or gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    setup(gl)
    name = {gl.GL_MODELVIEW: gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION: gl.GL_PROJECTION_MATRIX}
    return _named(gl.glGetFloatv(name[mode or gl.GL_MODELVIEW]))


_AFFINE_WITH_INF = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, _INF, 0, 1]
_PRODUCTS = {
    "translate inf, rotate": lambda gl: (gl.glTranslatef(0, _INF, 0), gl.glRotatef(1, 0, 0, 1)),
    "scale inf, ortho": lambda gl: (gl.glScalef(_INF, 1, 1), gl.glOrtho(-1, 1, -1, 1, -1, 1)),
    "scale nan, rotate": lambda gl: (gl.glScalef(float("nan"), 1, 1), gl.glRotatef(30, 1, 1, 0)),
    "load affine inf, rotate": lambda gl: (
        gl.glLoadMatrixf(_AFFINE_WITH_INF),
        gl.glRotatef(1, 0, 0, 1),
    ),
    "load affine inf, draw, rotate": lambda gl: (
        gl.glLoadMatrixf(_AFFINE_WITH_INF),
        _draw_nothing(gl),
        gl.glRotatef(1, 0, 0, 1),
    ),
    "load affine inf, push, rotate": lambda gl: (
        gl.glLoadMatrixf(_AFFINE_WITH_INF),
        gl.glPushMatrix(),
        gl.glRotatef(1, 0, 0, 1),
        gl.glPopMatrix(),
    ),
    "mult general, identity, translate inf, rotate": lambda gl: (
        gl.glMultMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.5]),
        gl.glLoadIdentity(),  # keeps Mesa's general flag
        gl.glTranslatef(0, _INF, 0),
        gl.glRotatef(1, 0, 0, 1),
    ),
    "mult identity, translate inf, rotate": lambda gl: (
        gl.glMultMatrixf([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),  # skipped
        gl.glTranslatef(0, _INF, 0),
        gl.glRotatef(1, 0, 0, 1),
    ),
    "frustum, translate inf, rotate": lambda gl: (
        gl.glFrustum(-1, 1, -1, 1, 1, 10),
        gl.glTranslatef(0, _INF, 0),
        gl.glRotatef(1, 0, 0, 1),
    ),
}


def matrix_products_with_infinities(gl) -> list:
    """Matrices read back after products with infinities in the matrix: NaNs appear where
    Mesa multiplies 4 x 4, not where its flags let it multiply 3 x 4."""
    results = [(name, _after(gl, setup)) for name, setup in _PRODUCTS.items()]
    results.append(("projection", _after(gl, _PRODUCTS["scale inf, ortho"], gl.GL_PROJECTION)))
    return results


_MODELVIEWS = {
    "identity": lambda gl: None,
    "rotate, translate": lambda gl: (gl.glRotatef(30, 1, 1, 0), gl.glTranslatef(1, 2, 3)),
    "uniform scale, rotate": lambda gl: (gl.glScalef(2, 2, 2), gl.glRotatef(45, 0, 1, 0)),
    "scale, translate": lambda gl: (gl.glScalef(2, 3, 4), gl.glTranslatef(1, 2, 3)),
    "2d scale": lambda gl: (gl.glScalef(2, 3, 1), gl.glTranslatef(1, 2, 0)),
    "singular scale": lambda gl: gl.glScalef(0, 1, 1),
    "singular uniform scale": lambda gl: gl.glScalef(0, 0, 0),
    "tiny determinant": lambda gl: (gl.glRotatef(10, 1, 2, 3), gl.glScalef(1e-9, 1e-9, 1e-9)),
    "shear": lambda gl: gl.glMultMatrixf([1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
    "frustum": lambda gl: gl.glFrustum(-1, 1, -1, 1, 1, 10),
    "general": lambda gl: gl.glLoadMatrixf([2, 1, 0, 0.5, 0, 3, 1, 0, 1, 0, 4, 0.25, 1, 2, 3, 1]),
    "general singular": lambda gl: gl.glLoadMatrixf([1, 2, 3, 4] * 2 + [0, 1, 0, 0, 0, 0, 0, 1]),
    "translate inf": lambda gl: gl.glTranslatef(0, _INF, 0),
    "load inf translation": lambda gl: gl.glLoadMatrixf(_AFFINE_WITH_INF),
    "scale nan": lambda gl: gl.glScalef(float("nan"), 1, 1),
    "load nan": lambda gl: gl.glLoadMatrixf([float("nan")] + [0.0] * 14 + [1.0]),
    "identity after general, translate": lambda gl: (
        gl.glLoadMatrixf([2, 1, 0, 0.5, 0, 3, 1, 0, 1, 0, 4, 0.25, 1, 2, 3, 1]),
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (0, 0, 1, 0)),
        gl.glLoadIdentity(),
        gl.glTranslatef(1, 2, 3),
    ),
    "rotation after a general inverse": lambda gl: (
        gl.glLoadMatrixf([2, 1, 0, 0.5, 0, 3, 1, 0, 1, 0, 4, 0.25, 1, 2, 3, 1]),
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (0, 0, 1, 0)),
        gl.glLoadMatrixf([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]),
    ),
}


def clip_planes_under_odd_modelviews(gl) -> list:
    """glClipPlane read back under modelviews of every type Mesa tells apart, singular and
    non-finite ones among them; planes with infinite coefficients too."""
    results = []
    for name, setup in _MODELVIEWS.items():
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        setup(gl)
        for plane in ((1, 2, 3, 4), (0, 0, 1, _INF)):
            gl.glClipPlane(gl.GL_CLIP_PLANE0, plane)
            results.append((name, plane, _named(gl.glGetClipPlane(gl.GL_CLIP_PLANE0))))
    return results


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def mesa_unchecked():
    """Mesa with PyOpenGL's error checking off, for probes that read errors themselves."""
    from glemu.reference.mesa import MesaRenderer

    renderer = MesaRenderer(error_checking=False)
    yield renderer
    renderer.close()


@pytest.mark.parametrize("scene", ["edge_flag_bytes_immediate", "edge_flag_bytes_from_arrays"])
def test_edge_flag_bytes_draw_as_mesa(mesa, scene):
    image = assert_matches_mesa(mesa, f"test_api_against_mesa:{scene}", 64, 32)
    assert image[:, :, :3].any()


def clear_does_not_analyse_matrices(gl) -> list:
    """glClear runs no matrix analysis in Mesa: a scale made singular before it keeps its
    affine flags, so the rotation after it multiplies 3 x 4 and the bottom row stays
    (0, 0, 0, 1) (found by the 20,000-sequence run, seed 11); after glReadPixels, which
    analyses, it would be NaN."""
    gl.glScaled(float("inf"), 0.0, 0.0)
    gl.glClear(0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glRotated(1.0, 1.0, 1.0, 1.0)
    return [
        float(v) for v in np.asarray(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)).reshape(4, 4)[:, 3]
    ]


def growing_format_in_compile_and_execute_list(gl) -> None:
    """Two triangles compiled into a GL_COMPILE_AND_EXECUTE list whose vertex format grows
    after the first vertex (glColor4f after glColor3f, glVertex3f after glVertex2f): Mesa
    sets GL_INVALID_OPERATION at glEndList (compile-and-execute-primitive-format-grows),
    and draws the primitive whole, as glemu draws it."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1, -1)
    gl.glColor4f(0, 1, 0, 1)
    gl.glVertex2f(0, -1)
    gl.glVertex2f(-1, 0)
    gl.glVertex3f(1, 1, 0)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0, 1)
    gl.glVertex2f(1, 0)
    gl.glEnd()
    try:
        gl.glEndList()
    except gl.GLError as error:  # Mesa's error (PyOpenGL raises it)
        assert error.err == gl.GL_INVALID_OPERATION


def test_growing_format_in_compile_and_execute_list_draws_as_mesa(mesa):
    image = assert_matches_mesa(
        mesa, "test_api_against_mesa:growing_format_in_compile_and_execute_list", 16, 16
    )
    assert image[:, :, 0].any() and image[:, :, 2].any()


def materials_while_color_material_tracks_one_face(gl) -> list:
    """glMaterial while GL_COLOR_MATERIAL tracks some terms of some faces: Mesa masks out
    only those (found by the long run, seed 11: the back diffuse of a GL_FRONT_AND_BACK
    glMaterial while the front diffuse is tracked)."""
    results = []
    for face, mode in ((gl.GL_FRONT, gl.GL_DIFFUSE), (gl.GL_BACK, gl.GL_AMBIENT_AND_DIFFUSE)):
        for pname in (gl.GL_DIFFUSE, gl.GL_AMBIENT_AND_DIFFUSE, gl.GL_SPECULAR):
            gl.glDisable(gl.GL_COLOR_MATERIAL)
            for f in (gl.GL_FRONT, gl.GL_BACK):
                for p in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR):
                    gl.glMaterialfv(f, p, (0.5, 0.5, 0.5, 0.5))
            gl.glBegin(gl.GL_POINTS)  # flushes them out of Mesa's vbo vertex first (see
            gl.glEnd()  # color-material-enable-after-material)
            gl.glColorMaterial(face, mode)
            gl.glEnable(gl.GL_COLOR_MATERIAL)
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, pname, (0.25, 0.0, 0.0, 0.0))
            for f in (gl.GL_FRONT, gl.GL_BACK):
                for p in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR):
                    results.append([float(v) for v in gl.glGetMaterialfv(f, p)])
    return results


# -- a draw compiled into a list joins vbo_save's store of the list's primitives ---------

_FAN_VERTICES = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1], [1, 1, 0, 1]], np.float32)


def _current_values(gl) -> list:
    return [
        [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)],
        [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_NORMAL)],
        [float(v) for v in gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)],
        gl.glGetError(),
    ]


def _reset_current_values(gl) -> None:
    gl.glColor4f(1, 1, 1, 1)
    gl.glNormal3f(0, 0, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    gl.glBegin(gl.GL_POINTS)  # flushes the material out of Mesa's vbo vertex (see
    gl.glEnd()  # color-material-enable-after-material)


def _values_without_vertex(gl, mode: int = 0) -> None:
    gl.glBegin(mode or gl.GL_TRIANGLE_FAN)
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glNormal3f(1, 0, 0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.125, 0.25, 0.5, 1.0))
    gl.glEnd()


def vertexless_primitive_values_reach_a_compiled_draw(gl) -> list:
    """A primitive without vertices, then a glDrawArrays or glDrawElements, compiled into
    a list: Mesa's vbo_save stores the draw with the primitive, so the draw's vertices take
    the primitive's values, which executed as compiled become current (found by the long
    run, seed 11). A glBegin, glMaterial or draw refused for a bad enum in between leaves
    the store as it is; a glMaterial with a bad shininess flushes it first (measured), so
    the values are dropped. Called, the list leaves the current values as they were."""
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, _FAN_VERTICES)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    draws = (
        lambda: gl.glDrawArrays(gl.GL_POINTS, 1, 2),
        lambda: gl.glDrawElements(gl.GL_POINTS, 2, gl.GL_UNSIGNED_INT, np.array([2, 1], np.uint32)),
    )
    refused = {
        "nothing": lambda: None,
        "bad face": lambda: gl.glMaterialfv(0, gl.GL_AMBIENT, (1, 1, 1, 1)),
        "bad parameter": lambda: gl.glMaterialfv(gl.GL_FRONT, 0x1234, (1, 1, 1, 1)),
        "bad glBegin": lambda: gl.glBegin(0x77),
        "bad draw": lambda: gl.glDrawArrays(0x77, 0, 1),
        "bad shininess": lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 500.0),
    }
    results = []
    for list_mode in (gl.GL_COMPILE_AND_EXECUTE, gl.GL_COMPILE):
        for draw in draws:
            for name, between in refused.items():
                _reset_current_values(gl)
                gl.glNewList(1, list_mode)
                _values_without_vertex(gl)
                between()
                draw()
                results.append((name, _current_values(gl)))  # not yet executed
                gl.glEndList()
                results.append(_current_values(gl))
                if name == "bad shininess":
                    continue  # called, the primitive flushed alone reads garbage (see
                    # list-primitive-without-vertex-current-color)
                _reset_current_values(gl)
                gl.glCallList(1)
                results.append(_current_values(gl))
    return results


def called_store_ending_in_draw(gl) -> list:
    """Primitives and draws compiled together, called: Mesa's vbo_save keeps no current
    values for a store whose last primitive begun is a draw (``no_current_update``), so
    the list leaves the current values and materials as they were; executed as compiled,
    they are the last vertex's (measured)."""
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, _FAN_VERTICES)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)

    def primitive() -> None:
        gl.glBegin(gl.GL_POINTS)
        gl.glColor4f(0.25, 0.5, 0.75, 1.0)
        gl.glNormal3f(1, 0, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.125, 0.25, 0.5, 1.0))
        gl.glVertex2f(0, 0)
        gl.glEnd()

    def draw() -> None:
        gl.glDrawArrays(gl.GL_POINTS, 1, 2)

    stores = (
        (primitive, draw),
        (draw, primitive),
        (_values_without_vertex, draw),
        (primitive, lambda: gl.glLineWidth(1.0), draw),
        (draw,),
        (primitive,),
    )
    results = []
    for list_mode in (gl.GL_COMPILE, gl.GL_COMPILE_AND_EXECUTE):
        for store in stores:
            _reset_current_values(gl)
            gl.glNewList(1, list_mode)
            for part in store:
                part(gl) if part is _values_without_vertex else part()
            gl.glEndList()
            results.append(_current_values(gl))
            _reset_current_values(gl)
            gl.glCallList(1)
            results.append(_current_values(gl))
    return results


def vertexless_color_colors_a_compiled_draw(gl) -> None:
    """The image: triangles drawn by glDrawArrays after a glBegin/glEnd that gives only a
    color, in a GL_COMPILE_AND_EXECUTE list (left) and in a called GL_COMPILE list (right):
    both take the color, as Mesa draws them."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glVertexPointer(4, gl.GL_FLOAT, 0, _FAN_VERTICES)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    for side, list_mode, color in (
        (-0.5, gl.GL_COMPILE_AND_EXECUTE, (1, 0, 0)),
        (0.5, gl.GL_COMPILE, (0, 1, 0)),
    ):
        gl.glLoadIdentity()
        gl.glTranslatef(side, 0, 0)
        gl.glScalef(0.4, 0.8, 1)
        gl.glNewList(1, list_mode)
        gl.glBegin(gl.GL_POINTS)
        gl.glColor3f(*color)
        gl.glEnd()
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glEndList()
        if list_mode == gl.GL_COMPILE:
            gl.glCallList(1)


_AFTER_THE_LOOP = ("nothing", "an empty primitive", "a vertex", "glLineWidth")


def _compile_after_the_loop(gl, after: str) -> None:
    """What follows a line loop compiled into a list: more primitives in vbo_save's store
    (one without vertices, or with one), a command that flushes the store, or nothing."""
    if after in ("an empty primitive", "a vertex"):
        gl.glBegin(gl.GL_POINTS)
        if after == "a vertex":
            gl.glVertex2f(0, 0)
        gl.glEnd()
    if after == "glLineWidth":
        gl.glLineWidth(1.0)


def compiled_line_loops_leave_their_elements_values(gl) -> list:
    """A glDrawElements(GL_LINE_LOOP) compiled into a list, colors from an array: vbo_save
    closes a line loop last in its store with a copy of its first vertex, so executed as
    compiled it leaves the first element's color; with a primitive after it in the store
    (no command between) the last element's, which that primitive's vertex takes too, and
    which calling the list then leaves (found by the long run, seed 11)."""
    data = np.zeros((3, 16), np.uint8)
    data[:, :4] = ((255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255))
    data[:, 4:] = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32).view(np.uint8)
    gl.glInterleavedArrays(gl.GL_C4UB_V3F, 0, data)
    results = []
    for list_mode in (gl.GL_COMPILE_AND_EXECUTE, gl.GL_COMPILE):
        for after in _AFTER_THE_LOOP:
            gl.glColor4f(0.5, 0.5, 0.5, 0.5)
            gl.glNewList(1, list_mode)
            gl.glDrawElements(gl.GL_LINE_LOOP, 3, gl.GL_UNSIGNED_BYTE, np.arange(3, dtype=np.uint8))
            _compile_after_the_loop(gl, after)
            gl.glEndList()
            executed = [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)]
            gl.glColor4f(0.5, 0.5, 0.5, 0.5)
            gl.glCallList(1)
            results.append(
                (after, executed, [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)])
            )
    return results


def compiled_line_loop_primitives_close_with_their_first_vertex(gl) -> list:
    """A glBegin(GL_LINE_LOOP) compiled into a list: executed as compiled, one last in
    vbo_save's store leaves its first vertex's values current (the copy that closes it);
    one with a primitive after it in the store, or called, its last vertex's (found by the
    long run, seed 11: glNormal3s(0, 0, 0) at the first vertex, glNormal3d(0, 0, 0) at the
    last)."""
    results = []
    for list_mode in (gl.GL_COMPILE_AND_EXECUTE, gl.GL_COMPILE):
        for after in _AFTER_THE_LOOP:
            gl.glColor4f(0.5, 0.5, 0.5, 0.5)
            gl.glNormal3f(0, 0, 1)
            gl.glNewList(1, list_mode)
            gl.glBegin(gl.GL_LINE_LOOP)
            gl.glColor3f(0, 1, 0)  # each attribute before the first vertex (else Mesa's
            gl.glNormal3f(0, 1, 0)  # vertex format grows: see
            gl.glEdgeFlag(gl.GL_TRUE)  # compile-and-execute-primitive-format-grows)
            gl.glVertex2f(0, 0)
            gl.glColor3f(1, 0, 0)
            gl.glNormal3s(0, 0, 0)
            gl.glVertex2f(1, 0)
            gl.glColor3f(0, 0, 1)
            gl.glNormal3d(0, 0, 0)
            gl.glEdgeFlag(gl.GL_FALSE)
            gl.glVertex2f(0, 1)
            gl.glEnd()
            _compile_after_the_loop(gl, after)
            gl.glEndList()
            executed = _line_loop_values(gl)
            gl.glColor4f(0.5, 0.5, 0.5, 0.5)
            gl.glNormal3f(0, 0, 1)
            gl.glEdgeFlag(gl.GL_TRUE)
            gl.glCallList(1)
            results.append((after, executed, _line_loop_values(gl)))
    return results


def _line_loop_values(gl) -> list:
    return [
        [float(v) for v in gl.glGetFloatv(gl.GL_CURRENT_COLOR)],
        [int(v) for v in gl.glGetIntegerv(gl.GL_CURRENT_NORMAL)],
        bool(gl.glGetBooleanv(gl.GL_EDGE_FLAG)),
    ]


def color_indexes_material_ends_the_list_primitives(gl) -> list:
    """A glMaterial of the color indexes compiled outside the list's primitives flushes
    vbo_save's store as any other glMaterial does: the front emission given in a primitive
    without vertices before it is dropped, not given to the next primitive's vertex (found
    by the long run, seed 11)."""
    results = []
    for indexes in (False, True):
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.0, 1.0))
        gl.glNewList(1, gl.GL_COMPILE_AND_EXECUTE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.0, 0.0))
        gl.glEnd()
        if indexes:
            gl.glMaterialiv(gl.GL_FRONT_AND_BACK, gl.GL_COLOR_INDEXES, (0, 129, 129))
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glVertex3f(0.0, 1.0, 1.0)
        gl.glEnd()
        gl.glEndList()
        results.append([float(v) for v in gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_EMISSION)])
    return results


def test_vertexless_color_colors_a_compiled_draw_as_mesa(mesa):
    image = assert_matches_mesa(
        mesa, "test_api_against_mesa:vertexless_color_colors_a_compiled_draw", 32, 16
    )
    assert image[:, :16, 0].any() and image[:, 16:, 1].any() and not image[:, :, 2].any()


PROBES = [
    "compiled_line_loop_primitives_close_with_their_first_vertex",
    "compiled_line_loops_leave_their_elements_values",
    "color_indexes_material_ends_the_list_primitives",
    "materials_while_color_material_tracks_one_face",
    "clear_does_not_analyse_matrices",
    "edge_flag_bytes_read_back",
    "array_element_conversions",
    "compiled_draws_set_current_values",
    "draw_errors_while_compiling",
    "matrix_products_with_infinities",
    "clip_planes_under_odd_modelviews",
]


# Probes that read the errors themselves (between glBegin and glEnd too), run with
# PyOpenGL's checking off on both sides.
UNCHECKED_PROBES = [
    "compile_and_execute_primitives",
    "vertexless_primitive_values_reach_a_compiled_draw",
    "called_store_ending_in_draw",
]


@pytest.mark.parametrize("probe", PROBES + UNCHECKED_PROBES)
def test_probe_agrees_with_mesa(request, probe):
    from glemu.api.command import Settings

    unchecked = probe in UNCHECKED_PROBES
    mesa = request.getfixturevalue("mesa_unchecked" if unchecked else "mesa")
    name = f"test_api_against_mesa:{probe}"
    checking = Settings.error_checking
    Settings.error_checking = checking and not unchecked
    try:
        ours = run_glemu(name)
    finally:
        Settings.error_checking = checking
    assert_same_observations(ours, mesa.run(name))

"""What real freeglut's shapes send to GL, captured through Mesa's feedback mode.

    DISPLAY=... python3 tests/freeglut_shapes.py OUT.npz

For each call in ``SHAPES`` this draws the shape twice in ``GL_FEEDBACK`` mode with an
orthographic projection that keeps it whole, and stores every primitive's vertices in
object coordinates (undone from window coordinates) and its normals, which the lighting
encodes in the colors: three white-on-one-channel directional lights along +x, +y, +z in
the first pass and along -x, -y, -z in the second, so that a vertex's normal is the first
color minus the second. Triangles are stored as ``NAME/tri_pos`` and ``NAME/tri_normal``
(T x 3 x 3), line segments as ``NAME/line_pos`` and ``NAME/line_normal`` (S x 2 x 3).

freeglut keeps the arrays of the polyhedra and the teapot in static memory and leaves
glVertexPointer and glNormalPointer at them, so for the shapes in ``STATIC`` the arrays
themselves are read back too, float for float: ``NAME/vertices`` and ``NAME/normals``.

The fonts go the same way (``fonts``): every character 0-127 of both stroke fonts, and the
strings of ``STROKE_STRINGS``, drawn in ``GL_3D`` feedback under ``glScalef`` by a power of
two, as line segments and points in font units (``stroke/FONT/C/segments`` and
``stroke_string/FONT/I/...``; points only with GLUT_STROKE_FONT_DRAW_JOIN_DOTS, in
``join_dots/...``) with the modelview matrix after the call (``.../matrix``), and the
return values of every metric (``metrics/FONT/...``): widths of the ``CHARACTERS`` (the
float variants through ctypes: PyOpenGL has none), heights, lengths of the ``STRINGS``.
"""

from __future__ import annotations

import sys

import numpy as np

# (label, GLUT function, arguments): solids and wires of every shape, and the teapot at a
# second size (freeglut keeps the normals of the first).
SHAPES: list[tuple[str, str, tuple]] = [
    ("solid_cube", "glutSolidCube", (1.0,)),
    ("solid_cube_1.5", "glutSolidCube", (1.5,)),
    ("wire_cube", "glutWireCube", (1.25,)),
    ("solid_tetrahedron", "glutSolidTetrahedron", ()),
    ("wire_tetrahedron", "glutWireTetrahedron", ()),
    ("solid_octahedron", "glutSolidOctahedron", ()),
    ("wire_octahedron", "glutWireOctahedron", ()),
    ("solid_dodecahedron", "glutSolidDodecahedron", ()),
    ("wire_dodecahedron", "glutWireDodecahedron", ()),
    ("solid_icosahedron", "glutSolidIcosahedron", ()),
    ("wire_icosahedron", "glutWireIcosahedron", ()),
    ("solid_rhombic", "glutSolidRhombicDodecahedron", ()),
    ("wire_rhombic", "glutWireRhombicDodecahedron", ()),
    ("solid_sphere", "glutSolidSphere", (1.25, 12, 8)),
    ("wire_sphere", "glutWireSphere", (0.8, 7, 5)),
    ("solid_cone", "glutSolidCone", (0.8, 1.5, 10, 4)),
    ("wire_cone", "glutWireCone", (0.9, 1.2, 6, 3)),
    ("solid_cylinder", "glutSolidCylinder", (0.7, 1.2, 9, 3)),
    ("wire_cylinder", "glutWireCylinder", (0.6, 1.0, 5, 2)),
    ("solid_torus", "glutSolidTorus", (0.3, 0.9, 8, 12)),
    ("wire_torus", "glutWireTorus", (0.25, 1.0, 5, 7)),
    ("solid_teapot", "glutSolidTeapot", (1.0,)),
    ("solid_teapot_0.6", "glutSolidTeapot", (0.6,)),
    ("wire_teapot", "glutWireTeapot", (0.8,)),
    ("solid_sponge", "glutSolidSierpinskiSponge", (2, (0.1, -0.2, 0.3), 1.3)),
    ("wire_sponge", "glutWireSierpinskiSponge", (1, (0.0, 0.25, 0.0), 1.1)),
]

# label -> vertices in freeglut's static arrays (read after drawing the shape)
STATIC = {
    "solid_cube": 24,
    "solid_tetrahedron": 12,
    "solid_octahedron": 24,
    "solid_dodecahedron": 60,
    "solid_icosahedron": 60,
    "solid_rhombic": 48,
    "solid_teapot": 2048,
    "solid_teapot_0.6": 2048,
    "wire_teapot": 3200,
}

STROKE_FONTS = ("GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN")
BITMAP_FONTS = (
    "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_9_BY_15",
    "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12",
    "GLUT_BITMAP_HELVETICA_18",
    "GLUT_BITMAP_TIMES_ROMAN_10",
    "GLUT_BITMAP_TIMES_ROMAN_24",
)
# characters whose metrics are compared: beyond both ends, and one that wraps as a C int
CHARACTERS = [*range(-3, 300), 2**31 - 1, -(2**31), 2**32 + 65]
STRINGS = [
    b"",
    b"A",
    b"Hello, World!",
    b"two\nlines",
    b"\nleading",
    b"trailing\n",
    b"a\n\nlonger line\nb",
    bytes(range(1, 256)),
    b"\x7f\x80\xff ~",
    b"tab\tbell\x07",
]
STROKE_STRINGS = [b"Hi!", b"two\nlines", b"\nab", b"a\n\nbc\n", b"\x01\x7f\x80\xff~q", b"t\tx\x07"]
GLYPH_SCALE = 32.0  # glyphs drawn at 1/32 fit the probe's volume; strings at 1/256
STRING_SCALE = 256.0

VIEWPORT = 1000  # pixels, square
EXTENT = 4.0  # glOrtho(-EXTENT, EXTENT) on every axis


def to_object(window: np.ndarray) -> np.ndarray:
    """Window coordinates (x, y, depth) back to object coordinates under the probe's
    orthographic projection and identity modelview."""
    xy = window[..., :2] / VIEWPORT * (2 * EXTENT) - EXTENT
    z = -(2 * window[..., 2:3] - 1) * EXTENT
    return np.concatenate([xy, z], axis=-1)


def _lights(gl, sign: float) -> None:
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0, 0, 0, 1))
    for axis in range(3):
        light = gl.GL_LIGHT0 + axis
        direction = [0.0, 0.0, 0.0, 0.0]
        direction[axis] = sign
        color = [0.0, 0.0, 0.0, 1.0]
        color[axis] = 1.0
        gl.glLightfv(light, gl.GL_POSITION, direction)
        gl.glLightfv(light, gl.GL_DIFFUSE, color)
        gl.glLightfv(light, gl.GL_AMBIENT, (0, 0, 0, 1))
        gl.glLightfv(light, gl.GL_SPECULAR, (0, 0, 0, 1))
        gl.glEnable(light)
    gl.glEnable(gl.GL_LIGHTING)


def _feedback(gl, glut, function: str, args: tuple, sign: float) -> dict[str, list]:
    _lights(gl, sign)
    gl.glFeedbackBuffer(4_000_000, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    getattr(glut, function)(*args)
    records = gl.glRenderMode(gl.GL_RENDER)
    found: dict[str, list] = {"tri": [], "line": []}
    for record in records:
        token, *vertices = record
        kind = {
            int(gl.GL_POLYGON_TOKEN): "tri",
            int(gl.GL_LINE_TOKEN): "line",
            int(gl.GL_LINE_RESET_TOKEN): "line",
        }[int(token)]
        found[kind].append([(list(v.vertex), list(v.color)[:3]) for v in vertices])
    return found


def _static_arrays(gl, count: int) -> tuple[np.ndarray, np.ndarray]:
    import ctypes

    arrays = []
    for pointer in (gl.GL_VERTEX_ARRAY_POINTER, gl.GL_NORMAL_ARRAY_POINTER):
        address = int(gl.glGetPointerv(pointer))
        values = (ctypes.c_float * (3 * count)).from_address(address)
        arrays.append(np.ctypeslib.as_array(values).reshape(count, 3).copy())
    return arrays[0], arrays[1]


def _strokes(gl, draw, scale: float) -> dict[str, np.ndarray]:
    """What ``draw()`` sends to GL in font units: its line segments (S x 2 x 2) and points
    (P x 2) in order, and the modelview matrix after it."""
    gl.glLoadIdentity()
    gl.glScalef(1 / scale, 1 / scale, 1 / scale)
    gl.glFeedbackBuffer(1_000_000, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw()
    records = gl.glRenderMode(gl.GL_RENDER)
    matrix = np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float32).reshape(16)
    gl.glLoadIdentity()
    found: dict[str, list] = {"segments": [], "points": []}
    for record in records:
        token, *vertices = record
        kind = "points" if int(token) == int(gl.GL_POINT_TOKEN) else "segments"
        found[kind].append([to_object(np.array(v.vertex))[:2] * scale for v in vertices])
    return {
        "segments": np.array(found["segments"], np.float64).reshape(-1, 2, 2),
        "points": np.array(found["points"], np.float64).reshape(-1, 2),
        "matrix": matrix,
    }


def fonts(gl, glut) -> dict[str, np.ndarray]:
    """Every stroke glyph and string as freeglut draws it, and every metric it returns."""
    import ctypes

    from OpenGL import platform

    out: dict[str, np.ndarray] = {}
    library = platform.PLATFORM.GLUT
    floats = {}
    for name, text in (("glutStrokeWidthf", ctypes.c_int), ("glutStrokeLengthf", None)):
        function = getattr(library, name)
        function.restype = ctypes.c_float
        function.argtypes = [ctypes.c_void_p, text or ctypes.POINTER(ctypes.c_ubyte)]
        floats[name] = function
    strings = [(ctypes.c_ubyte * (len(s) + 1)).from_buffer_copy(s + b"\0") for s in STRINGS]
    for name in STROKE_FONTS:
        font = getattr(glut, name)
        for c in range(128):
            drawn = _strokes(
                gl, lambda font=font, c=c: glut.glutStrokeCharacter(font, c), GLYPH_SCALE
            )
            out.update({f"stroke/{name}/{c}/{k}": v for k, v in drawn.items()})
        for i, text in enumerate(STROKE_STRINGS):
            drawn = _strokes(
                gl, lambda font=font, text=text: glut.glutStrokeString(font, text), STRING_SCALE
            )
            out.update({f"stroke_string/{name}/{i}/{k}": v for k, v in drawn.items()})
        out[f"metrics/{name}/width"] = np.array([glut.glutStrokeWidth(font, c) for c in CHARACTERS])
        out[f"metrics/{name}/widthf"] = np.array(
            [floats["glutStrokeWidthf"](font, c) for c in CHARACTERS], np.float32
        )
        out[f"metrics/{name}/length"] = np.array([glut.glutStrokeLength(font, s) for s in strings])
        out[f"metrics/{name}/lengthf"] = np.array(
            [floats["glutStrokeLengthf"](font, s) for s in strings], np.float32
        )
        out[f"metrics/{name}/height"] = np.array(glut.glutStrokeHeight(font), np.float32)
    for name in BITMAP_FONTS:
        font = getattr(glut, name)
        out[f"metrics/{name}/width"] = np.array([glut.glutBitmapWidth(font, c) for c in CHARACTERS])
        out[f"metrics/{name}/length"] = np.array([glut.glutBitmapLength(font, s) for s in strings])
        out[f"metrics/{name}/height"] = np.array(glut.glutBitmapHeight(font))
    glut.glutSetOption(0x0206, 1)  # GLUT_STROKE_FONT_DRAW_JOIN_DOTS
    font = glut.GLUT_STROKE_ROMAN
    drawn = _strokes(gl, lambda: glut.glutStrokeCharacter(font, ord("R")), GLYPH_SCALE)
    out.update({f"join_dots/R/{k}": v for k, v in drawn.items()})
    drawn = _strokes(gl, lambda: glut.glutStrokeString(font, b"R"), GLYPH_SCALE)
    out.update({f"join_dots/string/{k}": v for k, v in drawn.items()})
    glut.glutSetOption(0x0206, 0)
    return out


def main() -> None:
    import OpenGL.GL as gl
    import OpenGL.GLUT as glut

    glut.glutInit([sys.argv[0]])
    glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH)
    glut.glutInitWindowSize(VIEWPORT, VIEWPORT)
    glut.glutCreateWindow(b"freeglut shapes")
    gl.glViewport(0, 0, VIEWPORT, VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-EXTENT, EXTENT, -EXTENT, EXTENT, -EXTENT, EXTENT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    out: dict[str, np.ndarray] = {}
    for label, function, args in SHAPES:
        plus = _feedback(gl, glut, function, args, 1.0)
        minus = _feedback(gl, glut, function, args, -1.0)
        for kind in ("tri", "line"):
            if not plus[kind]:
                continue
            window = np.array([[p for p, _ in prim] for prim in plus[kind]], np.float64)
            again = np.array([[p for p, _ in prim] for prim in minus[kind]], np.float64)
            assert np.array_equal(window, again), f"{label}: the two passes differ"
            up = np.array([[c for _, c in prim] for prim in plus[kind]], np.float64)
            down = np.array([[c for _, c in prim] for prim in minus[kind]], np.float64)
            out[f"{label}/{kind}_pos"] = to_object(window)
            out[f"{label}/{kind}_normal"] = up - down
        if label in STATIC:
            out[f"{label}/vertices"], out[f"{label}/normals"] = _static_arrays(gl, STATIC[label])
    gl.glDisable(gl.GL_LIGHTING)
    out.update(fonts(gl, glut))
    out["renderer"] = np.array(gl.glGetString(gl.GL_RENDERER).decode())
    np.savez(sys.argv[1], **out)


if __name__ == "__main__":
    main()

"""Probes of selection and feedback, run on glemu and on Mesa (``test_select_against_mesa.py``):
each takes the GL namespace and returns what it observed: the values written into the
buffers (read through the buffer PyOpenGL's glSelectBuffer/glFeedbackBuffer returned), what
glRenderMode returned as PyOpenGL returns it, errors and queries."""

from __future__ import annotations

import random

import numpy as np
from probes_raster import _frame

_MODES = ("GL_RENDER_MODE", "GL_SELECTION_BUFFER_SIZE", "GL_NAME_STACK_DEPTH")
_FEEDBACK = ("GL_FEEDBACK_BUFFER_SIZE", "GL_FEEDBACK_BUFFER_TYPE", "GL_MAX_NAME_STACK_DEPTH")


def _state(gl):
    return [int(gl.glGetIntegerv(getattr(gl, name))) for name in _MODES + _FEEDBACK]


def _errors(gl):
    return int(gl.glGetError())


def _values(buffer, count):
    """The first ``count`` values, the zeros after the last other left out."""
    values = np.asarray(buffer).reshape(-1)[: max(count, 0)]
    used = np.flatnonzero(values)
    return [float(v) for v in values[: used[-1] + 1 if len(used) else 0]]


def _records(records):
    """PyOpenGL's hit records as plain values, with the types a program sees."""
    return [
        [float(r.near), float(r.far), [int(n) for n in r.names], type(r.near).__name__]
        + [type(n).__name__ for n in r.names[:1]]
        for r in records
    ]


def _parsed(records):
    """PyOpenGL's parsed feedback: each token and its vertices' values."""
    out = []
    for record in records:
        row = [int(record[0])]
        for item in record[1:]:
            if hasattr(item, "vertex"):
                parts = (item.vertex, item.color, item.texture)
                row.append([None if p is None else [float(v) for v in p] for p in parts])
                row.append(type(item.vertex).__name__)
            else:
                row.append(float(item))
        out.append(row)
    return out


def _quad(gl):
    gl.glBegin(gl.GL_QUADS)
    for i, (x, y) in enumerate(((-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5))):
        gl.glColor3f(i == 0, i == 1, i == 2)
        gl.glTexCoord2f(x, y)
        gl.glVertex3f(x, y, -2 - 0.3 * i)
    gl.glEnd()


def _feedback(gl, draw, kind, size=3000):
    """What one feedback pass writes: glRenderMode's result as PyOpenGL parses it, and the
    buffer's values."""
    buffer = gl.glFeedbackBuffer(size, kind)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw(gl)
    parsed = gl.glRenderMode(gl.GL_RENDER)
    return [_parsed(parsed), _values(buffer, len(buffer)), _errors(gl)]


def feedback_primitives(gl):
    """Every primitive mode, clipped and not, in every feedback type, under a perspective
    projection: the tokens, the order of the vertices and their values."""
    _frame(gl)

    def draw(gl):
        gl.glColor4f(2.0, 0.5, -0.5, 0.25)  # clamped
        gl.glTexCoord4f(0.1, 0.2, 0.3, 0.4)
        for mode in ("GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_POLYGON"):
            gl.glBegin(getattr(gl, mode))
            for k, (x, y) in enumerate(((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5), (0.6, 0.7), (3, 0))):
                gl.glColor3f(k * 0.2, 1 - k * 0.2, 0.5)
                gl.glVertex3f(x, y, -2 - 0.2 * k)
            gl.glEnd()
        _quad(gl)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for x, y in ((-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5), (-3, 0.8), (0.5, 0.8)):
            gl.glVertex3f(x, y, -2)
        gl.glEnd()
        for mode in ("GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_POINTS"):
            gl.glBegin(getattr(gl, mode))
            for x in (-0.5, 0, 0.5, 3, -0.2):
                gl.glColor3f(0.1, x, 0.3)
                gl.glVertex3f(x, x * 0.3, -2 + x)
            gl.glEnd()
        gl.glPassThrough(7.5)

    return [
        _feedback(gl, draw, getattr(gl, kind))
        for kind in ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")
    ]


def feedback_stages(gl):
    """The draw module's stages ahead of the feedback stage: flat shading (with and without
    polygon modes), culling, polygon modes and their line resets, offset, two-sided lighting
    with a separate specular color, texgen and the texture matrix with and without a
    texture, wide and stippled lines."""
    _frame(gl)
    kind = gl.GL_3D_COLOR_TEXTURE
    out = []
    gl.glShadeModel(gl.GL_FLAT)
    out.append(_feedback(gl, _quad, kind))
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    out.append(_feedback(gl, _quad, kind))

    def lines(gl):
        gl.glBegin(gl.GL_LINES)
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(-0.5, 0, -2)
        gl.glColor3f(0, 1, 0)
        gl.glVertex3f(0.5, 0.1, -2)
        gl.glEnd()

    out.append(_feedback(gl, lines, kind))  # flat lines while a polygon mode is LINE
    gl.glShadeModel(gl.GL_SMOOTH)
    out.append(_feedback(gl, _quad, kind))
    out.append(_feedback(gl, lines, kind))  # no reset pending after the quad's lines
    gl.glPolygonMode(gl.GL_FRONT, gl.GL_POINT)
    gl.glPolygonMode(gl.GL_BACK, gl.GL_FILL)
    out.append(_feedback(gl, _quad, kind))
    gl.glFrontFace(gl.GL_CW)
    out.append(_feedback(gl, _quad, kind))
    gl.glEnable(gl.GL_CULL_FACE)
    out.append(_feedback(gl, _quad, kind))
    gl.glFrontFace(gl.GL_CCW)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    out.append(_feedback(gl, _quad, kind))
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    out.append(_feedback(gl, _quad, kind))
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glPolygonOffset(2.5, 1000)
    for cap in ("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE"):
        gl.glEnable(getattr(gl, cap))
        out.append(_feedback(gl, _quad, kind))
        gl.glDisable(getattr(gl, cap))

    def degenerate(gl):
        gl.glBegin(gl.GL_TRIANGLES)
        for x in (-0.5, 0.0, 0.5):
            gl.glVertex3f(x, 0, -2)
        gl.glEnd()

    out.append(_feedback(gl, degenerate, kind))
    gl.glEnable(gl.GL_POLYGON_OFFSET_LINE)
    out.append(_feedback(gl, degenerate, kind))
    gl.glDisable(gl.GL_POLYGON_OFFSET_LINE)
    gl.glEnable(gl.GL_CULL_FACE)
    out.append(_feedback(gl, degenerate, kind))
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.9, 0.1, 0.5))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.5, 0.4, 1))
    gl.glNormal3f(0, 0, 1)
    out.append(_feedback(gl, _quad, kind))
    gl.glFrontFace(gl.GL_CW)
    out.append(_feedback(gl, _quad, kind))
    gl.glFrontFace(gl.GL_CCW)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(2, 3, 4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    out.append(_feedback(gl, _quad, kind))
    gl.glEnable(gl.GL_TEXTURE_2D)
    out.append(_feedback(gl, _quad, kind))  # incomplete: no texture applies
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4
    )
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    out.append(_feedback(gl, _quad, kind))
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glLineWidth(5)
    gl.glPointSize(7)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0xF0F0)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glEnable(gl.GL_POINT_SMOOTH)

    def strip(gl):
        gl.glBegin(gl.GL_LINE_STRIP)
        for x, y in ((-0.5, 0), (0.5, 0), (0.5, 0.5)):
            gl.glVertex3f(x, y, -2)
        gl.glEnd()
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.99, 0, -2)
        gl.glEnd()

    out.append(_feedback(gl, strip, gl.GL_2D))
    return out


def feedback_pixels_and_lists(gl):
    """glBitmap, glDrawPixels and glCopyPixels (valid and invalid raster positions, empty
    sizes), glPassThrough in and out of lists, a list's and a vertex array's draws, glClear
    (not drawn), and an overflowing buffer."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 16, 0, 12, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(1, 1, 1, 1)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPassThrough(3.25)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(1, 1)
    gl.glVertex2f(4, 1)
    gl.glVertex2f(1, 4)
    gl.glEnd()
    gl.glEndList()
    gl.glPassThrough(9)  # outside feedback: nothing

    def draw(gl):
        gl.glColor4f(0.2, 0.4, 0.6, 0.8)
        gl.glTexCoord4f(1, 2, 3, 4)
        gl.glRasterPos3f(2.5, 3.25, 0.5)
        gl.glBitmap(0, 0, 0, 0, 1.5, 2, None)
        gl.glDrawPixels(0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"")
        gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
        gl.glCopyPixels(0, 0, 0, 1, gl.GL_COLOR)
        gl.glPassThrough(-2.5)
        gl.glRasterPos3f(-2.5, 3.25, 0.5)
        gl.glBitmap(0, 0, 0, 0, 1.5, 2, None)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 4)
        gl.glWindowPos2f(1, 1)
        gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 4)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glCallList(lst)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array([5, 5, 9, 5, 5, 9, 9, 9], np.float32))
        gl.glDrawArrays(gl.GL_LINE_LOOP, 0, 4)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, np.array([3, 1, 0], np.uint32))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)

    out = [_feedback(gl, draw, gl.GL_4D_COLOR_TEXTURE)]
    out.append(list(bytes(gl.glReadPixels(0, 0, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE))))
    buffer = gl.glFeedbackBuffer(30, gl.GL_3D)
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw(gl)
    out.append(_state(gl))
    try:
        gl.glRenderMode(gl.GL_RENDER)
        out.append("returned")
    except gl.GLError as error:
        out.append([int(error.err), str(error.result)])
    out.append([_values(buffer, 30), _errors(gl), _state(gl)])
    return out


def _names_scene(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 16, 0, 12, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glInitNames()
    gl.glPushName(7)
    for z in (1.0, 0.5, 0.0):  # a depth of 1 is 0 in the record
        gl.glLoadName(int(z * 10))
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(3, 3, -z * 2 + 1)
        gl.glEnd()
    gl.glLoadName(99)
    gl.glBegin(gl.GL_TRIANGLES)  # clipped: the depths of the clipped vertices
    gl.glVertex3f(1, 1, 0.3)
    gl.glVertex3f(30, 1, -0.9)
    gl.glVertex3f(1, 5, 0.123)
    gl.glEnd()
    for name, call in ((5, "in"), (6, "out"), (8, "window"), (9, "pixels")):
        gl.glPushName(name)
        if call == "in":
            gl.glRasterPos3f(2, 2, 0.77)
        elif call == "out":
            gl.glRasterPos3f(-2, 2, 0.77)
        elif call == "window":
            gl.glWindowPos3f(-2, 2, 0.4)
        else:
            gl.glBitmap(0, 0, 0, 0, 1, 1, None)
            gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 4)
        gl.glPopName()
    gl.glPushName(0xFFFFFFFF)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_POINT)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((4, 4), (8, 4), (8, 8), (4, 8)):
        gl.glVertex3f(x, y, x / 10)
    gl.glEnd()


def selection_records(gl):
    """Hit records: names, depths (points, a clipped triangle, raster positions, polygon
    modes), PyOpenGL's GLSelectRecord objects, and the buffer's values; then an
    overflowing buffer."""
    out = []
    buffer = gl.glSelectBuffer(64)
    out.append(gl.glRenderMode(gl.GL_SELECT))
    _names_scene(gl)
    out.append(_state(gl))
    out.append(_records(gl.glRenderMode(gl.GL_RENDER)))
    out.append([[int(v) for v in buffer], _errors(gl), _state(gl)])
    buffer = gl.glSelectBuffer(9)
    gl.glRenderMode(gl.GL_SELECT)
    _names_scene(gl)
    try:
        gl.glRenderMode(gl.GL_RENDER)
        out.append("returned")
    except gl.GLError as error:
        out.append([int(error.err), str(error.result)])
    out.append([[int(v) for v in buffer], _errors(gl), _state(gl)])
    return out


def selection_in_lists(gl):
    """The name commands and draws compiled into a list and called while selecting; the
    list's own glInitNames."""
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glInitNames()
    gl.glPushName(3)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in ((-0.5, -0.5), (0.5, -0.5), (0, 0.5)):
        gl.glVertex3f(x, y, 0.25)
    gl.glEnd()
    gl.glLoadName(4)
    gl.glRectf(-0.25, -0.25, 0.25, 0.25)
    gl.glPopName()
    gl.glEndList()
    buffer = gl.glSelectBuffer(40)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(1)
    gl.glPushName(2)
    gl.glCallList(lst)
    gl.glCallList(lst)
    records = gl.glRenderMode(gl.GL_RENDER)
    return [_records(records), [int(v) for v in buffer], _errors(gl), _state(gl)]


def _attempt(gl, call):
    try:
        result = call()
    except gl.GLError as error:
        return ["GLError", int(error.err)]
    except Exception as error:  # noqa: BLE001 - the kind is what is compared
        return [type(error).__name__]
    return ["ok", None if result is None else repr(result)]


def mode_errors(gl):
    """glRenderMode's and the buffers' errors and their effects (the mode set even when
    refused for a missing buffer, a bad mode finishing the mode left, inside glBegin), the
    name stack's errors, the queries."""
    out = [_state(gl)]
    rm = gl.glRenderMode
    steps = [
        lambda: gl.glPopName(),  # ignored outside GL_SELECT
        lambda: gl.glLoadName(3),
        lambda: rm(gl.GL_SELECT),  # no buffer: refused, and set
        lambda: gl.glBegin(gl.GL_POINTS) or gl.glVertex2f(0, 0) or gl.glEnd(),
        lambda: rm(gl.GL_FEEDBACK),  # leaving a selection that overflowed size 0
        lambda: gl.glPassThrough(3),
        lambda: rm(gl.GL_RENDER),
        lambda: gl.glSelectBuffer(4),
        lambda: rm(gl.GL_SELECT),
        lambda: gl.glLoadName(3),
        lambda: gl.glPopName(),
        lambda: [gl.glPushName(i) for i in range(65)],
        lambda: gl.glSelectBuffer(3),
        lambda: gl.glFeedbackBuffer(3, gl.GL_3D),
        lambda: rm(0x1234),  # finishes the selection, keeps the mode
        lambda: rm(gl.GL_FEEDBACK),
        lambda: gl.glFeedbackBuffer(3, gl.GL_3D),
        lambda: rm(gl.GL_RENDER),
        lambda: gl.glFeedbackBuffer(-1, 0x1234, np.zeros(4, np.float32)),
        lambda: gl.glFeedbackBuffer(4, 0x1234, np.zeros(4, np.float32)),
        lambda: gl.glSelectBuffer(-1, np.zeros(4, np.uint32)),
        lambda: gl.glSelectBuffer(-1),
        lambda: gl.glFeedbackBuffer(4, gl.GL_2D, np.zeros(4, np.uint32)),
        lambda: gl.glSelectBuffer(4, np.zeros(4, np.float32)),
        lambda: (gl.glBegin(gl.GL_POINTS), rm(gl.GL_SELECT), gl.glEnd()),
        lambda: (gl.glBegin(gl.GL_POINTS), gl.glPushName(1), gl.glEnd()),
    ]
    for step in steps:
        out.append([_attempt(gl, step), _errors(gl), _state(gl)])
    return out


_PRIMITIVES = (
    "GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON",
)  # fmt: skip
_TYPES = ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")
_POLYGON_MODES = ("GL_FILL", "GL_LINE", "GL_POINT")


def random_scene(gl, seed):
    """A random scene (state, primitives with vertices inside and outside the view volume,
    names) drawn in GL_SELECT and in GL_FEEDBACK: the hit records, the feedback values."""
    rng = random.Random(seed)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if rng.random() < 0.5:
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTranslatef(0, 0, -3)
    else:
        gl.glOrtho(-1.5, 1.5, -1.2, 1.2, -2, 2)
        gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRotatef(rng.uniform(-40, 40), rng.random(), rng.random(), 1)
    if rng.random() < 0.3:
        gl.glViewport(
            rng.randint(-4, 4), rng.randint(-4, 4), rng.randint(4, 24), rng.randint(4, 24)
        )
    if rng.random() < 0.3:
        gl.glDepthRange(rng.random(), rng.random())
    for face in ("GL_FRONT", "GL_BACK"):
        if rng.random() < 0.4:
            gl.glPolygonMode(getattr(gl, face), getattr(gl, rng.choice(_POLYGON_MODES)))
    if rng.random() < 0.3:
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, rng.choice(("GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"))))
    if rng.random() < 0.3:
        gl.glFrontFace(gl.GL_CW)
    kind = rng.choice(_TYPES)
    # (flat shading only where no color is fed back: Mesa gives a clipped triangle's new
    # vertices the colors its clipper's scratch vertices last held)
    if rng.random() < 0.3 and "COLOR" not in kind:
        gl.glShadeModel(gl.GL_FLAT)
    if rng.random() < 0.25:
        gl.glPolygonOffset(rng.uniform(-3, 3), rng.uniform(-3, 3))
        gl.glEnable(getattr(gl, rng.choice(("GL_POLYGON_OFFSET_FILL", "GL_POLYGON_OFFSET_LINE"))))
    if rng.random() < 0.2:
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (rng.uniform(-1, 1), rng.uniform(-1, 1), 0, 0.3))
    if rng.random() < 0.25:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, rng.random() < 0.5)

    batches = []
    for _ in range(rng.randint(1, 5)):
        mode = rng.choice(_PRIMITIVES)
        vertices = [
            (
                [rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6), rng.uniform(-1.6, 1.6)],
                [rng.random() for _ in range(4)],
                [rng.uniform(-2, 2) for _ in range(4)],
            )
            for _ in range(rng.randint(1, 8))
        ]
        batches.append((mode, vertices, rng.randint(0, 0xFFFFFFFF)))

    def draw(gl, names):
        for mode, vertices, name in batches:
            if names:
                gl.glLoadName(name)
            gl.glBegin(getattr(gl, mode))
            for position, color, texcoord in vertices:
                gl.glColor4fv(color)
                gl.glTexCoord4fv(texcoord)
                gl.glNormal3f(*position)
                gl.glVertex3fv(position)
            gl.glEnd()

    out = []
    buffer = gl.glSelectBuffer(200)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glPushName(0)
    draw(gl, True)
    # (the records' depths as floats, compared within roundings: a vertex's depth may
    # differ by one, 128 in the record)
    out.append(_records(gl.glRenderMode(gl.GL_RENDER)))
    size = 4000
    buffer = gl.glFeedbackBuffer(size, getattr(gl, kind))
    gl.glRenderMode(gl.GL_FEEDBACK)
    draw(gl, False)
    from_pyopengl = gl.glRenderMode(gl.GL_RENDER)
    out.append([len(from_pyopengl), _values(buffer, size)])
    out.append(_errors(gl))
    return out

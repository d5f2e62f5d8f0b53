"""Probes of buffer objects, occlusion queries and the other GL 1.5 commands: call sequences run
on glemu and on Mesa (through PyOpenGL) whose observations (errors raised, values and types
returned, buffer contents, pixels drawn, samples counted) must agree. Each takes the GL
namespace and returns a list."""

from __future__ import annotations

import ctypes

import numpy as np
from probes_state import _attempt, _type_name


def _error(gl, function, *args):
    """What the call raised: ('ok', type of its result) or ('error', code), or the name of
    another exception PyOpenGL raised before any GL call."""
    try:
        status, result = _attempt(gl, function, *args)
    except Exception as refused:  # noqa: BLE001 - the exception is the observation
        return ("raised", type(refused).__name__)
    return (status, _type_name(result) if status == "ok" else result)


def _ortho(gl):
    gl.glViewport(0, 0, 16, 16)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 16, 0, 16, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _lit(gl):
    """How many pixels have some red, and the sum of the red channel."""
    pixels = np.frombuffer(gl.glReadPixels(0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    red = pixels.reshape(16, 16, 4)[..., 0].astype(int)
    return [int((red > 0).sum()), int(red.sum())]


def buffer_object_errors(gl):
    """Names, binding, data, sub-data, mapping and parameters, with bad input of each."""
    out = []
    a, b, c = (int(n) for n in gl.glGenBuffers(3))
    out.append([a, b, c, gl.glIsBuffer(a)])
    gl.glDeleteBuffers(1, [c])
    out.append([int(gl.glGenBuffers(1)), _error(gl, gl.glGenBuffers, -1)])
    out.append(_error(gl, gl.glBindBuffer, gl.GL_TEXTURE_2D, a))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 77)  # a name never generated: made
    out.append([gl.glIsBuffer(a), gl.glIsBuffer(77), gl.glIsBuffer(b)])
    for pname in ("GL_BUFFER_SIZE", "GL_BUFFER_USAGE", "GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED"):
        value = gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, getattr(gl, pname))
        out.append([pname, int(value), _type_name(value)])
    data = np.arange(16, dtype=np.uint8)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    for args in (
        (gl.GL_ELEMENT_ARRAY_BUFFER, 16, data, gl.GL_STATIC_DRAW),  # none bound
        (gl.GL_TEXTURE_2D, 16, data, gl.GL_STATIC_DRAW),
        (gl.GL_ARRAY_BUFFER, -1, data, gl.GL_STATIC_DRAW),
        (gl.GL_ARRAY_BUFFER, 16, data, gl.GL_TEXTURE_2D),
        (gl.GL_ELEMENT_ARRAY_BUFFER, -1, data, 5),
        (gl.GL_ARRAY_BUFFER, 8, None, gl.GL_STREAM_COPY),
        (gl.GL_ARRAY_BUFFER, 16, data, gl.GL_DYNAMIC_READ),
    ):
        out.append(_error(gl, gl.glBufferData, *args))
    out.append(int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_USAGE)))
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 4, np.array([99, 98, 97, 96], np.uint8))
    for offset, size in ((-1, 4), (0, -1), (14, 4), (16, 0), (17, 0), (3, 0)):
        out.append(_error(gl, gl.glBufferSubData, gl.GL_ARRAY_BUFFER, offset, size, data))
    out.append(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16))
    out.append(_error(gl, gl.glGetBufferSubData, gl.GL_ARRAY_BUFFER, 14, 4))
    out.append(_error(gl, gl.glGetBufferSubData, gl.GL_ELEMENT_ARRAY_BUFFER, 0, 4))
    out.append(_error(gl, gl.glGetBufferParameteriv, gl.GL_ARRAY_BUFFER, 0))
    out.append(_error(gl, gl.glGetBufferParameteriv, gl.GL_TEXTURE_2D, gl.GL_BUFFER_SIZE))
    out.append(_error(gl, gl.glGetBufferParameteriv, gl.GL_ELEMENT_ARRAY_BUFFER, gl.GL_BUFFER_SIZE))
    return out


def buffer_mapping(gl):
    """glMapBuffer and glUnmapBuffer, what mapping refuses, and data written through the
    pointer."""
    out = []
    (name,) = (int(gl.glGenBuffers(1)),)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, name)
    out.append(_error(gl, gl.glMapBuffer, gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE))  # size 0
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.arange(8, dtype=np.uint8), gl.GL_STATIC_DRAW)
    out.append(_error(gl, gl.glMapBuffer, gl.GL_ARRAY_BUFFER, gl.GL_STATIC_DRAW))
    out.append(_error(gl, gl.glMapBuffer, gl.GL_TEXTURE_2D, 0))
    out.append(_error(gl, gl.glMapBuffer, gl.GL_ELEMENT_ARRAY_BUFFER, gl.GL_READ_ONLY))
    address = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    out.append([type(address).__name__, address != 0])
    for pname in ("GL_BUFFER_ACCESS", "GL_BUFFER_MAPPED"):
        out.append(int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, getattr(gl, pname))))
    pointer = ctypes.c_void_p()
    gl.glGetBufferPointerv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER, ctypes.byref(pointer))
    out.append(pointer.value == address)
    out.append(_error(gl, gl.glGetBufferPointerv, gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE, pointer))
    out.append(_error(gl, gl.glGetBufferPointerv, gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAP_POINTER))
    (ctypes.c_ubyte * 8).from_address(address)[2] = 200
    out.append(_error(gl, gl.glMapBuffer, gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY))  # twice
    out.append(_error(gl, gl.glBufferSubData, gl.GL_ARRAY_BUFFER, 0, 4, np.zeros(4, np.uint8)))
    out.append(_error(gl, gl.glBufferSubData, gl.GL_ARRAY_BUFFER, 0, 0, np.zeros(4, np.uint8)))
    out.append(_error(gl, gl.glGetBufferSubData, gl.GL_ARRAY_BUFFER, 0, 4))
    unmapped = gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    out.append([unmapped, _error(gl, gl.glUnmapBuffer, gl.GL_ARRAY_BUFFER)])
    out.append(_error(gl, gl.glUnmapBuffer, gl.GL_TEXTURE_2D))
    out.append(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 8))
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 4, None, gl.GL_STATIC_DRAW)  # unmaps
    out.append(int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED)))
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    gl.glDeleteBuffers(1, [name])  # unmaps, unbinds
    out.append(int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)))
    gl.glBegin(gl.GL_POINTS)
    inside = [gl.glIsBuffer(name), _error(gl, gl.glBindBuffer, gl.GL_ARRAY_BUFFER, 1)]
    out.append([inside, _error(gl, gl.glEnd), gl.glGetError()])
    return out


_BINDINGS = (
    "GL_ARRAY_BUFFER_BINDING",
    "GL_ELEMENT_ARRAY_BUFFER_BINDING",
    "GL_VERTEX_ARRAY_BUFFER_BINDING",
    "GL_NORMAL_ARRAY_BUFFER_BINDING",
    "GL_COLOR_ARRAY_BUFFER_BINDING",
    "GL_INDEX_ARRAY_BUFFER_BINDING",
    "GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING",
    "GL_EDGE_FLAG_ARRAY_BUFFER_BINDING",
    "GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING",
    "GL_FOG_COORD_ARRAY_BUFFER_BINDING",
)


def buffer_bindings(gl):
    """The binding queries, what deleting a bound buffer resets, glPushClientAttrib's
    vertex array bit, and the array pointers' values."""
    out = []

    def bindings():
        out.append([int(gl.glGetIntegerv(getattr(gl, name))) for name in _BINDINGS])

    a, b = (int(n) for n in gl.glGenBuffers(2))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 64, None, gl.GL_STATIC_DRAW)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, b)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(8))
    gl.glNormalPointer(gl.GL_FLOAT, 12, None)
    gl.glColorPointer(4, gl.GL_UNSIGNED_BYTE, 0, 20)
    gl.glTexCoordPointer(2, gl.GL_SHORT, 0, ctypes.c_void_p(4))
    gl.glSecondaryColorPointer(3, gl.GL_FLOAT, 0, ctypes.c_void_p(12))
    bindings()
    for pname in ("VERTEX", "NORMAL", "COLOR", "TEXTURE_COORD", "SECONDARY_COLOR"):
        pointer = gl.glGetPointerv(getattr(gl, f"GL_{pname}_ARRAY_POINTER"))
        out.append([pname, int(pointer), _type_name(pointer)])
    out.append(_error(gl, gl.glGetPointerv, gl.GL_TEXTURE_2D))
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, None)
    bindings()
    gl.glPopClientAttrib()
    bindings()
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glPopClientAttrib()
    bindings()
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
    gl.glPushClientAttrib(gl.GL_CLIENT_VERTEX_ARRAY_BIT)
    gl.glDeleteBuffers(2, [a, b])
    bindings()
    out.append([gl.glIsBuffer(a), gl.glIsBuffer(b)])
    gl.glPopClientAttrib()  # binds the names again, made anew (the arrays keep the old)
    bindings()
    out.append([gl.glIsBuffer(a), gl.glIsBuffer(b)])
    out.append(int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE)))
    out.append(int(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)))
    return out


def draws_from_buffers(gl):
    """Arrays and indices read from buffers: at offsets, after a sub-data change, through
    a display list compiled before the change, misaligned, in ranges and multi-draws, with
    their errors."""
    out = []
    _ortho(gl)
    square = np.array([0, 0, 8, 0, 8, 8, 0, 8, 8, 8, 16, 8, 16, 16, 8, 16], np.float32)
    a, b = (int(n) for n in gl.glGenBuffers(2))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, a)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 8 + square.nbytes, None, gl.GL_STATIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, square)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, ctypes.c_void_p(8))
    gl.glColor3f(1, 0, 0)

    def drawn(action, *args):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        result = _error(gl, action, *args)
        out.append([result, *_lit(gl)])

    drawn(gl.glDrawArrays, gl.GL_QUADS, 0, 8)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
    gl.glEndList()
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 8, square[:8] * 0.5)
    drawn(gl.glCallList, 1)  # the list keeps the vertices it was compiled with
    drawn(gl.glDrawArrays, gl.GL_TRIANGLE_FAN, 0, 4)
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    drawn(gl.glDrawArrays, gl.GL_TRIANGLE_FAN, 0, 4)  # while mapped: drawn (Mesa 22.3)
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, b)
    indices = np.array([7, 4, 5, 6, 7, 0, 1, 2, 3], np.uint16)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, indices, gl.GL_STATIC_DRAW)
    drawn(gl.glDrawElements, gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))
    drawn(gl.glDrawElements, gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(3))
    drawn(gl.glDrawElements, gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_BYTE, ctypes.c_void_p(2))
    drawn(gl.glDrawRangeElements, gl.GL_QUADS, 4, 7, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))
    drawn(gl.glDrawRangeElements, gl.GL_QUADS, 7, 4, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))
    drawn(gl.glDrawRangeElements, gl.GL_QUADS, 0, 7, -1, gl.GL_UNSIGNED_SHORT, None)
    drawn(gl.glDrawRangeElements, gl.GL_QUADS, 0, 7, 4, gl.GL_FLOAT, None)
    drawn(gl.glDrawRangeElements, 99, 0, 7, 4, gl.GL_UNSIGNED_SHORT, None)
    drawn(gl.glMultiDrawArrays, gl.GL_TRIANGLE_STRIP, [0, 4], [3, 3], 2)
    drawn(gl.glMultiDrawArrays, gl.GL_TRIANGLE_STRIP, [0, 4], [3, -3], 2)
    drawn(gl.glMultiDrawArrays, 99, [0, 4], [3, 3], -1)
    drawn(gl.glMultiDrawArrays, gl.GL_POINTS, [0], [1], -1)
    pointers = np.array([2, 10], np.uint64)
    drawn(gl.glMultiDrawElements, gl.GL_TRIANGLE_FAN, [4, 4], gl.GL_UNSIGNED_SHORT, pointers, 2)
    drawn(gl.glMultiDrawElements, gl.GL_TRIANGLE_FAN, [4, -1], gl.GL_UNSIGNED_SHORT, pointers, 2)
    drawn(gl.glMultiDrawElements, gl.GL_TRIANGLE_FAN, [4, 4], gl.GL_FLOAT, pointers, 2)
    drawn(gl.glMultiDrawElements, gl.GL_TRIANGLE_FAN, [4, 4], gl.GL_UNSIGNED_SHORT, pointers, -2)
    gl.glNewList(2, gl.GL_COMPILE)  # compiled: each with its own checks, read now
    gl.glDrawRangeElements(gl.GL_QUADS, 4, 7, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(2))
    gl.glDrawRangeElements(gl.GL_QUADS, 4, 7, 4, gl.GL_FLOAT, ctypes.c_void_p(2))
    gl.glMultiDrawArrays(gl.GL_TRIANGLE_FAN, [0], [4], 1)
    gl.glMultiDrawElements(gl.GL_TRIANGLE_FAN, [4, 0], gl.GL_UNSIGNED_SHORT, pointers, 2)
    gl.glEndList()
    out.append(gl.glGetError())
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, 4, None, gl.GL_STATIC_DRAW)
    drawn(gl.glCallList, 2)
    # Indices at an odd offset: not drawn, but compiled into a list read where they are.
    odd = np.array([9, 4, 0, 5, 0, 6, 0, 7, 0, 0], np.uint8)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, odd, gl.GL_STATIC_DRAW)
    drawn(gl.glDrawElements, gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(1))
    gl.glNewList(3, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_SHORT, ctypes.c_void_p(1))
    gl.glEndList()
    drawn(gl.glCallList, 3)
    return out


def transpose_matrices(gl):
    """glLoadTransposeMatrix and glMultTransposeMatrix, f and d, and compiled."""
    out = []
    m = np.arange(1, 17, dtype=np.float64) / 8
    gl.glLoadTransposeMatrixf(m.astype(np.float32))
    out.append(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX))
    gl.glMultTransposeMatrixd(m)
    out.append(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX))
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadTransposeMatrixd(m * 1e40)  # beyond float
    out.append(gl.glGetFloatv(gl.GL_TRANSPOSE_PROJECTION_MATRIX))
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glLoadTransposeMatrixf(m[::-1].astype(np.float32))
    gl.glMultTransposeMatrixf(m.astype(np.float32))
    gl.glEndList()
    gl.glLoadIdentity()
    gl.glCallList(1)
    out.append(gl.glGetFloatv(gl.GL_PROJECTION_MATRIX))
    out.append(_error(gl, gl.glLoadTransposeMatrixf, [1, 2, 3]))
    gl.glBegin(gl.GL_POINTS)
    gl.glMultTransposeMatrixf(m.astype(np.float32))
    out.append([_error(gl, gl.glEnd), gl.glGetError()])
    return out


def occlusion_query_errors(gl):
    """Names, begin and end, the queries of a query and its object, and their errors."""
    out = []
    names = gl.glGenQueries(3)
    out.append([_type_name(names), names.tolist(), gl.glIsQuery(int(names[0]))])
    q0, q1, q2 = (int(n) for n in names)
    for pname in ("GL_QUERY_COUNTER_BITS", "GL_CURRENT_QUERY"):
        value = gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, getattr(gl, pname))
        out.append([pname, int(value), _type_name(value)])
    out.append(_error(gl, gl.glGetQueryiv, gl.GL_TEXTURE_2D, gl.GL_CURRENT_QUERY))
    out.append(_error(gl, gl.glGetQueryiv, gl.GL_SAMPLES_PASSED, gl.GL_TEXTURE_2D))
    out.append(_error(gl, gl.glGetQueryObjectuiv, q0, gl.GL_QUERY_RESULT))  # never begun
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, q0)
    out.append([gl.glIsQuery(q0), int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY))])
    out.append(_error(gl, gl.glBeginQuery, gl.GL_SAMPLES_PASSED, q1))  # one already active
    out.append(_error(gl, gl.glGetQueryObjectiv, q0, gl.GL_QUERY_RESULT))  # active
    out.append(_error(gl, gl.glEndQuery, gl.GL_TEXTURE_2D))
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    out.append(_error(gl, gl.glEndQuery, gl.GL_SAMPLES_PASSED))
    for pname in ("GL_QUERY_RESULT", "GL_QUERY_RESULT_AVAILABLE"):
        for getter in (gl.glGetQueryObjectiv, gl.glGetQueryObjectuiv):
            value = getter(q0, getattr(gl, pname))
            out.append([pname, int(value), _type_name(value)])
    out.append(_error(gl, gl.glGetQueryObjectuiv, q0, gl.GL_TEXTURE_2D))
    out.append(_error(gl, gl.glGetQueryObjectuiv, 12345, gl.GL_QUERY_RESULT))
    out.append(_error(gl, gl.glBeginQuery, gl.GL_TEXTURE_2D, q1))
    out.append(_error(gl, gl.glBeginQuery, gl.GL_SAMPLES_PASSED, 0))
    out.append(_error(gl, gl.glBeginQuery, gl.GL_SAMPLES_PASSED, 999))  # made: compatibility
    out.append(gl.glIsQuery(999))
    gl.glDeleteQueries(1, [999])  # the active query: ended
    out.append([gl.glIsQuery(999), int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY))])
    out.append(_error(gl, gl.glEndQuery, gl.GL_SAMPLES_PASSED))
    out.append(gl.glGenQueries(1).tolist())  # above the highest name ever used
    out.append([_error(gl, gl.glGenQueries, -1), _error(gl, gl.glDeleteQueries, -1, [q1])])
    gl.glDeleteQueries([q2])
    gl.glBegin(gl.GL_POINTS)
    inside = [gl.glIsQuery(q0), _error(gl, gl.glBeginQuery, gl.GL_SAMPLES_PASSED, q1)]
    out.append([inside, _error(gl, gl.glEnd), gl.glGetError()])
    gl.glNewList(1, gl.GL_COMPILE)  # compiled, not run
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, q1)
    gl.glEndList()
    out.append(int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY)))
    gl.glCallList(1)
    out.append(int(gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY)))
    return out


def _square(gl, x, y, size, z=0.0):
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(x, y, z)
    gl.glVertex3f(x + size, y, z)
    gl.glVertex3f(x + size, y + size, z)
    gl.glVertex3f(x, y + size, z)
    gl.glEnd()


def samples_counted(gl):
    """What GL_SAMPLES_PASSED counts: after the depth, stencil and alpha tests, with the
    color mask off and no draw buffer, for points, lines, pixel rectangles, a cleared
    buffer, culled and stippled polygons and smooth lines."""
    _ortho(gl)
    (query,) = (int(n) for n in gl.glGenQueries(1))
    out = []

    def counted(name, action):
        gl.glBeginQuery(gl.GL_SAMPLES_PASSED, query)
        action()
        gl.glEndQuery(gl.GL_SAMPLES_PASSED)
        out.append([name, int(gl.glGetQueryObjectuiv(query, gl.GL_QUERY_RESULT))])

    def state(enable, *calls):
        def run():
            for call in calls:
                call[0](*call[1:])
            _square(gl, 0.5, 0.5, 9.5)
            gl.glDisable(enable)

        return run

    counted("square", lambda: _square(gl, 0.5, 0.5, 9.5))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    _square(gl, 0, 0, 6, -0.5)
    counted("depth", lambda: _square(gl, 0, 0, 10, 0.25))
    gl.glDisable(gl.GL_DEPTH_TEST)
    counted("alpha", state(gl.GL_ALPHA_TEST, (gl.glEnable, gl.GL_ALPHA_TEST),
                           (gl.glAlphaFunc, gl.GL_LESS, 0.5)))  # fmt: skip
    counted("stencil", state(gl.GL_STENCIL_TEST, (gl.glEnable, gl.GL_STENCIL_TEST),
                             (gl.glStencilFunc, gl.GL_NEVER, 0, 0xFF)))  # fmt: skip
    counted("scissor", state(gl.GL_SCISSOR_TEST, (gl.glEnable, gl.GL_SCISSOR_TEST),
                             (gl.glScissor, 0, 0, 5, 3)))  # fmt: skip
    gl.glColorMask(False, False, False, False)
    counted("masked", lambda: _square(gl, 0.5, 0.5, 9.5))
    gl.glColorMask(True, True, True, True)
    gl.glDrawBuffer(gl.GL_NONE)
    counted("no draw buffer", lambda: _square(gl, 0.5, 0.5, 9.5))
    gl.glDrawBuffer(gl.GL_FRONT_AND_BACK)
    counted("front and back", lambda: _square(gl, 0.5, 0.5, 9.5))
    gl.glDrawBuffer(gl.GL_FRONT)
    counted("cleared", lambda: gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT))
    counted("culled", state(gl.GL_CULL_FACE, (gl.glEnable, gl.GL_CULL_FACE),
                            (gl.glCullFace, gl.GL_FRONT_AND_BACK)))  # fmt: skip
    counted("stippled", state(gl.GL_POLYGON_STIPPLE, (gl.glEnable, gl.GL_POLYGON_STIPPLE),
                              (gl.glPolygonStipple, bytes([0xAA, 0x55] * 64))))  # fmt: skip

    def points():
        gl.glPointSize(3)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(5.5, 5.5)
        gl.glVertex2f(12.5, 12.5)
        gl.glVertex2f(15.9, 0.5)
        gl.glEnd()
        gl.glPointSize(1)

    def lines(smooth):
        def run():
            if smooth:
                gl.glEnable(gl.GL_LINE_SMOOTH)
            gl.glBegin(gl.GL_LINE_STRIP)
            gl.glVertex2f(0.5, 0.5)
            gl.glVertex2f(14.5, 3.5)
            gl.glVertex2f(2.5, 12.5)
            gl.glEnd()
            gl.glDisable(gl.GL_LINE_SMOOTH)

        return run

    counted("points", points)
    counted("lines", lines(False))
    counted("smooth lines", lines(True))
    gl.glRasterPos2f(2, 2)
    image = np.full((3, 4, 4), 255, np.uint8)
    counted("draw pixels", lambda: gl.glDrawPixels(4, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image))
    stencil = np.ones((3, 4), np.uint8)
    counted(
        "stencil pixels",
        lambda: gl.glDrawPixels(4, 3, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, stencil),
    )
    bits = np.array([0xF0, 0, 0, 0, 0x0F, 0, 0, 0], np.uint8)
    counted("bitmap", lambda: gl.glBitmap(8, 2, 0, 0, 0, 0, bits))
    counted("copy pixels", lambda: gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR))
    gl.glPixelZoom(2, 2)
    counted("zoomed copy", lambda: gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR))
    gl.glPixelZoom(1, 1)
    gl.glNewList(1, gl.GL_COMPILE)  # a query begun and ended in a list
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, query)
    _square(gl, 0, 0, 4)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glEndList()
    gl.glCallList(1)
    out.append(["listed", int(gl.glGetQueryObjectiv(query, gl.GL_QUERY_RESULT))])
    return out


def vbo_helper(gl):
    """OpenGL.arrays.vbo.VBO as programs use it (PyOpenGL's own under Mesa, glemu's under
    glemu): made at the first bind or int(), the data copied whole, then by the slices
    changed, offsets as pointers, mapVBO, delete() and the deletion of a collected VBO."""
    import gc
    import importlib

    glemu_side = gl.__name__.startswith("glemu")
    vbo = importlib.import_module("glemu.pyopengl.vbo" if glemu_side else "OpenGL.arrays.vbo")
    out = []

    def state(buffer):
        gl.glBindBuffer(gl.GL_ARRAY_BUFFER, int(buffer))
        size = int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE))
        usage = int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_USAGE))
        data = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, size).view(np.float32).tolist()
        return [int(buffer), size, usage, data]

    data = np.arange(12, dtype=np.float32).reshape(4, 3)
    buffer = vbo.VBO(data)
    out.append([len(buffer), buffer.shape, bool(vbo.get_implementation())])
    buffer.bind()
    out.append([int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)), state(buffer)])
    buffer[1:3] = np.array([[20, 21, 22], [30, 31, 32]], np.float32)
    out.append(state(buffer))  # not yet copied: at the next bind
    buffer.bind()
    out.append(state(buffer))
    buffer.set_array(np.ones((2, 3), np.float32))
    buffer.bind()
    out.append(state(buffer))
    with buffer:
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, buffer + 12)
        gl.glNormalPointer(gl.GL_FLOAT, 0, (buffer + 4) + 8)
        out.append([int(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)),
                    int(gl.glGetPointerv(gl.GL_NORMAL_ARRAY_POINTER)),
                    int(gl.glGetIntegerv(gl.GL_VERTEX_ARRAY_BUFFER_BINDING))])  # fmt: skip
    out.append(int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)))
    buffer.bind()
    mapped = vbo.mapVBO(buffer)  # (PyOpenGL 4.0's array holds the pointer, not the data)
    mapped[:4] = np.frombuffer(np.float32(7).tobytes(), np.uint8)
    out.append(
        [mapped.size, int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED))]
    )
    del mapped
    gc.collect()
    out.append(state(buffer))
    name = int(buffer)
    buffer.delete()
    out.append([gl.glIsBuffer(name), buffer.buffers])
    dropped = vbo.VBO(np.zeros(3, np.float32), usage="GL_STATIC_DRAW")
    dropped.bind()
    name = int(dropped)
    out.append(
        [
            gl.glIsBuffer(name),
            int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_USAGE)),
        ]
    )
    del dropped
    gc.collect()
    out.append(gl.glIsBuffer(name))
    elements = vbo.VBO(np.array([0, 1, 2], np.uint16), target="GL_ELEMENT_ARRAY_BUFFER")
    elements.bind()
    out.append([int(gl.glGetIntegerv(gl.GL_ELEMENT_ARRAY_BUFFER_BINDING)), int(elements)])
    elements.unbind()
    return out

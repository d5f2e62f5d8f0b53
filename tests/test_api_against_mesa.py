"""API behaviour the differential tester found glemu getting wrong (the glemu-bug entries of
conformance/mesa_deviations.toml, fixed), compared with Mesa: images by glemu.compare's rule,
errors and queries value by value. The scene and probe functions are in this module, so
that the Mesa worker runs the same code (``mesa.render("test_api_against_mesa:...")``)."""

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


@pytest.mark.parametrize("scene", ["edge_flag_bytes_immediate", "edge_flag_bytes_from_arrays"])
def test_edge_flag_bytes_draw_as_mesa(mesa, scene):
    image = assert_matches_mesa(mesa, f"test_api_against_mesa:{scene}", 64, 32)
    assert image[:, :, :3].any()


PROBES = ["edge_flag_bytes_read_back", "draw_errors_while_compiling"]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"test_api_against_mesa:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

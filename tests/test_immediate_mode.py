"""Immediate mode's entry points (api/vertex.py) and the vertex batch (batch.py): current
values inside and outside glBegin/glEnd and display lists, compared with Mesa; argument
forms; several contexts; resolving events into per-vertex values."""

from __future__ import annotations

import ctypes
import dataclasses

import numpy as np
import pytest
from conftest import assert_same_observations, run_glemu

import glemu
import glemu.GL as gl
from glemu.core.state import CurrentState
from glemu.vertex.batch import VertexBatch

# -- probes, run by glemu and by Mesa -----------------------------------------------------


def _current(gl):
    return [
        gl.glGetFloatv(gl.GL_CURRENT_COLOR),
        gl.glGetFloatv(gl.GL_CURRENT_NORMAL),
        gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS),
        gl.glGetBooleanv(gl.GL_EDGE_FLAG),
    ]


def fast_forms_set_current_values(gl):
    """The hand-written forms with PyOpenGL's argument kinds (numpy scalars, ints, bools,
    bytes wrapped), outside glBegin/glEnd and after a batch that set them."""
    out = []
    gl.glColor3f(np.float32(0.25), True, 0)
    gl.glNormal3f(1, np.float64(0.5), np.int32(-2))
    gl.glTexCoord2f(np.float32(0.75), 2)
    gl.glEdgeFlag(False)
    out.append(_current(gl))
    gl.glColor3ub(255, np.uint8(128), 0)
    out.append(_current(gl))
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3ub(1, 2, 3)
    gl.glVertex3f(0, 0, 0)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glVertex2f(1, 0)
    gl.glTexCoord2f(0.5, 0.25)
    gl.glEdgeFlag(True)
    gl.glVertex4f(0, 1, 0, 1)
    gl.glColor4f(0.5, 0.5, 0.5, 0.5)  # after the last vertex: still the current value
    gl.glEnd()
    out.append(_current(gl))
    out.append(gl.glGetError())
    return out


def vector_forms_set_current_values(gl):
    """The v-forms with tuples, lists, numpy arrays (rows, 2-D) and ints."""
    out = []
    gl.glColor3fv((0.25, 0.5, 1))
    gl.glNormal3fv([0, 0, -1])
    gl.glTexCoord2fv(np.array([0.5, 0.75], np.float32))
    out.append(_current(gl))
    gl.glColor4fv(np.array([[0.1, 0.2], [0.3, 0.4]]))
    gl.glNormal3dv(np.arange(3, dtype=np.int16))
    out.append(_current(gl))
    gl.glBegin(gl.GL_POINTS)
    gl.glColor4dv([0.5, 0.25, 0.125, 1.0])
    gl.glVertex3fv((0, 0, 0))
    gl.glNormal3fv(np.array([0.0, 1.0, 0.0], np.float32))
    gl.glVertex3dv(np.array([0.5, 0.5, 0.0]))
    gl.glTexCoord4fv((1, 2, 3, 4))
    gl.glEnd()
    out.append(_current(gl))
    out.append(gl.glGetError())
    return out


def current_values_and_display_lists(gl):
    """While compiling, attribute calls do not change the current values (GL_COMPILE) or
    change them as executed (GL_COMPILE_AND_EXECUTE); a list called between glBegin and
    glEnd sets them as its calls would."""
    out = []
    base = gl.glGenLists(3)
    gl.glNewList(base, gl.GL_COMPILE)
    gl.glColor3f(1, 0, 0)
    gl.glBegin(gl.GL_POINTS)
    gl.glNormal3f(0, 1, 0)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glTexCoord2f(0.5, 0.5)
    gl.glEndList()
    out.append(_current(gl))
    gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    gl.glEndList()
    out.append(_current(gl))
    gl.glCallList(base)
    out.append(_current(gl))
    gl.glNewList(base + 2, gl.GL_COMPILE)
    gl.glColor3ub(0, 255, 0)
    gl.glNormal3f(1, 0, 0)
    gl.glEndList()
    gl.glBegin(gl.GL_POINTS)
    gl.glTexCoord2f(0.25, 0.25)
    gl.glCallList(base + 2)
    gl.glVertex2f(0, 0)
    gl.glEnd()
    out.append(_current(gl))
    out.append(gl.glGetError())
    return out


PROBES = [
    "fast_forms_set_current_values",
    "vector_forms_set_current_values",
    "current_values_and_display_lists",
]


@pytest.mark.parametrize("probe", PROBES)
def test_current_values_agree_with_mesa(mesa, probe):
    name = f"test_immediate_mode:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


# -- glemu only ----------------------------------------------------------------------------


@pytest.fixture
def context():
    ctx = glemu.Context(8, 8)
    ctx.make_current()
    return ctx


def _pixel_center(index: int) -> float:
    return (index + 0.5) / 4 - 1  # normalized device coordinate of pixel `index` of 8


def test_switching_contexts_inside_begin_end(context):
    """make_current between glBegin and glEnd: the calls act on the context made current,
    and the first context's batch continues where it stopped."""
    other = glemu.Context(8, 8)  # (made current in this thread)
    context.make_current()
    gl.glPointSize(1)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(_pixel_center(1), _pixel_center(1))
    other.make_current()
    gl.glColor3f(0, 1, 0)  # the other context is outside glBegin/glEnd: its current color
    gl.glVertex2f(_pixel_center(2), _pixel_center(2))  # outside glBegin/glEnd: nothing
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex2f(_pixel_center(3), _pixel_center(3))
    gl.glEnd()
    context.make_current()
    gl.glVertex2f(_pixel_center(6), _pixel_center(6))
    gl.glEnd()
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist() == [1, 0, 0, 1]
    ours, theirs = context.read_rgb(), other.read_rgb()
    lit = lambda image: sorted(map(tuple, np.argwhere(image.any(axis=2)).tolist()))  # noqa: E731
    assert lit(ours) == [(1, 6), (6, 1)]  # rows top-down: GL y 1 is row 6
    assert ours[6, 1].tolist() == [255, 0, 0] and ours[1, 6].tolist() == [255, 0, 0]
    assert lit(theirs) == [(4, 3)] and theirs[4, 3].tolist() == [0, 255, 0]
    other.make_current()
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist() == [0, 1, 0, 1]


@pytest.mark.parametrize(
    "call",
    [
        lambda: gl.glVertex3f(1, 2),
        lambda: gl.glNormal3f(1, 2, 3, 4.0),  # (an int more is passed on and ignored)
        lambda: gl.glColor3f(),
        lambda: gl.glColor3ub(1, 2),
        lambda: gl.glTexCoord2f(1),
        lambda: gl.glVertex3d(1, 2),
        lambda: gl.glColor4s(1, 2, 3),
        lambda: gl.glVertex3fv((1, 2)),
        lambda: gl.glNormal3d(None, 0, 0),
        lambda: gl.glColor3f(None, 0, 0),
        lambda: gl.glColor3fv([1, [2, 3], 4]),
    ],
)
def test_wrong_arguments_raise_and_change_nothing(context, call):
    """As PyOpenGL raises for them: TypeError for too few arguments, ctypes' ArgumentError
    for a value its C type takes not, ValueError for an array of the wrong size."""
    gl.glBegin(gl.GL_TRIANGLES)
    with pytest.raises((TypeError, ctypes.ArgumentError, ValueError)):
        call()
    batch = context.batch
    assert batch.positions == [] and batch.color == [] and batch.normal == []
    gl.glEnd()


def _three_triangles(bad_middle=False, read_between=False):
    """Three triangles of the program's own glBegin/glEnd, a color set between them; the
    middle one's vertex given None when ``bad_middle``; the image (RGB)."""
    context = glemu.Context(16, 16)
    context.make_current()
    raised = []
    for k, color in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        gl.glColor3f(*color)
        gl.glBegin(gl.GL_TRIANGLES)
        x = -1 + 0.6 * k
        gl.glVertex2f(x, -1)
        gl.glVertex2f(x + 0.6, -1)
        gl.glVertex2f(None if bad_middle and k == 1 else x, 1)
        try:
            gl.glEnd()
        except TypeError:
            raised.append(k)
        if read_between:
            context.read_rgb()
    waiting = len(context.deferred_batches)
    return context.read_rgb(), waiting, raised


def test_the_programs_primitives_wait_together_and_draw_as_one_by_one():
    image, waiting, _ = _three_triangles()
    assert waiting == 1  # one run (primitive.runs.ImmediateRun), drawn once
    one_by_one, _, _ = _three_triangles(read_between=True)
    assert np.array_equal(image, one_by_one)
    assert {tuple(image[8, x]) for x in (1, 6, 11)} == {(255, 0, 0), (0, 255, 0), (0, 0, 255)}


def test_a_value_float_refuses_raises_at_glend_and_drops_that_primitive_only():
    """glVertex keeps its numbers as given until glEnd converts them: the bad one raises
    there, the context is outside glBegin/glEnd, and the primitives before and after are
    drawn as without it."""
    image, _, raised = _three_triangles(bad_middle=True)
    assert raised == [1]
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert tuple(image[8, 6]) == (0, 0, 0)  # the middle triangle's pixels: not drawn
    assert tuple(image[8, 1]) == (255, 0, 0) and tuple(image[8, 11]) == (0, 0, 255)
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist() == [0, 0, 1, 1]


def test_the_hot_path_without_a_current_context_raises():
    """glVertex & co. read the current context's sink from ``context.CURRENT``: with no
    context current (as after GLUT destroys the current window) they raise as every
    other call does, and a context made current again takes vertices."""
    from glemu.core.context import release_current

    release_current()
    for call in (lambda: gl.glVertex3f(1, 2, 3), lambda: gl.glNormal3f(0, 0, 1)):
        with pytest.raises(RuntimeError, match="no current glemu context"):
            call()
    context = glemu.Context(4, 4)
    context.make_current()
    gl.glBegin(gl.GL_TRIANGLES)  # the whole window
    gl.glVertex2f(-1, -1)
    gl.glVertex2f(3, -1)
    gl.glVertex2f(-1, 3)
    gl.glEnd()
    assert context.read_rgb().min() == 255


def test_too_few_components_raise_value_error(context):
    with pytest.raises(ValueError):
        gl.glColor3fv([1.0, 0.5])
    with pytest.raises(ValueError):
        gl.glVertex3fv(np.zeros(2))


def test_vector_forms_take_strings_as_pyopengl_does(context):
    """PyOpenGL converts a list item by item as ctypes does (no strings), a numpy array as
    numpy converts it (strings too)."""
    with pytest.raises(TypeError):
        gl.glColor3fv(["0.5", "1", "0.25"])
    gl.glColor3fv(np.array(["0.5", "1", "0.25"]))
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist() == [0.5, 1.0, 0.25, 1.0]


# -- the vertex batch ------------------------------------------------------------------------

INITIAL = dataclasses.asdict(CurrentState())  # each attribute's initial current value


def _vertex(batch, x):
    batch.positions.extend((x, 0.0, 0.0, 1.0))


def test_resolve_takes_the_last_event_at_or_before_each_vertex():
    batch = VertexBatch()
    _vertex(batch, 0)  # the initial normal
    batch.add_event("normal", (1.0, 0.0, 0.0))
    batch.add_event("normal", (0.0, 1.0, 0.0))  # replaces the one before for vertex 1
    _vertex(batch, 1)
    _vertex(batch, 2)  # keeps it
    batch.add_event("normal", (0.0, 0.0, -1.0))
    _vertex(batch, 3)
    batch.add_event("normal", (5.0, 5.0, 5.0))  # after the last vertex: no vertex takes it
    batch.add_event("color", (0.5, 0.5, 0.5, 1.0))
    _vertex(batch, 4)
    vertices = batch.resolve(INITIAL)
    assert vertices.positions[:, 0].tolist() == [0, 1, 2, 3, 4]
    assert vertices.normal.tolist() == [[0, 0, 1], [0, 1, 0], [0, 1, 0], [0, 0, -1], [5, 5, 5]]
    assert vertices.color.tolist() == [[1, 1, 1, 1]] * 4 + [[0.5, 0.5, 0.5, 1]]
    assert vertices.texcoord.tolist() == [[0, 0, 0, 1]] * 5
    assert vertices.edge_flag.tolist() == [[1]] * 5


def test_resolve_with_a_value_before_every_vertex_and_segments():
    """One normal per vertex (the shortcut), across an appended segment, and the numbers
    of glVertex3f converted as float() converts them."""
    inner = VertexBatch()
    inner.add_event("normal", (0.0, 1.0, 0.0))
    _vertex(inner, 10)
    segment = inner.freeze()
    batch = VertexBatch()
    for x in range(3):
        batch.add_event("normal", (float(x), 0.0, 0.0))
        batch.positions.extend((np.float32(0.1), True, x, 1))
    batch.add_segment(segment)
    batch.add_event("normal", (7.0, 7.0, 7.0))
    _vertex(batch, 20)
    vertices = batch.resolve(INITIAL)
    assert vertices.positions.tolist() == [[float(np.float32(0.1)), 1, x, 1] for x in range(3)] + [
        [10, 0, 0, 1],
        [20, 0, 0, 1],
    ]
    assert vertices.normal.tolist() == [[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [7, 7, 7]]
    assert batch.freeze().last_values() == {"normal": (7.0, 7.0, 7.0)}

"""What a display list's replay and the waiting batches keep from one draw to the next
(batch.Segment.resolve, batch.Vertices.joined, triangles._joined, assembly.batch_triangles):
kept values are the values recomputing them would give, and never stand in for others."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, render_glemu
from test_immediate_mode import INITIAL, _vertex

import glemu
import glemu.core.enums as E
from glemu.primitive import triangles
from glemu.primitive.assembly import batch_triangles
from glemu.vertex import lighting, matrices, stage
from glemu.vertex.batch import ATTRIBUTES, VertexBatch, Vertices


def _segment_normal_after_the_first_vertex():
    batch = VertexBatch()
    _vertex(batch, 0)  # takes the current normal
    batch.add_event("normal", (1.0, 0.0, 0.0))
    _vertex(batch, 1)
    _vertex(batch, 2)
    return batch.freeze()


# -- Segment.resolve -------------------------------------------------------------------------


def test_a_segment_resolves_once_for_the_same_current_values():
    segment = _segment_normal_after_the_first_vertex()
    first = segment.resolve(dict(INITIAL))
    assert segment.resolve(dict(INITIAL)) is first
    assert first.normal.tolist() == [[0, 0, 1], [1, 0, 0], [1, 0, 0]]
    assert first.color.tolist() == [[1, 1, 1, 1]] * 3


@pytest.mark.parametrize(
    "name, value",
    [
        ("normal", (0.0, 1.0, 0.0)),  # taken by the first vertex only
        ("color", (0.5, 0.25, 0.0, 1.0)),  # no event: taken by every vertex
        ("normal", (-0.0, 0.0, 1.0)),  # equal to the initial normal, but another value
    ],
)
def test_other_current_values_resolve_again(name, value):
    segment = _segment_normal_after_the_first_vertex()
    first = segment.resolve(dict(INITIAL))
    other = segment.resolve({**INITIAL, name: value})
    assert other is not first
    column = getattr(other, name)
    assert column[0].tolist() == list(value)
    assert np.signbit(column[0]).tolist() == np.signbit(value).tolist()
    # ... and the values first given are still those of the first call.
    assert first.normal[0].tolist() == [0, 0, 1] and not np.signbit(first.normal[0, 0])
    assert first.color[0].tolist() == [1, 1, 1, 1]


def test_values_given_before_the_first_vertex_do_not_depend_on_the_current_ones():
    batch = VertexBatch()
    batch.add_event("normal", (0.0, 1.0, 0.0))
    _vertex(batch, 0)
    _vertex(batch, 1)
    segment = batch.freeze()
    first = segment.resolve(dict(INITIAL))
    assert segment.resolve({**INITIAL, "normal": (1.0, 0.0, 0.0)}).normal is first.normal
    assert first.normal.tolist() == [[0, 1, 0], [0, 1, 0]]


def test_resolved_values_are_read_only():
    vertices = _segment_normal_after_the_first_vertex().resolve(dict(INITIAL))
    for values in (vertices.color, vertices.normal, vertices.texcoord, vertices.edge_flag):
        with pytest.raises(ValueError):
            values[0, 0] = 2.0


def test_material_changes_resolve_again_for_another_material():
    batch = VertexBatch()
    _vertex(batch, 0)
    change = np.zeros(4 * 17)
    change[0], change[34] = 0.5, 1.0  # front ambient red, given
    batch.add_event("material", tuple(change))
    _vertex(batch, 1)
    segment = batch.freeze()
    before = np.arange(34, dtype=np.float64)
    first = segment.resolve(dict(INITIAL), before)
    assert first.material[:, 0].tolist() == [0.0, 0.5]
    other = segment.resolve(dict(INITIAL), before + 100)
    assert other.material[:, 0].tolist() == [100.0, 0.5]
    assert other.material[:, 1].tolist() == [101.0, 101.0]


# -- Vertices.joined -------------------------------------------------------------------------


def _plain_batch(xs):
    batch = VertexBatch()
    for x in xs:
        batch.add_event("normal", (float(x), 0.0, 0.0))
        _vertex(batch, x)
    return batch.freeze()


def test_joined_constants_stay_constant_and_the_rest_is_c_ordered():
    a = _plain_batch([0, 1]).resolve(dict(INITIAL))
    b = _plain_batch([2]).resolve(dict(INITIAL))
    c = _plain_batch([3]).resolve({**INITIAL, "color": (0.0, 0.0, 0.0, 1.0)})
    same = Vertices.joined([a, b])
    assert same.color.strides[0] == 0 and same.color.tolist() == [[1, 1, 1, 1]] * 3
    assert same.normal.tolist() == [[0, 0, 0], [1, 0, 0], [2, 0, 0]]
    mixed = Vertices.joined([a, b, c])
    assert mixed.color.tolist() == [[1, 1, 1, 1]] * 3 + [[0, 0, 0, 1]]
    for values in (mixed.positions, mixed.color, mixed.normal):
        assert values.flags.c_contiguous
    assert mixed.texcoord.strides[0] == 0  # the same in all three


def _zero_vertices(positions: np.ndarray, **given: np.ndarray) -> Vertices:
    """Vertices at ``positions`` whose attributes are zeros but those ``given``."""
    n = len(positions)
    zeros = {name: np.zeros((n, size)) for name, size in ATTRIBUTES}
    return Vertices(positions=positions, **{**zeros, **given})


def test_constants_viewing_other_rows_of_one_array_are_not_joined_as_one():
    table = np.array([[1.0, 1.0, 1.0, 1.0], [0.0, 0.0, 0.0, 1.0]])
    parts = [
        _zero_vertices(
            np.zeros((2, 4), np.float32),
            color=np.ndarray((2, 4), np.float64, table, 8 * 4 * row, (0, 8)),
        )
        for row in (0, 1)
    ]
    assert Vertices.joined(parts).color[:, 0].tolist() == [1, 1, 0, 0]


def test_positions_from_glvertex_are_float32_and_join_with_float64_ones():
    """Positions are rounded to float32 when frozen, as the vertex stage (and Mesa at the
    call) rounds them; vertex arrays give float64, and joining keeps every value."""
    batch = VertexBatch()
    _vertex(batch, 0.1)
    ours = batch.freeze().resolve(dict(INITIAL))
    assert ours.positions.dtype == np.float32 and ours.positions[0, 0] == np.float32(0.1)
    arrays = _zero_vertices(np.array([[0.1, 0.0, 0.0, 1.0]]), color=np.ones((1, 4)))
    joined = Vertices.joined([ours, arrays])
    assert joined.positions[:, 0].tolist() == [float(np.float32(0.1)), 0.1]


def test_constants_equal_in_value_but_not_in_bits_are_not_joined_as_one():
    a = _plain_batch([0]).resolve({**INITIAL, "color": (0.0, 0.0, 0.0, 1.0)})
    b = _plain_batch([1]).resolve({**INITIAL, "color": (-0.0, 0.0, 0.0, 1.0)})
    joined = Vertices.joined([a, b])
    assert np.signbit(joined.color[:, 0]).tolist() == [False, True]


# -- the waiting batches ------------------------------------------------------------------


@pytest.fixture
def context():
    ctx = glemu.Context(8, 8)
    ctx.make_current()
    return ctx


def _entry(vertices, *materials):
    """A waiting batch: its vertices, under one modelview, split evenly among ``materials``."""
    n = len(vertices)
    spans = [(n // len(materials), material) for material in materials]
    return triangles.TriangleBatches(
        (E.GL_TRIANGLES,), (n,), vertices, spans, np.eye(4), [(n, np.eye(4))], None
    )


def test_the_material_table_has_a_row_per_material_run_or_per_vertex(context):
    a = _plain_batch([0, 1]).resolve(dict(INITIAL))
    b = _plain_batch([2]).resolve(dict(INITIAL))
    red, blue = np.full(34, 1.0), np.full(34, 2.0)
    per_vertex = np.stack([np.full(34, 3.0), np.full(34, 4.0)])
    deferred = [_entry(a, red), _entry(b, red), _entry(a, per_vertex), _entry(b, blue)]
    _, (table, rows) = triangles._joined(context, deferred)
    assert table[:, 0].tolist() == [1.0, 3.0, 4.0, 2.0]
    assert rows.tolist() == [0, 0, 0, 1, 2, 3]
    # A run whose material changed between its primitives: a row per span.
    deferred = [_entry(b, blue), _entry(a, red, blue), _entry(a, per_vertex)]
    _, (table, rows) = triangles._joined(context, deferred)
    assert table[:, 0].tolist() == [2.0, 1.0, 2.0, 3.0, 4.0]
    assert rows.tolist() == [0, 1, 2, 3, 4]


def test_joined_vertices_are_kept_for_the_same_batches_only(context):
    a = _plain_batch([0, 1]).resolve(dict(INITIAL))
    b = _plain_batch([2]).resolve(dict(INITIAL))
    c = _plain_batch([5]).resolve(dict(INITIAL))
    material = np.zeros(34)
    first, _ = triangles._joined(context, [_entry(a, material), _entry(b, material)])
    again, _ = triangles._joined(context, [_entry(a, material), _entry(b, material)])
    assert again is first
    other, _ = triangles._joined(context, [_entry(a, material), _entry(c, material)])
    assert other is not first
    assert other.positions[:, 0].tolist() == [0, 1, 5]
    assert first.positions[:, 0].tolist() == [0, 1, 2]


def test_joined_vertices_of_draws_that_never_repeat_stay_few(context):
    """Immediate mode and vertex arrays make new vertices at every draw: the kept joins
    stay bounded, so that a lookup stays cheap (once a growing list, 13 ms a draw)."""
    material = np.zeros(34)
    for k in range(3 * triangles.MAX_JOINED_DRAWS):
        a = _plain_batch([k]).resolve(dict(INITIAL))
        b = _plain_batch([k + 1]).resolve(dict(INITIAL))
        joined, _ = triangles._joined(context, [_entry(a, material), _entry(b, material)])
        assert joined.positions[:, 0].tolist() == [k, k + 1]
    assert len(context.joined_vertices) == triangles.MAX_JOINED_DRAWS


def test_the_lighting_kernel_gets_writable_arrays():
    """Numba compiles a kernel again for a read-only argument (seconds for a parallel one):
    batches' read-only colors and materials are copied for it. The two cases found: a
    glColor after the first vertex, and lit lines with glMaterial between their vertices."""
    context = glemu.Context(16, 16)
    context.make_current()
    gl = glemu.GL
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(-0.5, -0.5)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(0.5, -0.5)
    gl.glVertex2f(0.0, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(-0.5, 0.2)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2, 0.4, 0.6, 1.0))
    gl.glVertex2f(0.5, 0.2)
    gl.glEnd()
    context.read_rgba()
    signatures = [
        str(argument) for signature in lighting._light_chunks.signatures for argument in signature
    ]
    assert signatures and not any("readonly" in argument for argument in signatures)


def test_batch_triangles_follow_each_batch():
    modes = (E.GL_TRIANGLES, E.GL_QUAD_STRIP, E.GL_TRIANGLE_FAN, E.GL_QUADS, E.GL_QUADS)
    counts = (3, 4, 4, 0, 4)
    tris = batch_triangles(modes, counts, bytes([0, 0, 0, 0, 1]))
    assert tris.tolist() == [
        [0, 1, 2, 2],
        [5, 3, 6, 6],  # the quad strip's (2, 0, 3) and (0, 1, 3) from vertex 3
        [3, 4, 6, 6],
        [7, 8, 9, 9],  # the fan from vertex 7
        [7, 9, 10, 10],
        [11, 12, 14, 14],  # a quad split as clipped ones are: (0, 1, 3), (1, 2, 3)
        [12, 13, 14, 14],
    ]
    with pytest.raises(ValueError):
        tris[0, 0] = 1  # shared by the draws that have these batches


# -- against Mesa --------------------------------------------------------------------------


def _lit_list(gl):
    """Lighting with color material, and a list of two batches whose vertices take the
    current color; the first batch's the current normal, the second's the list's."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    for y in (-0.9, -0.6):
        if y > -0.9:
            gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        gl.glVertex2f(-0.9, y)
        gl.glVertex2f(-0.3, y)
        gl.glVertex2f(-0.9, y + 0.25)
        gl.glVertex2f(-0.3, y + 0.25)
        gl.glEnd()
    gl.glEndList()
    return name


def _frame(gl, name):
    """The list called with one normal and color, another, the first again, then in a
    draw of its own (after glFlush) twice."""
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glLoadIdentity()
    for normal, color in (
        ((1.0, 0.0, 0.2), (0.9, 0.3, 0.1)),
        ((0.0, 1.0, 0.5), (0.2, 0.8, 0.4)),
        ((1.0, 0.0, 0.2), (0.9, 0.3, 0.1)),
    ):
        gl.glNormal3f(*normal)
        gl.glColor3f(*color)
        gl.glCallList(name)
        gl.glTranslatef(0.6, 0.0, 0.0)
    gl.glFlush()
    gl.glTranslatef(-1.8, 0.9, 0.0)
    gl.glCallList(name)
    gl.glTranslatef(0.6, 0.0, 0.0)
    gl.glCallList(name)


def list_under_changing_current_values_one_frame(gl):
    _frame(gl, _lit_list(gl))


def list_under_changing_current_values_three_frames(gl):
    """The frame drawn three times: the later ones from what the first kept."""
    name = _lit_list(gl)
    for _ in range(3):
        _frame(gl, name)


def test_list_under_changing_current_values_matches_mesa(mesa):
    scene = "test_batches:list_under_changing_current_values_three_frames"
    image = assert_matches_mesa(mesa, scene, 64, 64)
    assert image[:, :, :3].any()


def test_a_frame_drawn_again_draws_the_same():
    once = render_glemu("test_batches:list_under_changing_current_values_one_frame", 64, 64)
    again = render_glemu("test_batches:list_under_changing_current_values_three_frames", 64, 64)
    assert np.array_equal(once, again)


# -- the vertex stage's normals ------------------------------------------------------------


@pytest.mark.parametrize("constant", [False, True])
def test_normals_of_several_batches_have_the_bits_of_each_batch_alone(context, constant):
    """Batches a translation apart are transformed together, NORMAL_ROWS at a time; each
    normal keeps the bits of its batch's own product, a constant's (zero strides) too."""
    gl = glemu.GL
    gl.glEnable(gl.GL_NORMALIZE)
    rng = np.random.default_rng(7)
    counts = [stage.NORMAL_ROWS + 5, 3, 1000]
    if constant:
        row = np.array([0.3, -0.7, 1.9])
        normals = np.ndarray((sum(counts), 3), np.float64, row, 0, (0, 8))
    else:
        normals = rng.standard_normal((sum(counts), 3))
    rotation = matrices.rotation(33.0, 0.2, 1.0, 0.5)  # glRotate's factor
    rotated = matrices.multiplied_by(matrices.identity(), rotation, matrices.ROTATION)
    scaled = matrices.scale(rotated, 1.5, 0.5, 2.0)
    modelviews = [scaled, matrices.translate(scaled, 1.0, 2.0, 3.0), rotated]
    firsts = np.cumsum([0] + counts)
    ranges = [(slice(a, b), m) for a, b, m in zip(firsts[:-1], firsts[1:], modelviews, strict=True)]
    together = stage._eye_normals(context, normals, ranges)
    for rows, modelview in ranges:
        inverse = matrices.analysed_inverse(modelview)[:3, :3].astype(np.float64)
        alone = lighting.eye_normals(np.array(normals[rows]), inverse, True, False)
        assert np.array_equal(together[rows].view(np.int64), alone.view(np.int64))


def test_draw_elements_lights_each_shared_vertex_once(monkeypatch):
    """A glDrawElements whose triangles share vertices lights each vertex once (as Mesa
    does), in a display list or not; glDrawArrays, whose vertices never repeat, lights
    them all."""
    import glemu
    import glemu.vertex.lighting as L
    from glemu import GL as gl

    lit = []
    light_vertices = L.light_vertices

    def counting(eye, *args):
        lit.append(len(eye))
        return light_vertices(eye, *args)

    monkeypatch.setattr(L, "light_vertices", counting)
    context = glemu.Context(16, 16)
    context.make_current()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], "f4"))
    quad = np.array([0, 1, 2, 0, 2, 3], np.uint8)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, quad)
    gl.glFinish()
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, quad)
    gl.glEndList()
    gl.glCallList(name)
    gl.glFinish()
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
    gl.glFinish()
    assert lit == [4, 4, 4]
    assert context.read_rgb().min() > 0  # every pixel drawn (lit gray)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glFinish()
    assert lit[-1] == 3


def test_a_listed_draw_takes_the_current_values_of_its_disabled_arrays_at_each_call(
    monkeypatch,
):
    """A glDrawArrays compiled into a list draws with the color current when the list is
    called; called again under the same color it draws the same Vertices (so the pipeline
    keeps their joined vertices), under another color new ones."""
    import glemu
    import glemu.primitive.draw as P
    from glemu import GL as gl

    drawn = []
    defer = P.defer

    def recording(ctx, modes, counts, vertices, *args, **kwargs):
        drawn.append(vertices)
        return defer(ctx, modes, counts, vertices, *args, **kwargs)

    context = glemu.Context(8, 8)
    context.make_current()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], "f4"))
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glEndList()
    monkeypatch.setattr(P, "defer", recording)
    images = []
    for color in ((1.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        gl.glColor3f(*color)
        gl.glCallList(name)
        images.append(context.read_rgb())
    assert [tuple(image[4, 4]) for image in images] == [(255, 0, 0), (255, 0, 0), (0, 255, 0)]
    assert drawn[0] is drawn[1] and drawn[2] is not drawn[1]

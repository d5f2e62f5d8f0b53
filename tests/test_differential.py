"""The differential tester (tests/differential): glemu and Mesa on the same call sequences.

The campaign runs 2,000 sequences of 50 calls with a fixed seed; every difference must be
explained by an entry of conformance/mesa_deviations.toml (known deviations are counted and
printed). A longer run: ``python3 -m tests.differential --sequences 20000 --seed 1``.
"""

from __future__ import annotations

import pytest
from differential import generator, runner
from differential.campaign import Differ, run_campaign
from differential.deviations import PAGE, load, page
from differential.program import program
from differential.shrink import shrink
from differential.tracking import scopes
from differential.values import Data

import glemu.api.queries as queries
from glemu.core import enums as E
from glemu.reference.mesa import MesaRenderer, MesaUnavailable

CI_SEQUENCES, CI_CALLS, CI_SEED = 2000, 50, 20240


@pytest.fixture
def mesa_unchecked():
    """Mesa with PyOpenGL's error checking off, as the tester needs it; one per test, as a
    sequence that crashes Mesa makes the Differ close this renderer and start another."""
    try:
        renderer = MesaRenderer(error_checking=False)
    except MesaUnavailable as exc:
        pytest.fail(f"Mesa is needed as the reference renderer: {exc}")
    yield renderer
    renderer.close()


def test_campaign_has_no_unexplained_mismatch(mesa_unchecked):
    report = run_campaign(mesa_unchecked, CI_SEQUENCES, CI_CALLS, CI_SEED)
    print("\n" + report.summary())
    for mismatch in report.unexplained:
        if mismatch.count:
            print(mismatch.program())
    for calls in report.mesa_crashes:  # Mesa bugs to keep out of the generator
        print("# crashes Mesa:\n" + program(calls))
    assert report.sequences == CI_SEQUENCES and report.calls == CI_SEQUENCES * CI_CALLS
    assert not report.unexplained, report.summary()


def test_every_state_value_is_queried_through_all_four_getters():
    """Each pname of queries.STATE is drawn by the generator with each getter, and the
    snapshot ending every sequence reads each as an integer and as a double."""
    getters = ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev")
    drawn = {
        (name, int(args[0]))
        for calls in generator.generate(CI_SEED, CI_SEQUENCES, CI_CALLS)
        for name, args in calls
        if name in getters
    }
    snapshot = {(name, int(args[0])) for name, args in runner.snapshot_calls() if name in getters}
    wanted = {(g, p) for g in getters for p in queries.STATE}
    print(f"\n{len(queries.STATE)} pnames: " + ", ".join(sorted(map(str, generator.PNAMES))))
    assert not wanted - drawn, f"never drawn: {sorted(wanted - drawn)}"
    assert snapshot == {(g, p) for g in runner.SNAPSHOT_GETTERS for p in queries.STATE}


def test_the_tester_finds_and_shrinks_a_planted_bug(mesa_unchecked, monkeypatch):
    """A wrong line width (once it is not 1) is found, and the sequence is shrunk to the
    one call that shows it."""
    _, kind = queries.STATE[queries.E.GL_LINE_WIDTH]
    wrong = lambda ctx: (ctx.line.width * (1 if ctx.line.width == 1.0 else 2),)  # noqa: E731
    monkeypatch.setitem(queries.STATE, queries.E.GL_LINE_WIDTH, (wrong, kind))
    differ = Differ(mesa_unchecked, deviations=[])
    # Without the known deviations the sequence must agree but for the planted bug: the
    # scalar glMaterial calls (scalar-material-vector-parameter) and the pointers of
    # negative stride (negative-stride-stored) go too.
    dropped = ("glLineWidth", "glMaterialf", "glMateriali")
    calls = [
        (name, args)
        for name, args in generator.generate(6, 1, 40)[0]
        if name not in dropped and not (name.endswith("Pointer") and args[-2] < 0)
    ]
    calls.insert(_outside_begin_and_lists(calls), ("glLineWidth", (3.0,)))
    assert differ.mismatches([calls]) != [None]
    mismatch = differ.minimal(calls)
    assert mismatch.calls == [("glLineWidth", (3.0,))]
    name, args = (runner.PROLOGUE + mismatch.calls + runner.EPILOGUE)[mismatch.index]
    assert args == (queries.E.GL_LINE_WIDTH,) and name != "glGetBooleanv"
    assert "GL.glLineWidth(3.0)" in mismatch.program()


def _outside_begin_and_lists(calls: list) -> int:
    """The place nearest the middle of ``calls`` where no glBegin is open and no list is
    being compiled (where a command takes effect), counting as Mesa does: a glBegin
    refused inside another opens none."""
    places, inside, compiling = [], False, False
    for index, (name, _) in enumerate(calls):
        if not inside and not compiling:
            places.append(index)
        if name == "glBegin":
            inside = True
        elif name == "glEnd":
            inside = False
        elif name == "glNewList" and not inside:
            compiling = True
        elif name == "glEndList" and not inside:
            compiling = False
    return min(places, key=lambda index: abs(index - len(calls) // 2))


def test_shrink_finds_a_minimal_subsequence():
    calls = [("glPushMatrix", ())] * 5 + [("glLineWidth", (2.5,))] + [("glPopMatrix", ())] * 9
    needs = lambda c: ("glLineWidth", (2.5,)) in c or ("glLineWidth", (1.0,)) in c  # noqa: E731
    assert shrink(calls, lambda cs: [needs(c) for c in cs]) == [("glLineWidth", (1.0,))]


def test_generated_sequences_are_safe_for_mesa():
    for calls in generator.generate(3, 300, CI_CALLS):
        assert generator.is_safe(calls)
    # A list calling itself, and a list call inside a glBegin being compiled (Mesa crashes).
    assert not generator.is_safe([("glNewList", (2, 0x1300)), ("glCallList", (2,))])
    inside = [("glNewList", (2, 0x1300)), ("glBegin", (0,)), ("glCallList", (3,))]
    assert not generator.is_safe(inside)
    assert generator.is_safe([("glNewList", (2, 0x1300)), ("glCallList", (3,))])
    # An attribute first given after a vertex, in a list that has called a list (Mesa
    # crashes at the attribute).
    primitive = [("glBegin", (7,)), ("glVertex4s", (0, 0, 1, 1)), ("glNormal3i", (1, 0, 0))]
    assert not generator.is_safe([("glNewList", (1, 0x1301)), ("glCallList", (6,)), *primitive])
    assert generator.is_safe([("glNewList", (1, 0x1301)), *primitive])
    wider = [("glBegin", (4,)), ("glVertex2d", (1, 0)), ("glVertex4f", (1, 0, 0.5, 0))]
    assert not generator.is_safe([("glNewList", (1, 0x1301)), ("glCallList", (3,)), *wider])
    narrower = [wider[0], wider[2], wider[1]]
    assert generator.is_safe([("glNewList", (1, 0x1301)), ("glCallList", (3,)), *narrower])


def test_draws_from_buffers_are_safe_only_within_what_the_tester_knows():
    """A draw reads a buffer only right after a buffer block's data (all within it); a
    pointer given while a buffer is bound, a deleted buffer or client indices while an
    element array buffer is bound keep draws out until every array is client memory again."""
    array, element = 0x8892, 0x8893
    block = [
        ("glBindBuffer", (array, 1)),
        ("glBufferData", (array, generator.BUFFER_BYTES, None, 0x88E4)),
        ("glVertexPointer", (3, 0x1406, 16, generator.Offset(8))),
        ("glDrawArrays", (4, 0, 3)),
    ]
    assert generator.is_safe(block)
    assert not generator.is_safe([block[0], block[2], block[3]])  # a buffer of any size
    assert not generator.is_safe([*block[:3], ("glDeleteBuffers", (1, (1,))), block[3]])
    client = ("glVertexPointer", (3, 0x1406, 0, generator.Pattern("float32", 64, 0)))
    assert not generator.is_safe([block[0], client, block[3]])  # its address as an offset
    elements = [("glBindBuffer", (element, 3)), ("glDrawElements", (4, 3, 0x1405, (0, 1, 2)))]
    assert not generator.is_safe(elements)
    restored = [*block, ("glBindBuffer", (array, 0)), ("glBindBuffer", (element, 0))]
    assert generator.is_safe([*restored, *generator.PROLOGUE, ("glDrawArrays", (4, 0, 3))])
    assert not generator.is_safe([*restored, ("glDrawArrays", (4, 0, 3))])
    for calls in generator.generate(5, 200, CI_CALLS):
        assert generator.is_safe(calls)


def test_deviation_page_is_generated_from_the_list():
    deviations = load()
    assert len({d.id for d in deviations}) == len(deviations)
    assert PAGE.read_text() == page(deviations), "run python3 -m tests.differential --write-page"


def test_scopes_follow_the_list_being_compiled():
    """list_mode: a glNewList inside glBegin/glEnd, while a list is compiled, or with a bad
    name or mode starts no list (the long run's seed 11 took the first for a
    GL_COMPILE list, so that a GL_COMPILE_AND_EXECUTE list after it went unseen)."""
    ce, compile_only = E.GL_COMPILE_AND_EXECUTE, E.GL_COMPILE
    calls = [
        ("glBegin", (E.GL_LINE_STRIP,)),
        ("glNewList", (1, compile_only)),  # an error: inside glBegin/glEnd
        ("glEnd", ()),
        ("glNewList", (1, ce)),
        ("glNewList", (2, compile_only)),  # an error: a list is being compiled
        ("glEndList", ()),
        ("glNewList", (0, ce)),  # an error: list name 0
        ("glNewList", (3, 0x1234)),  # an error: a bad mode
        ("glNewList", (3, compile_only)),
        ("glBegin", (0,)),
    ]
    modes = [scope["list_mode"] for scope in scopes(calls)]
    assert modes == [0, 0, 0, 0, ce, ce, 0, 0, 0, compile_only]


def _grows(calls: list) -> list[int]:
    return [i for i, scope in enumerate(scopes(calls)) if scope["grows_list_format"]]


def test_scopes_see_the_saved_vertex_format_grow():
    """grows_list_format, as vbo_save's upgrade_vertex wraps a primitive (each case
    measured on Mesa 22.3: an error at glEndList or not)."""
    new_list = ("glNewList", (1, E.GL_COMPILE_AND_EXECUTE))
    begin, end = ("glBegin", (E.GL_LINES,)), ("glEnd", ())
    v2, v3 = ("glVertex2f", (0, 0)), ("glVertex3f", (0, 0, 1))
    c3, c4 = ("glColor3f", (1, 0, 0)), ("glColor4f", (0, 1, 0, 1))
    assert _grows([new_list, begin, v2, v3, end]) == [3]
    assert _grows([new_list, begin, v3, v2, end]) == []
    assert _grows([new_list, begin, v2, c3, v2, end]) == [3]
    assert _grows([new_list, begin, c3, v2, c3, v2, end]) == []
    assert _grows([new_list, begin, c3, v2, c4, v2, end]) == [4]
    # The vertices of an earlier primitive are still stored; any other command compiled
    # outside a primitive flushes them and empties the format, a glColor too.
    assert _grows([new_list, begin, v2, end, begin, v3, end]) == [5]
    assert _grows([new_list, begin, v2, end, ("glLineWidth", (2,)), begin, v3, end]) == []
    assert _grows([new_list, begin, v2, end, c3, begin, v2, v2, end]) == []
    assert _grows([new_list, begin, v2, end, c3, begin, v2, c3, end]) == [7]
    assert _grows([new_list, c3, begin, v2, c3, end]) == [4]
    assert _grows([new_list, c3, begin, c3, v2, c3, end]) == []
    # glArrayElement gives the enabled arrays (the prologue's pointers have 4 components).
    arrays = [("glEnableClientState", (E.GL_VERTEX_ARRAY,)), new_list, begin, v2]
    assert _grows([*arrays, ("glArrayElement", (0,)), end]) == [4]
    # An empty glPopClientAttrib changes nothing: glArrayElement gives no vertex here.
    pop = ("glPopClientAttrib", ())
    v4 = ("glVertex4i", (0, 0, 0, 1))
    assert _grows([pop, new_list, begin, ("glArrayElement", (0,)), v2, v4, end]) == [5]
    # A draw is a primitive of glArrayElement calls.
    draw, no_draw = ("glDrawArrays", (E.GL_POINTS, 0, 1)), ("glDrawArrays", (E.GL_POINTS, 0, 0))
    assert _grows([*arrays, end, draw, draw]) == [5]
    assert _grows([*arrays, end, no_draw]) == []
    assert _grows([arrays[0], new_list, draw, draw]) == []


# Sequences measured on Mesa 22.3 for the entries settled in session 4: each listed one
# differs from glemu and is explained by its entry alone; each near miss agrees.
_CE = ("glNewList", (1, E.GL_COMPILE_AND_EXECUTE))
_END_LIST, _BEGIN, _END = ("glEndList", ()), ("glBegin", (E.GL_LINES,)), ("glEnd", ())
_V2, _V3 = ("glVertex2f", (0.5, 0.25)), ("glVertex3f", (0.5, 0.25, 0.125))
_C3, _C4 = ("glColor3f", (0.5, 0, 0)), ("glColor4f", (0, 0.5, 0, 0.5))
_NORMALS = ("glEnableClientState", (E.GL_NORMAL_ARRAY,))
_VERTICES = ("glEnableClientState", (E.GL_VERTEX_ARRAY,))
_NORMAL = ("glGetFloatv", (E.GL_CURRENT_NORMAL,))
_AMBIENT = ("glMaterialfv", (E.GL_FRONT, E.GL_AMBIENT, (0.0, 0.0, 0.0, 0.0)))
_TRACK = ("glEnable", (E.GL_COLOR_MATERIAL,))
_READ_AMBIENT = ("glGetMaterialfv", (E.GL_FRONT, E.GL_AMBIENT))
_READ_COLOR = ("glGetFloatv", (E.GL_CURRENT_COLOR,))
_BACK_AMBIENT_AND_DIFFUSE = ("glMaterialfv", (E.GL_BACK, E.GL_AMBIENT_AND_DIFFUSE, (0, 0, 0, 0)))
_READ_BACK_AMBIENT = ("glGetMaterialfv", (E.GL_BACK, E.GL_AMBIENT))
_LATER_AMBIENT = ("glMaterialfv", (E.GL_FRONT, E.GL_AMBIENT, (0.75, 0.5, 0.25, 1.0)))
_AMBIENT_AND_DIFFUSE = ("glMaterialiv", (E.GL_FRONT, E.GL_AMBIENT_AND_DIFFUSE, (64, 128, 1, 129)))
_LOOP = ("glDrawArrays", (E.GL_LINE_LOOP, 0, 1))
_POINTS = ("glDrawArrays", (E.GL_POINTS, 0, 3))
_COMPILE = ("glNewList", (1, E.GL_COMPILE))
# Refused before vbo_save flushes its vertices, or after (the shininess).
_BAD_FACE = ("glMaterialfv", (0, E.GL_AMBIENT, (1.0, 1.0, 1.0, 1.0)))
_BAD_PNAME = ("glMaterialfv", (E.GL_FRONT, 0x1234, (1.0, 1.0, 1.0, 1.0)))
_BAD_BEGIN = ("glBegin", (0x77,))
_BAD_DRAW = ("glDrawArrays", (0x77, 0, 1))
_BAD_SHININESS = ("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, 500.0))
_REFUSED = (_BAD_FACE, _BAD_PNAME, _BAD_BEGIN, _BAD_DRAW)
_SEED_11 = [  # the long run's unexplained sequence
    ("glBegin", (E.GL_LINE_STRIP,)),
    ("glNewList", (1, E.GL_COMPILE)),
    ("glEnd", ()),
    _CE,
    ("glBegin", (E.GL_POLYGON,)),
    ("glVertex3f", (0, 0, 0)),
    ("glVertex4f", (0, 0, 0, 0)),
    ("glEnd", ()),
    _END_LIST,
]
_EVAL_COLOR = (
    ("glMap1f", (E.GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, Data("float32", (0, 1, 0, 1, 0, 0, 1, 1)))),
    ("glEnable", (E.GL_MAP1_COLOR_4,)),
)
_EVAL_VERTEX = ("glEnable", (E.GL_MAP1_VERTEX_3,))  # the initial map: the origin
_EVAL, _FOG = ("glEvalCoord1f", (0.5,)), ("glFogf", (E.GL_FOG_DENSITY, 0.5))
_POINT_BEGIN = ("glBegin", (E.GL_POINTS,))
SETTLED = {
    "compile-and-execute-primitive-format-grows": (
        [
            _SEED_11,
            [_CE, _BEGIN, _V2, _V3, _END, _END_LIST],
            [_CE, _BEGIN, _C3, _V2, _C4, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _V2, _END, _BEGIN, _C3, _V2, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _V3, _END, ("glLineWidth", (2,)), _END_LIST],
            [_CE, _C3, _BEGIN, _V2, _C3, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _END, _C3, _BEGIN, _V2, _C3, _END, _END_LIST],
            [_VERTICES, _CE, _BEGIN, _V2, _END, _POINTS, ("glLineWidth", (2,)), _END_LIST],
            # The long run's (seed 11): a bad glMaterial (or glBegin, or draw) between.
            *([_CE, _BEGIN, _V2, _END, bad, _BEGIN, _V3, _END, _END_LIST] for bad in _REFUSED),
        ],
        [
            [_CE, _BEGIN, _V3, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _C3, _V2, _C3, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _V2, _END, _C3, _BEGIN, _V2, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _END, ("glLineWidth", (2,)), _BEGIN, _V3, _END, _END_LIST],
            [("glNewList", (1, E.GL_COMPILE)), _BEGIN, _V2, _V3, _END, _END_LIST],
            [_CE, _C3, _BEGIN, _C3, _V2, _C3, _V2, _END, _END_LIST],
            [_CE, _BEGIN, _V2, _V2, _END, _C3, _BEGIN, _V2, _V2, _END, _END_LIST],
            [_VERTICES, _CE, _POINTS, _POINTS, ("glLineWidth", (2,)), _END_LIST],
            [_VERTICES, _CE, _BEGIN, _V2, _END, ("glLineWidth", (2,)), _POINTS, _END_LIST],
            [_CE, _BEGIN, _V2, _END, _BAD_SHININESS, _BEGIN, _V3, _END, _END_LIST],
        ],
    ),
    "compile-and-execute-line-loop-without-vertex": (
        [
            [_CE, ("glBegin", (E.GL_LINE_LOOP,)), _C4, _END, _END_LIST],
            [_NORMALS, _CE, _LOOP, _END_LIST, _NORMAL],
            [_CE, _NORMALS, ("glDrawArrays", (E.GL_LINE_LOOP, 0, 3)), _END_LIST],
            [
                _NORMALS,
                _CE,
                ("glDrawElements", (2, 3, E.GL_UNSIGNED_BYTE, Data("uint8", (2, 1, 0)))),
                _END_LIST,
            ],
        ],
        [
            [_NORMALS, _VERTICES, _CE, _LOOP, _END_LIST],
            [_NORMALS, _CE, ("glDrawArrays", (E.GL_LINE_STRIP, 0, 2)), _END_LIST],
            [_NORMALS, _CE, ("glDrawArrays", (E.GL_POINTS, 2, 3)), _END_LIST],
            [_NORMALS, _LOOP, _NORMAL],
            [_CE, ("glBegin", (E.GL_LINE_STRIP,)), _C4, _END, _END_LIST],
            [_CE, ("glBegin", (E.GL_LINE_LOOP,)), _C4, _V2, _END, _END_LIST],
        ],
    ),
    "compile-and-execute-draw-without-vertex-array": (
        [[_CE, _NORMALS, ("glDrawArrays", (E.GL_TRIANGLES, 0, 1)), _BEGIN, _V2, _END, _END_LIST]],
        [
            [_CE, _NORMALS, ("glDrawArrays", (E.GL_TRIANGLES, 0, 1)), _END_LIST],
            [_CE, _NORMALS, _VERTICES, ("glDrawArrays", (E.GL_TRIANGLES, 0, 1)), _END_LIST],
        ],
    ),
    "draw-inside-list-primitive": (
        [
            [_CE, ("glBegin", (E.GL_QUADS,)), _POINTS, ("glLineWidth", (2,)), _END, _END_LIST],
            [_COMPILE, ("glBegin", (E.GL_QUADS,)), _POINTS, ("glLineWidth", (2,)), _END]
            + [_END_LIST, ("glCallList", (1,))],
            [
                _CE,
                _BEGIN,
                ("glDrawElements", (E.GL_LINES, 0, E.GL_UNSIGNED_BYTE, Data("uint8", (0,)))),
            ]
            + [("glDepthMask", (0,)), _END, _END_LIST],
        ],
        [
            [_CE, ("glBegin", (E.GL_QUADS,)), ("glLineWidth", (2,)), _END, _END_LIST],
            [_CE, ("glBegin", (E.GL_QUADS,)), _END, _POINTS, ("glLineWidth", (2,)), _END_LIST],
        ],
    ),
    "compile-and-execute-material-before-its-primitives": (
        [
            [_CE, ("glBegin", (E.GL_POINTS,)), _AMBIENT, _V2, _END, _LATER_AMBIENT]
            + [_END_LIST, _READ_AMBIENT],
            # The long run's (seed 11): a term of both faces, read as the front diffuse.
            [_CE, ("glBegin", (E.GL_TRIANGLE_FAN,)), _AMBIENT_AND_DIFFUSE, _V2, _END]
            + [("glMaterialfv", (E.GL_FRONT_AND_BACK, E.GL_DIFFUSE, (0.0, 0.0, 0.0, 0.0)))]
            + [_END_LIST, ("glGetMaterialfv", (E.GL_FRONT, E.GL_DIFFUSE))],
        ],
        [
            [_CE, ("glBegin", (E.GL_POINTS,)), _AMBIENT, _V2, _END, ("glLineWidth", (2,))]
            + [_LATER_AMBIENT, _END_LIST, _READ_AMBIENT],
            [_CE, ("glBegin", (E.GL_POINTS,)), _AMBIENT, _V2, _END]
            + [("glMaterialfv", (E.GL_BACK, E.GL_AMBIENT, (0.75, 0.5, 0.25, 1.0)))]
            + [_END_LIST, _READ_AMBIENT, ("glGetMaterialfv", (E.GL_BACK, E.GL_AMBIENT))],
            [_COMPILE, ("glBegin", (E.GL_POINTS,)), _AMBIENT, _V2, _END, _LATER_AMBIENT]
            + [_END_LIST, ("glCallList", (1,)), _READ_AMBIENT],
        ],
    ),
    "color3-after-color4-twice-keeps-alpha": (
        [
            [_C4, _C3, ("glColor4f", (0, 0, 0, 0.5)), _C3, _READ_COLOR],
            [_C4, _C3, _C4, _READ_COLOR, _C3, _READ_COLOR],
        ],
        [
            [_C4, _C3, _READ_COLOR],
            [_C3, _C4, _C3, _READ_COLOR],
            [_C4, _C3, _C4, _BEGIN, _END, _C3, _READ_COLOR],
        ],
    ),
    "evaluated-attribute-changes-current": (
        [
            [*_EVAL_COLOR, _EVAL_VERTEX, _POINT_BEGIN, _EVAL, _END, _FOG, _READ_COLOR],
            [*_EVAL_COLOR, _EVAL_VERTEX, _C3, _POINT_BEGIN, _EVAL, _END, _FOG, _READ_COLOR],
        ],
        [
            [_EVAL_VERTEX, _POINT_BEGIN, _EVAL, _END, _FOG, _READ_COLOR],
        ],
    ),
}

# Sequences of entries glemu now follows Mesa in (they differed while glemu kept the
# specification's values): listed ones and near misses, all agree with Mesa.
_BACK_DIFFUSE = ("glMaterialfv", (E.GL_BACK, E.GL_DIFFUSE, (0.5, 0.5, 0.5, 0.5)))
FOLLOWED = {
    "color-material-change-with-pending-color": (
        [[_TRACK, ("glColor4f", (0, 0, 0, 0)), ("glColorMaterial", (E.GL_BACK, E.GL_SPECULAR))]],
        [
            [_TRACK, ("glColor4f", (0, 0, 0, 0)), _BEGIN, _END]
            + [("glColorMaterial", (E.GL_BACK, E.GL_SPECULAR))],
            [("glColor4f", (0, 0, 0, 0)), ("glColorMaterial", (E.GL_BACK, E.GL_SPECULAR))],
        ],
    ),
    "color-material-enable-after-material": (
        [
            [_AMBIENT, _TRACK, _READ_AMBIENT],
            [_AMBIENT, _TRACK, ("glDisable", (E.GL_COLOR_MATERIAL,)), _READ_AMBIENT],
            [_AMBIENT, _C3, ("glLineWidth", (2,)), _TRACK, _BEGIN, _END, _READ_AMBIENT],
            [_CE, _AMBIENT, _TRACK, _END_LIST, _READ_AMBIENT],
            [
                ("glColorMaterial", (E.GL_FRONT, E.GL_SPECULAR)),
                ("glMaterialfv", (E.GL_FRONT, E.GL_SPECULAR, (0, 0.5, 0, 0))),
                _TRACK,
                ("glGetMaterialfv", (E.GL_FRONT, E.GL_SPECULAR)),
            ],
        ],
        [
            [_AMBIENT, _BEGIN, _END, _TRACK, _READ_AMBIENT],
            [_AMBIENT, _READ_AMBIENT, _TRACK, _READ_AMBIENT],
            [_AMBIENT, ("glGetFloatv", (E.GL_CURRENT_COLOR,)), _TRACK, _READ_AMBIENT],
            [_AMBIENT, ("glCallList", (0,)), _TRACK, _READ_AMBIENT],
            [_AMBIENT, ("glColorMaterial", (E.GL_FRONT, E.GL_EMISSION)), _TRACK, _READ_AMBIENT],
            [_BEGIN, _AMBIENT, _V2, _END, _TRACK, _READ_AMBIENT],
            [_AMBIENT, _BEGIN, _TRACK, _END, _READ_AMBIENT],
        ],
    ),
    "list-primitive-material-of-a-tracked-term": (
        [
            [_TRACK, _CE, ("glBegin", (E.GL_QUADS,)), _BACK_AMBIENT_AND_DIFFUSE, _V2, _END]
            + [_END_LIST, _READ_BACK_AMBIENT],
            [_TRACK, _COMPILE, ("glBegin", (E.GL_QUADS,)), _BACK_AMBIENT_AND_DIFFUSE, _V2]
            + [_END, _END_LIST, ("glCallList", (1,)), _READ_BACK_AMBIENT],
        ],
        [
            [_TRACK, _CE, _BACK_AMBIENT_AND_DIFFUSE, ("glBegin", (E.GL_QUADS,)), _V2, _END]
            + [_END_LIST, _READ_BACK_AMBIENT],
            [_TRACK, _CE, ("glBegin", (E.GL_QUADS,))]
            + [("glMaterialfv", (E.GL_BACK, E.GL_SPECULAR, (0.5, 0.0, 0.0, 0.0))), _V2, _END]
            + [_END_LIST, ("glGetMaterialfv", (E.GL_BACK, E.GL_SPECULAR))],
        ],
    ),
    "pop-lighting-keeps-later-materials": (
        [
            [("glPushAttrib", (E.GL_LIGHTING_BIT,)), _BACK_DIFFUSE, ("glPopAttrib", ())]
            + [("glGetMaterialfv", (E.GL_BACK, E.GL_DIFFUSE))],
        ],
        [],
    ),
}


@pytest.mark.parametrize("entry", sorted(FOLLOWED))
def test_entries_glemu_follows_now_agree_with_mesa(mesa_unchecked, entry):
    listed, near_misses = FOLLOWED[entry]
    sequences = listed + near_misses
    assert Differ(mesa_unchecked).mismatches(sequences) == [None] * len(sequences)
    assert next(d for d in load() if d.id == entry).follows == "mesa"


@pytest.mark.parametrize("entry", sorted(SETTLED))
def test_settled_entries_explain_what_they_list_and_no_more(mesa_unchecked, entry):
    listed, near_misses = SETTLED[entry]
    differ = Differ(mesa_unchecked)
    indices = differ.mismatches(listed + near_misses)
    assert None not in indices[: len(listed)], "a listed sequence agrees with Mesa"
    assert indices[len(listed) :] == [None] * len(near_misses), "a near miss differs"
    for calls, (ids, _, left) in zip(
        listed, differ.explain(list(zip(listed, indices, strict=False))), strict=True
    ):
        # A glCallList also meets list-primitive-without-vertex-current-color.
        calls_a_list = any(name == "glCallList" for name, _ in calls)
        assert entry in ids and left is None and (calls_a_list or ids == [entry])
    for calls in near_misses:
        index = len(runner.PROLOGUE) + len(calls) - 1
        assert entry not in [d.id for d in differ.triggered(calls, index)]


def test_a_growing_format_only_adds_the_error(mesa_unchecked):
    """compile-and-execute-primitive-format-grows: everything but the error at the flush
    (the glEndList, or the command compiled after the primitive) is observed as glemu
    observes it: the image drawn and every state value."""
    listed, _ = SETTLED["compile-and-execute-primitive-format-grows"]
    # A bad glBegin's error is read at the next glEnd, which Mesa executes inside the
    # wrapped primitive (glGetError returns 0 there): that sequence differs there too.
    listed = [calls for calls in listed if _BAD_BEGIN not in calls]
    for calls, (ours, theirs) in zip(listed, Differ(mesa_unchecked).observe(listed), strict=True):
        differing = [
            i
            for i, (a, b) in enumerate(zip(ours, theirs, strict=True))
            if runner.first_mismatch([a], [b]) is not None
        ]
        assert len(differing) == 1
        (flush,) = differing
        # The first command compiled after the primitive, or glEndList.
        first_after = next(i for i, c in enumerate(calls) if c[0] in ("glLineWidth", "glEndList"))
        assert flush == len(runner.PROLOGUE) + first_after
        assert ours[flush][0] == E.GL_NO_ERROR and theirs[flush][0] == E.GL_INVALID_OPERATION

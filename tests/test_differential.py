"""The differential tester (tests/differential): glemu and Mesa on the same call sequences.

The campaign runs 2,000 sequences of 50 calls with a fixed seed; every difference must be
explained by an entry of conformance/mesa_deviations.toml (known deviations are counted and
printed). A longer run: ``python3 -m tests.differential --sequences 20000 --seed 1``.
"""

from __future__ import annotations

import pytest
from differential import generator, runner
from differential.campaign import Differ, run_campaign
from differential.deviations import PAGE, list_modes, load, page
from differential.program import program
from differential.shrink import shrink

import glemu.api.queries as queries
from glemu.mesa import MesaRenderer, MesaUnavailable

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
    calls = [c for c in generator.generate(5, 1, 40)[0] if c[0] != "glLineWidth"]
    calls.insert(len(calls) // 2, ("glLineWidth", (3.0,)))
    assert differ.mismatches([calls]) != [None]
    mismatch = differ.minimal(calls)
    assert mismatch.calls == [("glLineWidth", (3.0,))]
    name, args = (runner.PROLOGUE + mismatch.calls + runner.EPILOGUE)[mismatch.index]
    assert args == (queries.E.GL_LINE_WIDTH,) and name != "glGetBooleanv"
    assert "GL.glLineWidth(3.0)" in mismatch.program()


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


def test_deviation_page_is_generated_from_the_list():
    deviations = load()
    assert len({d.id for d in deviations}) == len(deviations)
    assert PAGE.read_text() == page(deviations), "run python3 -m tests.differential --write-page"


def test_conditions_see_the_mode_of_the_list_being_compiled():
    """A glBegin is attributed to compile-and-execute-primitive-format-grows only while a
    GL_COMPILE_AND_EXECUTE list is being compiled."""
    compile_and_execute, compile_only = 0x1301, 0x1300
    calls = [
        ("glBegin", (0,)),
        ("glNewList", (1, compile_and_execute)),
        ("glBegin", (0,)),
        ("glNewList", (2, compile_only)),  # an error: a list is being compiled
        ("glEndList", ()),
        ("glNewList", (0, compile_and_execute)),  # an error: list name 0
        ("glBegin", (0,)),
        ("glNewList", (3, compile_only)),
        ("glBegin", (0,)),
    ]
    modes = list_modes(calls)
    ce = compile_and_execute
    assert modes == [0, 0, ce, ce, ce, 0, 0, 0, compile_only]
    (entry,) = [d for d in load() if d.id == "compile-and-execute-primitive-format-grows"]
    matched = [i for i, (c, m) in enumerate(zip(calls, modes, strict=True)) if entry.matches(c, m)]
    assert matched == [2]

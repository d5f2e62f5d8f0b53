"""An exception raised inside glemu's code (Ctrl-C's KeyboardInterrupt, or any other) leaves
the context consistent: not inside glBegin unless the program is, nothing half-recorded, the
next calls work, and the next frame is the one a fresh context draws (ARCHITECTURE.md,
"Exceptions inside glemu")."""

from __future__ import annotations

import _thread
import functools
import gc
import math
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from test_contexts_and_threads import STRIPS

import glemu
import glemu.GL as gl
import glemu.GLU as glu
from glemu.core.errors import GLError
from glemu.primitive.runs import ImmediateRun

SIZE = 40
GLEMU = str(Path(glemu.__file__).parent)


def setup() -> dict:
    """Lights, and a display list drawing a sphere."""
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    sphere = gl.glGenLists(1)
    quadric = glu.gluNewQuadric()
    gl.glNewList(sphere, gl.GL_COMPILE)
    glu.gluSphere(quadric, 0.6, 10, 8)
    gl.glEndList()
    glu.gluDeleteQuadric(quadric)
    return {"sphere": sphere}


def draw_frame(index: int, data: dict) -> None:
    """A lit frame written as a careful legacy program writes it: every glBegin closed by a
    ``finally``, and every state the frame draws with set in the frame (but the lights and
    the list), so that an interrupted frame leaves nothing of its own behind."""
    gl.glClearColor(0.1, 0.1, 0.2, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for item in range(2):
        gl.glEnable(gl.GL_LIGHTING)
        gl.glLoadIdentity()
        gl.glTranslatef(1.1 * item - 0.5, 0.2, -5.0)
        gl.glRotatef(29.0 * index + 40.0 * item, 0.3, 1.0, 0.2)
        diffuse = (0.4 + 0.3 * item, 0.6, 0.4, 1)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, diffuse)
        for strip in STRIPS[::2]:
            gl.glBegin(gl.GL_QUAD_STRIP)
            try:
                for x, y, z in strip:
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(x, y, z)
            finally:
                gl.glEnd()
        gl.glLoadIdentity()
        gl.glTranslatef(-0.8, -0.6 + 0.4 * item, -4.0)
        gl.glCallList(data["sphere"])
        gl.glDisable(gl.GL_LIGHTING)
        gl.glBegin(gl.GL_LINE_STRIP)
        try:
            for step in range(12):
                gl.glColor3f(step / 12, 0.5, 1 - step / 12)
                gl.glVertex3f(step / 6 - 1, 0.3 * ((step + index) % 3) - 0.5, -1.5)
        finally:
            gl.glEnd()
    gl.glFinish()


# A long immediate-mode frame: strips of a few hundred vertices one after the other (one
# run of batches, as a gluSphere's stacks), each vertex with a color and a normal, and the
# display list after them.
STRIPS_LONG = [
    [(math.cos(0.05 * k + s), math.sin(0.05 * k + s), 0.3 * (k % 2) - 0.15) for k in range(160)]
    for s in range(40)
]


def long_frame(index: int, data: dict) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.5, 1.5, -1.5, 1.5, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    for item in range(2):
        gl.glLoadIdentity()
        gl.glRotatef(13.0 * index + 90.0 * item, 0.2, 0.3, 1.0)
        for strip in STRIPS_LONG:
            gl.glBegin(gl.GL_TRIANGLE_STRIP)
            try:
                for k, (x, y, z) in enumerate(strip):
                    gl.glColor3f(0.3 + 0.2 * item, k / 160, 0.5)
                    gl.glNormal3f(x, y, 1.0)
                    gl.glVertex3f(x * 0.9, y * 0.9, z)
            finally:
                gl.glEnd()
        gl.glCallList(data["sphere"])
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glFinish()


@functools.cache
def fresh_frame(index: int, draw=draw_frame) -> np.ndarray:  # noqa: ANN001
    """Frame ``index`` drawn in a fresh context (which is left current)."""
    context = glemu.Context(SIZE, SIZE)
    context.make_current()
    draw(index, setup())
    return context.read_rgba()


def assert_consistent(context: glemu.Context, inside: bool = False) -> None:
    """glemu's own bookkeeping agrees with itself (what an exception must not tear), and
    the context is inside glBegin only if ``inside``."""
    from glemu.core.context import CURRENT

    if inside and context.primitive_mode is not None:
        run = context.open_run
        assert run is not None and context.batch is run.batch
        assert context.vertex_sink is run.batch and CURRENT.sink is run.batch
        gl.glEnd()  # the program's, as GL needs it
    assert context.primitive_mode is None, "inside glBegin after the program's glEnd"
    with pytest.raises(GLError):  # PyOpenGL's idea of being inside glBegin agrees: raised
        gl.glEnable(0x1234)
    assert context.open_run is None and context.batch is None
    assert context.vertex_sink is None and CURRENT.sink is None
    assert context.list_depth == 0
    waiting = 0
    for entry in context.deferred_batches:
        if type(entry) is ImmediateRun:
            batch = entry.batch
            assert len(entry.modes) == len(entry.counts)
            assert sum(entry.counts) == entry.vertices == batch.vertex_count()
            assert not batch.positions, "vertices not converted outside glBegin/glEnd"
            waiting += entry.vertices
        else:
            assert len(entry.modes) == len(entry.counts)
            vertices = len(entry.vertices)
            drawn = sum(entry.counts) if entry.elements is None else vertices
            assert drawn == vertices == sum(n for n, _ in entry.materials)
            assert sum(n for n, _ in entry.modelviews) == vertices
            waiting += vertices
    assert context.deferred_vertices == waiting


def check_after_interruption(
    context: glemu.Context, data: dict, index: int, inside: bool = False, draw=draw_frame
) -> None:  # noqa: ANN001
    assert_consistent(context, inside)
    assert gl.glGetError() == gl.GL_NO_ERROR
    draw(index, data)
    ours = context.read_rgba()
    assert np.array_equal(ours, fresh_frame(index, draw))
    context.make_current()


# The module that holds SIGINT back (core/interrupts.py) is not interrupted: its lines run
# with the program's handler swapped for one that notes the signal, so a Ctrl-C there is
# delivered after them, and an exception injected into its ``finally`` would skip the very
# restore that makes the rest interruptible.
HOLDS_SIGINT = str(Path(glemu.__file__).parent / "core" / "interrupts.py")


class Injector:
    """Raises KeyboardInterrupt at the ``at``-th line glemu's own code runs (sys.settrace,
    this thread only; not in HOLDS_SIGINT), or counts the lines when ``at`` is None.

    ``before_glend``: it was raised at the first line of glEnd's entry point, before glEnd
    did anything: as an exception in the program just before the call, which leaves GL
    inside glBegin (an entry point's first statement is its ``try``)."""

    def __init__(self, at: int | None) -> None:
        self.at, self.lines = at, 0
        self.before_glend = False

    def trace(self, frame, event, arg):  # noqa: ANN001, ANN201 - sys.settrace's protocol
        filename = frame.f_code.co_filename
        if event == "call" and filename.startswith(GLEMU) and filename != HOLDS_SIGINT:
            return self.line
        return None

    def line(self, frame, event, arg):  # noqa: ANN001, ANN201
        if event == "line":
            self.lines += 1
            if self.lines == self.at:
                code = frame.f_code
                self.before_glend = (
                    code.co_name == "entry"
                    and frame.f_locals.get("closes") is True
                    and frame.f_lineno == code.co_firstlineno + 1
                )
                raise KeyboardInterrupt(f"injected at line {self.at}")
        return self.line

    def run(self, draw) -> bool:  # noqa: ANN001
        """``draw()`` traced; whether it was interrupted. The garbage of earlier runs is
        collected first and the collector kept off meanwhile, so that no collection runs
        glemu's weakref callbacks inside the trace (they would add to the lines counted)."""
        gc.collect()
        gc.disable()
        sys.settrace(self.trace)
        try:
            draw()
        except KeyboardInterrupt:
            return True
        finally:
            sys.settrace(None)
            gc.enable()
        return False


def test_an_exception_at_any_line_of_glemu_leaves_the_context_consistent():
    """A frame is traced to count the lines of glemu's code it runs; then for many
    seeds KeyboardInterrupt is raised at a random one of them (each run a fresh context
    drawing that frame), and the context is checked, used for the next frame and that
    frame compared with a fresh context's."""
    # Counted until two frames agree: the first frames after other tests run once-only
    # work (their counts were 13,863 then 13,491, and once 13,804 then 13,774).
    counts: list[int] = []
    while len(counts) < 2 or counts[-1] != counts[-2]:
        assert len(counts) < 6, f"the frame's line counts do not settle: {counts}"
        context = glemu.Context(SIZE, SIZE)
        data = setup()
        counter = Injector(None)
        assert not counter.run(functools.partial(draw_frame, 0, data))
        counts.append(counter.lines)
    rng = np.random.default_rng(int(os.environ.get("GLEMU_INTERRUPT_SEED", "17")))
    seeds = int(os.environ.get("GLEMU_INTERRUPT_RUNS", "150"))
    for at in sorted(rng.integers(1, counter.lines + 1, seeds)):
        context = glemu.Context(SIZE, SIZE)
        context.make_current()
        data = setup()
        injector = Injector(int(at))
        assert injector.run(functools.partial(draw_frame, 0, data)), f"line {at}/{counter.lines}"
        try:
            check_after_interruption(context, data, 1, injector.before_glend)
        except AssertionError as exc:
            raise AssertionError(f"interrupted at line {at} of {counter.lines}: {exc}") from exc


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT as on POSIX")
def test_ctrl_c_during_long_draws_leaves_the_context_usable():
    """The issue's case: SIGINT (as Ctrl-C sends it, through _thread.interrupt_main) at a
    random moment while the main thread draws frames, then the context used again."""
    rng = np.random.default_rng(3)
    context = glemu.Context(SIZE, SIZE)
    context.make_current()
    data = setup()
    start = time.perf_counter()
    long_frame(0, data)
    frame_time = time.perf_counter() - start
    for run in range(int(os.environ.get("GLEMU_INTERRUPT_SIGNALS", "40"))):
        delay = float(rng.uniform(0.001, 2 * frame_time))
        timer = threading.Timer(delay, _thread.interrupt_main)
        index = 0
        try:
            timer.start()
            while True:
                index += 1
                long_frame(index, data)
        except KeyboardInterrupt:
            pass
        timer.join()
        try:
            # A signal may also come at the very start of glEnd, before its first line.
            check_after_interruption(context, data, index + 1, inside=True, draw=long_frame)
        except AssertionError as exc:
            raise AssertionError(f"run {run}, after {delay:.4f} s: {exc}") from exc


def setup_list_scene() -> dict:
    """The benchmark geometry scene's shape: one display list of spheres, each in a
    glPushMatrix/glPopMatrix with its translation, material and a state change (so that
    each is drawn inside the list)."""
    data = setup()
    quadric = glu.gluNewQuadric()
    data["scene"] = gl.glGenLists(1)
    gl.glNewList(data["scene"], gl.GL_COMPILE)
    for item in range(12):
        gl.glPushMatrix()
        gl.glTranslatef(0.4 * (item % 4) - 0.6, 0.4 * (item // 4) - 0.4, 0.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.2 + 0.05 * item, 0.5, 0.6, 1.0))
        (gl.glEnable if item % 2 else gl.glDisable)(gl.GL_LIGHT1)
        glu.gluSphere(quadric, 0.18, 24, 16)
        gl.glPopMatrix()
    gl.glEndList()
    glu.gluDeleteQuadric(quadric)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    return data


def list_frame(index: int, data: dict) -> None:
    """The list called under the state the setup left (as the benchmark's frame is)."""
    if "scene" not in data:
        data.update(setup_list_scene())
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glCallList(data["scene"])
    gl.glFinish()


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT as on POSIX")
def test_ctrl_c_waits_for_the_end_of_a_display_list():
    """A display list runs as one GL call, which Ctrl-C cannot cut in two (in C, Python
    delivers the signal when the call returns): a SIGINT during glCallList is delivered
    when the list is done, so its glPushMatrix is never left without its glPopMatrix."""
    rng = np.random.default_rng(5)
    context = glemu.Context(SIZE, SIZE)
    context.make_current()
    data = setup_list_scene()
    start = time.perf_counter()
    list_frame(0, data)
    frame_time = time.perf_counter() - start
    for run in range(int(os.environ.get("GLEMU_INTERRUPT_SIGNALS", "40"))):
        timer = threading.Timer(float(rng.uniform(0.001, 2 * frame_time)), _thread.interrupt_main)
        try:
            timer.start()
            while True:
                list_frame(0, data)
        except KeyboardInterrupt:
            pass
        timer.join()
        try:
            check_after_interruption(context, data, 0, draw=list_frame)
        except AssertionError as exc:
            raise AssertionError(f"run {run}: {exc}") from exc

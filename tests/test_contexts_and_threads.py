"""The current context is per thread, as in GL (glXMakeCurrent, OSMesaMakeCurrent): threads
drawing into their own contexts at once draw what each draws alone; a context is current in
one thread at a time; a new context, ``with context:`` and ``release`` say what is current.
And a load test (threads x contexts, switched between and inside frames) and a memory test
(the geometry scene's frames, resident memory flat)."""

from __future__ import annotations

import math
import subprocess
import sys
import threading
from collections.abc import Callable, Iterator

import numpy as np
import pytest

import glemu
import glemu.GL as gl
import glemu.GLU as glu
from glemu.core.errors import GLError

# -- lit scenes drawn in steps -------------------------------------------------------------
#
# A frame is a generator that yields between its objects, so that a driver can switch
# contexts (and let other threads run) in the middle of a frame. Each frame sets all the
# state it draws with but the lights and lists of its context's setup, and depends on its
# index, so that frames of other contexts or indices drawn into it would show.

VARIANTS = ("immediate", "list", "arrays", "lines")


def _sphere_strips(slices: int, stacks: int) -> list[list[tuple[float, ...]]]:
    """Quad strips of a unit sphere, each vertex (nx, ny, nz) = (x, y, z)."""
    rings = []
    for stack in range(stacks + 1):
        phi = math.pi * stack / stacks
        rings.append(
            [
                (
                    math.cos(2 * math.pi * s / slices) * math.sin(phi),
                    math.sin(2 * math.pi * s / slices) * math.sin(phi),
                    math.cos(phi),
                )
                for s in range(slices + 1)
            ]
        )
    pairs = zip(rings[:-1], rings[1:], strict=True)
    return [[v for pair in zip(a, b, strict=True) for v in pair] for a, b in pairs]


STRIPS = _sphere_strips(14, 12)
SPHERE = np.array([v for strip in STRIPS for v in strip], np.float32)
SPHERE_ELEMENTS = np.concatenate(
    [np.arange(i * len(s), (i + 1) * len(s)) for i, s in enumerate(STRIPS)]
).astype(np.uint32)


def setup(variant: str, size: int) -> dict:
    """A context's state for ``variant``: lights, and its display list or arrays."""
    gl.glViewport(0, 0, size, size)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    for index, (position, diffuse) in enumerate(
        (((1.0, 1.0, 2.0, 0.0), (0.8, 0.7, 0.6, 1.0)), ((-3.0, 0.5, 1.0, 1.0), (0.2, 0.3, 0.9, 1)))
    ):
        gl.glEnable(gl.GL_LIGHT0 + index)
        gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_POSITION, position)
        gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_DIFFUSE, diffuse)
        gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    data: dict = {}
    if variant == "list":
        quadric = glu.gluNewQuadric()
        data["list"] = gl.glGenLists(1)
        gl.glNewList(data["list"], gl.GL_COMPILE)
        glu.gluSphere(quadric, 1.0, 16, 12)
        gl.glEndList()
        glu.gluDeleteQuadric(quadric)
    elif variant == "arrays":
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, SPHERE)
        gl.glNormalPointer(gl.GL_FLOAT, 0, SPHERE)
    return data


def frame(variant: str, index: int, data: dict) -> Iterator[None]:
    """Frame ``index`` of ``variant``: three lit objects, yielding after each."""
    gl.glClearColor(0.1, 0.05 * (index % 5), 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for item in range(3):
        gl.glLoadIdentity()
        gl.glTranslatef(1.4 * (item - 1), 0.3 * (item % 2), -5.0)
        gl.glRotatef(23.0 * index + 50.0 * item, 0.3, 1.0, 0.2)
        gl.glMaterialfv(
            gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0.3 + 0.3 * item, 0.6, 0.4, 1)
        )
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0 + 30.0 * item)
        if variant == "immediate":
            for strip in STRIPS:
                gl.glBegin(gl.GL_QUAD_STRIP)
                for x, y, z in strip:
                    gl.glNormal3f(x, y, z)
                    gl.glVertex3f(x, y, z)
                gl.glEnd()
        elif variant == "list":
            gl.glCallList(data["list"])
        elif variant == "arrays":
            count = len(SPHERE_ELEMENTS)
            gl.glDrawElements(gl.GL_QUAD_STRIP, count, gl.GL_UNSIGNED_INT, SPHERE_ELEMENTS)
        else:
            gl.glLineWidth(1.0 + item)
            gl.glBegin(gl.GL_LINE_STRIP)
            for step in range(120):
                angle = step * 0.3 + index
                gl.glNormal3f(math.cos(angle), math.sin(angle), 0.5)
                gl.glVertex3f(math.cos(angle), math.sin(angle), step / 60.0 - 1.0)
            gl.glEnd()
            gl.glPointSize(3.0)
            gl.glBegin(gl.GL_POINTS)
            for x, y, z in STRIPS[index % len(STRIPS)]:
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(x, y, z)
            gl.glEnd()
        yield


def draw_alone(variant: str, size: int, frames: int) -> list[np.ndarray]:
    """Frames 0..frames-1 of ``variant`` in a fresh context, nothing else drawing."""
    context = glemu.Context(size, size)
    context.make_current()
    data = setup(variant, size)
    images = []
    for index in range(frames):
        for _ in frame(variant, index, data):
            pass
        images.append(context.read_rgba())
    return images


def run_threads(target: Callable[[int], None], count: int) -> None:
    """``target(i)`` in ``count`` threads at once; re-raises the first failure."""
    failures: list[BaseException] = []

    def run(i: int) -> None:
        try:
            target(i)
        except BaseException as exc:  # noqa: BLE001 - handed to the main thread
            failures.append(exc)

    threads = [threading.Thread(target=run, args=(i,), name=f"drawer-{i}") for i in range(count)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    if failures:
        raise failures[0]


# -- the current context, per thread -------------------------------------------------------


def test_two_threads_drawing_at_once_give_the_images_each_gives_alone():
    size, frames = 48, 3
    expected = {v: draw_alone(v, size, frames) for v in ("immediate", "lines")}
    start = threading.Barrier(2)
    drawn: dict[str, list] = {}

    def draw(i: int) -> None:
        variant = ("immediate", "lines")[i]
        context = glemu.Context(size, size)
        data = setup(variant, size)
        start.wait()
        drawn[variant] = []
        for index in range(frames):
            for _ in frame(variant, index, data):
                pass
            drawn[variant].append(context.read_rgba())

    run_threads(draw, 2)
    for variant, images in expected.items():
        for index, image in enumerate(images):
            assert np.array_equal(drawn[variant][index], image), (variant, index)


def test_a_new_context_is_made_current_in_its_thread():
    first = glemu.Context(4, 4)
    second = glemu.Context(4, 4)  # while the first is current
    assert glemu.current_context() is second
    gl.glClearColor(0, 0, 1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert second.read_rgb()[0, 0].tolist() == [0, 0, 255]
    assert first.read_rgb()[0, 0].tolist() == [0, 0, 0]


def test_with_makes_a_context_current_for_the_block_and_restores_the_one_before():
    outer, inner = glemu.Context(4, 4), glemu.Context(4, 4)
    outer.make_current()
    with inner as entered:
        assert entered is inner and glemu.current_context() is inner
        with outer:
            assert glemu.current_context() is outer
        assert glemu.current_context() is inner
    assert glemu.current_context() is outer
    outer.release()
    with inner:
        gl.glClearColor(1, 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    with pytest.raises(RuntimeError, match="no current glemu context"):
        glemu.current_context()
    assert inner.read_rgb()[0, 0].tolist() == [255, 0, 0]


def test_a_context_current_in_another_thread_is_refused():
    context = glemu.Context(4, 4)
    context.release()
    made, draw, drawn, finish = (threading.Event() for _ in range(4))

    def hold() -> None:
        context.make_current()
        made.set()
        draw.wait()
        gl.glBegin(gl.GL_TRIANGLES)  # a batch waits to be drawn (by this thread)
        for x, y in ((-1, -1), (3, -1), (-1, 3)):
            gl.glVertex2f(x, y)
        gl.glEnd()
        drawn.set()
        finish.wait()

    holder = threading.Thread(target=hold, name="holder")
    holder.start()
    made.wait()
    try:
        for attempt in (context.make_current, context.__enter__, context.release):
            with pytest.raises(RuntimeError, match="current in thread 'holder'"):
                attempt()
        with pytest.raises(RuntimeError, match="no current glemu context"):
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)  # this thread has none
        assert context.read_rgba().shape == (4, 4, 4)  # nothing waits: it may be read
        draw.set()
        drawn.wait()
        with pytest.raises(RuntimeError, match="current in thread 'holder', which is drawing"):
            context.read_rgba()
    finally:
        draw.set()
        finish.set()
        holder.join()
    assert context.read_rgb().min() == 255  # the thread ended: it lets go of its context
    context.make_current()
    assert glemu.current_context() is context


def test_a_second_thread_making_a_context_current_inside_glbegin():
    """The one-thread fast path gives way to per-thread values while this thread is inside
    glBegin/glEnd: its vertices still go to its primitive (a subprocess, so that the
    switch, which is for good, happens here)."""
    code = """
import threading, numpy as np, glemu, glemu.GL as gl
from glemu.core.context import CURRENT

def draw(switch):
    context = glemu.Context(8, 8)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(-1, -1)
    if switch:
        assert type(CURRENT).__name__ == "_CurrentHolder"
        other = threading.Thread(target=lambda: glemu.Context(2, 2))
        other.start()
        other.join()
        assert type(CURRENT).__name__ == "_PerThreadCurrent"
    gl.glVertex2f(3, -1)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(-1, 3)
    gl.glEnd()
    return context.read_rgba()

assert np.array_equal(draw(True), draw(False))
"""
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-3000:]


def test_a_thread_without_a_context_gets_the_error_not_another_threads_context():
    context = glemu.Context(4, 4)  # current in the main thread
    errors = []

    def stray() -> None:
        for call in (
            lambda: gl.glClear(gl.GL_COLOR_BUFFER_BIT),
            lambda: gl.glVertex3f(0, 0, 0),
            lambda: gl.glColor3f(1, 0, 0),
        ):
            try:
                call()
            except RuntimeError as exc:
                errors.append(str(exc))

    run_threads(lambda _: stray(), 1)
    assert len(errors) == 3 and all("no current glemu context" in e for e in errors)
    assert glemu.current_context() is context
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR).tolist() == [1, 1, 1, 1]


def test_a_thread_inside_glbegin_does_not_hold_back_another_threads_errors():
    """PyOpenGL raises no error between a glBegin call and the next glEnd call; that is per
    thread here, so a thread's errors are raised as they would be alone."""
    inside, checked = threading.Event(), threading.Event()

    def begin(_: int) -> None:
        glemu.Context(4, 4)
        gl.glBegin(gl.GL_POINTS)
        inside.set()
        checked.wait()
        gl.glEnd()

    drawer = threading.Thread(target=begin, args=(0,))
    drawer.start()
    inside.wait()
    try:
        glemu.Context(4, 4)
        with pytest.raises(GLError) as raised:
            gl.glEnable(0x1234)
        assert raised.value.err == gl.GL_INVALID_ENUM
    finally:
        checked.set()
        drawer.join()


# -- load ------------------------------------------------------------------------------------


def test_load_threads_by_contexts_switched_between_and_inside_frames():
    """4 threads, each drawing into 2 contexts of its own at once, switching between them
    after every object of a frame; after each round the threads hand their contexts on
    to the next thread (released there, made current here). Every frame must be the one
    drawn alone, bit for bit: 576 frames drawn so and 576 alone, about 4 s on an idle
    2-core machine (kept short for the suite; raise ``rounds`` for a longer run)."""
    threads, per_thread, rounds, frames_per_round = 4, 2, 12, 6
    contexts = threads * per_thread
    size = 64
    variant_of = [VARIANTS[c % len(VARIANTS)] for c in range(contexts)]
    frames = rounds * frames_per_round
    expected = [draw_alone(variant_of[c], size, frames) for c in range(contexts)]

    made = [glemu.Context(size, size) for _ in range(contexts)]
    datas = []
    for c, context in enumerate(made):
        with context:
            datas.append(setup(variant_of[c], size))
    glemu.core.context.release_current()
    drawn: list[list] = [[] for _ in range(contexts)]
    handed_on = threading.Barrier(threads)

    def work(t: int) -> None:
        for round_ in range(rounds):
            # Round r: thread t draws contexts of thread (t + r) mod threads.
            owner = (t + round_) % threads
            mine = [owner * per_thread + k for k in range(per_thread)]
            for step in range(frames_per_round):
                index = round_ * frames_per_round + step
                steps = []
                for c in mine:
                    made[c].make_current()
                    steps.append(frame(variant_of[c], index, datas[c]))
                busy = list(zip(mine, steps, strict=True))
                while busy:
                    for c, steps_c in list(busy):
                        made[c].make_current()
                        if next(steps_c, StopIteration) is StopIteration:
                            busy.remove((c, steps_c))
                            drawn[c].append(made[c].read_rgba())
            glemu.core.context.release_current()
            handed_on.wait()

    run_threads(work, threads)
    for c in range(contexts):
        assert len(drawn[c]) == frames
        for index in range(frames):
            assert np.array_equal(drawn[c][index], expected[c][index]), (variant_of[c], c, index)


# -- memory ------------------------------------------------------------------------------------


def _resident_bytes() -> int:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * 4096


@pytest.mark.skipif(not hasattr(__import__("os"), "sysconf"), reason="reads /proc")
def test_resident_memory_stays_flat_over_frames_of_the_geometry_scene():
    """The benchmark's geometry scene (25 lit spheres in a display list) frame after frame:
    after warm-up, resident memory stops growing (no cache or pool grows per frame).
    1,000 frames at 512 x 512 (46 s) measured 234.2 MB after 50 frames, 234.3 MB after
    1,000 (the note of issue 17); here fewer, smaller ones."""
    from glemu.reference.bench.scenes import geometry

    glemu.Context(96, 96).make_current()
    draw = geometry(gl, glu, None, 96, 96)
    for _ in range(20):  # warm-up: the caches and the allocator's pools fill
        draw()
        gl.glFinish()
    after_warm_up = _resident_bytes()
    samples = []
    for index in range(120):
        draw()
        gl.glFinish()
        if index % 20 == 19:
            samples.append(_resident_bytes())
    growth = max(samples) - after_warm_up
    assert growth < 4 << 20, [s - after_warm_up for s in samples]

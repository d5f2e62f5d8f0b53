"""Immediate mode's Python cost, glemu against PyOpenGL into Mesa (OSMesa) in the same run.

    python3 tools/bench_immediate_calls.py [--calls N] [--repeats R] [--triangles T]

For each fast form (glVertex3f, glNormal3f, glColor3ub, glVertex3fv with a tuple, ...) it
times N calls between glBegin and glEnd (and the attribute forms also outside them, where
PyOpenGL's ERROR_CHECKING calls glGetError after each) and prints ns per call: the loop's
time minus the same loop without the call, the median of R repetitions. The same function
runs in glemu (this process) and in PyOpenGL on OSMesa (glemu.reference.mesa's worker process, with
PyOpenGL's default ERROR_CHECKING). Then a whole immediate-mode frame (T lit triangles, a
glNormal3f and a glVertex3f per vertex) in both, and VertexBatch.resolve for 100k vertices
with a normal each. A measurement, not a test: the machine is shared and noisy.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

# Read from the environment so that Mesa's worker process, which imports this module
# afresh, uses the same figures as this one.
CALLS = int(os.environ.get("BENCH_CALLS", "20000"))
REPEATS = int(os.environ.get("BENCH_REPEATS", "9"))
TRIANGLES = int(os.environ.get("BENCH_TRIANGLES", "5000"))


def _loop(arity: int, vector: bool):
    """A loop calling ``f`` on every item of ``items`` as a program would write the call,
    and the same loop without the call, to subtract."""
    if vector:
        return (lambda f, items: [f(a) for a in items] and None), (
            lambda f, items: [a for a in items] and None
        )
    source = {
        1: ("for (a,) in items: f(a)", "for (a,) in items: pass"),
        2: ("for a, b in items: f(a, b)", "for a, b in items: pass"),
        3: ("for a, b, c in items: f(a, b, c)", "for a, b, c in items: pass"),
        4: ("for a, b, c, d in items: f(a, b, c, d)", "for a, b, c, d in items: pass"),
    }[arity]
    loops = []
    for body in source:
        namespace: dict = {}
        exec(f"def loop(f, items):\n    {body}\n", namespace)
        loops.append(namespace["loop"])
    return loops


def _forms(gl) -> list[tuple[str, str, int, bool, list]]:
    """(label, function name, arity, vector form, arguments) for every form measured."""
    rng = np.random.default_rng(1)
    n = CALLS
    f3 = [tuple(row) for row in rng.random((n, 3)).tolist()]
    f4 = [tuple(row) for row in rng.random((n, 4)).tolist()]
    f2 = [row[:2] for row in f3]
    ub3 = [tuple(row) for row in rng.integers(0, 256, (n, 3)).tolist()]
    i3 = [tuple(row) for row in rng.integers(-100, 100, (n, 3)).tolist()]
    np32 = rng.random((n, 3)).astype(np.float32)
    return [
        ("glVertex2f", "glVertex2f", 2, False, f2),
        ("glVertex3f", "glVertex3f", 3, False, f3),
        ("glVertex4f", "glVertex4f", 4, False, f4),
        ("glVertex3f(np.float32 scalars)", "glVertex3f", 3, False, [tuple(r) for r in np32]),
        ("glVertex3d", "glVertex3d", 3, False, f3),
        ("glVertex3i", "glVertex3i", 3, False, i3),
        ("glVertex3fv(tuple)", "glVertex3fv", 1, True, f3),
        ("glVertex3fv(list)", "glVertex3fv", 1, True, [list(v) for v in f3]),
        ("glVertex3fv(ndarray row)", "glVertex3fv", 1, True, list(np32)),
        ("glNormal3f", "glNormal3f", 3, False, f3),
        ("glNormal3fv(tuple)", "glNormal3fv", 1, True, f3),
        ("glNormal3fv(ndarray row)", "glNormal3fv", 1, True, list(np32)),
        ("glColor3f", "glColor3f", 3, False, f3),
        ("glColor4f", "glColor4f", 4, False, f4),
        ("glColor3ub", "glColor3ub", 3, False, ub3),
        ("glColor3fv(tuple)", "glColor3fv", 1, True, f3),
        ("glColor4fv(list)", "glColor4fv", 1, True, [list(v) for v in f4]),
        ("glTexCoord2f", "glTexCoord2f", 2, False, f2),
        ("glTexCoord2fv(tuple)", "glTexCoord2fv", 1, True, f2),
        ("glEdgeFlag", "glEdgeFlag", 1, False, [(i & 1,) for i in range(n)]),
    ]


def _ns_per_call(gl, function, arity: int, vector: bool, items: list, inside: bool) -> float:
    call_loop, empty_loop = _loop(arity, vector)
    samples = []
    for _ in range(REPEATS):
        if inside:
            gl.glBegin(gl.GL_POINTS)
        start = time.perf_counter()
        call_loop(function, items)
        middle = time.perf_counter()
        empty_loop(function, items)
        end = time.perf_counter()
        if inside:
            # A vertex after the attribute calls: drawing stays cheap (the viewport is tiny).
            gl.glEnd()
        samples.append(((middle - start) - (end - middle)) / len(items) * 1e9)
    return statistics.median(samples)


def calls(gl) -> dict:
    """ns per call of every form, between glBegin/glEnd and (attributes) outside them."""
    gl.glViewport(0, 0, 1, 1)
    results = {}
    for label, name, arity, vector, items in _forms(gl):
        function = getattr(gl, name)
        results[label] = {"inside": _ns_per_call(gl, function, arity, vector, items, True)}
        if not name.startswith("glVertex"):
            results[label]["outside"] = _ns_per_call(gl, function, arity, vector, items, False)
    return results


def frame(gl) -> dict:
    """A lit immediate-mode frame: T triangles, glNormal3f + glVertex3f per vertex."""
    rng = np.random.default_rng(2)
    vertices = (rng.random((TRIANGLES * 3, 3)) * 2 - 1).tolist()
    normals = (rng.random((TRIANGLES * 3, 3)) * 2 - 1).tolist()
    data = list(zip(normals, vertices, strict=True))
    gl.glViewport(0, 0, 64, 64)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_DEPTH_TEST)
    normal3f, vertex3f = gl.glNormal3f, gl.glVertex3f
    frames, calls_only = [], []
    for index in range(REPEATS + 2):  # two warm-up frames
        start = time.perf_counter()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glBegin(gl.GL_TRIANGLES)
        for (nx, ny, nz), (x, y, z) in data:
            normal3f(nx, ny, nz)
            vertex3f(x, y, z)
        middle = time.perf_counter()
        gl.glEnd()
        gl.glFinish()
        end = time.perf_counter()
        if index >= 2:
            frames.append(end - start)
            calls_only.append(middle - start)
    return {
        "frame_ms": statistics.median(frames) * 1e3,
        "calls_ms": statistics.median(calls_only) * 1e3,
        "calls": 2 * len(data),
    }


def resolve_times(vertices: int = 100_000) -> dict:
    """VertexBatch.resolve and freeze for ``vertices`` vertices with a normal each."""
    from glemu.core.state import CurrentState
    from glemu.vertex.batch import VertexBatch

    rng = np.random.default_rng(3)
    positions = rng.random((vertices, 3)).tolist()
    normals = rng.random((vertices, 3)).tolist()
    initial = {name: getattr(CurrentState(), name) for name in ("color", "normal", "texcoord")}
    initial["edge_flag"] = (1.0,)
    resolves, freezes = [], []
    for _ in range(REPEATS):
        batch = VertexBatch()
        for normal, (x, y, z) in zip(normals, positions, strict=True):
            batch.add_event("normal", tuple(normal))
            batch.positions.extend((x, y, z, 1.0))
        start = time.perf_counter()
        batch.freeze()
        middle = time.perf_counter()
        batch.resolve(initial)
        end = time.perf_counter()
        freezes.append(middle - start)
        resolves.append(end - middle)
    return {
        "freeze_ms": statistics.median(freezes) * 1e3,
        "resolve_ms": statistics.median(resolves) * 1e3,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=CALLS)
    parser.add_argument("--repeats", type=int, default=REPEATS)
    parser.add_argument("--triangles", type=int, default=TRIANGLES)
    parser.add_argument("--no-mesa", action="store_true", help="glemu's figures only")
    args = parser.parse_args()
    os.environ.update(
        BENCH_CALLS=str(args.calls),
        BENCH_REPEATS=str(args.repeats),
        BENCH_TRIANGLES=str(args.triangles),
    )
    globals().update(CALLS=args.calls, REPEATS=args.repeats, TRIANGLES=args.triangles)

    sys.path.insert(0, str(Path(__file__).parent))
    import glemu
    import glemu.GL
    from glemu.reference.mesa import MesaRenderer

    glemu.Context(16, 16).make_current()
    ours = calls(glemu.GL)
    glemu.Context(64, 64).make_current()
    our_frame = frame(glemu.GL)
    theirs, their_frame, info = {}, None, None
    if not args.no_mesa:
        with MesaRenderer() as mesa:
            theirs = mesa.run("bench_immediate_calls:calls", 16, 16)
            their_frame = mesa.run("bench_immediate_calls:frame", 64, 64)
            info = f"{mesa.info.renderer}, {mesa.info.version}"

    header = ("ns/call", "glemu in", "PyOpenGL", "ratio", "glemu out", "PyOpenGL")
    print("{:<31} {:>9} {:>9} {:>6}   {:>9} {:>9}".format(*header))
    for label, ns in ours.items():
        mesa_ns = theirs.get(label, {})
        inside = mesa_ns.get("inside")
        ratio = f"{ns['inside'] / inside:6.2f}" if inside else ""
        row = f"{label:<31} {ns['inside']:>9.0f} {inside or float('nan'):>9.0f} {ratio:>6}"
        if "outside" in ns:
            row += f"   {ns['outside']:>9.0f} {mesa_ns.get('outside', float('nan')):>9.0f}"
        print(row)
    print(
        f"\nframe of {TRIANGLES} lit triangles ({our_frame['calls']} calls): glemu "
        f"{our_frame['frame_ms']:.1f} ms (calls {our_frame['calls_ms']:.1f} ms)"
    )
    if their_frame:
        print(
            f"  PyOpenGL+Mesa {their_frame['frame_ms']:.1f} ms (calls {their_frame['calls_ms']:.1f}"
            f" ms); ratio {our_frame['frame_ms'] / their_frame['frame_ms']:.2f}x, calls only "
            f"{our_frame['calls_ms'] / their_frame['calls_ms']:.2f}x  ({info})"
        )
    times = resolve_times()
    print(
        f"100k vertices with a normal each: freeze {times['freeze_ms']:.1f} ms, "
        f"resolve {times['resolve_ms']:.1f} ms"
    )


if __name__ == "__main__":
    main()

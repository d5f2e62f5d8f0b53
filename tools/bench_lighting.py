"""Lit vertices per second, glemu against Mesa (llvmpipe) in the same run.

    python3 tools/bench_lighting.py [--vertices N] [--frames F]

The same scene function runs in glemu (this process) and in Mesa (glemu.reference.mesa's worker
process): a sphere of N vertices as a vertex array (positions and normals), lit by 1 and
by 8 lights (directional, point with attenuation, spots, all specular), drawn into a
small window so that the time is the vertex stage's. Each prints the median time per frame
after a warm-up, and the ratio. A benchmark, not a test: the machine is shared and noisy.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

# Read from the environment so that Mesa's worker process, which imports this module
# afresh, uses the same figures as this one.
VERTICES = int(os.environ.get("BENCH_VERTICES", "120000"))
FRAMES = int(os.environ.get("BENCH_FRAMES", "7"))


def _sphere_triangles(vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """Unindexed triangles of a unit sphere, about ``vertices`` vertices."""
    n = max(4, int(math.sqrt(vertices / 6)))
    theta = np.linspace(0, 2 * np.pi, 2 * n + 1)
    phi = np.linspace(-np.pi / 2, np.pi / 2, n + 1)
    t, p = np.meshgrid(theta, phi)
    grid = np.stack([np.cos(p) * np.cos(t), np.sin(p), np.cos(p) * np.sin(t)], axis=-1)
    a, b = grid[:-1, :-1], grid[:-1, 1:]
    c, d = grid[1:, 1:], grid[1:, :-1]
    triangles = np.stack([a, b, c, a, c, d], axis=2).reshape(-1, 3)
    return triangles.astype(np.float32), triangles.astype(np.float32)


def _draw_lit(gl, lights: int, vertices: int, frames: int) -> dict:
    positions, normals = _sphere_triangles(vertices)
    gl.glViewport(0, 0, 64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.2, 1.2, -1.2, 1.2, -3, 3)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(lights):
        light = gl.GL_LIGHT0 + i
        angle = i * math.pi / 4
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_DIFFUSE, (0.5, 0.4, 0.3, 1))
        gl.glLightfv(light, gl.GL_SPECULAR, (0.3, 0.3, 0.3, 1))
        w = 0.0 if i % 3 == 0 else 1.0
        gl.glLightfv(light, gl.GL_POSITION, (2 * math.cos(angle), 2 * math.sin(angle), 2, w))
        if i % 3 == 1:
            gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, 0.2)
        if i % 3 == 2:
            gl.glLightfv(light, gl.GL_SPOT_DIRECTION, (-math.cos(angle), -math.sin(angle), -1))
            gl.glLightf(light, gl.GL_SPOT_CUTOFF, 45)
            gl.glLightf(light, gl.GL_SPOT_EXPONENT, 4)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    times = []
    for frame in range(frames + 2):  # two warm-up frames: compilation, caches
        start = time.perf_counter()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, len(positions))
        gl.glFinish()
        if frame >= 2:
            times.append(time.perf_counter() - start)
    return {"vertices": len(positions), "seconds": statistics.median(times)}


def one_light(gl) -> dict:
    return _draw_lit(gl, 1, VERTICES, FRAMES)


def eight_lights(gl) -> dict:
    return _draw_lit(gl, 8, VERTICES, FRAMES)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vertices", type=int, default=VERTICES)
    parser.add_argument("--frames", type=int, default=FRAMES)
    args = parser.parse_args()
    os.environ["BENCH_VERTICES"], os.environ["BENCH_FRAMES"] = str(args.vertices), str(args.frames)
    globals().update(VERTICES=args.vertices, FRAMES=args.frames)

    sys.path.insert(0, str(Path(__file__).parent))
    import glemu
    import glemu.GL
    from glemu.reference.mesa import MesaRenderer

    print(f"{'scene':<14} {'vertices':>9} {'glemu Mvert/s':>14} {'Mesa Mvert/s':>13} {'ratio':>7}")
    with MesaRenderer() as mesa:
        for name in ("one_light", "eight_lights"):
            glemu.Context(64, 64).make_current()
            ours = globals()[name](glemu.GL)
            theirs = mesa.run(f"bench_lighting:{name}", 64, 64)
            rate = ours["vertices"] / ours["seconds"] / 1e6
            mesa_rate = theirs["vertices"] / theirs["seconds"] / 1e6
            print(
                f"{name:<14} {ours['vertices']:>9} {rate:>14.2f} {mesa_rate:>13.2f} "
                f"{ours['seconds'] / theirs['seconds']:>6.2f}x"
            )
    print(f"(ratio: glemu's time over Mesa's; {mesa.info.renderer}, {mesa.info.version})")


if __name__ == "__main__":
    main()

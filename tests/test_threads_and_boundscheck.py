"""Output does not depend on the number of threads, and the kernels never index outside
their arrays (the pipeline tests run again in a process with NUMBA_BOUNDSCHECK=1)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import glemu
import glemu.GL as gl


def _draw(scene, size: int, bands: int) -> np.ndarray:
    context = glemu.Context(size, size, threads=bands)
    context.make_current()
    scene(gl)
    return context.read_rgba()


def test_same_image_for_1_2_4_and_7_bands():
    from scenes_core import fill_rule_random_subpixel
    from scenes_lighting import eight_lights

    for scene, size in ((fill_rule_random_subpixel, 128), (eight_lights, 64)):
        one = _draw(scene, size, 1)
        for bands in (2, 4, 7):
            assert np.array_equal(_draw(scene, size, bands), one), (scene.__name__, bands)


def test_same_image_for_any_bands_with_per_pixel_lighting():
    from scenes_lighting import two_sided_cw

    def phong(gl_):
        two_sided_cw(gl_)

    contexts = [glemu.Context(64, 64, threads=n, shading="phong") for n in (1, 3)]
    images = []
    for context in contexts:
        context.make_current()
        phong(gl)
        images.append(context.read_rgba())
    assert np.array_equal(images[0], images[1])


@pytest.mark.skipif(
    os.environ.get("NUMBA_BOUNDSCHECK") == "1", reason="this is the bounds-checked run itself"
)
@pytest.mark.xdist_group("boundscheck")  # after or before the fuzzer, which shares the cache
def test_pipeline_tests_pass_with_numba_boundscheck(boundscheck_cache):
    """Kernels compiled with bounds checks (into a cache of their own, so nothing compiled
    without checks is reused) run the scene and hostile-input tests."""
    tests = Path(__file__).parent
    env = dict(os.environ, NUMBA_BOUNDSCHECK="1", NUMBA_CACHE_DIR=str(boundscheck_cache))
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-x",
            "-p",
            "no:cacheprovider",
            str(tests / "test_core_scenes.py"),
            str(tests / "test_hostile_input.py"),
            str(tests / "test_polygon_modes.py"),
            str(tests / "test_threads_and_boundscheck.py"),
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=1200,
    )
    print(result.stdout[-2000:])
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]

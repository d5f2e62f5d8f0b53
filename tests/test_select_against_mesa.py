"""Selection and feedback compared with Mesa value by value: the buffers' contents (every
feedback value within float32 roundings, every hit record's integers exactly), what PyOpenGL's
glRenderMode returns (GLSelectRecord objects, parsed feedback) and the errors and queries,
on fixed probes and on randomized scenes drawn in GL_SELECT and GL_FEEDBACK."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_same_observations, run_glemu
from differential.generator import SELECTS

# Under PyOpenGL 3.1 Mesa's side cannot run these: its glRenderMode fails on leaving
# GL_SELECT or GL_FEEDBACK (tests/differential/generator.py: SELECTS).
pytestmark = pytest.mark.skipif(
    not SELECTS, reason="PyOpenGL 3.1's glRenderMode raises AttributeError (ctypes.voidp)"
)

PROBES = [
    "feedback_primitives",
    "feedback_stages",
    "feedback_pixels_and_lists",
    "selection_records",
    "selection_in_lists",
    "mode_errors",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_select:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


def test_random_scenes_agree_with_mesa(mesa):
    """The hit records and the feedback values agree, floats within four float32 roundings
    of the largest value of their buffer (the differential tester's rule): glemu lights in
    float64 where Mesa computes in float32, and some positions differ by a rounding."""
    import glemu
    from glemu.reference.scenes import resolve_scene

    seeds = list(range(150))
    theirs = mesa.run_each("probes_select:random_scene", [(seed,) for seed in seeds])
    scene = resolve_scene("probes_select:random_scene")
    for seed, expected in zip(seeds, theirs, strict=True):
        glemu.Context(16, 16).make_current()
        ours = scene(glemu.GL, seed)
        (our_hits, (our_count, our_values), our_error) = ours
        (hits, (count, values), error) = expected
        assert [our_count, our_error] == [count, error], f"seed {seed}"
        assert len(our_hits) == len(hits) and len(our_values) == len(values), f"seed {seed}"
        for ours_hit, hit in zip(our_hits, hits, strict=True):
            assert ours_hit[2:] == hit[2:], f"seed {seed}: names {ours_hit} != {hit}"
            assert ours_hit[:2] == pytest.approx(hit[:2], abs=_roundings(1.0)), f"seed {seed}"
        tolerance = _roundings(max(map(abs, values), default=0.0))
        assert our_values == pytest.approx(values, abs=tolerance), f"seed {seed}"


def _roundings(largest: float) -> float:
    """Four float32 roundings of ``largest``."""
    return 4 * float(np.spacing(np.float32(largest)))

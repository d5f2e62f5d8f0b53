"""Lighting against Mesa: scenes pixel by pixel, state value by value."""

from __future__ import annotations

import pytest
from conftest import assert_matches_mesa, assert_same_observations, run_glemu
from scenes_lighting import SCENES

LIGHTING_PROBES = [
    "light_defaults_and_queries",
    "light_positions_under_modelview",
    "lighting_errors",
    "materials_and_color_material",
    "push_and_pop_attributes",
    "color_material_waits_for_a_flush",
    "scalar_forms_of_vector_parameters",
]


@pytest.mark.parametrize("probe", LIGHTING_PROBES)
def test_lighting_state_agrees_with_mesa(mesa, probe):
    name = f"probes_lighting:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.parametrize("name", sorted(SCENES))
def test_lighting_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    assert_matches_mesa(mesa, f"scenes_lighting:{name}", width, height)


def test_infinite_normals_light_without_warnings():
    """GL leaves the result of an infinite normal undefined; glemu must not raise (a
    program run with warnings as errors would stop). Found by tests/fuzz_raster.py."""
    import warnings

    import glemu
    from glemu import GL as gl

    context = glemu.Context(16, 16)
    context.make_current()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(float("inf"), 0, 0)
        gl.glVertex2f(-1, -1)
        gl.glVertex2f(1, -1)
        gl.glVertex2f(0, 1)
        gl.glEnd()
        context.read_rgba()
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_power_agrees_with_libm():
    """lighting._power (exp and ln from series, so that it vectorizes) against libm's pow
    for the spot and specular factors' whole range: bases from subnormal to 10, exponents
    in (0, 128]; 0 for bases <= 0 (Mesa's LIT), NaN stays NaN, infinity stays infinite."""
    import numba
    import numpy as np

    from glemu.vertex.lighting import _power

    @numba.njit(error_model="numpy")
    def powers(bases, exponents):
        out = np.empty_like(bases)
        for i in range(bases.shape[0]):
            out[i] = _power(bases[i], exponents[i])
        return out

    rng = np.random.default_rng(5)
    n = 200_000
    bases = np.concatenate(
        [
            rng.random(n),
            rng.random(n) * 10,
            10 ** rng.uniform(-300, 0, n),
            10 ** rng.uniform(-323, -308, n),
        ]
    )
    exponents = np.concatenate(
        [rng.uniform(0, 128, 2 * n), rng.uniform(0, 2, n), rng.uniform(1e-4, 0.01, n)]
    )
    ours, libm = powers(bases, exponents), bases**exponents
    normal = libm > 2.0**-1000  # below, both are 0 for the 8-bit colors lighting makes
    assert np.abs(ours[normal] / libm[normal] - 1).max() < 2e-12
    assert np.abs(ours[~normal] - libm[~normal]).max() < 2.0**-1000
    special = powers(
        np.array([0.0, -0.5, np.nan, np.inf, 1.0]), np.array([2.0, 3.0, 2.0, 2.0, 128.0])
    )
    assert special[0] == 0.0 and special[1] == 0.0 and np.isnan(special[2])
    assert special[3] == np.inf and special[4] == 1.0

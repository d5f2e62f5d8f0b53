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
]


@pytest.mark.parametrize("probe", LIGHTING_PROBES)
def test_lighting_state_agrees_with_mesa(mesa, probe):
    name = f"probes_lighting:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.parametrize("name", sorted(SCENES))
def test_lighting_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    assert_matches_mesa(mesa, f"scenes_lighting:{name}", width, height)

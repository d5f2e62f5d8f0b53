"""Multitexture state, errors and queries, compared with Mesa through PyOpenGL."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "unit_selection",
    "unit_state",
    "units_past_coordinates",
    "attrib_units",
    "units_in_lists",
    "crossbar_sources",
    "refused_coordinates",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_multitexture:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

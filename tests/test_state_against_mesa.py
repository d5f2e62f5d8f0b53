"""Errors, state queries and their return types, compared with Mesa through PyOpenGL."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "initial_state",
    "transforms_and_stacks",
    "stack_overflow_and_underflow",
    "invalid_arguments",
    "begin_end_errors",
    "failed_begin_stops_pyopengl_checks",
    "display_list_state",
    "current_value_conversions",
    "clamped_values",
    "read_pixels_forms",
    "read_pixels_conversions",
    "read_pixels_pack_layout",
    "read_pixels_pack_layout_owned",
    "math_check",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_state:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

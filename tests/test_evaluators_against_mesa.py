"""Evaluators compared with Mesa value by value: errors in Mesa's order, the state through
every getter and glGetMap form, glPushAttrib and display lists, and the evaluated vertices
(GL_FEEDBACK's values, bit for bit)."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu
from differential.generator import SELECTS

PROBES = ["initial_state", "map_errors", "map_values", "attributes_and_lists"]
FEEDBACK_PROBES = [
    "evaluated_curves",
    "evaluated_patches",
    "evaluators_in_lists",
    "attributes_before_a_compiled_evaluation",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_evaluators:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.skipif(not SELECTS, reason="PyOpenGL 3.1's glRenderMode fails leaving GL_FEEDBACK")
@pytest.mark.parametrize("probe", FEEDBACK_PROBES)
def test_evaluated_vertices_agree_with_mesa(mesa, probe):
    name = f"probes_evaluators:{probe}"
    assert_same_observations(run_glemu(name, 64, 64), mesa.run(name, 64, 64))

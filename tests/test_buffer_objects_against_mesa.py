"""Buffer objects, occlusion queries and the rest of GL 1.5 (glDrawRangeElements, the
multi-draws, the transpose matrices, glGetPointerv), compared with Mesa through PyOpenGL:
errors, values and their types, buffer contents, pixels and samples counted."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "buffer_object_errors",
    "buffer_mapping",
    "buffer_bindings",
    "draws_from_buffers",
    "transpose_matrices",
    "occlusion_query_errors",
    "samples_counted",
    "vbo_helper",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_buffers:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

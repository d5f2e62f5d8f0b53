"""Buffer objects, occlusion queries and the rest of GL 1.5 (glDrawRangeElements, the
multi-draws, the transpose matrices, glGetPointerv), compared with Mesa through PyOpenGL:
errors, values and their types, buffer contents, pixels and samples counted."""

from __future__ import annotations

from importlib.metadata import version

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


# Where PyOpenGL 3.1.10 differs from 4.0, which glemu follows (measured with 3.1.10 on Mesa):
# under 3.1 these probes are not compared.
PYOPENGL_31_CHANGES = {
    "buffer_object_errors": "glGetBufferParameteriv returns a one-element array, not a number",
    "vbo_helper": "glGetBufferParameteriv returns a one-element array, not a number",
    "buffer_bindings": "glColorPointer refuses an int offset (ctypes.c_ubyte has no handler)",
}


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    if version("PyOpenGL").startswith("3.") and probe in PYOPENGL_31_CHANGES:
        pytest.skip(
            f"PyOpenGL 3.1 differs from 4.0, which glemu follows: {PYOPENGL_31_CHANGES[probe]}"
        )
    name = f"probes_buffers:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

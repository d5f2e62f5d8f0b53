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
    "image_pixel_store_and_hints",
    "math_check",
    "fragment_op_state",
    "stencil_state",
    "fog_state",
    "color_sum_state",
    "buffers_and_accum_state",
    "point_parameter_state",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_state:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


def test_hint_bit_restores_the_generate_mipmap_hint():
    """GL 2.1 section 6.2, the hints table: GL_HINT_BIT saves GL_GENERATE_MIPMAP_HINT too
    (Mesa 22.3 does not restore it: conformance/MESA_DEVIATIONS.md)."""
    import glemu
    import glemu.GL as gl

    glemu.Context(4, 4).make_current()
    gl.glHint(gl.GL_GENERATE_MIPMAP_HINT, gl.GL_NICEST)
    gl.glPushAttrib(gl.GL_HINT_BIT)
    gl.glHint(gl.GL_GENERATE_MIPMAP_HINT, gl.GL_FASTEST)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_GENERATE_MIPMAP_HINT) == gl.GL_NICEST

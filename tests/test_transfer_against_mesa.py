"""Pixel transfer, pixel maps and the color index calls compared with Mesa through PyOpenGL
(tests/probes_transfer.py): errors, queries, display lists, and what glReadPixels and
glTexImage give under the transfer operations."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "pixel_transfer_state",
    "pixel_map_state",
    "index_state",
    "read_pixels_transfer",
    "tex_image_transfer",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_transfer:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

"""The raster position (glRasterPos lit and unlit, clipped, with texgen and the texture
matrix; glWindowPos; push, pop and lists), glBitmap's moves and the pixel rectangles'
errors, compared with Mesa value for value: every raster value as its float32 bits."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "lit_raster_positions",
    "raster_positions",
    "bitmap_moves_and_errors",
    "pixel_rectangle_errors",
    "nan_raster_position",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_raster:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

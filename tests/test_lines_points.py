"""Points and lines against Mesa, by the one rule of glemu.reference.compare; glLineWidth and
glPointSize errors and read-back against Mesa; images independent of the band count."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, assert_same_observations, render_with_bands, run_glemu
from scenes_lines import SCENES

from glemu.raster import lines as raster_lines


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    image = assert_matches_mesa(mesa, f"scenes_lines:{name}", width, height)
    assert image[:, :, :3].any(), "the scene drew nothing at all"


@pytest.mark.parametrize(
    "probe",
    [
        "line_width_values",
        "point_size_values",
        "line_and_point_limits",
        "width_inside_begin_end_and_lists",
    ],
)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"scenes_lines:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.parametrize(
    "scene",
    [
        "lines_random_overlapping",
        "lines_clipped_by_near_plane_and_sides",
        "points_in_perspective_with_depth",
    ],
)
def test_same_image_for_1_2_and_4_bands(scene):
    """Every band draws the primitives in order, so neither the colors nor the depths
    depend on the number of bands."""
    color, depth = render_with_bands(f"scenes_lines:{scene}", *SCENES[scene], 1)
    assert color[:, :, :3].any()
    for bands in (2, 4):
        other_color, other_depth = render_with_bands(f"scenes_lines:{scene}", *SCENES[scene], bands)
        assert np.array_equal(other_color, color), bands
        assert np.array_equal(other_depth, depth), bands


@pytest.mark.parametrize(
    ("width", "fixed"), [(1.0, 256), (0.25, 256), (2.5, 768), (2.49, 512), (1e6, 65280)]
)
def test_line_width_rounds_half_up_within_range(width, fixed):
    assert raster_lines.line_fixed_width(width) == fixed


@pytest.mark.parametrize(
    ("size", "pixels"), [(1.0, 1), (0.01, 1), (2.5, 2), (2.51, 3), (float("nan"), 1), (1e9, 255)]
)
def test_point_size_rounds_half_down_within_range(size, pixels):
    clamped = raster_lines.clamped_point_size(size, 0.0, 255.0)  # Mesa's initial range
    assert raster_lines.point_pixel_sizes(np.array([clamped]))[0] == pixels

"""Core pipeline scenes against Mesa, by the one rule of glemu.reference.compare."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, render_glemu
from scenes_core import SCENES


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    image = assert_matches_mesa(mesa, f"scenes_core:{name}", width, height)
    if name not in ("depth_never",):
        assert image[:, :, :3].any(), "the scene drew nothing at all"


@pytest.mark.parametrize(
    "name", ["grid_display_list", "grid_vertex_arrays", "grid_elements_in_display_list"]
)
def test_lists_and_arrays_draw_what_immediate_mode_draws(name):
    immediate = render_glemu("scenes_core:grid_immediate", 64, 64)
    assert np.array_equal(render_glemu(f"scenes_core:{name}", 64, 64), immediate)

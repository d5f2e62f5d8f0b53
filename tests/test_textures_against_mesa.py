"""Texture state, errors and queries, compared with Mesa through PyOpenGL."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "texture_objects",
    "texture_parameters",
    "texture_environment",
    "texgen",
    "teximage_errors",
    "teximage_contents",
    "teximage_in_lists",
    "generated_mipmaps",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_textures:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))

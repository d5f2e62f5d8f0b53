"""Texture state, errors and queries, compared with Mesa through PyOpenGL."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_mesa, assert_same_observations, run_glemu
from reference_pyopengl import is_3
from scenes_texture_matrix import AFTER_POP, CELL, SCENES

PROBES = [
    "texture_objects",
    "texture_parameters",
    "texture_environment",
    "texgen",
    "teximage_errors",
    "teximage_contents",
    "teximage_in_lists",
    "teximage_in_lists_unpacked",
    "generated_mipmaps",
    "border_color_in_lists",
    "color_index_images",
    "color_index_images_in_lists",
    "swapped_images_in_lists",
    "copied_images",
    "images_1d",
    "generated_mipmaps_1d",
    "texture_3d_state",
    "teximage_3d_errors",
    "teximage_3d_contents",
    "generated_mipmaps_3d",
    "cube_map_images",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_textures:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.parametrize(
    "probe",
    [
        "listed_formats",
        "generic_formats",
        "specific_formats",
        "compressed_errors",
        "compressed_in_lists",
        "derived_levels",
        "read_back",
        "pyopengl_conventions",
        "palette_example",
        "cube_and_3d_forms",
    ],
)
def test_compressed_probe_agrees_with_mesa(mesa, probe):
    if probe != "listed_formats" and is_3(mesa):
        pytest.skip(
            "PyOpenGL 3.1's glGetCompressedTexImage raises AttributeError (its wrapper calls "
            "glget.glGetTexLevelParameteriv, which 3.1 lacks): the probes read levels by it"
        )
    name = f"probes_compressed:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


@pytest.mark.parametrize(
    "probe",
    [
        "uploads",
        "transfer_and_swapping",
        "copies",
        "sub_images_and_errors",
        "generated_mipmaps",
        "pyopengl_forms",
    ],
)
def test_depth_texture_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_depth:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


def _checks_across(image, cells, size):
    """How many times the color changes along the middle row of each cell."""
    row = image[size // 2, :, :3].astype(int)
    return [
        int((np.abs(np.diff(row[size * k : size * (k + 1)], axis=0)).sum(axis=1) > 0).sum())
        for k in range(cells)
    ]


def test_texture_matrix_applies_when_mesa_validation_says(mesa):
    width, height = SCENES["after_pop"]
    image = assert_matches_mesa(mesa, "scenes_texture_matrix:after_pop", width, height)
    # Scaled by 3: 11 changes across a cell; unapplied: 3 (the cells of the module's doc).
    expected = [11] + [3] * 5 + [11] * 4 + [11, 3, 3, 3]
    assert _checks_across(image, AFTER_POP + 4, CELL) == expected

"""Stipples, polygon modes with edge flags, polygon offset, user clip planes and the scissor
test against Mesa, by the one rule of glemu.reference.compare; their state (initial values, errors,
glGet, glPushAttrib) against Mesa; where glemu follows the specification instead; images
independent of the band count."""

from __future__ import annotations

import numpy as np
import pytest
import scenes_polygon_modes
from conftest import assert_matches_mesa, assert_same_observations, render_with_bands, run_glemu
from scenes_polygon_modes import SCENES

import glemu
import glemu.GL as gl


@pytest.mark.parametrize("name", sorted(SCENES))
def test_scene_matches_mesa(mesa, name):
    width, height = SCENES[name]
    image = assert_matches_mesa(mesa, f"scenes_polygon_modes:{name}", width, height)
    assert image[:, :, :3].any(), "the scene drew nothing at all"


@pytest.mark.parametrize(
    "probe",
    [
        "initial_state",
        "state_errors",
        "state_in_begin_end_and_lists",
        "clip_plane_transforms",
        "stipples_and_pixel_store",
        "push_and_pop_attributes",
        "stipple_unpacked_when_compiled",
    ],
)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"scenes_polygon_modes:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


def test_filled_polygons_are_offset_as_llvmpipe_offsets_them(mesa):
    """llvmpipe offsets filled polygons with any of the three offset enables on, not with
    GL_POLYGON_OFFSET_FILL alone as GL 2.1 section 3.5.5 says (offset-without-fill-enable)."""
    name = "scenes_polygon_modes:coplanar_triangles_offset"
    ours = run_glemu(name, 32, 32)
    assert_same_observations(ours, mesa.run(name, 32, 32))
    assert ours == [[0, 255, 0]] * 3 + [[255, 0, 0]]  # the offset one wins, but with none


@pytest.mark.parametrize(
    "scene",
    [
        "wireframe_over_solid_with_offset",
        "polygon_modes_front_line_back_fill",
        "scissored_clears_and_draws",
    ],
)
def test_same_image_for_1_2_and_4_bands(scene):
    color, depth = render_with_bands(f"scenes_polygon_modes:{scene}", *SCENES[scene], 1)
    for bands in (2, 4):
        other_color, other_depth = render_with_bands(
            f"scenes_polygon_modes:{scene}", *SCENES[scene], bands
        )
        assert np.array_equal(other_color, color), bands
        assert np.array_equal(other_depth, depth), bands


def test_no_new_feature_leaves_triangles_as_they_were():
    """With every new enable off, the disabled state (a plane, an offset, a stipple, a
    scissor box) changes no pixel."""

    def draw(gl_, configure):
        context = glemu.Context(48, 48)
        context.make_current()
        configure()
        scenes_polygon_modes._lit(gl_)
        scenes_polygon_modes._perspective(gl_, 50, 1.0, 1.0, 10.0)
        gl_.glTranslatef(0, 0, -4)
        scenes_polygon_modes._sphere(gl_, 1.6, 12, 8)
        return context.read_rgba()

    def configure():
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1, 0, 0, 0))
        gl.glPolygonOffset(3, 5)
        gl.glLineStipple(3, 0x0F0F)
        gl.glPolygonStipple(bytes(range(128)))
        gl.glScissor(3, 4, 5, 6)

    assert np.array_equal(draw(gl, lambda: None), draw(gl, configure))

"""Stipples, polygon modes with edge flags, polygon offset, user clip planes and the scissor
test against Mesa, by the one rule of glemu.compare; their state (initial values, errors,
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


def _coplanar_triangles(gl_, enable: int | None) -> np.ndarray:
    """A red triangle, then a green one in the same plane offset towards the eye with only
    ``enable`` on: the green one wins GL_LESS only if it was offset."""
    context = glemu.Context(32, 32)
    context.make_current()
    gl_.glEnable(gl_.GL_DEPTH_TEST)
    gl_.glClear(gl_.GL_COLOR_BUFFER_BIT | gl_.GL_DEPTH_BUFFER_BIT)
    for color, offset in (((1, 0, 0), None), ((0, 1, 0), enable)):
        if offset is not None:
            gl_.glEnable(offset)
            gl_.glPolygonOffset(-2, -4)
        gl_.glBegin(gl_.GL_TRIANGLES)
        gl_.glColor3f(*color)
        gl_.glVertex3f(-0.9, -0.9, 0.0)
        gl_.glVertex3f(0.9, -0.9, 0.5)
        gl_.glVertex3f(0.0, 0.9, -0.5)
        gl_.glEnd()
    return context.read_rgb()[16, 16]


@pytest.mark.parametrize(
    ("enable", "winner"),
    [
        ("GL_POLYGON_OFFSET_FILL", (0, 255, 0)),
        ("GL_POLYGON_OFFSET_LINE", (255, 0, 0)),
        ("GL_POLYGON_OFFSET_POINT", (255, 0, 0)),
    ],
)
def test_only_the_fill_enable_offsets_filled_polygons(enable, winner):
    """GL 2.1 section 3.5.5: the offset applies to filled polygons with POLYGON_OFFSET_FILL
    alone (llvmpipe offsets them whichever enable is on: conformance/MESA_DEVIATIONS.md)."""
    assert tuple(_coplanar_triangles(gl, getattr(gl, enable))) == winner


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


def _strips_and_fans(flags: list[bool]) -> np.ndarray:
    context = glemu.Context(48, 32)
    context.make_current()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    scenes_polygon_modes._pixels(gl, 48, 32)
    for mode, points in (
        (gl.GL_TRIANGLE_STRIP, [(2, 2), (3, 29), (12, 3), (14, 28), (22, 2)]),
        (gl.GL_TRIANGLE_FAN, [(36, 16), (46, 3), (46, 29), (30, 30), (26, 4)]),
        (gl.GL_QUAD_STRIP, [(24, 10), (24, 20), (30, 11), (29, 21)]),
    ):
        scenes_polygon_modes._shape(gl, mode, points, edges=flags)
    gl.glEdgeFlag(gl.GL_TRUE)
    return context.read_rgba()


def test_edge_flags_do_not_hide_edges_of_strips_and_fans():
    """GL 2.1 section 2.6.2: only polygons, separate triangles and separate quads take edge
    flags; strips and fans draw every edge (Mesa applies the flags to them too:
    conformance/MESA_DEVIATIONS.md)."""
    image = _strips_and_fans([True])
    assert image[:, :, :3].any()
    assert np.array_equal(_strips_and_fans([False, True, False]), image)
    assert np.array_equal(_strips_and_fans([False]), image)

"""Per-pixel (Phong) shading: GL_WIN_phong_shading's GL_PHONG_WIN, and the same switched on
from outside with Context(shading="phong") or GLEMU_SHADING=phong."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
from conftest import render_glemu

import glemu
import glemu.GL as gl
from glemu.reference.compare import compare_images
from glemu.reference.scenes import resolve_scene


def _render(scene: str, shading: str | None, size: int = 96) -> np.ndarray:
    context = glemu.Context(size, size, shading=shading)
    context.make_current()
    resolve_scene(f"scenes_lighting:{scene}")(gl)
    return context.read_rgba()


def _mean_error(image: np.ndarray, reference: np.ndarray) -> float:
    return float(np.abs(image.astype(float) - reference.astype(float))[:, :, :3].mean())


def test_per_pixel_equals_per_vertex_on_a_flat_surface():
    gouraud = _render("flat_plane_one_normal", None)
    phong = _render("flat_plane_one_normal", "phong")
    result = compare_images(phong, gouraud)
    print(f"flat plane, Phong against Gouraud: {result}")
    assert result.passed and result.max_difference <= 1


def test_per_pixel_is_closer_to_a_finely_tessellated_sphere(mesa):
    """Phong on a coarse sphere against Mesa's Gouraud of a fine one, and glemu's own
    Gouraud of the coarse one against the same: per-pixel lighting must be closer."""
    reference = mesa.render("scenes_lighting:sphere_fine", 96, 96)
    coarse_gouraud = _render("sphere_coarse", None)
    coarse_phong = _render("sphere_coarse", "phong")
    gouraud_error = _mean_error(coarse_gouraud, reference)
    phong_error = _mean_error(coarse_phong, reference)
    print(
        f"mean error against Mesa's fine sphere: Gouraud {gouraud_error:.3f}, "
        f"Phong {phong_error:.3f}"
    )
    assert phong_error < 0.6 * gouraud_error


def test_per_pixel_textured_equals_per_vertex_on_a_flat_surface():
    gouraud = _render("flat_plane_textured", None)
    phong = _render("flat_plane_textured", "phong")
    result = compare_images(phong, gouraud)
    print(f"textured flat plane, Phong against Gouraud: {result}")
    assert result.passed and result.max_difference <= 1
    assert len(np.unique(gouraud.reshape(-1, 4), axis=0)) > 2  # lit and textured, not flat


def test_per_pixel_textured_is_closer_to_a_finely_tessellated_sphere(mesa):
    """The textured spheres: the texture is sampled alike per pixel and per vertex, and
    per-pixel lighting under it is still closer to Mesa's fine sphere."""
    reference = mesa.render("scenes_lighting:sphere_fine_textured", 96, 96)
    gouraud_error = _mean_error(_render("sphere_coarse_textured", None), reference)
    phong_error = _mean_error(_render("sphere_coarse_textured", "phong"), reference)
    print(
        f"mean error against Mesa's fine textured sphere: Gouraud {gouraud_error:.3f}, "
        f"Phong {phong_error:.3f}"
    )
    assert phong_error < 0.6 * gouraud_error


def test_phong_shade_model_matches_the_context_switch():
    """glShadeModel(GL_PHONG_WIN) draws what Context(shading="phong") draws for GL_SMOOTH,
    and GL_SHADE_MODEL reads back the program's own choice."""
    assert np.array_equal(_render("phong_shade_model", None), _render("sphere_coarse", "phong"))
    context = glemu.Context(8, 8, shading="phong")
    context.make_current()
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH
    assert b"GL_WIN_phong_shading" in gl.glGetString(gl.GL_EXTENSIONS)


def test_phong_is_not_gouraud_on_the_coarse_sphere():
    assert not compare_images(
        _render("sphere_coarse", "phong"), _render("sphere_coarse", None)
    ).passed


def test_two_sided_and_separate_specular_per_pixel():
    for scene in (
        "two_sided_cw",
        "two_sided_ccw",
        "separate_specular_color",
        "eight_lights",
        "color_material_ambient_and_diffuse",
        "material_changes_inside_begin_end",
    ):
        phong = _render(scene, "phong", 64)
        gouraud = _render(scene, None, 64)
        # Both lit the same surfaces: per-pixel differs from per-vertex in shading only.
        assert (phong[:, :, :3].sum(-1) > 30).sum() > 0.8 * (gouraud[:, :, :3].sum(-1) > 30).sum()


def test_environment_variable_switches_an_unchanged_program(tmp_path):
    script = tmp_path / "program.py"
    script.write_text(
        "import sys, numpy as np\n"
        f"sys.path.insert(0, {os.path.dirname(__file__)!r})\n"
        "import glemu, glemu.GL as gl\n"
        "from scenes_lighting import sphere_coarse\n"
        "c = glemu.Context(96, 96)\n"
        "sphere_coarse(gl)\n"
        "np.save(sys.argv[1], c.read_rgba())\n"
    )
    out = tmp_path / "image.npy"
    env = dict(os.environ, GLEMU_SHADING="phong")
    subprocess.run([sys.executable, str(script), str(out)], env=env, check=True, timeout=300)
    assert np.array_equal(np.load(out), _render("sphere_coarse", "phong"))
    assert not np.array_equal(np.load(out), render_glemu("scenes_lighting:sphere_coarse", 96, 96))

"""``glemu bench``: every scene gives a complete row, and draws in glemu what Mesa draws.

The command runs as users run it, on a tiny window with one frame per scene; the images it
saves are judged here by glemu.reference.compare's rule, so the benchmark is known to time the right
pictures. Timings are never asserted (the machine is shared).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from glemu.reference.bench.runner import GLEMU, GLEMU_GOURAUD, MESA, format_report
from glemu.reference.bench.scenes import SCENES
from glemu.reference.compare import RULE, compare_images

SIZE = 48


def _bench(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    command = [sys.executable, "-m", "glemu.cli", "bench", "--frames", "1", "--repeat", "1"]
    return subprocess.run(
        [*command, *args], capture_output=True, text=True, env=env, timeout=300, check=False
    )


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def bench_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bench")
    run = _bench("--size", str(SIZE), "--warmup", "0", "--json", "--save-images", str(folder))
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout), folder


def _image(folder, scene: str, side: str) -> np.ndarray:
    with Image.open(folder / f"{scene}-{SIZE}-{side}.png") as image:
        return np.asarray(image)


def test_every_scene_has_a_complete_row(bench_run):
    report, _ = bench_run
    assert "llvmpipe" in report["mesa"]
    rows = {row["scene"]: row for row in report["rows"]}
    assert list(rows) == [scene.name for scene in SCENES]
    for row in rows.values():
        assert "error" not in row, row
        assert row["glemu_ms"] > 0 and row["mesa_ms"] > 0
        assert row["ratio"] == pytest.approx(row["glemu_ms"] / row["mesa_ms"])
        assert row["image"]["passed"], row
    assert rows["teapots"]["window"] == [SIZE, round(SIZE * 6 / 5)]
    immediate = rows["immediate"]
    assert immediate["calls_per_frame"] == 2 * 25 * 48 * 49 * 2  # normal + vertex, quad strips
    assert set(immediate["ns_per_call"]) == {GLEMU, MESA}
    phong = rows["phong"]
    assert phong["gouraud_ms"] > 0
    assert phong["phong_over_gouraud"] == pytest.approx(phong["glemu_ms"] / phong["gouraud_ms"])
    table = format_report(report).splitlines()
    for scene in SCENES:
        line = next(line for line in table if line.startswith(f"{scene.name} "))
        glemu_ms, mesa_ms, ratio, image = line.split()[3:7]
        assert float(glemu_ms) > 0 and float(mesa_ms) > 0
        assert ratio.endswith("x") and image == "same"


@pytest.mark.parametrize("scene", SCENES, ids=lambda scene: scene.name)
def test_glemu_draws_each_bench_scene_as_mesa_does(bench_run, scene):
    _, folder = bench_run
    ours = _image(folder, scene.name, GLEMU_GOURAUD if scene.phong else GLEMU)
    reference = _image(folder, scene.name, MESA)
    assert len(np.unique(reference.reshape(-1, 4), axis=0)) > 20  # the scene draws something
    result = compare_images(ours, reference)
    print(f"{scene.name}: {result}")
    assert result.passed, f"{scene.name}: {result} (rule: {RULE})"


def test_the_phong_row_is_shaded_per_pixel(bench_run):
    _, folder = bench_run
    phong, gouraud = _image(folder, "phong", GLEMU), _image(folder, "phong", GLEMU_GOURAUD)
    assert compare_images(phong, gouraud).bad_pixels > 0


def test_the_blend_row_shows_the_fogged_floor_through_its_layers(bench_run):
    # The floor (the lower part) shows through the translucent layers, changing with the
    # distance (the light's falloff, the fog); above it, the clear color under the layers.
    _, folder = bench_run
    for side in (GLEMU, MESA):
        image = _image(folder, "blend", side).astype(int)
        sky, far, near = image[2, SIZE // 2], image[SIZE // 2 + 4, SIZE // 2], image[-2, SIZE // 2]
        assert np.abs(sky - near).max() >= 4, (side, sky, near)
        assert np.abs(far - near).max() >= 2, (side, far, near)


def test_startup_figures_time_a_cold_and_a_warm_glemu_run(tmp_path):
    program = tmp_path / "clear.py"
    program.write_text(CLEARING_PROGRAM)
    run = _bench("--startup", "--program", str(program), "--json")
    assert run.returncode == 0, run.stderr
    (figures,) = json.loads(run.stdout)
    assert figures["program"] == str(program)
    for times in (figures["cold"], figures["warm"], *figures["warm"]["runs"]):
        assert 0 < times["first_frame"] <= times["exit"]
    assert len(figures["warm"]["runs"]) == 1 and figures["imports_only"] > 0


# A program whose first frame needs no kernel, so that even its cold run is quick.
CLEARING_PROGRAM = """
from OpenGL.GL import *
from OpenGL.GLUT import *

def display():
    glClearColor(0.2, 0.4, 0.6, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()

glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutCreateWindow(b"clear")
glutDisplayFunc(display)
glutMainLoop()
"""


def test_without_mesa_it_prints_glemu_figures_alone():
    run = _bench("fill", "--size", "16", env=dict(os.environ, GLEMU_NO_MESA="1"))
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0].startswith("Mesa is unavailable")
    fill = next(line for line in lines if line.startswith("fill "))
    glemu_ms, mesa_ms, ratio = fill.split()[3:6]
    assert float(glemu_ms) > 0 and mesa_ms == "-" and ratio == "-"

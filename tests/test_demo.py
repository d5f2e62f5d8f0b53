"""The README's first command: `glemu render` draws the built-in demo, as Mesa draws it."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
from conftest import assert_matches_mesa
from PIL import Image


def test_demo_scene_matches_mesa(mesa):
    assert_matches_mesa(mesa, "glemu.cli.demo:draw_demo", 512, 384)


def test_glemu_render_writes_the_demo_png(tmp_path):
    out = tmp_path / "demo.png"
    result = subprocess.run(
        [sys.executable, "-m", "glemu.cli", "render", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    assert "wrote" in result.stdout
    image = np.asarray(Image.open(out))
    assert image.shape == (384, 512, 3)
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 1000  # a shaded scene, not a clear

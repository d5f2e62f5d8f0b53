"""Shared fixtures: Mesa (OSMesa llvmpipe through PyOpenGL) as the reference renderer."""

from __future__ import annotations

import numpy as np
import pytest

import glemu
import glemu.GL
from glemu.compare import RULE, compare_images
from glemu.mesa import MesaRenderer, MesaUnavailable, resolve_scene


@pytest.fixture(scope="session")
def mesa():
    """The reference renderer. Its absence is a broken test setup, not a reason to skip:
    `.ci/run` installs PyOpenGL and Debian's libosmesa6."""
    try:
        renderer = MesaRenderer()
    except MesaUnavailable as exc:
        pytest.fail(f"Mesa is needed as the reference renderer: {exc}")
    print(f"\nreference: {renderer.info.renderer}, {renderer.info.version}")
    yield renderer
    renderer.close()


def render_glemu(scene: str, width: int, height: int) -> np.ndarray:
    """The scene drawn by glemu, RGBA top row first, like MesaRenderer.render."""
    context = glemu.Context(width, height)
    context.make_current()
    resolve_scene(scene)(glemu.GL)
    return context.read_rgba()


def assert_matches_mesa(mesa: MesaRenderer, scene: str, width: int, height: int) -> np.ndarray:
    """Render the scene with both, print the comparison, and hold glemu to the rule."""
    reference = mesa.render(scene, width, height)
    ours = render_glemu(scene, width, height)
    result = compare_images(ours, reference)
    print(f"{scene} {width}x{height}: {result}")
    assert result.passed, f"{scene}: {result} (rule: {RULE})"
    return ours

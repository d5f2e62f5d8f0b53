"""Shared fixtures: Mesa (OSMesa llvmpipe through PyOpenGL) as the reference renderer."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import glemu
import glemu.GL
from glemu.reference.compare import RULE, compare_images
from glemu.reference.mesa import MesaRenderer, MesaUnavailable
from glemu.reference.scenes import resolve_scene

# The processes the tests start (glemu's command line, Mesa's worker, whole programs) import
# the glemu of this checkout, whichever glemu is installed (none, or another checkout's).
ROOT = Path(__file__).resolve().parents[1]
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))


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
    return render_with_bands(scene, width, height, None)[0]


def render_with_bands(
    scene: str, width: int, height: int, bands: int | None
) -> tuple[np.ndarray, np.ndarray]:
    """The scene drawn by glemu rasterized in ``bands`` row bands: color and depth."""
    context = glemu.Context(width, height, threads=bands)
    context.make_current()
    resolve_scene(scene)(glemu.GL)
    return context.read_rgba(), context.framebuffer.depth.copy()


def assert_matches_mesa(mesa: MesaRenderer, scene: str, width: int, height: int) -> np.ndarray:
    """Render the scene with both, print the comparison, and hold glemu to the rule."""
    reference = mesa.render(scene, width, height)
    ours = render_glemu(scene, width, height)
    result = compare_images(ours, reference)
    print(f"{scene} {width}x{height}: {result}")
    assert result.passed, f"{scene}: {result} (rule: {RULE})"
    return ours


def run_glemu(probe: str, width: int = 16, height: int = 16):
    """What ``probe`` returns when run on a fresh glemu context, like MesaRenderer.run."""
    context = glemu.Context(width, height)
    context.make_current()
    return resolve_scene(probe)(glemu.GL)


def plain(value):
    """Query results as plain Python data (numpy scalars and arrays to numbers and lists)."""
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()] if value.ndim else plain(value.item())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    return value


def assert_same_observations(ours, theirs, path="result", rel=1e-6):
    """Equal, but floats within float32 rounding: glemu keeps matrices in double, Mesa in
    float."""
    ours, theirs = plain(ours), plain(theirs)
    if isinstance(theirs, list):
        assert isinstance(ours, list) and len(ours) == len(theirs), f"{path}: {ours} != {theirs}"
        for i, (a, b) in enumerate(zip(ours, theirs, strict=True)):
            assert_same_observations(a, b, f"{path}[{i}]", rel)
    elif isinstance(theirs, float) and isinstance(ours, float):
        assert ours == pytest.approx(theirs, rel=rel, abs=1e-6), f"{path}: {ours} != {theirs}"
    else:
        assert ours == theirs and type(ours) is type(theirs), f"{path}: {ours!r} != {theirs!r}"

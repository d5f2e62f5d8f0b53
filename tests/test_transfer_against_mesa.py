"""Pixel transfer, pixel maps and the color index calls compared with Mesa through PyOpenGL
(tests/probes_transfer.py): errors, queries, display lists, and what glReadPixels and
glTexImage give under the transfer operations."""

from __future__ import annotations

import pytest
from conftest import assert_same_observations, run_glemu

PROBES = [
    "pixel_transfer_state",
    "pixel_map_state",
    "index_state",
    "read_pixels_transfer",
    "tex_image_transfer",
]


@pytest.mark.parametrize("probe", PROBES)
def test_probe_agrees_with_mesa(mesa, probe):
    name = f"probes_transfer:{probe}"
    assert_same_observations(run_glemu(name), mesa.run(name))


# Maps of several sizes (1 to 256) with values that are not 8-bit steps, so that the
# quantization and the lookup index both show.
_MAP_VALUES = {
    "GL_PIXEL_MAP_R_TO_R": [((k * 5 + 1) % 8) / 7.3 for k in range(8)],
    "GL_PIXEL_MAP_G_TO_G": [0.9, 0.123],
    "GL_PIXEL_MAP_B_TO_B": [((k * 37) % 256) / 256.7 for k in range(256)],
    "GL_PIXEL_MAP_A_TO_A": [0.77],
    "GL_PIXEL_MAP_I_TO_R": [((k * 3) % 16) / 15.1 for k in range(16)],
    "GL_PIXEL_MAP_I_TO_G": [((k * 101) % 256) / 255.3 for k in range(256)],
    "GL_PIXEL_MAP_I_TO_B": [0.333],
    "GL_PIXEL_MAP_I_TO_A": [1.0 - k / 64.5 for k in range(64)],
}
_MAPS = [("glPixelMapfv", name, len(values), values) for name, values in _MAP_VALUES.items()]
_SCALE_BIAS = [
    ("glPixelTransferf", "GL_RED_SCALE", 1.37),
    ("glPixelTransferf", "GL_RED_BIAS", -0.21),
    ("glPixelTransferf", "GL_GREEN_SCALE", -0.61),
    ("glPixelTransferf", "GL_GREEN_BIAS", 0.93),
    ("glPixelTransferf", "GL_BLUE_BIAS", 0.117),
    ("glPixelTransferf", "GL_ALPHA_SCALE", 3.3),
]
_MAP_COLOR = [("glPixelTransferi", "GL_MAP_COLOR", 1)]
_INDEX_OPS = [("glPixelTransferi", "GL_INDEX_SHIFT", 1), ("glPixelTransferi", "GL_INDEX_OFFSET", 3)]
_DRAW_CASES = [
    ("GL_COLOR_INDEX", _MAPS),
    ("GL_COLOR_INDEX", _MAPS + _INDEX_OPS),
    ("GL_COLOR_INDEX", _MAPS + _INDEX_OPS + _SCALE_BIAS + _MAP_COLOR),
]


def _transfer_state(settings: list) -> tuple:
    """glemu's PixelModeState and PixelMaps after ``settings`` (glemu's own commands,
    compared with Mesa's by the probes above)."""
    import glemu
    import glemu.GL as gl

    ctx = glemu.Context(4, 4)
    for name, *args in settings:
        getattr(gl, name)(*(getattr(gl, a) if isinstance(a, str) else a for a in args))
    return ctx.pixel_mode, ctx.pixel_maps


def test_color_index_draw_pixels_agrees_with_mesa(mesa):
    """pixels/transfer.py for glDrawPixels(GL_COLOR_INDEX), against what Mesa 22.3.6 writes:
    index_to_rgba (the I_TO_RGBA maps at ``index & (N - 1)``, no index shift or offset),
    then, measured so (the source read suggested none), the RGBA scale, bias and MAP_COLOR
    as on the CPU (``rgba_transfer_cpu``), stored as 8 bits. Every output is then an 8-bit
    value the fragment path keeps, so the bytes compare exactly."""
    import numpy as np

    from glemu.pixels import convert, transfer

    rng = np.random.default_rng(22)
    cases = [
        (fmt, settings, rng.integers(0, 256, 16 * 16, np.uint8)) for fmt, settings in _DRAW_CASES
    ]
    theirs = mesa.run_each(
        "probes_transfer:draw_pixels", [(f, s, d.tobytes()) for f, s, d in cases]
    )
    for (_, settings, data), (error, pixels) in zip(cases, theirs, strict=True):
        mode, maps = _transfer_state(settings)
        ours = transfer.index_to_rgba(maps, data.reshape(16, 16))
        if mode.transfer_ops:
            rgba = transfer.rgba_transfer_cpu(mode, maps, ours / np.float32(255), clamp=True)
            ours = convert.float_to_ubyte(rgba).astype(np.uint8)
        got = np.frombuffer(pixels, np.uint8).reshape(16, 16, 4)
        assert error == 0
        bad = np.argwhere((ours != got).any(axis=-1))
        assert not len(bad), f"{len(bad)} pixels differ, first {bad[0]}: " + (
            f"{ours[tuple(bad[0])]} != {got[tuple(bad[0])]}"
        )

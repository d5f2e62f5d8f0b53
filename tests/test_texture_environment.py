"""The texture environment (glemu.texture.environment) against Mesa: every legacy mode on
every base format, and GL_COMBINE states of every function with varied sources, operands
and scales, one and two units; each fragment's primary color and texel are known, Mesa's
pixels must equal the combiner's result taken to 8 bits as the color write takes it."""

from __future__ import annotations

import numba as nb
import numpy as np
import pytest

from glemu.core import enums as E
from glemu.fragment.stages import color_word
from glemu.texture import environment as T

SIZE, TEXELS = 32, 16  # the framebuffer's side (one point a pixel), the texture's
N = SIZE * SIZE
FORMATS = (E.GL_ALPHA, E.GL_LUMINANCE, E.GL_LUMINANCE_ALPHA, E.GL_INTENSITY, E.GL_RGB, E.GL_RGBA)
MODES = (E.GL_MODULATE, E.GL_DECAL, E.GL_BLEND, E.GL_REPLACE, E.GL_ADD)
# A texel's channels from its RGBA data by base format (glTexImage2D from GL_RGBA keeps
# R for L and I), as the sampler delivers them: L (L,L,L,1), A (0,0,0,A), I (I,I,I,I).
EXPANSION = {
    E.GL_ALPHA: "000A", E.GL_LUMINANCE: "RRR1", E.GL_LUMINANCE_ALPHA: "RRRA",
    E.GL_INTENSITY: "RRRR", E.GL_RGB: "RGB1", E.GL_RGBA: "RGBA",
}  # fmt: skip
RGB_FUNCTIONS = (
    E.GL_REPLACE, E.GL_MODULATE, E.GL_ADD, E.GL_ADD_SIGNED, E.GL_INTERPOLATE, E.GL_SUBTRACT,
    E.GL_DOT3_RGB, E.GL_DOT3_RGBA, T.GL_DOT3_RGB_EXT, T.GL_DOT3_RGBA_EXT,
    T.GL_MODULATE_ADD_ATI, T.GL_MODULATE_SIGNED_ADD_ATI, T.GL_MODULATE_SUBTRACT_ATI,
)  # fmt: skip
ALPHA_FUNCTIONS = tuple(f for f in RGB_FUNCTIONS if f in T.ALPHA_FUNCTIONS)
SOURCES = (E.GL_TEXTURE, E.GL_CONSTANT, E.GL_PRIMARY_COLOR, E.GL_PREVIOUS, E.GL_ZERO, E.GL_ONE,
           E.GL_TEXTURE0, E.GL_TEXTURE1)  # fmt: skip
OPERANDS = (E.GL_SRC_COLOR, E.GL_ONE_MINUS_SRC_COLOR, E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)


def _data(rng):
    """Two units' textures (edge values first), the primary colors (half of them k/255,
    half any float in [0, 1]) and which texel each pixel samples."""
    textures = rng.integers(0, 256, (2, TEXELS, TEXELS, 4), dtype=np.uint8)
    textures.reshape(2, -1, 4)[:, :6] = [
        [0, 0, 0, 0], [255, 255, 255, 255], [128, 128, 128, 128], [1, 254, 127, 129],
        [255, 0, 255, 0], [64, 192, 32, 224],
    ]  # fmt: skip
    primary = rng.random((N, 4)).astype(np.float32)
    primary[: N // 2] = (rng.integers(0, 256, (N // 2, 4)) / 255).astype(np.float32)
    primary[:3] = [[0, 0, 0, 0], [1, 1, 1, 1], [0.5, 0.5, 0.5, 0.5]]
    return textures, primary, rng.integers(0, TEXELS * TEXELS, (2, N))


def _random_combine(rng, rgb_function, units):
    """A GL_COMBINE state: the RGB function given, the rest drawn."""
    sources = SOURCES[: 6 + units]
    combine = {
        E.GL_COMBINE_RGB: rgb_function,
        E.GL_COMBINE_ALPHA: ALPHA_FUNCTIONS[rng.integers(len(ALPHA_FUNCTIONS))],
        E.GL_RGB_SCALE: (1, 1, 2, 4)[rng.integers(4)],
        E.GL_ALPHA_SCALE: (1, 1, 2, 4)[rng.integers(4)],
    }
    for i in range(3):
        combine[E.GL_SOURCE0_RGB + i] = sources[rng.integers(len(sources))]
        combine[E.GL_SOURCE0_ALPHA + i] = sources[rng.integers(len(sources))]
        combine[E.GL_OPERAND0_RGB + i] = OPERANDS[rng.integers(4)]
        combine[E.GL_OPERAND0_ALPHA + i] = OPERANDS[2 + rng.integers(2)]
    return combine


def _cases(rng):
    """(name, units) of each case."""
    cases = [
        (f"{f:#x} mode {m:#x}", [{"format": f, "mode": m, "env": tuple(rng.random(4))}])
        for f in FORMATS
        for m in MODES
    ]
    # An environment color outside [0, 1] is clamped.
    cases.append(("env color clamped", [{"format": E.GL_RGBA, "mode": E.GL_ADD,
                                         "env": (1.5, -0.5, 2.0, -1.0)}]))  # fmt: skip
    for i in range(8 * len(RGB_FUNCTIONS)):
        function = RGB_FUNCTIONS[i % len(RGB_FUNCTIONS)]
        unit = {
            "format": FORMATS[rng.integers(len(FORMATS))],
            "mode": E.GL_COMBINE,
            "env": tuple(rng.random(4)),
            "combine": _random_combine(rng, function, 1),
        }
        cases.append((f"combine {i}", [unit]))
    for i in range(24):  # two units: PREVIOUS is unit 0's result, TEXTURE0/1 the crossbar
        units = [
            {
                "format": FORMATS[(i + 5 * u) % 6],
                "mode": E.GL_COMBINE if u or i % 2 else E.GL_MODULATE,
                "env": tuple(rng.random(4)),
                "combine": _random_combine(rng, RGB_FUNCTIONS[rng.integers(13)], 2),
            }
            for u in range(2)
        ]
        cases.append((f"two units {i}", units))
    return cases


@nb.njit(cache=True)
def _environment(combines, units, values, texels, env_colors):
    """The units' combiners in turn over all fragments, then each taken to 8 bits."""
    n = values.shape[1]
    primary = values.copy()
    for i in range(len(units)):
        T.combine_row(combines[i], units[i], values, primary, texels, env_colors, n)
    words = np.empty(n, np.uint32)
    for k in range(n):
        words[k] = color_word(values[0, k], values[1, k], values[2, k], values[3, k])
    return words


def _predicted(units, textures, primary, texel_index):
    """The pixels glemu's combiners make of the case's known fragments."""
    texels = np.zeros((len(units), 4, N), np.float32)
    env_colors = np.zeros((len(units), 4), np.float32)
    combines, enabled = [], []
    for u, unit in enumerate(units):
        data = textures[u].reshape(-1, 4)[texel_index[u]]
        # llvmpipe's 8-bit to float: x * float32(1/255), not x / 255 correctly rounded
        # (which differs for a few values).
        floats = data.astype(np.float32) * np.float32(1 / 255)
        for c, channel in enumerate(EXPANSION[unit["format"]]):
            texels[u, c] = (
                {"0": 0.0, "1": 1.0}.get(channel, None)
                if channel in "01"
                else (floats[:, "RGBA".index(channel)])
            )
        env_colors[u] = np.clip(np.array(unit["env"], np.float32), 0, 1)  # as glTexEnv keeps it
        state = T.COMBINE_DEFAULTS
        for pname, value in unit.get("combine", {}).items():
            state, error = T.combine_parameter(state, pname, float(value))
            assert error == E.GL_NO_ERROR
        combines.append(T.derived_combine(unit["mode"], unit["format"], state))
        enabled.append(u)
    values = np.ascontiguousarray(primary.T)
    words = _environment(tuple(combines), tuple(enabled), values, texels, env_colors)
    return words.view(np.uint8).reshape(N, 4)


def test_environment_matches_mesa(mesa):
    rng = np.random.default_rng(2024)
    textures, primary, texel_index = _data(rng)
    cases = _cases(rng)
    [pixels] = mesa.run_each(
        "probes_texenv:draw_cases",
        [([units for _, units in cases], textures, primary, texel_index)],
        SIZE,
        SIZE,
    )
    differing = []
    for (name, units), theirs in zip(cases, pixels, strict=True):
        ours = _predicted(units, textures, primary, texel_index)
        wrong = np.abs(ours.astype(int) - theirs.astype(int)).max(1)
        if wrong.any():
            differing.append(f"{name}: {np.count_nonzero(wrong)} pixels, max {wrong.max()}")
    print(f"{len(cases)} states x {N} fragments, {len(differing)} differ")
    assert not differing, "; ".join(differing)


# glTexEnvf's combine parameters: legal and illegal values of each kind.
PARAMETER_CALLS = [
    (E.GL_COMBINE_RGB, E.GL_SUBTRACT), (E.GL_COMBINE_RGB, T.GL_DOT3_RGBA_EXT),
    (E.GL_COMBINE_RGB, E.GL_SOURCE0_RGB), (E.GL_COMBINE_RGB, float("nan")),
    (E.GL_COMBINE_RGB, E.GL_ADD + 0.7), (E.GL_COMBINE_ALPHA, E.GL_DOT3_RGB),
    (E.GL_COMBINE_ALPHA, T.GL_MODULATE_SUBTRACT_ATI), (E.GL_SOURCE0_RGB, E.GL_TEXTURE7),
    (E.GL_SOURCE1_RGB, E.GL_TEXTURE0 + 8), (E.GL_SOURCE2_ALPHA, E.GL_ONE),
    (T.GL_SOURCE3_RGB_NV, E.GL_ZERO), (E.GL_SOURCE0_ALPHA, E.GL_SRC_COLOR),
    (E.GL_OPERAND0_ALPHA, E.GL_SRC_COLOR), (E.GL_OPERAND1_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA),
    (E.GL_OPERAND2_RGB, E.GL_ONE_MINUS_SRC_COLOR), (T.GL_OPERAND3_ALPHA_NV, E.GL_SRC_ALPHA),
    (E.GL_OPERAND0_RGB, E.GL_ZERO), (E.GL_RGB_SCALE, 2.0), (E.GL_RGB_SCALE, 2.5),
    (E.GL_RGB_SCALE, 3.0), (E.GL_ALPHA_SCALE, 4.0), (E.GL_ALPHA_SCALE, float("nan")),
    (E.GL_TEXTURE_ENV_MODE, T.GL_REPLACE_EXT), (E.GL_TEXTURE_ENV_MODE, T.GL_COMBINE4_NV),
    (E.GL_TEXTURE_ENV_MODE, E.GL_SUBTRACT),
]  # fmt: skip


def _parameters_as_glemu(calls):
    state, mode, out = T.COMBINE_DEFAULTS, E.GL_MODULATE, []
    for pname, value in calls:
        if pname == E.GL_TEXTURE_ENV_MODE:
            stored = T.env_mode(value)
            error = E.GL_INVALID_ENUM if stored is None else E.GL_NO_ERROR
            mode = mode if stored is None else stored
            out.append((error, mode))
            continue
        state, error = T.combine_parameter(state, pname, value)
        out.append((error, T.combine_value(state, pname)))
    return out


def test_parameters_agree_with_mesa(mesa):
    theirs = mesa.run_each("probes_texenv:texenv_parameters", [(PARAMETER_CALLS,)])[0]
    assert _parameters_as_glemu(PARAMETER_CALLS) == [tuple(x) for x in theirs]


@pytest.mark.parametrize("mode", MODES)
def test_legacy_modes_ignore_the_combine_state(mode):
    """Under a legacy mode the unit's GL_COMBINE state is not read (texstate.c)."""
    changed = T.CombineState(combine_rgb=E.GL_SUBTRACT, rgb_scale=4)
    for base_format in FORMATS:
        assert T.derived_combine(mode, base_format, changed) == T.derived_combine(mode, base_format)

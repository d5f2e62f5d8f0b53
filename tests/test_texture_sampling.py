"""The texture sampler (glemu.texture.sampling) against Mesa's llvmpipe, pixel by pixel.

Each scene is drawn by Mesa (OSMesa, probes_texture.draw_textured: glTexImage with RGBA
bytes, glTexParameter, REPLACE, triangles given in clip space) and replayed by
texture_replay.replay: glemu's triangle setup makes the planes, row_span the rows, and
texture_row the texels, each written as the 8-bit color REPLACE gives. Every pixel must be
equal. Scenes are grouped so that each test takes one round trip to the Mesa worker.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from texture_replay import floor, quad, replay, texture_image, texture_volume, with_r

from glemu.core import enums as E
from glemu.texture import sampling as S

WRAPS = {
    "repeat": E.GL_REPEAT,
    "edge": E.GL_CLAMP_TO_EDGE,
    "clamp": E.GL_CLAMP,
    "border": E.GL_CLAMP_TO_BORDER,
    "mirror": E.GL_MIRRORED_REPEAT,
}
MIN_FILTERS = {
    "nearest": E.GL_NEAREST,
    "linear": E.GL_LINEAR,
    "nmn": E.GL_NEAREST_MIPMAP_NEAREST,
    "lmn": E.GL_LINEAR_MIPMAP_NEAREST,
    "nml": E.GL_NEAREST_MIPMAP_LINEAR,
    "lml": E.GL_LINEAR_MIPMAP_LINEAR,
}
MIPMAPPED = ("nmn", "lmn", "nml", "lml")
BORDER = (0.2, 0.4, 0.6, 0.8)


def params(wrap="repeat", min_filter="lml", mag_filter=E.GL_LINEAR, **extra) -> list:
    """glTexParameter pairs: the wraps, the filters, a border color, then ``extra``."""
    out = [
        (E.GL_TEXTURE_WRAP_S, WRAPS[wrap]),
        (E.GL_TEXTURE_WRAP_T, WRAPS[wrap]),
        (E.GL_TEXTURE_WRAP_R, WRAPS[wrap]),
        (E.GL_TEXTURE_MIN_FILTER, MIN_FILTERS[min_filter]),
        (E.GL_TEXTURE_MAG_FILTER, mag_filter),
        (E.GL_TEXTURE_BORDER_COLOR, BORDER),
    ]
    return out + [(getattr(E, f"GL_TEXTURE_{name.upper()}"), v) for name, v in extra.items()]


def chain(width: int, height: int, seed: int, dims: int = 2) -> list:
    """Random images for every level from width x height down to 1 x 1."""
    levels, level = [], 0
    while True:
        levels.append((level, width, height, texture_image(width, height, seed + level)))
        if width == 1 and height == 1:
            return levels
        width, height, level = max(width // 2, 1), max(height // 2, 1), level + 1


def chain_3d(width: int, height: int, depth: int, seed: int) -> list:
    """Random 3D images for every level from width x height x depth down to 1 x 1 x 1."""
    levels, level = [], 0
    while True:
        levels.append((level, width, height, texture_volume(width, height, depth, seed), depth))
        if width == height == depth == 1:
            return levels
        width, height, depth = max(width // 2, 1), max(height // 2, 1), max(depth // 2, 1)
        level, seed = level + 1, seed + 1


def turned(vertices: list, angle: float, q: float = 1.0, shift=(0.0, 0.0)) -> list:
    """The vertices' texture coordinates turned by ``angle``, moved by ``shift``, and
    given in projective form with q (s q, t q, 0, q)."""
    c, s = math.cos(angle), math.sin(angle)
    out = []
    for x, y, z, w, u, v, _, _ in vertices:
        u, v = c * u - s * v + shift[0], s * u + c * v + shift[1]
        out.append((x, y, z, w, u * q, v * q, 0.0, q))
    return out


def scene(levels, parameters, triangles, dims=2, env_bias=0.0) -> dict:
    return dict(dims=dims, levels=levels, params=parameters, triangles=triangles, env_bias=env_bias)


def assert_all_match(mesa, scenes: dict, size: int, height: int | None = None) -> None:
    """Every scene drawn by Mesa and by glemu's sampler into a window ``size`` wide and
    ``height`` (else ``size``) high, equal in every pixel."""
    names = list(scenes)
    width, height = size, height or size
    references = mesa.run_each(
        "probes_texture:draw_textured", [(scenes[n],) for n in names], width, height
    )
    failures = []
    for name, reference in zip(names, references, strict=True):
        assert reference[..., :3].any(), f"{name}: Mesa drew nothing (an incomplete texture?)"
        # (the channels REPLACE takes from the texture; the others are the current color's)
        channels = list(scenes[name].get("channels", range(4)))
        ours = replay(scenes[name], width, height)[..., channels]
        difference = np.abs(ours.astype(int) - reference[..., channels].astype(int))
        if difference.max() > 0:
            off = int((difference.max(axis=2) > 0).sum())
            failures.append(f"{name}: max difference {difference.max()}, {off} pixels")
    assert not failures, "\n".join(failures)


# A ground plane seen in perspective, its texture turned so that s and t both change
# along rows and columns: LOD varies from quad to quad, the near part magnified.
FLOOR = turned(floor(1.0, 12.0, 1.0, 5.0), 0.4)
DEEP_FLOOR = turned(floor(1.0, 16.0, 2.0, 6.0), 0.6)
LEVELS_16 = chain(16, 16, 7)


def test_magnified_every_wrap_and_filter(mesa):
    """A quad over coordinates beyond [0, 1] on both sides, magnified: power-of-two and
    NPOT images, each wrap mode (AoS path: repeat and edge; SoA: the others) and filter."""
    scenes = {}
    for size in ((4, 4), (3, 5), (17, 9)):
        image = [(0, *size, texture_image(*size, 1))]
        for wrap in WRAPS:
            for name in ("nearest", "linear"):
                filters = params(wrap, name, MIN_FILTERS[name])
                triangles = quad(-0.9, -0.8, 0.95, 0.9, -0.3, -0.2, 1.4, 1.3)
                scenes[f"{size} {wrap} {name}"] = scene(image, filters, triangles)
    assert_all_match(mesa, scenes, 64)


def test_mipmapped_floor_every_wrap_and_filter(mesa):
    """The perspective floor (one LOD per 2x2 quad, magnified near, minified far) in every
    wrap mode, each minification filter with each magnification filter."""
    scenes = {}
    for wrap in WRAPS:
        for name in MIN_FILTERS:
            for mag in (E.GL_NEAREST, E.GL_LINEAR):
                scenes[f"{wrap} {name} mag {mag:#x}"] = scene(
                    LEVELS_16, params(wrap, name, mag), DEEP_FLOOR
                )
    assert_all_match(mesa, scenes, 64)


def test_quads_follow_the_stored_rows(mesa):
    """Windows of odd heights and widths: the quads pair rows 2k, 2k + 1 counted from the
    top of the buffer as stored (GL's rows from the bottom pair the other way there)."""
    scenes = {}
    for wrap in ("repeat", "clamp"):
        for name in ("nmn", "lml", "linear"):
            for mag in (E.GL_NEAREST, E.GL_LINEAR):
                parameters = params(wrap, name, mag)
                scenes[f"{wrap} {name} {mag:#x}"] = scene(LEVELS_16, parameters, DEEP_FLOOR)
    assert_all_match(mesa, scenes, 61, 63)
    assert_all_match(mesa, scenes, 64, 63)


def test_npot_mipmaps(mesa):
    """NPOT base images and their halved chains (17x9 to 8x4 ... 1x1, 3x5, 5x3), and
    images one texel high or wide."""
    scenes = {}
    for size in ((17, 9), (3, 5), (5, 3), (16, 1), (1, 16), (7, 1)):
        for wrap in ("repeat", "edge", "mirror", "clamp"):
            for name in ("nmn", "lml"):
                scenes[f"{size} {wrap} {name}"] = scene(
                    chain(*size, 20), params(wrap, name), turned(floor(1.0, 10.0, 3.0, 9.0), 0.3)
                )
    assert_all_match(mesa, scenes, 64)


def test_one_dimensional_textures(mesa):
    """1D textures (t ignored, rho from s alone), mipmapped and not, on the floor and on a
    quad, NPOT and power-of-two."""
    scenes = {}
    for width in (7, 32):
        levels = [(k, w, 1, data) for k, w, _, data in chain(width, 1, 90)]
        for wrap in WRAPS:
            for name, mag in (
                ("linear", E.GL_NEAREST),
                ("nml", E.GL_LINEAR),
                ("lmn", E.GL_NEAREST),
            ):
                parameters = params(wrap, name, mag)
                scenes[f"{width} {wrap} {name} floor"] = scene(levels, parameters, FLOOR, dims=1)
                flat = quad(-1, -1, 1, 1, -0.3, 0.0, 1.3, 1.0)
                scenes[f"{width} {wrap} {name} quad"] = scene(levels, parameters, flat, dims=1)
        bias = params("repeat", "lml", lod_bias=0.4)
        scenes[f"{width} bias"] = scene(levels, bias, FLOOR, dims=1)
    assert_all_match(mesa, scenes, 64)


def test_3d_textures_magnified(mesa):
    """3D textures magnified over a quad whose r runs across it beyond [0, 1]: power-of-two
    and NPOT volumes, each wrap mode on every axis, the r wrap alone off the AoS path."""
    scenes = {}
    for size in ((4, 4, 4), (3, 5, 6), (2, 3, 1)):
        image = [(0, size[0], size[1], texture_volume(*size, 3), size[2])]
        triangles = with_r(quad(-0.9, -0.8, 0.95, 0.9, -0.3, -0.2, 1.4, 1.3), 0.7, -0.6, 0.2)
        for wrap in WRAPS:
            for name in ("nearest", "linear"):
                filters = params(wrap, name, MIN_FILTERS[name])
                scenes[f"{size} {wrap} {name}"] = scene(image, filters, triangles, dims=3)
        for name in ("nearest", "linear"):
            only_r = params("repeat", name, MIN_FILTERS[name]) + [(E.GL_TEXTURE_WRAP_R, E.GL_CLAMP)]
            scenes[f"{size} clamp r {name}"] = scene(image, only_r, triangles, dims=3)
    assert_all_match(mesa, scenes, 64)


def test_3d_textures_mipmapped(mesa):
    """3D mipmaps on the perspective floor, r changing across and into the distance (rho's
    third term), cubes and boxes, every minification filter, both paths."""
    scenes = {}
    floor_r = with_r(FLOOR, 0.4, 0.3, 0.1)
    for size in ((16, 16, 16), (16, 8, 32), (8, 8, 2)):
        levels = chain_3d(*size, 40)
        for wrap in ("repeat", "edge", "clamp", "mirror"):
            for name in MIN_FILTERS:
                for mag in (E.GL_NEAREST, E.GL_LINEAR):
                    scenes[f"{size} {wrap} {name} {mag:#x}"] = scene(
                        levels, params(wrap, name, mag), floor_r, dims=3
                    )
        scenes[f"{size} bias"] = scene(levels, params("repeat", "lml", lod_bias=0.7), floor_r, 3)
    assert_all_match(mesa, scenes, 64)


def _directions(corners: list, q: float = 1.0) -> list:
    """Two triangles over the window whose corners point the ``corners`` directions (the
    bottom left, bottom right, top right, top left), each (s, t, r) times q."""
    xy = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))
    v = [
        (x, y, 0.0, 1.0, s * q, t * q, r * q, q)
        for (x, y), (s, t, r) in zip(xy, corners, strict=True)
    ]
    return [v[0], v[1], v[2], v[0], v[2], v[3]]


def assert_cubes_match(mesa, scenes: dict, size: int) -> None:
    """Every cube map scene drawn by Mesa and by glemu (the whole pipeline), equal in
    every pixel."""
    import probes_texture

    import glemu

    names = list(scenes)
    references = mesa.run_each(
        "probes_texture:draw_cube", [(scenes[n],) for n in names], size, size
    )
    failures = []
    for name, reference in zip(names, references, strict=True):
        assert reference[..., :3].any(), f"{name}: Mesa drew nothing"
        glemu.Context(size, size).make_current()
        ours = probes_texture.draw_cube(glemu.GL, scenes[name])
        difference = np.abs(ours.astype(int) - reference.astype(int))
        if difference.max() > 0:
            off = int((difference.max(axis=2) > 0).sum())
            failures.append(f"{name}: max difference {difference.max()}, {off} pixels")
    assert not failures, "\n".join(failures)


# Directions sweeping across faces and their edges, magnified, and a wide sweep whose
# faces are minified (one quad's LOD from its reference pixel's face).
CUBE_VIEWS = {
    "front": _directions([(-0.8, -0.7, 1.0), (0.9, -0.6, 1.0), (0.7, 0.8, 1.0), (-0.6, 0.9, 1.0)]),
    "edges": _directions(
        [(-1.0, -0.4, 0.3), (0.5, -1.0, -0.2), (1.0, 0.6, -0.5), (-0.3, 1.0, 0.9)]
    ),
    "sweep": _directions(
        [(-3.0, -2.0, 1.0), (3.0, -1.0, -2.0), (2.0, 3.0, -1.0), (-1.0, 2.0, 3.0)], q=2.0
    ),
    "corner": _directions(
        [(1.0, 1.0, 1.0), (1.0, -1.0, 1.0), (-1.0, -1.0, -1.0), (-1.0, 1.0, 1.0)]
    ),
}


def test_cube_maps(mesa):
    """Cube maps: each face chosen per pixel and its (s, t) as llvmpipe's cube lookup
    computes them, every wrap on the faces (AoS: repeat, edge; SoA: the others), nearest
    and linear, and mipmapped with the LOD from the reference pixel's face derivatives."""
    scenes = {}
    for view, triangles in CUBE_VIEWS.items():
        for wrap in WRAPS:
            for name in ("nearest", "linear", "nmn", "lml", "nml"):
                filters = [(E.GL_TEXTURE_WRAP_S, WRAPS[wrap]), (E.GL_TEXTURE_WRAP_T, WRAPS[wrap])]
                filters += [(E.GL_TEXTURE_MIN_FILTER, MIN_FILTERS[name])]
                filters += [
                    (E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST if name == "nml" else E.GL_LINEAR)
                ]
                scene = dict(
                    seed=len(scenes), size=16, levels=5, params=filters, triangles=triangles
                )
                scenes[f"{view} {wrap} {name}"] = scene
    assert_cubes_match(mesa, scenes, 64)


def test_border_color(mesa):
    """The border color, given in and out of [0, 1], where GL_CLAMP and CLAMP_TO_BORDER
    read it (GL_CLAMP with NEAREST never does)."""
    image = [(0, 4, 4, texture_image(4, 4, 2))]
    scenes = {}
    for border in ((0.3, 0.5, 1 / 3, 0.7), (1.5, -0.2, 0.999, 0.001)):
        for wrap in ("clamp", "border"):
            for name in ("nearest", "linear"):
                parameters = params(wrap, name, MIN_FILTERS[name], border_color=border)
                triangles = quad(-1, -1, 1, 1, -0.6, -0.4, 1.5, 1.7)
                scenes[f"{border} {wrap} {name}"] = scene(image, parameters, triangles)
    for name in MIPMAPPED:
        scenes[f"floor {name}"] = scene(LEVELS_16, params("border", name), FLOOR)
    assert_all_match(mesa, scenes, 64)


def test_base_formats(mesa):
    """L, A, I, LA and RGB textures (from RGBA data: L and I take R): their texels, and the
    border color expanded as the texels are (GL_LUMINANCE's border is (R, R, R, 1), ...),
    blended with it on the SoA path."""
    formats = {  # the channels REPLACE takes from the texture
        E.GL_LUMINANCE: (0, 1, 2),
        E.GL_ALPHA: (3,),
        E.GL_INTENSITY: (0, 1, 2, 3),
        E.GL_LUMINANCE_ALPHA: (0, 1, 2, 3),
        E.GL_RGB: (0, 1, 2),
    }
    scenes = {}
    for base_format, channels in formats.items():
        for wrap in ("clamp", "border", "repeat"):
            for name in ("linear", "lml"):
                parameters = params(wrap, name, E.GL_LINEAR)
                tag = f"{base_format:#x} {wrap} {name}"
                for label, triangles in (("quad", quad(-1, -1, 1, 1, -0.6, -0.4, 1.5, 1.7)),
                                         ("floor", FLOOR)):  # fmt: skip
                    scenes[f"{tag} {label}"] = dict(
                        scene(chain(8, 8, 30), parameters, triangles),
                        internal=base_format,
                        color=(0.1, 0.3, 0.5, 0.7),
                        channels=channels,
                    )
    assert_all_match(mesa, scenes, 64)


def test_lod_bias(mesa):
    """The texture's and the environment's LOD bias, summed and quantized to 1/256 (0.001
    is no bias, 1/512 rounds up to 1/256), and one past the clamp at 16."""
    scenes = {}
    for wrap in ("repeat", "border"):
        for name in MIPMAPPED:
            for bias in (0.3, -0.7, 0.001, 1 / 512, 3 / 512, 20.0):
                parameters = params(wrap, name, lod_bias=float(bias))
                scenes[f"{wrap} {name} {bias}"] = scene(LEVELS_16, parameters, FLOOR)
            for env in (0.5, -0.25):
                parameters = params(wrap, name, lod_bias=0.25)
                scenes[f"{wrap} {name} env {env}"] = scene(LEVELS_16, parameters, FLOOR, 2, env)
    assert_all_match(mesa, scenes, 64)


def test_base_and_max_level_and_lod_range(mesa):
    """GL_TEXTURE_BASE_LEVEL / MAX_LEVEL, and MIN_LOD / MAX_LOD: a range, one LOD
    (MIN_LOD == MAX_LOD), all negative, and MIN_LOD above MAX_LOD."""
    cases = {
        "base 1 max 3": dict(base_level=1, max_level=3),
        "max 1": dict(max_level=1),
        "base 4": dict(base_level=4),
        "lod 1.2..2.5": dict(min_lod=1.2, max_lod=2.5),
        "lod 1.5 only": dict(min_lod=1.5, max_lod=1.5),
        "max lod 0.6": dict(max_lod=0.6),
        "lod -2..-1": dict(min_lod=-2.0, max_lod=-1.0),
        "lod 3 over 1": dict(min_lod=3.0, max_lod=1.0),
    }
    scenes = {}
    for wrap in ("repeat", "border"):
        for name in MIPMAPPED:
            for case, extra in cases.items():
                parameters = params(wrap, name, E.GL_NEAREST, **extra)
                scenes[f"{wrap} {name} {case}"] = scene(LEVELS_16, parameters, FLOOR)
    assert_all_match(mesa, scenes, 64)


def test_projective_coordinates(mesa):
    """glTexCoord4f with q != 1: the same q at every vertex, q varying across the
    triangles, on the floor (each coordinate projected by the reciprocal of q)."""
    scenes = {}
    for wrap in ("repeat", "border"):
        for name in MIPMAPPED:
            parameters = params(wrap, name)
            scenes[f"{wrap} {name} q 3"] = scene(LEVELS_16, parameters, turned(FLOOR, 0.0, 3.0))
            varying = [(*v[:4], *(c * (1 + 0.3 * i) for c in v[4:8])) for i, v in enumerate(FLOOR)]
            scenes[f"{wrap} {name} q varying"] = scene(LEVELS_16, parameters, varying)
    assert_all_match(mesa, scenes, 64)


def test_sensitive_coordinates(mesa):
    """A 512 x 512 image magnified with LINEAR, where one ulp of a coordinate moves the
    8-bit weights: s * (1/q), not s / q (which is 1 off on 7-38 of these pixels at 1024),
    and the wraps' arithmetic on coordinates from -2.7 to 3.1 (mirror: |2 (s/2 -
    round(s/2))|, not 1 - fract on odd repeats)."""
    rng = np.random.default_rng(5)
    image = [(0, 512, 512, texture_image(512, 512, 9))]
    npot = [(0, 500, 300, texture_image(500, 300, 11))]
    ground = turned(floor(1.0, 3.0, 1.5, 1.5), 0.7, shift=(-1.5, -1.2))
    scenes = {}
    for wrap in WRAPS:
        for data, label in ((image, "512"), (npot, "500x300")):
            parameters = params(wrap, "linear", E.GL_LINEAR)
            scenes[f"{label} {wrap} quad"] = scene(
                data, parameters, quad(-1, -1, 1, 1, -2.7, -1.9, 2.3, 3.1)
            )
            scenes[f"{label} {wrap} floor"] = scene(data, parameters, ground)
    qs = rng.uniform(0.3, 3.0, len(ground))
    projective = [(*v[:4], v[4] * q, v[5] * q, 0.0, q) for v, q in zip(ground, qs, strict=True)]
    scenes["512 q random"] = scene(image, params("repeat", "linear"), projective)
    assert_all_match(mesa, scenes, 128)


def test_lod_at_the_switch_points(mesa):
    """Screen-aligned quads whose LOD is exactly 0 (n = 64 texels on 64 pixels: magnified),
    exactly 1 (128), either side of log2(rho) = 0.5 (90, 91; 181, 182), and with biases
    that put it on a half (LINEAR_MIPMAP_NEAREST rounds half to even) or MAX_LOD 0."""
    scenes = {}
    cases = (
        ("linear", E.GL_NEAREST, "repeat"),
        ("nmn", E.GL_LINEAR, "repeat"),
        ("lmn", E.GL_NEAREST, "repeat"),
        ("lmn", E.GL_LINEAR, "clamp"),
        ("nml", E.GL_LINEAR, "clamp"),
    )
    full = quad(-1, -1, 1, 1, 0, 0, 1, 1)
    for n in (64, 128, 90, 91, 181, 182):
        levels = chain(n, n, 60)
        for name, mag, wrap in cases:
            tag = f"{n} {name} {mag:#x} {wrap}"
            scenes[tag] = scene(levels, params(wrap, name, mag), full)
            for bias in (0.5, 1.5, -0.5):
                parameters = params(wrap, name, mag, lod_bias=bias)
                scenes[f"{tag} bias {bias}"] = scene(levels, parameters, full)
            scenes[f"{tag} max lod 0"] = scene(levels, params(wrap, name, mag, max_lod=0.0), full)
    assert_all_match(mesa, scenes, 64)


# -- without Mesa ---------------------------------------------------------------------


def test_fast_log2_is_linear_between_powers_of_two():
    for x, expected in ((1.0, 0.0), (2.0, 1.0), (0.25, -2.0), (1.5, 0.5), (3.0, 1.5), (0.0, -127)):
        assert S.fast_log2(np.float32(x)) == np.float32(expected)


def test_bias_is_quantized_as_the_state_tracker_does():
    assert S.quantized_bias(0.001, 0.0) == 0.0
    assert S.quantized_bias(1 / 512, 0.0) == 1 / 256  # roundf: half away from zero
    assert S.quantized_bias(-1 / 512, 0.0) == -1 / 256
    assert S.quantized_bias(10.0, 10.0) == 16.0
    assert S.quantized_bias(0.3, 0.5) == round(0.8 * 256) / 256


@pytest.mark.parametrize(
    ("wraps", "float_path"),
    [
        ((E.GL_REPEAT, E.GL_CLAMP_TO_EDGE), False),
        ((E.GL_REPEAT, E.GL_CLAMP), True),
        ((E.GL_CLAMP_TO_BORDER, E.GL_REPEAT), True),
        ((E.GL_MIRRORED_REPEAT, E.GL_MIRRORED_REPEAT), True),
    ],
)
def test_the_path_follows_the_wrap_modes(wraps, float_path):
    sampler = S.pack_sampler(2, *wraps, E.GL_LINEAR, E.GL_LINEAR)
    assert bool(sampler[S.S_FLOAT_PATH]) is float_path


def test_lod_paths():
    """Which of lp_build_lod_selector's paths the sampler state takes."""

    def mode(min_filter=E.GL_NEAREST_MIPMAP_NEAREST, mag=E.GL_LINEAR, **kw) -> int:
        sampler = S.pack_sampler(2, E.GL_REPEAT, E.GL_REPEAT, min_filter, mag, last_level=4, **kw)
        return int(sampler[S.S_LOD_MODE])

    assert mode(E.GL_LINEAR, E.GL_LINEAR) == S.LOD_NONE
    assert mode(E.GL_NEAREST, E.GL_LINEAR) == S.LOD_FAST
    assert mode() == S.LOD_FAST
    assert mode(E.GL_LINEAR_MIPMAP_LINEAR) == S.LOD_GENERAL
    assert mode(texture_lod_bias=0.001) == S.LOD_FAST  # quantized to no bias
    assert mode(texture_lod_bias=0.25) == S.LOD_GENERAL
    assert mode(min_lod=0.5) == S.LOD_GENERAL
    assert mode(max_lod=7.0) == S.LOD_GENERAL
    assert mode(min_lod=2.0, max_lod=2.0) == S.LOD_FIXED


def _floor_setup(name: str, wrap: str = "repeat"):
    """The floor scene's planes, spans, texels, levels and sampler, and its replay."""
    from texture_replay import scene_sampler, setup

    floor_scene = scene(LEVELS_16, params(wrap, name, E.GL_NEAREST), FLOOR)
    return setup(floor_scene, 64, 64), scene_sampler(floor_scene), replay(floor_scene, 64, 64)


@pytest.mark.parametrize(("name", "wrap"), [("lml", "repeat"), ("nml", "clamp")])
def test_one_fragment_alone_is_sampled_as_in_its_row(name, wrap):
    """texel_at gives each fragment what texture_row gives it among its row's (the quad
    LOD and the 4 x 2 block's filter choice from the planes, whatever the span)."""
    from glemu.fragment.kernels import row_span
    from glemu.fragment.stages import PLANE_ATTRIBUTES

    prims, (texels, levels, sampler), image = _floor_setup(name, wrap)
    out = np.zeros((4, 1), np.float32)
    checked = 0
    for t in np.flatnonzero(prims.live):
        for y in range(prims.bounds[t, 1], prims.bounds[t, 3] + 1, 3):
            x_first, span = row_span(prims.edges, prims.bounds, t, y)
            for x in range(x_first, x_first + span, 5):
                S.texel_at(prims.planes, t, PLANE_ATTRIBUTES, x, y, texels, levels, sampler, out, 0)
                ours = np.rint(np.clip(out[:, 0], 0, 1) * np.float32(255)).astype(np.uint8)
                assert (ours == image[y, x]).all(), (x, y)
                checked += 1
    assert checked > 100


def test_nan_and_huge_coordinates_read_inside_the_texels():
    """Planes of NaN, infinity and 1e30 sample without reading outside the arrays (the
    values are whatever they are) on both paths, every filter."""
    from glemu.fragment.stages import PLANE_ATTRIBUTES

    texels, levels = S.pack_levels([np.zeros((4, 4, 4), np.uint8), np.zeros((2, 2, 4), np.uint8)])
    out = np.zeros((4, 8), np.float32)
    for value in (np.nan, np.inf, -np.inf, 1e30, -1e30):
        planes = np.full((1, PLANE_ATTRIBUTES + 4, 3), value, np.float32)
        for wrap in WRAPS.values():
            for name in MIN_FILTERS.values():
                sampler = S.pack_sampler(2, wrap, wrap, name, E.GL_LINEAR, last_level=1)
                S.texture_row(planes, 0, PLANE_ATTRIBUTES, 0, 8, 0, texels, levels, sampler, out)


def test_levels_are_llvmpipes(mesa):
    """MAX_LEVELS holds every level of llvmpipe's largest texture."""
    assert mesa.run("probes_texture:max_texture_size") == 2 ** (S.MAX_LEVELS - 1)

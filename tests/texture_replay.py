"""The sampler tests' scenes (probes_texture.py) reproduced with glemu's rasterizer setup and
sampler, no GL involved: the planes from raster.triangles.setup_triangles, each row's span
from fragment.kernels.row_span, the texels from texture.sampling.texture_row."""

from __future__ import annotations

import numba as nb
import numpy as np

from glemu.core import enums as E
from glemu.fragment import kernels, stages
from glemu.fragment.kernels import row_span
from glemu.fragment.key import SHADE_INTERPOLATED
from glemu.fragment.stages import PLANE_ATTRIBUTES
from glemu.jit import intrinsics
from glemu.jit.kernel_cache import sources_stamp
from glemu.raster.triangles import CULL_NONE, setup_triangles, window_positions
from glemu.texture import sampling
from glemu.texture.sampling import (
    effective_max_level,
    expand_base_format,
    pack_levels,
    pack_sampler,
    texture_row,
)

DEFAULTS = {
    E.GL_TEXTURE_WRAP_S: E.GL_REPEAT,
    E.GL_TEXTURE_WRAP_T: E.GL_REPEAT,
    E.GL_TEXTURE_WRAP_R: E.GL_REPEAT,
    E.GL_TEXTURE_MIN_FILTER: E.GL_NEAREST_MIPMAP_LINEAR,
    E.GL_TEXTURE_MAG_FILTER: E.GL_LINEAR,
    E.GL_TEXTURE_BORDER_COLOR: (0.0, 0.0, 0.0, 0.0),
    E.GL_TEXTURE_MIN_LOD: -1000.0,
    E.GL_TEXTURE_MAX_LOD: 1000.0,
    E.GL_TEXTURE_LOD_BIAS: 0.0,
    E.GL_TEXTURE_BASE_LEVEL: 0,
    E.GL_TEXTURE_MAX_LEVEL: 1000,
}


def scene_sampler(scene: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """texels, levels and sampler for the scene's texture and parameters."""
    images: list = [None] * 15
    base_format = scene.get("internal", E.GL_RGBA)
    for level, w, h, data, *depth in scene["levels"]:  # (a 3D level's depth last)
        rgba = np.frombuffer(data, np.uint8).reshape(*depth, h, w, 4)
        images[level] = expand_base_format(rgba, base_format)
    texels, levels = pack_levels(images)
    p = dict(DEFAULTS)
    p.update(scene["params"])
    base = p[E.GL_TEXTURE_BASE_LEVEL]
    last = effective_max_level(base, p[E.GL_TEXTURE_MAX_LEVEL], *levels[base, 1:4])
    sampler = pack_sampler(
        scene["dims"],
        p[E.GL_TEXTURE_WRAP_S],
        p[E.GL_TEXTURE_WRAP_T],
        p[E.GL_TEXTURE_MIN_FILTER],
        p[E.GL_TEXTURE_MAG_FILTER],
        p[E.GL_TEXTURE_BORDER_COLOR],
        p[E.GL_TEXTURE_MIN_LOD],
        p[E.GL_TEXTURE_MAX_LOD],
        p[E.GL_TEXTURE_LOD_BIAS],
        scene.get("env_bias", 0.0),
        base,
        last,
        base_format,
        wrap_r=p[E.GL_TEXTURE_WRAP_R],
    )
    return texels, levels, sampler


def _draw(planes, edges, bounds, live, texels, levels, sampler, image) -> None:
    out = np.empty((4, image.shape[1]), np.float32)
    for t in range(live.shape[0]):
        if not live[t]:
            continue
        for y in range(bounds[t, 1], bounds[t, 3] + 1):
            x_first, span = row_span(edges, bounds, t, y)
            if span <= 0:
                continue
            texture_row(planes, t, PLANE_ATTRIBUTES, x_first, span, y, texels, levels, sampler, out)
            for i in range(span):
                for c in range(4):
                    v = min(max(out[c, i], np.float32(0.0)), np.float32(1.0))
                    image[y, x_first + i, c] = np.uint8(np.rint(np.float32(v * np.float32(255.0))))


# Numba checks a cached function against its own file only: named after the sources it
# inlines, the driver compiles again when the sampler changes.
_draw.__qualname__ += "__" + sources_stamp(sampling, stages, kernels, intrinsics)
_draw = nb.njit(cache=True)(_draw)


def setup(scene: dict, width: int, height: int):
    """The scene's triangles set up by glemu's rasterizer (raster.triangles.SetUp)."""
    vertices = np.asarray(scene["triangles"], np.float64)
    clip = np.ascontiguousarray(vertices[:, :4], np.float32)
    scale = np.array([width / 2, -height / 2, 0.5], np.float32)
    translate = np.array([width / 2, height / 2, 0.5], np.float32)
    window = window_positions(clip, scale, translate)
    n = len(vertices) // 3
    triangles = np.array([[3 * k, 3 * k + 1, 3 * k + 2, 3 * k + 2] for k in range(n)], np.int64)
    return setup_triangles(
        window,
        vertices[:, 4:8],
        triangles,
        cull=CULL_NONE,
        front_ccw=True,
        shading=SHADE_INTERPOLATED,
        clip_rect=(0, 0, width - 1, height - 1),
    )


def replay(scene: dict, width: int, height: int) -> np.ndarray:
    """The scene as glemu's sampler draws it: RGBA (height, width, 4), top row first."""
    prims = setup(scene, width, height)
    texels, levels, sampler = scene_sampler(scene)
    image = np.zeros((height, width, 4), np.uint8)
    _draw(prims.planes, prims.edges, prims.bounds, prims.live, texels, levels, sampler, image)
    return image


def texture_image(width: int, height: int, seed: int) -> bytes:
    """A random RGBA image, row 0 first."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (height, width, 4), np.uint8).tobytes()


def texture_volume(width: int, height: int, depth: int, seed: int) -> bytes:
    """A random RGBA 3D image, slice 0 first."""
    rng = np.random.default_rng(seed)
    return rng.integers(0, 256, (depth, height, width, 4), np.uint8).tobytes()


def with_r(vertices: list, a: float, b: float, c: float) -> list:
    """The vertices given r = a s + b t + c (in projective form: times q)."""
    return [(x, y, z, w, s, t, a * s + b * t + c * q, q) for x, y, z, w, s, t, _, q in vertices]


def solid_levels(width: int, height: int, count: int, seed: int = 0) -> list:
    """``count`` levels from width x height down, each random (level k's texels all
    differ from level k+1's)."""
    levels = []
    for k in range(count):
        levels.append((k, width, height, texture_image(width, height, seed + k)))
        width, height = max(width // 2, 1), max(height // 2, 1)
    return levels


def quad(x0, y0, x1, y1, s0, t0, s1, t1, q=1.0) -> list:
    """A rectangle in clip space at w = 1 (x, y in [-1, 1]) textured from (s0, t0) at
    (x0, y0) to (s1, t1) at (x1, y1), each texture coordinate times q (q the fourth)."""
    corners = [
        (x0, y0, s0, t0),
        (x1, y0, s1, t0),
        (x1, y1, s1, t1),
        (x0, y1, s0, t1),
    ]
    v = [(x, y, 0.0, 1.0, s * q, t * q, 0.0, q) for x, y, s, t in corners]
    return [v[0], v[1], v[2], v[0], v[2], v[3]]


def floor(near_w, far_w, repeat_s, repeat_t, far_y=0.6) -> list:
    """A ground plane seen in perspective: the near edge at the bottom of the window at
    w = near_w, the far edge at y = far_y (in NDC) at w = far_w, each side at the window's
    edge; texture coordinates 0..repeat across and 0..repeat_t into the distance."""
    corners = [
        (-near_w, -near_w, near_w, 0.0, 0.0),
        (near_w, -near_w, near_w, repeat_s, 0.0),
        (far_w, far_y * far_w, far_w, repeat_s, repeat_t),
        (-far_w, far_y * far_w, far_w, 0.0, repeat_t),
    ]
    v = [(x, y, 0.0, w, s, t, 0.0, 1.0) for x, y, w, s, t in corners]
    return [v[0], v[1], v[2], v[0], v[2], v[3]]

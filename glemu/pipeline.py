"""One primitive batch through stages 4-7: vertex stage, assembly and clipping, window
transform, rasterization into the current context's framebuffer."""

from __future__ import annotations

import numpy as np

from . import enums as E
from . import raster
from .batch import Vertices
from .clip import clip_triangles
from .context import Context
from .primitives import TRIANGLE_MODES, triangles

_CULL = {
    E.GL_FRONT: raster.CULL_FRONT,
    E.GL_BACK: raster.CULL_BACK,
    E.GL_FRONT_AND_BACK: raster.CULL_ALL,
}


def vertex_stage(ctx: Context, vertices: Vertices) -> tuple[np.ndarray, np.ndarray]:
    """Clip-space positions (n, 4) and the colors (n, 4) to rasterize, clamped to [0, 1]."""
    eye = vertices.positions @ ctx.modelview.T
    clip = eye @ ctx.projection.T
    colors = np.clip(vertices.color, 0.0, 1.0)
    return clip, colors


def window_coordinates(ctx: Context, clip: np.ndarray) -> np.ndarray:
    """(n, 4): x, y counted down from the top row, z in the depth range, and 1/w."""
    vp = ctx.viewport
    fb_height = ctx.framebuffer.height
    with np.errstate(divide="ignore", invalid="ignore"):
        inv_w = 1.0 / clip[:, 3]
        ndc = clip[:, :3] * inv_w[:, None]
    half_w, half_h = vp.width / 2.0, vp.height / 2.0
    window = np.empty((len(clip), 4))
    window[:, 0] = ndc[:, 0] * half_w + (vp.x + half_w)
    # GL's y counts up from the bottom row; the framebuffer's rows count down, as llvmpipe
    # renders a window-system buffer with the viewport flipped.
    window[:, 1] = ndc[:, 1] * -half_h + (fb_height - vp.y - half_h)
    window[:, 2] = ndc[:, 2] * ((vp.far - vp.near) / 2.0) + (vp.near + vp.far) / 2.0
    window[:, 3] = inv_w
    return window


def _clip_rect(ctx: Context) -> tuple[int, int, int, int]:
    """Inclusive pixel bounds (x0, y0, x1, y1), rows counted down, that drawing may touch."""
    vp, fb = ctx.viewport, ctx.framebuffer
    x0 = max(vp.x, 0)
    x1 = min(vp.x + vp.width, fb.width) - 1
    y_top = fb.height - (vp.y + vp.height)
    y0 = max(y_top, 0)
    y1 = min(fb.height - vp.y, fb.height) - 1
    return x0, y0, x1, y1


def draw(ctx: Context, mode: int, vertices: Vertices) -> None:
    """Draw one batch of ``mode`` primitives into the framebuffer."""
    if mode not in TRIANGLE_MODES:
        raise NotImplementedError(
            "glemu does not rasterize points and lines yet (GL_POINTS, GL_LINES, "
            "GL_LINE_STRIP, GL_LINE_LOOP)"
        )
    if ctx.viewport.width == 0 or ctx.viewport.height == 0:
        return
    clip, colors = vertex_stage(ctx, vertices)
    outside = np.abs(clip[:, :3]) > clip[:, 3:4]  # outside -w <= x, y, z <= w
    tris = triangles(mode, len(vertices), clipping=bool(outside.any()))
    if len(tris) == 0:
        return
    clipped, tris = clip_triangles(np.concatenate([clip, colors], axis=1), tris)
    window = window_coordinates(ctx, clipped[:, :4])
    cull = _CULL[ctx.polygon.cull_face_mode] if ctx.enabled[E.GL_CULL_FACE] else raster.CULL_NONE
    fb = ctx.framebuffer
    depth_test = ctx.enabled[E.GL_DEPTH_TEST]
    raster.rasterize_triangles(
        window,
        clipped[:, 4:8],
        tris,
        cull=cull,
        front_is_clockwise=ctx.polygon.front_face == E.GL_CW,
        flat=ctx.lighting.shade_model == E.GL_FLAT,
        clip_rect=_clip_rect(ctx),
        depth_test=depth_test,
        depth_func=ctx.depth.func - E.GL_NEVER,
        depth_write=depth_test and bool(ctx.depth.mask),
        color_mask=ctx.color_buffer.color_mask,
        color=fb.color,
        depth=fb.depth,
    )

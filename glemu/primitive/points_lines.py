"""Drawing points and lines: the vertex stage (lit per vertex), assembly, clipping, the
window transform, the line stipple, and llvmpipe's line and point setup (raster/lines.py),
or with GL_POINT_SMOOTH and GL_LINE_SMOOTH the draw module's quads (raster/smooth.py)."""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.state import POINT_SIZE_RANGE
from ..fragment.key import SHADE_FLAT
from ..raster import lines as raster_lines
from ..raster import smooth
from ..vertex import matrices as M
from ..vertex.batch import Vertices
from ..vertex.stage import Shaded, vertex_stage
from . import feedback
from .assembly import lines, points
from .clip import clip_lines, clip_points
from .window import (
    clip_planes,
    clipped_window_coordinates,
    fragments,
    framebuffer_rect,
    line_stipple,
    window_coordinates,
)


def point_sizes(ctx: Context, vertices: Vertices) -> np.ndarray:
    """(n) float32: each vertex's point size. GL_POINT_SIZE clamped to the point parameters'
    minimum and maximum; with their distance attenuation, as Mesa's fixed-function vertex
    program computes it (``ffvertex_prog.c: build_atten_pointsize``): GL_POINT_SIZE
    (within the size range, not the parameters': measured) times 1/sqrt(|a + d (b + d c)|)
    for d = |z_eye|, then clamped to the minimum and maximum."""
    point = ctx.point
    if not point.attenuated:
        size = raster_lines.clamped_point_size(point.size, point.size_min, point.size_max)
        return np.full(len(vertices), size, np.float32)
    size = np.float32(raster_lines.clamped_point_size(point.size, *POINT_SIZE_RANGE))
    positions = np.asarray(vertices.positions, np.float32)
    distance = np.abs(M.transform_spans([ctx.modelview], [len(positions)], positions)[:, 2])
    a, b, c = (np.float32(v) for v in point.distance_attenuation)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        factor = distance * (distance * c + b) + a
        attenuated = size * (np.float32(1.0) / np.sqrt(np.abs(factor)))
        low, high = np.float32(point.size_min), np.float32(point.size_max)
        return np.minimum(np.maximum(attenuated, low), high).astype(np.float32)


def draw_points(ctx: Context, vertices: Vertices) -> None:
    # Even an empty viewport draws points (all at its corner), as Mesa does.
    shaded = vertex_stage(ctx, vertices, per_pixel_allowed=False)
    kept = clip_points(shaded.clip, points(len(vertices)), clip_planes(ctx))
    if len(kept) == 0:
        return
    if ctx.render_mode != E.GL_RENDER:
        window = window_coordinates(ctx, shaded.clip)
        feedback.points(ctx, window, shaded.front_values(), _texcoords(shaded), kept)
        return
    sizes = point_sizes(ctx, vertices)
    arguments = (window_coordinates(ctx, shaded.clip), shaded.front_values(), kept, fragments(ctx))
    setup = dict(clip_rect=framebuffer_rect(ctx), colors=shaded.colors, trailing=shaded.trailing)
    if ctx.enabled[E.GL_POINT_SMOOTH]:
        radii = smooth.point_radii(sizes, ctx.point.attenuated)
        smooth.rasterize_smooth_points(*arguments, radii=radii, **setup)
    else:
        raster_lines.rasterize_points(*arguments, sizes=sizes, **setup)


def draw_lines(ctx: Context, mode: int, vertices: Vertices) -> None:
    shaded = vertex_stage(ctx, vertices, per_pixel_allowed=False)
    segments = lines(mode, len(vertices))
    if len(segments) == 0:
        return
    clipped, segments, source = clip_lines(  # lines always show their front colors
        np.concatenate([shaded.clip, shaded.front_values()], axis=1),
        segments,
        clip_planes(ctx),
        float32=ctx.render_mode != E.GL_RENDER,  # reported as Mesa computes them
    )
    if len(segments) == 0:
        return
    window, attributes = window_coordinates(ctx, clipped[:, :4]), clipped[:, 4:]
    if ctx.render_mode != E.GL_RENDER:
        window = clipped_window_coordinates(ctx, clipped[:, :4], len(vertices))
        flat = shaded.shading == SHADE_FLAT
        texcoords = _texcoords(shaded)
        feedback.lines(
            ctx, window, attributes, texcoords, segments, flat, shaded.colors, len(vertices)
        )
        return
    stipple = line_stipple(ctx)
    smooth_lines = ctx.enabled[E.GL_LINE_SMOOTH]
    if stipple is not None:
        # GL_LINES restart the pattern at every segment, strips and loops only at their
        # first (draw_decompose's RESET_STIPPLE).
        reset = source == 0 if mode != E.GL_LINES else np.ones(len(source), np.bool_)
        window, attributes, segments, _ = raster_lines.stipple_lines(
            window, attributes, segments, reset, *stipple, smooth=smooth_lines
        )
    rasterize = smooth.rasterize_smooth_lines if smooth_lines else raster_lines.rasterize_lines
    rasterize(
        window,
        attributes,
        segments,
        fragments(ctx),
        width=ctx.line.width,
        flat=shaded.shading == SHADE_FLAT,
        clip_rect=framebuffer_rect(ctx),
        colors=shaded.colors,
        trailing=shaded.trailing,
    )


def _texcoords(shaded: Shaded) -> int | None:
    """Where the texture coordinates are among the front values, None without them."""
    return 4 * shaded.colors if shaded.texture_units else None

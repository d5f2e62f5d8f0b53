"""Pixel rectangles (glBitmap, glDrawPixels, glCopyPixels) drawn as Mesa's state tracker
draws them: a screen-aligned quad of two triangles whose fragments take the texel of the
rectangle's image their centers sample (NEAREST, CLAMP_TO_EDGE), through the draw's
fragment stage: texturing with the current texture coordinates (constants, not the raster
position's; see ``_texcoords``), fog with a fog coordinate of 0 (the pass-through vertex
shader writes none), then the tests, blending and masks. The quad is clipped to the
framebuffer and scissor box only, not to the viewport (Mesa draws it with a viewport of the
whole framebuffer).
A depth image's fragments take its depths, without texturing and fog; a stencil image is
written straight into the stencil buffer through the write mask (Mesa's stencil-export
program, with the tests off and no color written)."""

from __future__ import annotations

import numba as nb
import numpy as np

from ..core import state as S
from ..core.context import Context
from ..fragment.kernels import row_span
from ..fragment.key import SHADE_IMAGE, SHADE_INTERPOLATED
from ..fragment.stages import FOG_OFF, image_texel
from ..raster.triangles import CULL_NONE, SetUp, setup_triangles, window_positions
from ..vertex.batch import texcoord_attribute
from .window import fragments, framebuffer_rect

F32 = np.float32


def _clip(v: float, size: int) -> np.float32:
    """A window coordinate as Mesa's state tracker hands it to the quad: v / size * 2 - 1,
    in float32."""
    return F32(F32(F32(v) / F32(size)) * F32(2.0)) - F32(1.0)


def _quad(
    ctx: Context, corners: tuple[float, float, float, float], z: float, trailing: list[float]
) -> SetUp:
    """The quad from (x0, y0) to (x1, y1), GL window coordinates, at the raster depth ``z``,
    as ``st_draw_quad`` makes it: a fan of four vertices in clip coordinates, (x0, y1),
    (x1, y1), (x1, y0), (x0, y0), mapped back by a viewport of the whole framebuffer
    (flipped: rows count down), and set up as two triangles. Planes s and t run from 0 at
    (x0, y0) to 1 at (x1, y1); then two zeros, then ``trailing``."""
    x0, y0, x1, y1 = corners
    fb = ctx.framebuffer
    cx0, cy0 = _clip(x0, fb.width), _clip(y0, fb.height)
    cx1, cy1 = _clip(x1, fb.width), _clip(y1, fb.height)
    zc = F32(F32(2.0) * F32(z)) - F32(1.0)
    points = (
        (cx0, cy1, 0.0, 1.0),
        (cx1, cy1, 1.0, 1.0),
        (cx1, cy0, 1.0, 0.0),
        (cx0, cy0, 0.0, 0.0),
    )
    clip = np.array([(x, y, zc, 1.0) for x, y, _, _ in points], np.float32)
    half_w, half_h = F32(fb.width) * F32(0.5), F32(fb.height) * F32(0.5)
    window = window_positions(
        clip,
        np.array([half_w, -half_h, 0.5], np.float32),
        np.array([half_w, half_h, 0.5], np.float32),
    )
    attributes = np.array([(s, t, 0.0, 0.0, *trailing) for _, _, s, t in points])
    return setup_triangles(
        window,
        attributes,
        np.array([(0, 1, 2, 2), (0, 2, 3, 3)], np.int64),
        cull=CULL_NONE,
        front_ccw=True,
        shading=SHADE_INTERPOLATED,
        clip_rect=framebuffer_rect(ctx),
        trailing=len(trailing),
    )


def draw_rectangle(
    ctx: Context,
    corners: tuple[float, float, float, float],
    z: float,
    pixels: np.ndarray,
    image_depth: bool = False,
    bitmap: bool = False,
) -> None:
    """Draw the quad ``corners`` (x0, y0, x1, y1: GL window coordinates, y up; x1 < x0 or
    y1 < y0 mirrors it) at the raster position's window z ``z``, each fragment colored by
    the texel of ``pixels`` (float32 (rows, columns, stages.IMAGE_WIDTH), row 0 at y0) its
    center falls on; with ``image_depth`` at the texel's depth, untextured and unfogged."""
    draw = fragments(ctx, color_stages=not image_depth)
    units = [unit for unit, _ in ctx.applied_units()] if draw.textures else []
    trailing = [c for unit in units for c in _texcoords(ctx, unit, bitmap)]
    trailing += [0.0] * (draw.fog_mode != FOG_OFF)
    prims = _quad(ctx, corners, z, trailing)
    draw.run(
        prims,
        shading=SHADE_IMAGE,
        pixels=np.ascontiguousarray(pixels, np.float32),
        image_depth=image_depth,
    )


def _texcoords(ctx: Context, unit: int, bitmap: bool) -> tuple:
    """A textured unit's coordinates for a pixel rectangle. Mesa's fragment program reads
    the current ones where the fixed-function vertex stage would not make them vary (a
    constant of the program): for a bitmap every unit's, for DrawPixels and CopyPixels
    unit 0's. Elsewhere it reads a coordinate the state tracker's vertex shader never
    writes (a unit with texgen on; DrawPixels' other units), and the unit takes the raster
    position's, as the specification says (MESA_DEVIATIONS.md: pixel-rectangle-texcoords)."""
    state = ctx.texture_units[unit]
    generated = any(state.enables[cap] for cap in S.TEXGEN_CAPABILITIES)
    if not generated and (bitmap or unit == 0):
        return getattr(ctx.current, texcoord_attribute(unit))
    return ctx.raster.texcoords[unit]


@nb.njit(cache=True)
def _footprint(edges, bounds, planes, live, rows, columns, stencil, values, write_mask) -> int:
    """The stencil image ``values`` (rows, columns) written where the quad covers the
    buffer, each pixel the texel its center samples (``stages.image_texel``),
    through ``write_mask``; the pixels written (an occlusion query counts them)."""
    keep = np.uint8(~write_mask & 0xFF)
    put = np.uint8(write_mask & 0xFF)
    written = 0
    for t in range(edges.shape[0]):
        if not live[t]:
            continue
        for y in range(bounds[t, 1], bounds[t, 3] + 1):
            x_first, span = row_span(edges, bounds, t, y)
            fy = np.float32(y)
            for i in range(max(span, 0)):
                x = x_first + i
                row, column = image_texel(planes, t, np.float32(x), fy, rows, columns)
                stencil[y, x] = (stencil[y, x] & keep) | (values[row, column] & put)
            written += max(span, 0)
    return written


def write_stencil_rectangle(
    ctx: Context, corners: tuple[float, float, float, float], values: np.ndarray
) -> None:
    """A stencil image (uint8 (rows, columns), row 0 at y0) written over the quad
    ``corners`` through glStencilMask's low 8 bits, as Mesa draws glDrawPixels and
    glCopyPixels of GL_STENCIL_INDEX: the stencil and depth tests off, no color written,
    the scissor box applying."""
    prims = _quad(ctx, corners, 0.0, [])
    rows, columns = values.shape
    ctx.framebuffer.samples[0] += _footprint(
        prims.edges,
        prims.bounds,
        prims.planes,
        prims.live,
        rows,
        columns,
        ctx.framebuffer.stencil,
        np.ascontiguousarray(values, np.uint8),
        ctx.stencil.write_mask & 0xFF,
    )

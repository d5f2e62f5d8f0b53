"""Pixel rectangles (glBitmap, glDrawPixels, glCopyPixels) drawn as Mesa's state tracker
draws them: a screen-aligned quad of two triangles whose fragments take the texel of the
rectangle's image their centers sample (NEAREST, CLAMP_TO_EDGE), through the draw's
fragment stage: texturing with the current texture coordinates (a constant, not the raster
position's), fog with a fog coordinate of 0 (the pass-through vertex shader writes none),
then the tests, blending and masks. The quad is clipped to the framebuffer and scissor
box only, not to the viewport (Mesa draws it with a viewport of the whole framebuffer)."""

from __future__ import annotations

import numpy as np

from ..core.context import Context
from ..fragment.key import SHADE_IMAGE, SHADE_INTERPOLATED
from ..fragment.stages import FOG_OFF
from ..raster.triangles import CULL_NONE, setup_triangles
from .window import fragments, framebuffer_rect

F32 = np.float32


def window_depth(z: float) -> float:
    """The depth a rectangle's fragments get for a raster position's window z: Mesa hands
    the quad 2 z - 1 and llvmpipe's viewport maps it back, in float32."""
    return float(F32(F32(F32(2.0) * F32(z)) - F32(1.0)) * F32(0.5) + F32(0.5))


def draw_rectangle(
    ctx: Context, x0: float, y0: float, x1: float, y1: float, z: float, pixels: np.ndarray
) -> None:
    """Draw the quad from (x0, y0) to (x1, y1) (GL window coordinates, y up; x1 < x0 or
    y1 < y0 mirrors it) at window depth ``z`` (``window_depth``), each fragment colored by
    the texel of ``pixels`` (float32 (rows, columns, 5): RGBA, and whether the texel is
    drawn; row 0 at y0) its center falls on."""
    draw = fragments(ctx)
    height = ctx.framebuffer.height
    corners = ((x0, y0, 0.0, 0.0), (x1, y0, 1.0, 0.0), (x1, y1, 1.0, 1.0), (x0, y1, 0.0, 1.0))
    window = np.array([(x, height - y, z, 1.0) for x, y, _, _ in corners])
    textured = draw.texture is not None
    fog = draw.fog_mode != FOG_OFF
    trailing = [*ctx.current.texcoord] * textured + [0.0] * fog
    attributes = np.array([(s, t, 0.0, 0.0, *trailing) for _, _, s, t in corners])
    quad = np.array([(0, 1, 2, 2), (0, 2, 3, 3)], np.int64)
    prims = setup_triangles(
        window,
        attributes,
        quad,
        cull=CULL_NONE,
        front_ccw=True,
        shading=SHADE_INTERPOLATED,
        clip_rect=framebuffer_rect(ctx),
        trailing=len(trailing),
    )
    draw.run(prims, shading=SHADE_IMAGE, pixels=np.ascontiguousarray(pixels, np.float32))

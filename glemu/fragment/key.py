"""The fragment key: what decides a fragment kernel's code, and nothing else.

Two draws whose states differ only in values (a depth function, a color mask, colors,
a stipple pattern, lights) have the same key and share one compiled kernel; values are
the kernel's uniforms (``kernels.Fragments``).
"""

from __future__ import annotations

from typing import NamedTuple

# How fragments get their color: interpolated, the provoking vertex's, lit per pixel, or
# the texel of a pixel rectangle's image (glBitmap, glDrawPixels, glCopyPixels).
SHADE_INTERPOLATED, SHADE_FLAT, SHADE_PHONG, SHADE_IMAGE = 0, 1, 2, 3
# Which antialiased primitive's coverage scales the alpha (raster/smooth.py).
AA_OFF, AA_LINE, AA_POINT = 0, 1, 2


class FragmentKey(NamedTuple):
    """The choices a fragment kernel is compiled for."""

    shading: int  # SHADE_INTERPOLATED, SHADE_FLAT (the planes' constants), _PHONG or _IMAGE
    color_sum: bool  # a secondary color (separate specular) is added to the primary
    polygon_stipple: bool  # some primitive keeps only its stipple pattern's fragments
    depth_test: bool  # GL_DEPTH_TEST on, with a depth buffer
    alpha_test: bool = False  # GL_ALPHA_TEST on
    stencil_test: bool = False  # GL_STENCIL_TEST on, with a stencil buffer
    blend: bool = False  # GL_BLEND on (and not the logic op)
    # Blending's factors (kernels.BLEND_FACTOR_CODES) and equation (stages.EQ_*), as
    # llvmpipe's variant key holds its blend state: a variant's code has only its own
    # factors' arithmetic (the blend color is a uniform). Without blending they are GL's
    # defaults, ONE, ZERO and ADD (codes 1, 0, 0), whatever glBlendFunc set, so that a
    # program that does not blend compiles no more variants.
    blend_src_rgb: int = 1
    blend_dst_rgb: int = 0
    blend_src_alpha: int = 1
    blend_dst_alpha: int = 0
    blend_equation: int = 0
    logic_op: bool = False  # GL_COLOR_LOGIC_OP on
    fog: int = 0  # GL_FOG's mode when on (stages.FOG_*), FOG_OFF when off
    antialias: int = AA_OFF  # smooth lines (AA_LINE) or points (AA_POINT)
    texture_units: int = 0  # the units that apply a texture (their combiners are values)
    image_depth: bool = False  # SHADE_IMAGE: the image's depths are the fragments' z

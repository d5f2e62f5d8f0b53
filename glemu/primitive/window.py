"""The window transform, and the bounds and per-fragment state a draw hands the rasterizer:
what triangles, lines and points share once they are assembled and clipped."""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import FRAGMENT_STATE
from ..core.state import TextureState
from ..core.textures import TextureObject
from ..fragment.kernels import FragmentOps, Fragments, TextureDraw
from ..raster import triangles as raster
from ..texture.environment import derived_combine, placed
from ..texture.sampling import S_FLOAT_PATH, pack_levels, pack_sampler
from .clip import clip_space_planes, planes_with


def window_coordinates(ctx: Context, clip: np.ndarray) -> np.ndarray:
    """(n, 4): x, y counted down from the top row, z in the depth range, and 1/w, as
    llvmpipe computes them: 1/w, then fma(ndc, scale, translate) in float32."""
    scale, translate = _viewport_transform(ctx)
    return raster.window_positions(np.ascontiguousarray(clip, np.float32), scale, translate)


def clipped_window_coordinates(ctx: Context, clip: np.ndarray, first_new: int) -> np.ndarray:
    """``window_coordinates``, but for the vertices from ``first_new`` on, made by the
    clipper, as gallium draw's clipper computes them (``draw_pipe_clip.c: interp``, C
    without fused multiply-adds): ((x * (1/w)) * scale) + translate, each step in float32."""
    window = window_coordinates(ctx, clip)
    if first_new < len(clip):
        scale, translate = _viewport_transform(ctx)
        new = np.asarray(clip[first_new:], np.float32)
        with np.errstate(all="ignore"):
            inv_w = np.float32(1.0) / new[:, 3:4]
            window[first_new:, :3] = (new[:, :3] * inv_w) * scale + translate
            window[first_new:, 3] = inv_w[:, 0]
    return window


def _viewport_transform(ctx: Context) -> tuple[np.ndarray, np.ndarray]:
    """The viewport's float32 scale and translate, y flipped (see window_coordinates)."""
    vp = ctx.viewport
    fb_height = ctx.framebuffer.height
    half_w, half_h = vp.width / 2.0, vp.height / 2.0
    # GL's y counts up from the bottom row; the framebuffer's rows count down, as llvmpipe
    # renders a window-system buffer with the viewport flipped.
    # Mesa keeps the depth range as floats, and makes its scale and translate in double.
    near, far = float(np.float32(vp.near)), float(np.float32(vp.far))
    scale = np.array([half_w, -half_h, 0.5 * (far - near)], np.float32)
    translate = np.array(
        [vp.x + half_w, fb_height - (vp.y + half_h), 0.5 * (near + far)], np.float32
    )
    return scale, translate


def _scissored(ctx: Context, rect: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
    """``rect`` (inclusive x0, y0, x1, y1, rows counted down) within the scissor box when
    the scissor test is on (an empty box gives an empty rectangle)."""
    if not ctx.enabled[E.GL_SCISSOR_TEST]:
        return rect
    x, y, width, height = ctx.scissor.box
    top = ctx.framebuffer.height - (y + height)
    return (
        max(rect[0], x),
        max(rect[1], top),
        min(rect[2], x + width - 1),
        min(rect[3], top + height - 1),
    )


def triangle_rect(ctx: Context) -> tuple[int, int, int, int]:
    """Inclusive pixel bounds (x0, y0, x1, y1), rows counted down, that triangles may touch:
    the viewport within the window, and the scissor box."""
    vp, fb = ctx.viewport, ctx.framebuffer
    x0 = max(vp.x, 0)
    x1 = min(vp.x + vp.width, fb.width) - 1
    y_top = fb.height - (vp.y + vp.height)
    y0 = max(y_top, 0)
    y1 = min(fb.height - vp.y, fb.height) - 1
    return _scissored(ctx, (x0, y0, x1, y1))


def fragments(ctx: Context, color_stages: bool = True) -> Fragments:
    """The per-fragment operations and buffers of the draw (kept until their state
    changes); without ``color_stages``, without texturing and fog (a depth image's
    fragments: Mesa's depth program has neither)."""
    return ctx.derived.get(
        f"fragments {color_stages}", FRAGMENT_STATE, lambda: _fragments(ctx, color_stages)
    )


def _fragments(ctx: Context, color_stages: bool) -> Fragments:
    fb = ctx.framebuffer
    depth_test = ctx.enabled[E.GL_DEPTH_TEST] and ctx.has_depth_buffer
    return Fragments(
        depth_test=depth_test,
        depth_func=ctx.depth.func - E.GL_NEVER,
        depth_write=depth_test and bool(ctx.depth.mask),
        color_mask=ctx.color_buffer.color_mask,
        colors=ctx.draw_colors(),
        depth=fb.depth,
        stencil=fb.stencil,
        threads=ctx.threads,
        stipple=ctx.polygon_stipple.pattern,
        ops=_fragment_ops(ctx, color_stages),
        textures=_texture_draws(ctx) if color_stages else (),
        samples=fb.samples,
    )


_DIMENSIONS = {E.GL_TEXTURE_1D: 1, E.GL_TEXTURE_2D: 2, E.GL_TEXTURE_3D: 3, E.GL_TEXTURE_CUBE_MAP: 2}


def _texture_draws(ctx: Context) -> tuple[TextureDraw, ...]:
    """The units that apply a texture, in order, as the fragment kernels take them."""
    applied = ctx.applied_units()
    places = {unit: place for place, (unit, _) in enumerate(applied)}
    return tuple(
        _texture_draw(ctx.texture_units[unit], texture, place, places)
        for place, (unit, texture) in enumerate(applied)
    )


def _texture_draw(
    unit: TextureState, texture: TextureObject, place: int, places: dict[int, int]
) -> TextureDraw:
    base = texture.levels[texture.base_level]
    last = texture.base_level + texture.level_count() - 1
    # A depth texture is sampled, and combined, as its GL_DEPTH_TEXTURE_MODE's base format.
    depth = base.base == E.GL_DEPTH_COMPONENT
    env_base = texture.depth_mode if depth else base.base
    compares = depth and texture.compare_mode == E.GL_COMPARE_R_TO_TEXTURE
    sampler = pack_sampler(
        _DIMENSIONS[texture.target],
        texture.wrap_s,
        texture.wrap_t,
        texture.min_filter,
        texture.mag_filter,
        texture.border_color,
        texture.min_lod,
        texture.max_lod,
        texture.lod_bias,
        unit.lod_bias,
        texture.base_level,
        last,
        base.base,
        base.storage.bits <= 8,
        base.code_scales(),
        texture.wrap_r,
        texture.target == E.GL_TEXTURE_CUBE_MAP,
        texture.depth_mode if depth else None,
        texture.compare_func if compares else None,
    )
    # The texels as the sampler's path reads them: packed once per object version and path.
    version = (texture.version, bool(sampler[S_FLOAT_PATH]))
    if texture.packed is None or texture.packed[0] != version:
        texture.packed = (version, _packed_levels(texture, version[1]))
    texels, levels = texture.packed[1]
    combine = placed(derived_combine(unit.env_mode, env_base, unit.combine), place, places)
    return TextureDraw(texels, levels, sampler, combine, np.array(unit.env_color, np.float32))


def _packed_levels(texture: TextureObject, float_path: bool) -> tuple[np.ndarray, np.ndarray]:
    """The complete texture's levels from its base level on, as the sampler's texels: for
    its float path the storage's codes (``StoredLevel.sampled_codes``), else 8-bit values
    (``rgba8``); a cube map's six faces of a level as the slices of one image."""
    images: list = [None] * len(texture.levels)
    for level in range(texture.base_level, texture.base_level + texture.level_count()):
        faces = [levels[level] for levels in texture.faces or [texture.levels]]
        texels = [face.sampled_codes() if float_path else face.rgba8() for face in faces]
        images[level] = np.stack(texels) if texture.faces else texels[0]
    return pack_levels(images)


def _fragment_ops(ctx: Context, fog: bool) -> FragmentOps:
    state, st, on = ctx.color_buffer, ctx.stencil, ctx.enabled
    return FragmentOps(
        alpha=(state.alpha_func, state.alpha_ref) if on[E.GL_ALPHA_TEST] else None,
        stencil=(
            (st.func, st.ref, st.value_mask, st.fail, st.depth_fail, st.depth_pass, st.write_mask)
            if on[E.GL_STENCIL_TEST] and ctx.stencil_bits
            else None
        ),
        blend=(
            (state.blend_func, state.blend_equation, state.blend_color) if on[E.GL_BLEND] else None
        ),
        logic_op=state.logic_op if on[E.GL_COLOR_LOGIC_OP] else None,
        fog=(
            (ctx.fog.mode, ctx.fog.density, ctx.fog.start, ctx.fog.end, ctx.fog.color)
            if on[E.GL_FOG] and fog
            else None
        ),
    )


def framebuffer_rect(ctx: Context) -> tuple[int, int, int, int]:
    # Wide lines and points are not cut to the viewport: llvmpipe clips them to its draw
    # region, the framebuffer (and the scissor box).
    fb = ctx.framebuffer
    return _scissored(ctx, (0, 0, fb.width - 1, fb.height - 1))


def clip_planes(ctx: Context, projection: np.ndarray | None = None) -> np.ndarray:
    """The clip volume's planes in clip space, under ``projection`` (default: the current
    one)."""
    return planes_with(clip_space_planes(ctx, ctx.projection if projection is None else projection))


def line_stipple(ctx: Context) -> tuple[int, int] | None:
    """(factor, pattern) when lines are stippled; Mesa's state tracker treats an all-ones
    pattern as no stipple."""
    line = ctx.line
    if ctx.enabled[E.GL_LINE_STIPPLE] and line.stipple_pattern != 0xFFFF:
        return line.stipple_factor, line.stipple_pattern
    return None

"""Capabilities and rendering modes: glEnable, glCullFace, glShadeModel, glDepthFunc, glHint..."""

from __future__ import annotations

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from .command import gl_command
from .convert import clamped01
from .flush import copy_color_to_material, flush_current
from .queries import refused_in_begin

CLIENT_ARRAYS = (
    E.GL_VERTEX_ARRAY,
    E.GL_NORMAL_ARRAY,
    E.GL_COLOR_ARRAY,
    E.GL_TEXTURE_COORD_ARRAY,
    E.GL_EDGE_FLAG_ARRAY,
    E.GL_INDEX_ARRAY,
    E.GL_FOG_COORD_ARRAY,
    E.GL_SECONDARY_COLOR_ARRAY,
)


def unit_capability(ctx: Context, cap: int) -> bool:
    """A texture unit capability's value on the active unit, as Mesa reads it: past the
    fixed-function units false, and for texgen with GL_INVALID_OPERATION."""
    if ctx.active_texture < S.MAX_TEXTURE_UNITS:
        return ctx.texture.enables[cap]
    if cap in S.TEXGEN_CAPABILITIES:
        ctx.set_error(E.GL_INVALID_OPERATION)
    return False


def _set_unit_capability(ctx: Context, cap: int, value: bool) -> None:
    """glEnable of a texture target or texgen on the active unit (past the fixed-function
    units, ignored; texgen then sets GL_INVALID_OPERATION, as Mesa's enable.c)."""
    if ctx.active_texture >= S.MAX_TEXTURE_UNITS:
        unit_capability(ctx, cap)
        return
    unit = ctx.texture
    if unit.enables[cap] != value:
        unit.enables[cap] = value
        unit.changes += 1  # Mesa flags the texture group for glPopAttrib


def _set_capability(ctx: Context, cap: int, value: bool) -> None:
    if cap in S.UNIT_CAPABILITIES:
        _set_unit_capability(ctx, cap, value)
        return
    if cap in ctx.arrays:  # Mesa's compatibility profile takes client arrays here too
        ctx.arrays[cap].enabled = value
        return
    if cap not in ctx.enabled:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if cap == E.GL_COLOR_MATERIAL and value != ctx.enabled[cap]:
        _switch_color_material(ctx, value)
        return
    ctx.enabled[cap] = value


def _switch_color_material(ctx: Context, on: bool) -> None:
    """As measured on Mesa 22.3 (api/flush.py): enabled, the color as last flushed is copied
    into the tracked terms, then the vbo vertex is flushed (so a glMaterial waiting there
    wins); disabled, the flush comes first, while the color is still tracked."""
    if on:
        copy_color_to_material(ctx, ctx.waiting.flushed_color)
        ctx.enabled[E.GL_COLOR_MATERIAL] = True
        flush_current(ctx)
    else:
        flush_current(ctx)
        ctx.enabled[E.GL_COLOR_MATERIAL] = False


@gl_command("glEnable", "enum", dirties=Dirty.ENABLE)
def enable(ctx: Context, cap: int) -> None:
    _set_capability(ctx, cap, True)


@gl_command("glDisable", "enum", dirties=Dirty.ENABLE)
def disable(ctx: Context, cap: int) -> None:
    _set_capability(ctx, cap, False)


@gl_command("glIsEnabled", "enum", compiled=False, allowed_in_begin=True, dirties=Dirty.NONE)
def is_enabled(ctx: Context, cap: int) -> int:
    if refused_in_begin(ctx):
        return 0
    if cap in S.UNIT_CAPABILITIES:
        return int(unit_capability(ctx, cap))
    if cap in ctx.enabled:
        return int(ctx.enabled[cap])  # PyOpenGL returns GLboolean results as int
    if cap in ctx.arrays:
        return int(ctx.arrays[cap].enabled)
    ctx.set_error(E.GL_INVALID_ENUM)
    return 0


def _set_client_state(ctx: Context, array: int, value: bool) -> None:
    if array not in ctx.arrays:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.arrays[array].enabled = value


@gl_command("glEnableClientState", "enum", compiled=False, dirties=Dirty.NONE)
def enable_client_state(ctx: Context, array: int) -> None:
    _set_client_state(ctx, array, True)


@gl_command("glDisableClientState", "enum", compiled=False, dirties=Dirty.NONE)
def disable_client_state(ctx: Context, array: int) -> None:
    _set_client_state(ctx, array, False)


@gl_command("glCullFace", "enum", dirties=Dirty.POLYGON)
def cull_face(ctx: Context, mode: int) -> None:
    if mode not in (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.polygon.cull_face_mode = mode


@gl_command("glFrontFace", "enum", dirties=Dirty.POLYGON)
def front_face(ctx: Context, mode: int) -> None:
    if mode not in (E.GL_CW, E.GL_CCW):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.polygon.front_face = mode


@gl_command("glShadeModel", "enum", dirties=Dirty.LIGHTING)
def shade_model(ctx: Context, mode: int) -> None:
    if mode not in (E.GL_FLAT, E.GL_SMOOTH, E.GL_PHONG_WIN):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.lighting.shade_model = mode


@gl_command("glDepthFunc", "enum", dirties=Dirty.DEPTH)
def depth_func(ctx: Context, func: int) -> None:
    if not E.GL_NEVER <= func <= E.GL_ALWAYS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.depth.func = func


@gl_command("glDepthMask", "boolean", dirties=Dirty.DEPTH)
def depth_mask(ctx: Context, flag: int) -> None:
    ctx.depth.mask = flag  # the GLboolean byte as given: Mesa reads it back unchanged


@gl_command("glSampleCoverage", "clampf boolean", dirties=Dirty.NONE)
def sample_coverage(ctx: Context, value: float, invert: int) -> None:
    """Stored only: without a multisample buffer the coverage changes nothing."""
    ctx.multisample.coverage_value = clamped01(value)
    ctx.multisample.coverage_invert = invert


@gl_command(
    "glColorMask",
    "boolean boolean boolean boolean",
    convert=lambda r, g, b, a: (bool(r), bool(g), bool(b), bool(a)),
    dirties=Dirty.COLOR,
)
def color_mask(ctx: Context, r: bool, g: bool, b: bool, a: bool) -> None:
    ctx.color_buffer.color_mask = (r, g, b, a)


@gl_command("glHint", "enum enum", dirties=Dirty.HINT)
def hint(ctx: Context, target: int, mode: int) -> None:
    if target not in ctx.hints.hints or mode not in (E.GL_FASTEST, E.GL_NICEST, E.GL_DONT_CARE):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.hints.hints[target] = mode

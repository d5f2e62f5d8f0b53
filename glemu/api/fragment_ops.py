"""Per-fragment operations' state: glAlphaFunc, glBlendFunc, glBlendFuncSeparate,
glBlendEquation, glBlendColor and glLogicOp (GL 2.1 sections 4.1.4, 4.1.8 and 4.1.10).

The factors and equations accepted are Mesa's for a desktop context: GL_SRC_ALPHA_SATURATE
as a destination factor too, the color factors for either side, and the second source's
factors of ARB_blend_func_extended (GL 3.3), which the fixed-function pipeline never
writes: Mesa blends with whatever its shader output holds (the pixels vary from run to
run), glemu with a second source color of zero (conformance/MESA_DEVIATIONS.md). The
alpha test's reference and the blend color are clamped to [0, 1] when set, as Mesa reads
them back for an RGBA8 buffer.
"""

from __future__ import annotations

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..fragment.kernels import BLEND_EQUATION_CODES, BLEND_FACTOR_CODES
from .command import gl_command
from .convert import clamped01, clamped01_each

BLEND_FACTORS = frozenset(BLEND_FACTOR_CODES)
BLEND_EQUATIONS = frozenset(BLEND_EQUATION_CODES)


@gl_command("glAlphaFunc", "enum clampf", dirties=Dirty.COLOR)
def alpha_func(ctx: Context, func: int, ref: float) -> None:
    if not E.GL_NEVER <= func <= E.GL_ALWAYS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.color_buffer.alpha_func = func
    ctx.color_buffer.alpha_ref = clamped01(ref)


def _set_blend_func(ctx: Context, src_rgb: int, dst_rgb: int, src_a: int, dst_a: int) -> None:
    if not {src_rgb, dst_rgb, src_a, dst_a} <= BLEND_FACTORS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.color_buffer.blend_func = (src_rgb, dst_rgb, src_a, dst_a)


@gl_command("glBlendFunc", "enum enum", dirties=Dirty.COLOR)
def blend_func(ctx: Context, src: int, dst: int) -> None:
    _set_blend_func(ctx, src, dst, src, dst)


@gl_command("glBlendFuncSeparate", "enum enum enum enum", dirties=Dirty.COLOR)
def blend_func_separate(ctx: Context, src_rgb: int, dst_rgb: int, src_a: int, dst_a: int) -> None:
    _set_blend_func(ctx, src_rgb, dst_rgb, src_a, dst_a)


@gl_command("glBlendEquation", "enum", dirties=Dirty.COLOR)
def blend_equation(ctx: Context, mode: int) -> None:
    if mode not in BLEND_EQUATIONS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.color_buffer.blend_equation = mode


@gl_command(
    "glBlendColor",
    "clampf clampf clampf clampf",
    convert=clamped01_each,
    dirties=Dirty.COLOR,
)
def blend_color(ctx: Context, r: float, g: float, b: float, a: float) -> None:
    ctx.color_buffer.blend_color = (r, g, b, a)


@gl_command("glLogicOp", "enum", dirties=Dirty.COLOR)
def logic_op(ctx: Context, opcode: int) -> None:
    if not E.GL_CLEAR <= opcode <= E.GL_SET:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.color_buffer.logic_op = opcode

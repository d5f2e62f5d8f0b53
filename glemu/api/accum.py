"""The accumulation buffer: glAccum and glClearAccum (GL 2.1 section 4.2.4; glClear's
GL_ACCUM_BUFFER_BIT is in ``buffers``), as Mesa's ``accum.c`` has them."""

from __future__ import annotations

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..framebuffer import accum as A
from .command import gl_command

ACCUM_OPS = frozenset((E.GL_ACCUM, E.GL_LOAD, E.GL_RETURN, E.GL_MULT, E.GL_ADD))


@gl_command("glClearAccum", "float float float float", dirties=Dirty.NONE)
def clear_accum(ctx: Context, r: float, g: float, b: float, a: float) -> None:
    ctx.accum.clear_value = tuple(min(max(c, -1.0), 1.0) for c in (r, g, b, a))


@gl_command("glAccum", "enum float", dirties=Dirty.FRAMEBUFFER)
def accum(ctx: Context, op: int, value: float) -> None:
    """The operation over the window, or the scissor box: LOAD and ACCUM read the read
    buffer (nothing without one), RETURN writes each draw buffer under the color mask."""
    if op not in ACCUM_OPS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if not ctx.accum_bits:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if ctx.render_mode != E.GL_RENDER:  # Mesa accumulates in GL_RENDER only
        return
    fb = ctx.framebuffer
    region = fb.region(ctx.scissor.box if ctx.enabled[E.GL_SCISSOR_TEST] else None)
    buffer = fb.accum[region]
    if op in (E.GL_LOAD, E.GL_ACCUM):
        source = ctx.read_color()
        if source is not None:
            (A.load if op == E.GL_LOAD else A.accumulate)(buffer, source[region], value)
    elif op == E.GL_ADD:
        A.add(buffer, value)
    elif op == E.GL_MULT:
        A.multiply(buffer, value)
    else:
        colors = A.returned(buffer, value)
        mask = list(ctx.color_buffer.color_mask)
        for target in ctx.draw_colors():
            target[region][..., mask] = colors[..., mask]

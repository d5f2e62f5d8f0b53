"""The stencil test's state: glStencilFunc, glStencilOp, glStencilMask (GL 2.1 section
4.1.5; glClearStencil is with glClear in ``buffers``).

Mesa keeps the reference and the masks as given (a GLint and GLuints) and reads the
reference back clamped to the buffer's range (``queries``); the test compares and writes
their low bits.
"""

from __future__ import annotations

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..fragment.kernels import STENCIL_OP_CODES
from .command import gl_command


@gl_command("glStencilFunc", "enum int uint", dirties=Dirty.STENCIL)
def stencil_func(ctx: Context, func: int, ref: int, mask: int) -> None:
    if not E.GL_NEVER <= func <= E.GL_ALWAYS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.stencil.func, ctx.stencil.ref, ctx.stencil.value_mask = func, ref, mask


@gl_command("glStencilOp", "enum enum enum", dirties=Dirty.STENCIL)
def stencil_op(ctx: Context, fail: int, depth_fail: int, depth_pass: int) -> None:
    if not {fail, depth_fail, depth_pass} <= STENCIL_OP_CODES.keys():
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.stencil.fail, ctx.stencil.depth_fail, ctx.stencil.depth_pass = fail, depth_fail, depth_pass


@gl_command("glStencilMask", "uint", dirties=Dirty.STENCIL)
def stencil_mask(ctx: Context, mask: int) -> None:
    ctx.stencil.write_mask = mask

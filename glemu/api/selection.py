"""Selection and feedback (GL 2.1 sections 5.2 and 5.3): glRenderMode, glSelectBuffer, the
name stack, glFeedbackBuffer and glPassThrough, as Mesa 22.3's ``feedback.c`` has them with
llvmpipe (no hardware-accelerated selection). The primitives go to the sinks of
``primitive/feedback.py``, glRasterPos and glWindowPos make hits (``raster_pos``), and the
pixel rectangles make feedback tokens (``pixel_rects``).

Mesa's ways, measured on OSMesa: glRenderMode returns the hits or the values written (-1
when they overflowed the buffer) of the mode it leaves, and sets the new mode even when it
sets GL_INVALID_OPERATION for a buffer never given (size 0); a bad mode is GL_INVALID_ENUM
*after* the mode left was finished (its hit written, its counts and, selecting, the name
stack reset), the mode kept. The name commands are ignored outside GL_SELECT (no error);
each that changes the stack first writes the pending hit. A hit record's depths are the
float32 depths times (float)0xffffffff (= 2^32) made unsigned as x86-64 does, so a depth of
1.0 gives 0. The commands that write records or tokens flush waiting primitives first
(Mesa's FLUSH_VERTICES): they dirty ``Dirty.FRAMEBUFFER``, the buffers' contents.
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..core.state import FEEDBACK_TYPES, MAX_NAME_STACK_DEPTH
from .command import gl_command

RENDER_MODES = frozenset((E.GL_RENDER, E.GL_SELECT, E.GL_FEEDBACK))


@gl_command("glRenderMode", "enum", compiled=False, dirties=Dirty.FRAMEBUFFER)
def render_mode(ctx: Context, mode: int) -> int:
    selection, feedback = ctx.selection, ctx.feedback
    result = 0
    if ctx.render_mode == E.GL_SELECT:
        selection.write_hit_record()
        result = -1 if selection.count > selection.size else selection.hits
        selection.count = selection.hits = 0
        selection.reset_names()
    elif ctx.render_mode == E.GL_FEEDBACK:
        result = -1 if feedback.count > feedback.size else feedback.count
        feedback.count = 0
    if mode not in RENDER_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return 0
    if (mode == E.GL_SELECT and selection.size == 0) or (
        mode == E.GL_FEEDBACK and feedback.size == 0
    ):
        ctx.set_error(E.GL_INVALID_OPERATION)  # and the mode is set all the same
    ctx.render_mode = mode
    return result


@gl_command("glSelectBuffer", "sizei pointer", compiled=False, dirties=Dirty.FRAMEBUFFER)
def select_buffer(ctx: Context, size: int, buffer: np.ndarray) -> None:
    """``buffer`` is the uint32 array GL writes (PyOpenGL's conversion of the program's)."""
    if size < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if ctx.render_mode == E.GL_SELECT:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    selection = ctx.selection
    selection.buffer, selection.size, selection.count = buffer, size, 0
    selection.hit, selection.min_z, selection.max_z = False, 1.0, 0.0


@gl_command("glFeedbackBuffer", "sizei enum pointer", compiled=False, dirties=Dirty.FRAMEBUFFER)
def feedback_buffer(ctx: Context, size: int, kind: int, buffer: np.ndarray) -> None:
    """``buffer``: the float32 array GL writes, as for glSelectBuffer."""
    if ctx.render_mode == E.GL_FEEDBACK:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    if size < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if kind not in FEEDBACK_TYPES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    feedback = ctx.feedback
    feedback.type, feedback.size, feedback.buffer, feedback.count = kind, size, buffer, 0


def _selecting(ctx: Context) -> bool:
    return ctx.render_mode == E.GL_SELECT


@gl_command("glInitNames", dirties=Dirty.FRAMEBUFFER)
def init_names(ctx: Context) -> None:
    if _selecting(ctx):
        ctx.selection.write_hit_record()
        ctx.selection.reset_names()


@gl_command("glPushName", "uint", dirties=Dirty.FRAMEBUFFER)
def push_name(ctx: Context, name: int) -> None:
    if not _selecting(ctx):
        return
    if len(ctx.selection.names) >= MAX_NAME_STACK_DEPTH:
        ctx.set_error(E.GL_STACK_OVERFLOW)
        return
    ctx.selection.write_hit_record()
    ctx.selection.names.append(name)


@gl_command("glPopName", dirties=Dirty.FRAMEBUFFER)
def pop_name(ctx: Context) -> None:
    if not _selecting(ctx):
        return
    if not ctx.selection.names:
        ctx.set_error(E.GL_STACK_UNDERFLOW)
        return
    ctx.selection.write_hit_record()
    ctx.selection.names.pop()


@gl_command("glLoadName", "uint", dirties=Dirty.FRAMEBUFFER)
def load_name(ctx: Context, name: int) -> None:
    if not _selecting(ctx):
        return
    if not ctx.selection.names:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    ctx.selection.write_hit_record()
    ctx.selection.names[-1] = name


@gl_command("glPassThrough", "float", dirties=Dirty.FRAMEBUFFER)
def pass_through(ctx: Context, token: float) -> None:
    if ctx.render_mode == E.GL_FEEDBACK:
        ctx.feedback.write(np.float32([E.GL_PASS_THROUGH_TOKEN, token]))

"""Occlusion queries (GL 1.5; GL 2.1 section 4.1.7), as Mesa's ``queryobj.c`` checks them.

A query counts the fragments that pass the depth and stencil tests (after the alpha test and
the stipples), as llvmpipe's occlusion counter does: the fragment kernels add each row's
passed fragments into ``Framebuffer.samples`` (one counter a row, so the bands never share
one), and a query's result is what the counters grew by between its glBeginQuery and
glEndQuery. glBeginQuery and glEndQuery are compiled into display lists (Mesa's
``save_BeginQuery``); the other commands run at once.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core.buffer_objects import QueryObject
from ..core.context import Context
from ..core.dirty import Dirty
from .buffer_objects import object_names
from .command import gl_command
from .convert import read_values

# llvmpipe's occlusion counter is 64 bits wide (Mesa's Const.QueryCounterBits.SamplesPassed).
COUNTER_BITS = 64


def samples_so_far(ctx: Context) -> int:
    """The fragments counted since the context was made, every draw waiting drawn."""
    return int(ctx.framebuffer.samples.sum())


gen_queries, is_query = object_names("glGenQueries", "glIsQuery", "queries")


@gl_command("glDeleteQueries", "sizei uint[]", compiled=False, dirties=Dirty.QUERY)
def delete_queries(ctx: Context, count: int, names: Any) -> None:
    """An active query deleted ends (its result is lost with it)."""
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    for name in (int(n) for n in read_values(names, count)) if count else ():
        if not name:
            continue
        if ctx.active_query is not None and ctx.active_query is ctx.queries.get(name):
            ctx.active_query = None
        ctx.queries.remove(name)


@gl_command("glBeginQuery", "enum uint", dirties=Dirty.QUERY)
def begin_query(ctx: Context, target: int, name: int) -> None:
    if target != E.GL_SAMPLES_PASSED:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if ctx.active_query is not None or name == 0:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    query = ctx.queries.get(name)
    if query is None:  # reserved, or in a compatibility context any name
        query = ctx.queries.insert(name, QueryObject(name, target))
    query.result = -samples_so_far(ctx)
    ctx.active_query = query


@gl_command("glEndQuery", "enum", dirties=Dirty.QUERY)
def end_query(ctx: Context, target: int) -> None:
    if target != E.GL_SAMPLES_PASSED:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    query = ctx.active_query
    if query is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    query.result += samples_so_far(ctx)
    query.ready = False
    ctx.active_query = None


def flush_queries(ctx: Context) -> None:
    """The draws are flushed (llvmpipe's scene: glFlush, glFinish, glReadPixels, or a query
    of a result): every query's result is available from now on."""
    for query in ctx.queries.objects.values():
        if query is not None:
            query.ready = True


@gl_command(
    "glGetQueryiv", "enum enum out", compiled=False, dirties=Dirty.NONE,
    convert=lambda target, pname, out=None: (target, pname, out),
)  # fmt: skip
def get_queryiv(ctx: Context, target: int, pname: int, out: Any) -> np.ndarray | None:
    if target != E.GL_SAMPLES_PASSED:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    if pname == E.GL_QUERY_COUNTER_BITS:
        return np.array([COUNTER_BITS], np.int32)
    if pname == E.GL_CURRENT_QUERY:
        active = ctx.active_query
        return np.array([0 if active is None else active.name], np.int32)
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


def query_object(ctx: Context, name: int, pname: int, limit: int) -> int | None:
    """glGetQueryObject{i,ui}v's value, clamped to ``limit`` as Mesa stores it into a GLint
    or GLuint; None with GL_INVALID_OPERATION for a name of no query or the active one, or
    GL_INVALID_ENUM for another pname. The result is always known (the draws waiting are
    drawn first), but it is available, as llvmpipe says, only once the draws were flushed:
    the first GL_QUERY_RESULT_AVAILABLE after glEndQuery with no flush between is 0 (and
    flushes them). Measured on small scenes; llvmpipe's answer after a flush depends on its
    threads having finished, which they always had there."""
    query = ctx.queries.get(name) if name else None
    if query is None or query is ctx.active_query:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return None
    if pname not in (E.GL_QUERY_RESULT, E.GL_QUERY_RESULT_AVAILABLE):
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    ready = query.ready
    flush_queries(ctx)  # the query flushes the draws (Mesa's check asks llvmpipe, which does)
    if pname == E.GL_QUERY_RESULT:
        return min(query.result, limit)
    return int(ready)


def _query_object_command(name: str, dtype: type, limit: int) -> Any:
    @gl_command(
        name, "uint enum out", compiled=False, dirties=Dirty.NONE,
        convert=lambda query, pname, out=None: (query, pname, out),
    )  # fmt: skip
    def get(ctx: Context, query: int, pname: int, out: Any) -> np.ndarray | None:
        value = query_object(ctx, query, pname, limit)
        return None if value is None else np.array([value], dtype)

    return get


glGetQueryObjectiv = _query_object_command("glGetQueryObjectiv", np.int32, 0x7FFFFFFF)
glGetQueryObjectuiv = _query_object_command("glGetQueryObjectuiv", np.uint32, 0xFFFFFFFF)

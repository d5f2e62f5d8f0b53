"""The pipeline's entry points for the API: draw a batch (triangles wait to be drawn with
the batches that follow: primitive/deferred.py; lines and points are drawn at once), and
begin and end the program's glBegin/glEnd primitives (primitive/runs.py)."""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..vertex.batch import Vertices
from .assembly import LINE_MODES, TRIANGLE_MODES, as_listed
from .deferred import MAX_DEFERRED_VERTICES, defer, make_room, settle_tail, wait
from .points_lines import draw_lines, draw_points
from .runs import ImmediateRun


def draw(ctx: Context, mode: int, vertices: Vertices) -> None:
    """Draw one batch of ``mode`` primitives into the framebuffer (triangles: later, with
    the batches that follow it: primitive/deferred.py)."""
    if mode in TRIANGLE_MODES:
        defer(ctx, (mode,), (len(vertices),), vertices)
        return
    ctx.finish_drawing()
    if not len(vertices):
        return
    if mode == E.GL_POINTS:
        draw_points(ctx, vertices)
    elif mode in LINE_MODES:
        draw_lines(ctx, mode, vertices)
    else:
        raise ValueError(f"not a primitive mode: {mode:#x}")


def draw_indexed(ctx: Context, mode: int, vertices: Vertices, elements: np.ndarray) -> None:
    """Draw ``mode`` (a triangle mode: lines and points are drawn vertex by vertex, see
    api.arrays._distinct) primitives of the vertices at ``elements``, an indexed draw's indices
    into ``vertices``: each vertex is transformed and lit once, however many elements name
    it, as Mesa's indexed draws are."""
    if mode not in TRIANGLE_MODES:
        raise ValueError(f"an indexed draw of triangles, not of {mode:#x}")
    defer(ctx, (mode,), (len(elements),), vertices, elements=elements)


def draw_batches(
    ctx: Context, modes: tuple[int, ...], counts: tuple[int, ...], vertices: Vertices
) -> None:
    """Draw consecutive batches (``counts[k]`` vertices of ``modes[k]`` each) whose
    vertices follow each other in ``vertices``, as drawing them one by one would."""
    if TRIANGLE_MODES.issuperset(modes):
        defer(ctx, modes, counts, vertices)
        return
    first = 0
    for mode, count in zip(modes, counts, strict=True):
        draw(ctx, mode, vertices.rows(first, first + count))
        first += count


def begin_primitive(
    ctx: Context, mode: int, continuable: bool, new_run: bool = False
) -> ImmediateRun:
    """The run a glBegin(mode) collects into: the waiting one it continues, or a new one
    (``continuable``: whether later glBegins may continue it; ``new_run``: not this one)."""
    waiting = ctx.deferred_batches
    run = waiting[-1] if waiting else None
    if type(run) is ImmediateRun and continuable and not new_run and run.continues(ctx, mode):
        run.catch_up(ctx)
        return run
    return ImmediateRun(ctx, continuable)


def end_primitive(ctx: Context, run: ImmediateRun, mode: int) -> None:
    """glEnd of a primitive begun with ``begin_primitive``: triangles wait (in the run),
    lines and points are drawn now. Failing (a number float() refuses, an interrupt),
    the primitive is dropped: the run is left as it was before it, and ends."""
    primitives, vertices, waiting_vertices = len(run.modes), run.vertices, ctx.deferred_vertices
    waiting = ctx.deferred_batches
    run.batch.forget_undo()  # (an earlier primitive's conversion is not this one's to undo)
    try:
        count = run.end(ctx)
        if not count:
            return
        run.modes.append(as_listed(mode) if ctx.list_depth else mode)
        run.counts.append(count)
        run.vertices += count
        if waiting and waiting[-1] is run:
            ctx.deferred_vertices += count
    except BaseException:
        run.batch.undo_convert()
        run.batch.drop_unconverted()
        del run.modes[primitives:], run.counts[primitives:]
        run.vertices, ctx.deferred_vertices, run.continuable = vertices, waiting_vertices, False
        raise
    if waiting and waiting[-1] is run:
        if ctx.deferred_vertices > MAX_DEFERRED_VERTICES:
            ctx.finish_drawing()
    elif mode in TRIANGLE_MODES:
        settle_tail(ctx)
        make_room(ctx, run.projection, count)
        wait(ctx, run, count)
    else:
        draw(ctx, mode, run.batch.resolve(run.initial, run.material))

"""The triangle batches that wait to be drawn together.

Triangle batches are not drawn at once: they wait in ``Context.deferred_batches`` until a
command that may change state (``api.command``) or a read of the framebuffer, and are then
drawn together, one vertex stage and one rasterizer call for all of them (a gluSphere is one
batch per stack; primitive/triangles.py). The tail of the queue may be an ``ImmediateRun``
that the program's glBegin/glEnd primitives continue (primitive/runs.py); every other entry
is a ``TriangleBatches``.
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..vertex import lighting as L
from ..vertex.batch import Vertices
from .assembly import as_listed
from .runs import ImmediateRun, Spans
from .triangles import TriangleBatches, draw_triangles

# Waiting batches are drawn once they hold this many vertices: enough to amortize a
# pipeline run, few enough to bound the memory a program that never reads back ties up.
MAX_DEFERRED_VERTICES = 1 << 18


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    """The same values to the bit (-0.0 is not 0.0: a matrix of either can transform a
    vertex to a different zero)."""
    return a is b or (a.shape == b.shape and a.tobytes() == b.tobytes())


def wait(ctx: Context, entry: TriangleBatches | ImmediateRun, count: int) -> None:
    """Let ``entry``, of ``count`` vertices, wait at the tail of the queue; the context
    draws the queue with ``draw_deferred`` (core does not import the pipeline)."""
    ctx.draw_waiting = draw_deferred
    ctx.deferred_batches.append(entry)
    ctx.deferred_vertices += count


def defer(
    ctx: Context,
    modes: tuple[int, ...],
    counts: tuple[int, ...],
    vertices: Vertices,
    given: tuple[np.ndarray, Spans, Spans] | None = None,
    elements: np.ndarray | None = None,
) -> None:
    """Let triangle batches wait (``given``: the projection, and the modelview and
    material spans they were drawn under; by default the current ones, or the batch's
    per-vertex material; ``elements``: see TriangleBatches)."""
    n = len(vertices)
    if not n:
        return
    if ctx.list_depth:
        modes = tuple(as_listed(mode) for mode in modes)
    # Matrix commands and glMaterial let batches wait, so each batch keeps the matrices and
    # the material it was given; batches are drawn together only under one projection.
    # The matrices themselves are kept: matrix commands replace a stack's matrix, never
    # change it in place (api/transform.py). A batch under the same modelview as the one
    # before shares it, so the vertex stage transforms such batches together.
    settle_tail(ctx)
    if given is None:
        material = vertices.material
        if material is None:
            material = L.packed_materials(ctx.lighting)
        given = ctx.projection, [(n, ctx.modelview)], [(n, material)]
    make_room(ctx, given[0], n)
    waiting = ctx.deferred_batches
    entry = _entry(modes, counts, vertices, given, elements, waiting[-1] if waiting else None)
    wait(ctx, entry, n)


def _entry(
    modes: tuple[int, ...],
    counts: tuple[int, ...],
    vertices: Vertices,
    given: tuple[np.ndarray, Spans, Spans],
    elements: np.ndarray | None,
    before: TriangleBatches | None,
) -> TriangleBatches:
    """The waiting entry of batches drawn under ``given`` (see ``defer``) after the entry
    ``before``, with which they share equal matrices and materials."""
    projection, modelviews, materials = given
    if before is not None:
        projection = before.projection
        count, modelview = modelviews[0]
        shared = before.modelviews[-1][1]
        if _same(shared, modelview):
            modelviews = [(count, shared), *modelviews[1:]]
        # The same material as the batch before: the same array, one row of the table.
        count, material = materials[0]
        shared = before.materials[-1][1]
        if material.ndim == 1 and _same(shared, material):
            materials = [(count, shared), *materials[1:]]
    return TriangleBatches(modes, counts, vertices, materials, projection, modelviews, elements)


def make_room(ctx: Context, projection: np.ndarray, count: int) -> None:
    """Draw the waiting batches if ``count`` vertices under ``projection`` cannot join them."""
    waiting = ctx.deferred_batches
    if waiting and (
        not _same(waiting[-1].projection, projection)
        or ctx.deferred_vertices + count > MAX_DEFERRED_VERTICES
    ):
        ctx.finish_drawing()


def settle_tail(ctx: Context) -> None:
    """A run at the tail of the waiting batches becomes a waiting entry like the others (in
    its place: it was let wait under the rules of ``defer``)."""
    waiting = ctx.deferred_batches
    if not waiting or type(waiting[-1]) is not ImmediateRun:
        return
    run = waiting[-1]
    vertices = run.batch.resolve(run.initial, run.material)
    before = waiting[-2] if len(waiting) > 1 else None
    waiting[-1] = _entry(
        tuple(run.modes), tuple(run.counts), vertices, run.given(vertices), None, before
    )


def draw_deferred(ctx: Context) -> None:
    """Draw the triangle batches waiting in ``ctx.deferred_batches``, as one (inside
    glBegin/glEnd, the run collecting the open primitive goes on waiting). Failing (an
    interrupt), the batches are dropped: a kernel's writes are whole, so each primitive is
    drawn or not."""
    waiting = ctx.deferred_batches
    kept = [waiting[-1]] if waiting[-1] is ctx.open_run else []
    try:
        if not kept:
            settle_tail(ctx)
        deferred = waiting[: len(waiting) - len(kept)]
        ctx.deferred_batches, ctx.deferred_vertices = kept, kept[0].vertices if kept else 0
        # (an empty viewport draws nothing, but its primitives reach selection and feedback)
        drawn = ctx.render_mode != E.GL_RENDER or (ctx.viewport.width and ctx.viewport.height)
        if deferred and drawn:
            draw_triangles(ctx, deferred)
    except BaseException:
        ctx.deferred_batches, ctx.deferred_vertices = kept, kept[0].vertices if kept else 0
        raise


def after_exception(ctx: Context, inside: bool, ending: bool) -> None:
    """A command raised (its arguments, an interrupt, glemu's own error): leave ``ctx`` as
    GL would be. Unless the program's primitive is still open (``inside``: it was before
    the command, which was not glEnd: ``ending``), no primitive is open: one the command
    ended, began or was ending is dropped, with the numbers not yet converted (the run at
    the tail is not continued). No list is being executed, and the count of the waiting
    vertices is made again."""
    if ctx.primitive_mode is None or ending or not inside:
        waiting = ctx.deferred_batches
        for run in (ctx.open_run, waiting[-1] if waiting else None):
            if type(run) is ImmediateRun and run.batch.drop_unconverted():
                run.continuable = False  # (its current values may be ahead of its events)
        ctx.primitive_mode, ctx.batch, ctx.open_run = None, None, None
        if ctx.compiling is None:
            ctx.vertex_sink = None
    ctx.list_depth = 0  # (commands are called outside lists)
    ctx.deferred_vertices = sum(
        entry.vertices if type(entry) is ImmediateRun else len(entry.vertices)
        for entry in ctx.deferred_batches
    )

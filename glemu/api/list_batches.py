"""Display lists: runs of glBegin / vertices / glEnd replayed as one op.

A list compiled from a gluSphere holds one glBegin, one frozen vertex segment and one glEnd
per stack. Replaying those three ops per stack costs a Python round of batch building and
resolving each; ``fuse_batches`` (called by glEndList) replaces every run of such triples
(also inside the op of primitives that end with a draw, command.STORE_WITHOUT_CURRENT_UPDATE)
with one op that resolves the run's vertices as one stream and hands the pipeline all its
batches at once. The stream gives each batch what replaying it alone would: a vertex takes
the last value given before it in the run, or the current value when the list is called.

Attribute calls between the batches (a gluSphere's glNormal before each glBegin) are frozen
as segments without vertices; they join the run, as their values are the next batch's
current values. The op keeps the ops it replaces and replays them instead wherever the fast
path would not be exact: between glBegin and glEnd (the list's glBegin is then an error and
its vertices join the open batch) and while a list is being compiled (COMPILE_AND_EXECUTE
of a glCallList). Like the run's first glBegin, the op flushes the current values first
(api/flush.py: a color given before it reaches GL_COLOR_MATERIAL's terms). Runs with
glMaterial between their vertices, or a glBegin with a bad mode, are not fused.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.context import Context
from ..core.dirty import Dirty
from ..primitive.draw import draw_batches
from ..vertex.batch import Segment, VertexBatch
from .command import STORE_WITHOUT_CURRENT_UPDATE
from .flush import flush_current
from .list_ops import APPEND_SEGMENT, PRIMITIVE_MODES
from .ops import Command
from .vertex import begin, end

_BEGIN, _END = begin.command, end.command


@dataclass(frozen=True)
class BatchRun:
    """Consecutive glBegin/glEnd batches of a list: modes, vertex counts, their vertices
    and attribute events as one segment, and the ops they were compiled as."""

    modes: tuple[int, ...]
    counts: tuple[int, ...]
    segment: Segment
    ops: tuple


def _replay_run(ctx: Context, run: BatchRun) -> None:
    if ctx.primitive_mode is not None or ctx.compiling is not None:
        for command, args in run.ops:
            command.execute(ctx, args)
        return
    flush_current(ctx)  # as the run's first glBegin flushes
    vertices = run.segment.resolve(ctx.current_values())
    for name, values in run.segment.last_values().items():
        setattr(ctx.current, name, values)
    draw_batches(ctx, run.modes, run.counts, vertices)


REPLAY_RUN = Command(
    "batch run", _replay_run, allowed_in_begin=True, dirties=Dirty.NONE, validates=True
)


def _plain(segment: Segment) -> bool:
    return not len(segment.events["material"][0])


def _item_at(ops: list, i: int) -> tuple[int | None, Segment | None, int] | None:
    """What ops[i:] starts with that a run can hold, as (mode, segment, ops used): a
    glBegin of a valid mode, at most one vertex segment and glEnd; or (None, segment, 1)
    for attribute values given between batches (a segment without vertices). Segments with
    glMaterial events end a run."""
    command, args = ops[i]
    if command is APPEND_SEGMENT:
        segment = args[0]
        if _plain(segment) and not len(segment.positions):
            return None, segment, 1
        return None
    if command is not _BEGIN or args[0] not in PRIMITIVE_MODES:
        return None
    segment = None
    j = i + 1
    if j < len(ops) and ops[j][0] is APPEND_SEGMENT:
        segment = ops[j][1][0]
        if not _plain(segment):
            return None
        j += 1
    if j < len(ops) and ops[j][0] is _END:
        return args[0], segment, j + 1 - i
    return None


def fuse_batches(ops: list) -> list:
    """``ops`` with each run of two or more glBegin/vertices/glEnd batches (and the
    attribute values between them) as one op."""
    fused: list = []
    i = 0
    while i < len(ops):
        items: list = []
        j = i
        while j < len(ops) and (item := _item_at(ops, j)) is not None:
            items.append(item)
            j += item[2]
        modes = tuple(mode for mode, _, _ in items if mode is not None)
        if len(modes) < 2:
            command, args = ops[i]
            if command is STORE_WITHOUT_CURRENT_UPDATE:  # primitives ending with a draw
                args = (tuple(fuse_batches(list(args[0]))),)
            fused.append((command, args))
            i += 1
            continue
        stream = VertexBatch()
        for _, segment, _ in items:
            if segment is not None:
                stream.add_segment(segment)
        counts = tuple(
            0 if segment is None else len(segment.positions)
            for mode, segment, _ in items
            if mode is not None
        )
        fused.append((REPLAY_RUN, (BatchRun(modes, counts, stream.freeze(), tuple(ops[i:j])),)))
        i = j
    return fused

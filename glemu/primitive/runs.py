"""Immediate runs: the program's glBegin/glEnd primitives collected into one batch while
they wait to be drawn, and the spans of modelviews and materials they are drawn under."""

from __future__ import annotations

import numpy as np

from ..core.context import Context
from ..vertex import lighting as L
from ..vertex.batch import ATTRIBUTES, VertexBatch, Vertices
from .assembly import TRIANGLE_MODES

# A span is (count, value): the next ``count`` vertices are drawn under ``value``, a
# modelview or both faces' packed materials ((34,), or (count, 34) one row per vertex).
Spans = list[tuple[int, np.ndarray]]


def _start_span(starts: list[tuple[int, np.ndarray]], first: int, value: np.ndarray) -> None:
    """``value`` holds from vertex ``first`` on (instead of the last value, if that held
    from there: a primitive without vertices came between)."""
    if starts[-1][0] == first:
        starts[-1] = first, value
    else:
        starts.append((first, value))


def _counted(starts: list[tuple[int, np.ndarray]], total: int) -> Spans:
    """Spans from (first vertex, value) pairs of ``total`` vertices."""
    ends = [first for first, _ in starts[1:]] + [total]
    return [(end - first, value) for (first, value), end in zip(starts, ends, strict=True)]


_ATTRIBUTE_SIZES = dict(ATTRIBUTES)


class ImmediateRun:
    """glBegin/glEnd primitives that wait to be drawn, their vertices collected in one
    batch: converted at each glEnd, resolved once when the run is drawn (per primitive,
    that work cost more than drawing). The program's own glBegin continues the run at the
    tail of ``Context.deferred_batches`` under the same projection: a current value changed
    between its primitives becomes an event of the batch, a modelview or material changed
    between them starts a span of the run's vertices drawn under it (matrices and materials
    are replaced when changed, never changed in place, so identity tells). Only the tail of
    the waiting batches is ever a run."""

    __slots__ = (
        "batch",
        "initial",
        "materials",
        "material_spans",
        "projection",
        "modelview",
        "modelview_spans",
        "continuable",
        "modes",
        "counts",
        "vertices",
        "current",
    )

    def __init__(self, ctx: Context, continuable: bool) -> None:
        self.batch = VertexBatch()
        self.initial = ctx.current_values()
        self.materials = tuple(ctx.lighting.materials)
        self.projection, self.modelview = ctx.projection, ctx.modelview
        # (first vertex, packed materials / modelview) from which on each holds.
        self.material_spans = [(0, L.packed_materials(ctx.lighting))]
        self.modelview_spans = [(0, self.modelview)]
        self.continuable = continuable
        self.modes: list[int] = []
        self.counts: list[int] = []
        self.vertices = 0  # in the primitives ended
        # The current values as the batch leaves them (the same tuples as the context's).
        self.current = dict(self.initial)

    @property
    def material(self) -> np.ndarray:
        """The packed materials the batch's glMaterial events change (they all come after
        the last material span began: see ``continues``)."""
        return self.material_spans[-1][1]

    def continues(self, ctx: Context, mode: int) -> bool:
        """Whether a glBegin(mode) of the program continues this run. Not across a
        material change once a primitive of the run called glMaterial: its events change
        the material they began under."""
        materials = ctx.lighting.materials
        return (
            self.continuable
            and mode in TRIANGLE_MODES
            and self.projection is ctx.projection
            and (
                (self.materials[0] is materials[0] and self.materials[1] is materials[1])
                or not self.batch.has_events("material")
            )
        )

    def catch_up(self, ctx: Context) -> None:
        """Events for the current values set since the run's last glEnd, spans for a new
        modelview or material."""
        current = ctx.current
        for name, value in self.current.items():
            now = getattr(current, name)
            if now is not value:
                self.batch.add_event(name, now)
                self.current[name] = now
        if ctx.modelview is not self.modelview:
            self.modelview = ctx.modelview
            _start_span(self.modelview_spans, self.vertices, self.modelview)
        materials = ctx.lighting.materials
        if self.materials[0] is not materials[0] or self.materials[1] is not materials[1]:
            self.materials = tuple(materials)
            _start_span(self.material_spans, self.vertices, L.packed_materials(ctx.lighting))

    def given(self, vertices: Vertices) -> tuple[np.ndarray, Spans, Spans]:
        """The projection, modelview spans and material spans of the resolved run."""
        materials = _counted(self.material_spans, self.vertices)
        if vertices.material is not None:  # per vertex from the last span's start on
            first = self.material_spans[-1][0]
            materials[-1] = (materials[-1][0], vertices.material[first:])
        return self.projection, _counted(self.modelview_spans, self.vertices), materials

    def end(self, ctx: Context) -> int:
        """glEnd: convert the primitive's numbers (raising as float() does, converting
        none), make the last values given current; returns the primitive's vertex count."""
        batch = self.batch
        changed, count = batch.convert()
        if batch.has_segments():
            # A list called inside the primitive: its values and the calls' in order (rare,
            # so such a run is not continued).
            self.continuable = False
            last = batch.last_values()
            count = batch.vertex_count() - self.vertices
        else:
            last = {}
            for name in changed:
                size = _ATTRIBUTE_SIZES.get(name)
                if size is not None:
                    last[name] = batch.last_converted(name, size)
        for name, value in last.items():
            setattr(ctx.current, name, value)
            self.current[name] = value
        return count

"""What a display list records for its vertex data, replayed when the list is called:
the vertices and attribute changes given while compiling (``APPEND_SEGMENT``, a batch
``Segment``) and the vertex-array draws (``DRAW_COMPILED``, a ``CompiledDraw``); and the
primitive modes glBegin and the draws take."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import Dirty
from ..primitive.assembly import LINE_MODES, TRIANGLE_MODES
from ..primitive.draw import draw, draw_indexed
from ..vertex.batch import ATTRIBUTES, Segment, Vertices, constant, values_key
from ..vertex.lighting import apply_material_change
from .flush import flush_current
from .ops import Command

PRIMITIVE_MODES = TRIANGLE_MODES | LINE_MODES | {E.GL_POINTS}


def _set_current_values(ctx: Context, segment: Segment) -> None:
    for name, values in segment.last_values().items():
        setattr(ctx.current, name, values)


def _append_segment(ctx: Context, segment: Segment) -> None:
    """Replay vertices and attribute changes recorded in a display list."""
    if ctx.batch is not None:
        ctx.batch.add_segment(segment)
    _set_current_values(ctx, segment)
    for change in segment.material_changes():
        apply_material_change(ctx.lighting, change)
        ctx.waiting.materials.append(change)  # as Mesa's vbo vertex keeps it (api/flush.py)


APPEND_SEGMENT = Command("vertices", _append_segment, allowed_in_begin=True, dirties=Dirty.NONE)


def vertices_of(fetched: dict[str, np.ndarray | None], current: dict[str, tuple]) -> Vertices:
    """The fetched vertices, with the current value (a read-only constant) of each
    attribute whose array is disabled."""
    n = len(fetched["positions"])  # type: ignore[arg-type]
    per_vertex = {
        name: fetched[name] if fetched[name] is not None else constant(current[name], n)
        for name, _ in ATTRIBUTES
    }
    return Vertices(positions=fetched["positions"], **per_vertex)


def draw_vertices(ctx: Context, mode: int, vertices: Vertices, elements: np.ndarray | None) -> None:
    """Draw ``vertices``, or with ``elements`` the ones at those indices."""
    if not len(vertices):
        return
    if elements is None:
        draw(ctx, mode, vertices)
    else:
        draw_indexed(ctx, mode, vertices, elements)


@dataclass(frozen=True)
class CompiledDraw:
    """What a display list records for glDrawArrays / glDrawElements: the data, already
    read, and the values the enabled arrays' last and first elements give. vbo_save stores
    the draw as glArrayElement calls, so the last element's values are current after it
    (and the next primitive's vertices take them); a line loop last in vbo_save's store is
    closed by a copy of its first vertex (``convert_line_loop_to_strip``), whose values
    are then current (measured)."""

    mode: int
    fetched: dict[str, np.ndarray | None]
    elements: np.ndarray | None  # see _distinct
    last_values: dict[str, tuple]
    first_values: dict[str, tuple]
    # The last (key, Vertices) of ``vertices``.
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def vertices(self, current: dict[str, tuple]) -> Vertices:
        """The draw's vertices under the ``current`` values; the same Vertices again for
        the same values of the attributes its arrays do not give (a list called every frame
        then draws the same batches, whose joined vertices the pipeline keeps)."""
        taken = tuple(name for name, _ in ATTRIBUTES if self.fetched[name] is None)
        key = values_key(current, taken)
        cached = self._cache.get("vertices")
        if cached is None or cached[0] != key:
            cached = self._cache["vertices"] = key, vertices_of(self.fetched, current)
        return cached[1]

    @property
    def vertex_count(self) -> int:
        """The vertices the draw gives (its elements)."""
        if self.elements is not None:
            return len(self.elements)
        return len(self.fetched["positions"])  # type: ignore[arg-type]


def _draw_compiled(ctx: Context, draw: CompiledDraw) -> None:
    flush_current(ctx)  # as vbo_save's playback of its store begins (FLUSH_FOR_DRAW)
    draw_vertices(ctx, draw.mode, draw.vertices(ctx.current_values()), draw.elements)
    for name, values in draw.last_values.items():
        setattr(ctx.current, name, values)


DRAW_COMPILED = Command(
    "vertex arrays", _draw_compiled, allowed_in_begin=False, dirties=Dirty.NONE, validates=True
)

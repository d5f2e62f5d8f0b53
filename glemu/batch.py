"""Stage 3, the vertex batch: what immediate mode, display lists and vertex arrays all produce.

Between ``glBegin`` and ``glEnd`` Python touches each vertex once: ``glVertex`` appends its
coordinates to a flat list, and ``glColor``/``glNormal``/... append an *event* (the index of
the next vertex and the new value) instead of copying the current value into every vertex.
``resolve`` turns positions and events into per-vertex arrays with numpy. A display list
keeps the same data frozen as a :class:`Segment`, which replays by being appended.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

# Per-vertex attributes with their component counts, in the order every array keeps them.
ATTRIBUTES: tuple[tuple[str, int], ...] = (
    ("color", 4),
    ("normal", 3),
    ("texcoord", 4),
    ("edge_flag", 1),
)


# glMaterial between glBegin and glEnd: events that change some of both faces' packed
# material values (glemu.lighting.material_change), resolved column by column.
MATERIAL_CHANNEL = ("material", 4 * 17)
EVENT_CHANNELS = ATTRIBUTES + (MATERIAL_CHANNEL,)


@dataclass(frozen=True)
class Vertices:
    """Resolved per-vertex data of one primitive batch, object space, float64."""

    positions: np.ndarray  # (n, 4)
    color: np.ndarray  # (n, 4)
    normal: np.ndarray  # (n, 3)
    texcoord: np.ndarray  # (n, 4)
    edge_flag: np.ndarray  # (n, 1), 1.0 where the edge that starts at the vertex is a boundary
    # (n, 34) both faces' materials per vertex when glMaterial changed them in the batch,
    # else None: the lighting state's material holds for every vertex.
    material: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.positions)

    def rows(self, start: int, stop: int) -> Vertices:
        """Vertices start..stop-1."""
        return Vertices(
            **{
                f.name: None if getattr(self, f.name) is None else getattr(self, f.name)[start:stop]
                for f in fields(self)
            }
        )

    @staticmethod
    def joined(parts: list[Vertices]) -> Vertices:
        """The vertices of ``parts`` one after the other (their per-vertex materials are
        left out: see pipeline's material table)."""
        return Vertices(
            **{
                f.name: np.concatenate([getattr(v, f.name) for v in parts])
                for f in fields(Vertices)
                if f.name != "material"
            }
        )


@dataclass(frozen=True)
class Segment:
    """Frozen vertices and attribute events; ``events[name] = (vertex_index, values)`` with
    indices relative to the segment's first vertex."""

    positions: np.ndarray  # (n, 4)
    events: dict[str, tuple[np.ndarray, np.ndarray]]
    # Per-vertex values of the attributes whose first event comes at the first vertex: they
    # do not depend on the current values, so a display list resolves them once.
    _given: dict[str, np.ndarray] = field(default_factory=dict, compare=False, repr=False)

    def attribute(self, name: str, size: int, initial: tuple) -> np.ndarray:
        """(n, size): each vertex's value of attribute ``name``, the last event at or before
        it, or ``initial`` before the first event."""
        if name in self._given:
            return self._given[name]
        n = len(self.positions)
        at, values = self.events[name]
        if not len(at) or at[0] > 0:
            table = np.concatenate([np.asarray(initial, np.float64).reshape(1, size), values])
            # Vertex v takes the last event at or before it; row 0 of the table is `initial`.
            return table[_rows(at, n)] if len(at) else np.broadcast_to(table[0], (n, size)).copy()
        if len(at) == n and (np.diff(at) == 1).all():
            given = np.ascontiguousarray(values)  # one value given before each vertex
        else:
            given = values[_rows(at, n) - 1]
        given.flags.writeable = False  # shared by every call of a list
        self._given[name] = given
        return given

    def resolve(self, initial: dict[str, tuple], material: np.ndarray | None = None) -> Vertices:
        """Per-vertex arrays; before its first event an attribute has its ``initial`` value
        (``material``: both faces' packed materials when the batch began)."""
        n = len(self.positions)
        per_vertex = {name: self.attribute(name, size, initial[name]) for name, size in ATTRIBUTES}
        at, changes = self.events["material"]
        if len(at):
            assert material is not None, "a batch with glMaterial calls needs the material"
            width = len(material)
            per_vertex["material"] = np.tile(material, (n, 1))
            for column in range(width):
                given = changes[:, width + column] > 0
                if given.any():
                    table = np.concatenate([[material[column]], changes[given, column]])
                    per_vertex["material"][:, column] = table[_rows(at[given], n)]
        return Vertices(positions=self.positions, **per_vertex)

    def last_values(self) -> dict[str, tuple]:
        """The value each attribute that changed in this segment was left at."""
        return {
            name: tuple(values[-1].tolist())
            for name, (at, values) in self.events.items()
            if len(at) and name != "material"
        }

    def material_changes(self) -> list[tuple]:
        """The segment's glMaterial changes, in order."""
        return [tuple(change.tolist()) for change in self.events["material"][1]]


def _float64(values: list) -> np.ndarray:
    """A flat list of numbers as a new float64 array: ``np.fromiter`` converts a list of
    Python floats about 1.5 times as fast as ``np.array``, which decides what it refuses
    (raising as it always did)."""
    try:
        return np.fromiter(values, np.float64, len(values))
    except (TypeError, ValueError):
        return np.array(values, dtype=np.float64)


def _rows(at: np.ndarray, n: int) -> np.ndarray:
    """For each of ``n`` vertices, how many of the (sorted) event indices ``at`` are at or
    before it: the row of its value in a table whose row 0 is the value before any event."""
    return np.cumsum(np.bincount(at, minlength=n + 1)[:n])


class VertexBatch:
    """Vertices and attribute events being collected, as flat Python lists until frozen.

    ``positions`` holds four numbers per vertex. Each channel of ``EVENT_CHANNELS`` is a flat
    list of events, each ``len(positions)`` when it happened (four times the index of the
    vertex it applies to) followed by the new value: one ``extend`` per call, which is what
    the immediate-mode entry points (api/vertex.py) do inline.
    """

    __slots__ = ("positions", "_segments") + tuple(name for name, _ in EVENT_CHANNELS)

    def __init__(self) -> None:
        self._segments: list[Segment] = []
        self._open()

    def _open(self) -> None:
        self.positions: list = []
        for name, _ in EVENT_CHANNELS:
            setattr(self, name, [])

    def add_event(self, name: str, values: tuple) -> None:
        events = getattr(self, name)
        events.append(len(self.positions))
        events.extend(values)

    def add_segment(self, segment: Segment) -> None:
        self._close()
        self._segments.append(segment)

    def _close(self) -> None:
        if self.positions or any(getattr(self, name) for name, _ in EVENT_CHANNELS):
            self._segments.append(self._freeze_open())
            self._open()

    def _freeze_open(self) -> Segment:
        positions = _float64(self.positions).reshape(-1, 4)
        events = {}
        for name, size in EVENT_CHANNELS:
            flat = _float64(getattr(self, name)).reshape(-1, 1 + size)
            events[name] = (flat[:, 0].astype(np.int64) >> 2, flat[:, 1:])
        return Segment(positions, events)

    def freeze(self) -> Segment:
        """Everything collected so far as one segment."""
        self._close()
        segments = self._segments
        if len(segments) == 1:
            return segments[0]
        if not segments:
            return self._freeze_open()
        offsets = np.cumsum([0] + [len(s.positions) for s in segments])
        positions = np.concatenate([s.positions for s in segments], axis=0)
        events = {}
        for name, _ in EVENT_CHANNELS:
            at = [
                s.events[name][0] + offset for s, offset in zip(segments, offsets[:-1], strict=True)
            ]
            events[name] = (
                np.concatenate(at),
                np.concatenate([s.events[name][1] for s in segments]),
            )
        return Segment(positions, events)

    def resolve(self, initial: dict[str, tuple], material: np.ndarray | None = None) -> Vertices:
        """Everything collected so far as per-vertex arrays (see ``Segment.resolve``)."""
        return self.freeze().resolve(initial, material)

"""Stage 3, the vertex batch: what immediate mode, display lists and vertex arrays all produce.

Between ``glBegin`` and ``glEnd`` Python touches each vertex once: ``glVertex`` appends its
coordinates to a flat list, and ``glColor``/``glNormal``/... append an *event* (the index of
the next vertex and the new value) instead of copying the current value into every vertex.
``resolve`` turns positions and events into per-vertex arrays with numpy. A display list
keeps the same data frozen as a :class:`Segment`, which replays by being appended.
"""

from __future__ import annotations

import functools
import struct
from dataclasses import dataclass, field, fields

import numpy as np

# Per-vertex attributes with their component counts, in the order every array keeps them.
ATTRIBUTES: tuple[tuple[str, int], ...] = (
    ("color", 4),
    ("normal", 3),
    ("texcoord", 4),
    ("edge_flag", 1),
    ("fog_coord", 1),
    ("secondary_color", 4),
    ("index", 1),  # glIndex's (kept with the vertices as Mesa's vbo keeps it; never drawn)
    *((f"texcoord{unit}", 4) for unit in range(1, 8)),  # texture units 1-7's (glMultiTexCoord)
)


def texcoord_attribute(unit: int) -> str:
    """The attribute of texture unit ``unit``'s coordinates."""
    return f"texcoord{unit}" if unit else "texcoord"


# glMaterial between glBegin and glEnd: events that change some of both faces' packed
# material values (glemu.vertex.lighting.material_change), resolved column by column.
MATERIAL_CHANNEL = ("material", 4 * 17)
EVENT_CHANNELS = ATTRIBUTES + (MATERIAL_CHANNEL,)


@dataclass(frozen=True)
class Vertices:
    """Resolved per-vertex data of one primitive batch, object space, float64 (positions
    given by glVertex: float32, as the vertex stage takes them)."""

    positions: np.ndarray  # (n, 4)
    color: np.ndarray  # (n, 4)
    normal: np.ndarray  # (n, 3)
    texcoord: np.ndarray  # (n, 4)
    edge_flag: np.ndarray  # (n, 1), 1.0 where the edge that starts at the vertex is a boundary
    fog_coord: np.ndarray  # (n, 1), glFogCoord's (GL 1.4)
    secondary_color: np.ndarray  # (n, 4), glSecondaryColor's (GL 1.4)
    index: np.ndarray  # (n, 1), glIndex's color index (no effect in RGBA)
    texcoord1: np.ndarray  # (n, 4) each: texture units 1-7's coordinates
    texcoord2: np.ndarray
    texcoord3: np.ndarray
    texcoord4: np.ndarray
    texcoord5: np.ndarray
    texcoord6: np.ndarray
    texcoord7: np.ndarray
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
        left out: see pipeline's material table). An attribute every part has as the same
        constant (see ``constant``) stays one."""
        n = sum(len(v) for v in parts)
        columns = {}
        for f in fields(Vertices):
            if f.name == "material":
                continue
            arrays = [getattr(v, f.name) for v in parts]
            row = _common_row(arrays)
            if row is not None:
                columns[f.name] = _repeated(row, n)
            else:
                # Into a C-ordered array: numpy orders the concatenation of constants by
                # their strides (Fortran order), which the kernels would see as another type.
                out = np.empty((n, arrays[0].shape[1]), np.result_type(*arrays))
                columns[f.name] = np.concatenate(arrays, out=out)
        return Vertices(**columns)


@dataclass(frozen=True)
class Segment:
    """Frozen vertices and attribute events; ``events[name] = (vertex_index, values)`` with
    indices relative to the segment's first vertex."""

    positions: np.ndarray  # (n, 4)
    events: dict[str, tuple[np.ndarray, np.ndarray]]
    # What depends on the segment alone, computed once (a display list's segment is
    # resolved at every call): "given:<name>" the per-vertex values of an attribute from
    # its first event on; "depends" the attributes whose current values it takes;
    # "resolved" the last (key, Vertices) of ``resolve``; "last" and "materials" the
    # values of ``last_values`` and ``material_changes``.
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def _given(self, name: str) -> np.ndarray:
        """Vertex at[0] on: each vertex's value of attribute ``name``, the last event at or
        before it (read-only: shared by every call of a list)."""
        key = "given:" + name
        given = self._cache.get(key)
        if given is None:
            n = len(self.positions)
            at, values = self.events[name]
            if len(at) == n - at[0] and (at[1:] - at[:-1] == 1).all():
                given = values[:]  # one value given before each vertex: the values
            else:
                given = values[_rows(at, n)[at[0] :] - 1]
            self._cache[key] = _read_only(given)
        return given

    def attribute(self, name: str, size: int, initial: tuple) -> np.ndarray:
        """(n, size): each vertex's value of attribute ``name``, the last event at or before
        it, or ``initial`` before the first event. Without events, a read-only broadcast of
        ``initial``."""
        n = len(self.positions)
        at = self.events[name][0]
        if not len(at) or at[0] >= n:
            return constant(initial, n)
        given = self._given(name)
        if at[0] == 0:
            return given
        values = np.empty((n, size))
        values[: at[0]] = initial
        values[at[0] :] = given
        return _read_only(values)

    def _depends_on(self) -> tuple[str, ...]:
        """The attributes whose values before the first event some vertex takes."""
        names = self._cache.get("depends")
        if names is None:
            n = len(self.positions)
            names = tuple(
                name
                for name, _ in ATTRIBUTES
                if n and (not len(self.events[name][0]) or self.events[name][0][0] > 0)
            )
            self._cache["depends"] = names
        return names

    def resolve(self, initial: dict[str, tuple], material: np.ndarray | None = None) -> Vertices:
        """Per-vertex arrays; before its first event an attribute has its ``initial`` value
        (``material``: both faces' packed materials when the batch began). Called again
        with the same values that matter, the same (read-only) Vertices."""
        at, changes = self.events["material"]
        key = values_key(initial, self._depends_on())
        if len(at):
            assert material is not None, "a batch with glMaterial calls needs the material"
            key += np.asarray(material, np.float64).tobytes()
        cached = self._cache.get("resolved")
        if cached is not None and cached[0] == key:
            return cached[1]
        n = len(self.positions)
        per_vertex = {name: self.attribute(name, size, initial[name]) for name, size in ATTRIBUTES}
        if len(at):
            width = len(material)
            per_vertex["material"] = np.tile(material, (n, 1))
            for column in range(width):
                given = changes[:, width + column] > 0
                if given.any():
                    table = np.concatenate([[material[column]], changes[given, column]])
                    per_vertex["material"][:, column] = table[_rows(at[given], n)]
            _read_only(per_vertex["material"])
        vertices = Vertices(positions=self.positions, **per_vertex)
        self._cache["resolved"] = key, vertices
        return vertices

    def last_values(self) -> dict[str, tuple]:
        """The value each attribute that changed in this segment was left at."""
        last = self._cache.get("last")
        if last is None:
            last = {
                name: tuple(values[-1].tolist())
                for name, (at, values) in self.events.items()
                if len(at) and name != "material"
            }
            self._cache["last"] = last
        return last

    def material_changes(self) -> list[tuple]:
        """The segment's glMaterial changes, in order."""
        changes = self._cache.get("materials")
        if changes is None:
            changes = [tuple(change.tolist()) for change in self.events["material"][1]]
            self._cache["materials"] = changes
        return changes


# Each recent constant by the tuple of current values it was made from (kept with it, so
# its id is not reused) and its length: batches begun under the same current values share
# the row, which lets joining them see at once that they are one constant.
_CONSTANTS: dict[int, tuple[tuple, np.ndarray, dict[int, np.ndarray]]] = {}
_MAX_CONSTANTS = 64


def values_key(values: dict[str, tuple], names: tuple[str, ...]) -> bytes:
    """The bits of ``values[name]`` for each of ``names``, for keeping what was made from
    them: bits, not values, as -0.0 == 0.0 and NaN != NaN."""
    return b"".join(float64s(len(values[name])).pack(*values[name]) for name in names)


def constant(values: tuple, n: int) -> np.ndarray:
    """(n, len(values)): ``values`` at every vertex, as a read-only view of one row."""
    if type(values) is not tuple:  # a list could change under its id
        return _repeated(_read_only(np.array(values, np.float64)), n)
    held = _CONSTANTS.get(id(values))
    if held is None:
        if len(_CONSTANTS) >= _MAX_CONSTANTS:
            _CONSTANTS.clear()
        held = _CONSTANTS[id(values)] = values, _read_only(np.array(values, np.float64)), {}
    _, row, by_length = held
    constant = by_length.get(n)
    if constant is None:
        if len(by_length) >= _MAX_CONSTANTS:
            by_length.clear()
        constant = by_length[n] = _repeated(row, n)
    return constant


def _repeated(row: np.ndarray, n: int) -> np.ndarray:
    repeated = np.ndarray((n, len(row)), np.float64, row, 0, (0, row.itemsize))
    repeated.flags.writeable = False
    return repeated


def _common_row(arrays: list[np.ndarray]) -> np.ndarray | None:
    """The row when every one of ``arrays`` is a constant of it (bit for bit), else None."""
    first = arrays[0]
    if first.strides[0] != 0 or not len(first):
        return None
    row = first[0].tobytes()
    # Views of one whole row with first's strides (``constant``'s) are equal to it.
    base = first.base
    if base is None or base.shape != first.shape[1:] or first.strides[1] != base.itemsize:
        base = None
    for array in arrays[1:]:
        if base is not None and array.base is base and array.strides == first.strides:
            continue
        if array.strides[0] != 0 or not len(array) or array[0].tobytes() != row:
            return None
    return first[0]


@functools.lru_cache(maxsize=256)
def float64s(count: int) -> struct.Struct:
    """The packing of ``count`` float64 numbers (made once: ``struct.pack`` reads its format
    again at each call, a quarter of the time of packing a primitive's numbers)."""
    return struct.Struct(f"{count}d")


def _packed(numbers: list) -> bytes:
    """Numbers as float64 bytes, each converted as float() converts it (raising as float()
    does). ``struct`` is about twice as fast as ``np.fromiter``; its 'd' takes what float()
    takes, but strings. Bytes, not an array: numpy's wrapping costs as much per chunk as
    packing a primitive's numbers, so the batch's bytes become arrays when it is frozen."""
    try:
        return float64s(len(numbers)).pack(*numbers)
    except (struct.error, TypeError):
        return np.array([float(number) for number in numbers], np.float64).tobytes()


def _rows(at: np.ndarray, n: int) -> np.ndarray:
    """For each of ``n`` vertices, how many of the (sorted) event indices ``at`` are at or
    before it: the row of its value in a table whose row 0 is the value before any event."""
    return np.cumsum(np.bincount(at, minlength=n + 1)[:n])


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


# A channel without events, shared by the segments that have none in it.
_NO_EVENTS = {
    name: (_read_only(np.empty(0, np.int64)), _read_only(np.empty((0, size))))
    for name, size in EVENT_CHANNELS
}


# The flat lists of a VertexBatch: positions, then each event channel.
_FLAT_LISTS = ("positions",) + tuple(name for name, _ in EVENT_CHANNELS)


class _Converted:
    """What a batch converted since its last segment. Of each flat list: its numbers as
    float64 bytes (one buffer, so that freezing does not join them); and for each
    conversion, the numbers of positions converted before it (its events' indices count
    from there) and the numbers it added. ``positions``: the numbers of positions in all.

    Freezing views the buffers, which cannot grow while viewed: a frozen part is replaced
    by a new one (``VertexBatch._close``), and converts no more."""

    __slots__ = ("numbers", "bases", "sizes", "positions")

    def __init__(self) -> None:
        self.numbers: dict[str, bytearray] = {name: bytearray() for name in _FLAT_LISTS}
        self.bases: dict[str, list[int]] = {name: [] for name in _FLAT_LISTS}
        self.sizes: dict[str, list[int]] = {name: [] for name in _FLAT_LISTS}
        self.positions = 0

    def copy(self) -> _Converted:
        """The same numbers in buffers of their own (nothing views them)."""
        part = _Converted()
        for name in _FLAT_LISTS:
            part.numbers[name] += self.numbers[name]
            part.bases[name] += self.bases[name]
            part.sizes[name] += self.sizes[name]
        part.positions = self.positions
        return part


class VertexBatch:
    """Vertices and attribute events being collected, as flat Python lists until converted.

    ``positions`` holds four numbers per vertex. Each channel of ``EVENT_CHANNELS`` is a flat
    list of events, each ``len(positions)`` when it happened (four times the index of the
    vertex it applies to, counted from the first vertex not yet converted) followed by the
    new value: one ``extend`` per call, which is what the immediate-mode entry points
    (api/vertex.py) do inline. The numbers are kept as given; ``convert`` turns them into
    float64 as float() would and empties the lists (glEnd calls it, so a value float()
    refuses raises there; and a primitive's indices stay small, which Python's ints cache).

    An exception (an interrupt) inside a method leaves the batch as it was before the call,
    or as after it: each change is made by one assignment, or undone when it fails halfway.
    """

    __slots__ = _FLAT_LISTS + ("_segments", "_part", "_undo")

    def __init__(self) -> None:
        for name in _FLAT_LISTS:
            setattr(self, name, [])
        self._segments: tuple[Segment, ...] = ()
        self._part = _Converted()
        self._undo: tuple | None = None  # what undoes the last convert (undo_convert)

    def add_event(self, name: str, values: tuple) -> None:
        getattr(self, name).extend((len(self.positions), *values))  # one change

    def add_segment(self, segment: Segment) -> None:
        self._close()
        self._segments = (*self._segments, segment)

    def has_segments(self) -> bool:
        return bool(self._segments)

    def has_events(self, name: str) -> bool:
        """Whether channel ``name`` had an event since the batch began."""
        return bool(getattr(self, name) or self._part.numbers[name]) or any(
            len(s.events[name][0]) for s in self._segments
        )

    def vertex_count(self) -> int:
        converted = self._part.positions + len(self.positions)
        return sum(len(s.positions) for s in self._segments) + converted // 4

    def convert(self) -> tuple[list[str], int]:
        """Convert the numbers added since the last call (raising as float() does, and then
        converting none); the names of the flat lists that had some, and the vertices
        converted."""
        self._undo = None
        part = self._part
        numbers, bases, sizes = part.numbers, part.bases, part.sizes
        # Each list's numbers, converted, and the lengths to undo them to.
        added = [
            (name, flat, _packed(flat), len(numbers[name]), len(bases[name]))
            for name in _FLAT_LISTS
            if (flat := getattr(self, name))
        ]
        before = part.positions
        self._undo = (part, before, added)
        try:
            for name, flat, chunk, _, _ in added:
                numbers[name] += chunk
                bases[name].append(before)
                sizes[name].append(len(flat))
                setattr(self, name, [])
            vertices = 0
            if added and added[0][0] == "positions":
                vertices = len(added[0][2]) // 32
            part.positions = before + 4 * vertices
        except BaseException:
            self.undo_convert()  # interrupted halfway
            raise
        return [entry[0] for entry in added], vertices

    def undo_convert(self) -> None:
        """Undo the last ``convert`` (if nothing was frozen since): its numbers are
        unconverted again, as they were given."""
        undo, self._undo = self._undo, None
        if undo is None or undo[0] is not self._part:
            return
        part, before, added = undo
        for name, flat, _, numbers, conversions in added:
            del part.numbers[name][numbers:]
            del part.bases[name][conversions:]
            del part.sizes[name][conversions:]
            setattr(self, name, flat)
        part.positions = before

    def forget_undo(self) -> None:
        """``undo_convert`` does nothing until the next ``convert``."""
        self._undo = None

    def drop_unconverted(self) -> bool:
        """Forget the numbers added since ``convert`` last ran; whether there were any."""
        dropped = False
        for name in _FLAT_LISTS:
            if getattr(self, name):
                setattr(self, name, [])
                dropped = True
        return dropped

    def last_converted(self, name: str, size: int) -> tuple:
        """The last value of channel ``name`` that ``convert`` converted (since the last
        segment)."""
        converted = self._part.numbers[name]
        return float64s(size).unpack_from(converted, len(converted) - 8 * size)

    def last_value(self, name: str, size: int) -> tuple | None:
        """The value of channel ``name``'s last event since the batch began (converted or
        not), or None when it had none."""
        flat = getattr(self, name)
        if flat:
            return tuple(float(number) for number in flat[-size:])
        if self._part.numbers[name]:
            return self.last_converted(name, size)
        for segment in reversed(self._segments):
            at, values = segment.events[name]
            if len(at):
                return tuple(values[-1].tolist())
        return None

    def last_values(self) -> dict[str, tuple]:
        """The value each attribute that changed in the batch was left at (of the numbers
        converted): ``freeze().last_values()``, without freezing."""
        last = {}
        for name, size in ATTRIBUTES:
            if self._part.numbers[name]:
                last[name] = self.last_converted(name, size)
                continue
            for segment in reversed(self._segments):
                at, values = segment.events[name]
                if len(at):
                    last[name] = tuple(values[-1].tolist())
                    break
        return last

    def _converted_list(self, name: str) -> np.ndarray:
        """The numbers converted (a read-only view: the part converts no more after)."""
        return _read_only(np.frombuffer(self._part.numbers[name], np.float64))

    def _converted_events(self, name: str, size: int) -> tuple[np.ndarray, np.ndarray]:
        """Channel ``name``'s events: the index of the vertex each applies to, the values."""
        events = self._converted_list(name).reshape(-1, 1 + size)
        at = events[:, 0].astype(np.int64)
        bases = self._part.bases[name]
        if bases[-1]:  # they only grow
            at += np.repeat(bases, np.array(self._part.sizes[name]) // (1 + size))
        return at >> 2, events[:, 1:]

    def _close(self) -> None:
        """The numbers collected since the last segment become one."""
        part = self._part
        if any(getattr(self, name) or part.numbers[name] for name in _FLAT_LISTS):
            try:
                segment = self._freeze_open()
            except BaseException:
                # Views of the part may live on (in the traceback), and a viewed buffer
                # cannot grow: go on with a copy.
                self._part = part.copy()
                raise
            self._segments, self._part, self._undo = (*self._segments, segment), _Converted(), None

    def _freeze_open(self) -> Segment:
        """The numbers collected since the last segment, as one. Its events are views of the
        converted bytes: the caller opens a new part next (``_close``), or converts no more."""
        self.convert()
        # Positions as the vertex stage takes them (Mesa converts glVertex*d at the call).
        positions = self._converted_list("positions").reshape(-1, 4).astype(np.float32)
        events = {}
        for name, size in EVENT_CHANNELS:
            if not self._part.numbers[name]:  # most batches give only some attributes
                events[name] = _NO_EVENTS[name]
                continue
            events[name] = self._converted_events(name, size)
        return Segment(positions, events)

    def freeze(self) -> Segment:
        """Everything collected so far as one segment."""
        self._close()
        segments = self._segments
        if len(segments) == 1:
            return segments[0]
        if not segments:  # nothing collected (and no view of the part made)
            return Segment(_read_only(np.empty((0, 4), np.float32)), dict(_NO_EVENTS))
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

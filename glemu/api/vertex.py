"""Immediate mode: glBegin/glEnd, glVertex and the current attributes (GL 2.1 section 2.6-2.7).

``glVertex*`` and the attribute commands are the hot path of legacy programs, so they are not
generic ops: they append straight into the context's vertex sink (the batch between glBegin
and glEnd, or the list's vertex batch while compiling, which records them as one op).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from .. import enums as E
from ..batch import Segment, VertexBatch
from ..context import Context, _current
from ..lighting import apply_material_change
from ..pipeline import begin_primitive, draw, end_primitive
from .command import Command, gl_command
from .convert import TYPE_SUFFIXES, components, floats, to_float

PRIMITIVE_MODES = frozenset(
    {
        E.GL_POINTS,
        E.GL_LINES,
        E.GL_LINE_LOOP,
        E.GL_LINE_STRIP,
        E.GL_TRIANGLES,
        E.GL_TRIANGLE_STRIP,
        E.GL_TRIANGLE_FAN,
        E.GL_QUADS,
        E.GL_QUAD_STRIP,
        E.GL_POLYGON,
    }
)


@gl_command("glBegin", convert=lambda mode: (int(mode),), brackets="begin")
def begin(ctx: Context, mode: int) -> None:
    if mode not in PRIMITIVE_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.primitive_mode = mode
    # Only the program's own primitives continue a run: a list's are resolved once and
    # replayed (batch.Segment.resolve), which a run of them would undo.
    run = begin_primitive(ctx, mode, continuable=ctx.compiling is None and ctx.list_depth == 0)
    ctx.open_run = run
    ctx.batch = run.batch
    if ctx.compiling is None:
        ctx.vertex_sink = run.batch


@gl_command("glEnd", allowed_in_begin=True, brackets="end")
def end(ctx: Context) -> None:
    mode, run = ctx.primitive_mode, ctx.open_run
    if mode is None or run is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    ctx.primitive_mode = None
    ctx.batch = None
    ctx.open_run = None
    if ctx.compiling is None:
        ctx.vertex_sink = None
    # The attribute calls between glBegin and glEnd only record events (nothing can read
    # the current values before glEnd): the current values become the last ones given.
    end_primitive(ctx, run, mode)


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


APPEND_SEGMENT = Command("vertices", _append_segment, allowed_in_begin=True)


# -- the hot path ------------------------------------------------------------------------
#
# Each call reads the calling thread's current context's vertex sink afresh from
# ``_current.sink`` (a slot while one thread has made contexts current, a thread-local read
# once several have: context._CurrentHolder; ``make_current`` may switch contexts at any
# time, and ``Context.vertex_sink`` changes at glBegin, glEnd and glNewList; both keep it
# up to date, and with no context it raises),
# then appends to it with one ``extend``: a vertex's four coordinates, or an event (the sink's
# ``len(positions)`` and the new value, see batch.VertexBatch). With no sink (outside
# glBegin/glEnd and not compiling) an attribute call sets the current value at once. This
# is ``Context.set_current`` inlined, except that inside glBegin/glEnd the current value is
# set by glEnd; while compiling it is set when the list's vertices run.
#
# The coordinates of glVertex{2,3,4}f are kept as given (numpy scalars, ints, bools) and
# converted to float64 as float() converts them at glEnd, or when a list being compiled
# records them (batch.VertexBatch.convert); attribute values are converted with float() at
# once, so that a wrong one raises at the call.


def glVertex2f(x: float, y: float) -> None:  # noqa: N802 - GL's names
    sink = _current.sink
    if sink is not None:
        sink.positions.extend((x, y, 0.0, 1.0))


def glVertex3f(x: float, y: float, z: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is not None:
        sink.positions.extend((x, y, z, 1.0))


def glVertex4f(x: float, y: float, z: float, w: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is not None:
        sink.positions.extend((x, y, z, w))


def glNormal3f(x: float, y: float, z: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is None:
        _current.context.current.normal = (float(x), float(y), float(z))
    else:
        sink.normal.extend((len(sink.positions), float(x), float(y), float(z)))


def glColor3f(r: float, g: float, b: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is None:
        _current.context.current.color = (float(r), float(g), float(b), 1.0)
    else:
        sink.color.extend((len(sink.positions), float(r), float(g), float(b), 1.0))


def glColor4f(r: float, g: float, b: float, a: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is None:
        _current.context.current.color = (float(r), float(g), float(b), float(a))
    else:
        sink.color.extend((len(sink.positions), float(r), float(g), float(b), float(a)))


# convert.to_float's "ub" conversion (Mesa's UBYTE_TO_FLOAT) of every byte.
_UBYTE_TO_FLOAT = tuple(to_float("ub", c, True) for c in range(256))


def glColor3ub(r: int, g: int, b: int) -> None:  # noqa: N802
    # Wrapped to a byte as ctypes wraps it, then looked up.
    table = _UBYTE_TO_FLOAT
    red, green, blue = table[int(r) & 0xFF], table[int(g) & 0xFF], table[int(b) & 0xFF]
    sink = _current.sink
    if sink is None:
        _current.context.current.color = (red, green, blue, 1.0)
    else:
        sink.color.extend((len(sink.positions), red, green, blue, 1.0))


def glTexCoord2f(s: float, t: float) -> None:  # noqa: N802
    sink = _current.sink
    if sink is None:
        _current.context.current.texcoord = (float(s), float(t), 0.0, 1.0)
    else:
        sink.texcoord.extend((len(sink.positions), float(s), float(t), 0.0, 1.0))


def edge_flag_value(byte: int) -> float:
    """The edge flag a GLboolean byte (wrapped as ctypes wraps it) sets: Mesa keeps the
    float of the byte and takes it as "edge" only when it is 1.0 (for GL_EDGE_FLAG and when
    drawing), so any byte other than 1 is false. Kept as 1.0 or 0.0, which nothing tells
    apart from Mesa's float."""
    return 1.0 if int(byte) & 0xFF == 1 else 0.0


def glEdgeFlag(flag: Any) -> None:  # noqa: N802
    value = edge_flag_value(flag)
    sink = _current.sink
    if sink is None:
        _current.context.current.edge_flag = (value,)
    else:
        sink.edge_flag.extend((len(sink.positions), value))


def glEdgeFlagv(flag: Any) -> None:  # noqa: N802
    glEdgeFlag(components(flag, 1, "glEdgeFlagv")[0])


# -- every other form --------------------------------------------------------------------

# Python floats and bools (and the numbers of numeric numpy arrays) convert to float64 in
# the batch exactly as float() converts them, so the float forms keep them as given and call
# float() now on anything else: numpy scalars, strings, Python ints (which may be too large
# for a float: the OverflowError comes from the call), or what float() refuses.
_PLAIN_NUMBERS = frozenset((float, bool))


def _float_components(values: Any, size: int, name: str) -> tuple:
    """A float v-form's components: convert.components(values, size, name) with float()
    applied, without numpy's round trip for a 1-D numeric array or a tuple or list of
    floats (numpy would also flatten nested sequences and stringify mixtures)."""
    kind = type(values)
    if (kind is tuple or kind is list) and len(values) >= size:
        if _PLAIN_NUMBERS.issuperset(map(type, values)):
            return tuple(values[:size])
    elif kind is np.ndarray and values.ndim == 1 and len(values) >= size:
        if values.dtype.kind in "fiub":
            return tuple(values[:size].tolist())
    return tuple(map(float, components(values, size, name)))


def _float_arguments(args: tuple, size: int, name: str) -> tuple:
    _counted(args, size, name)
    if _PLAIN_NUMBERS.issuperset(map(type, args)):
        return args
    return tuple(map(float, args))


def _values_of(name: str, size: int, suffix: str, normalized: bool, vector: bool):
    """The function giving a form's values from its arguments: numbers float64 converts
    as convert.floats(suffix, values, normalized) would."""
    if suffix in ("f", "d"):
        if vector:
            return lambda values: _float_components(values, size, name)
        return lambda *args: _float_arguments(args, size, name)

    if vector:
        return lambda values: floats(suffix, components(values, size, name), normalized)
    return lambda *args: floats(suffix, _counted(args, size, name), normalized)


def _counted(args: tuple, size: int, name: str) -> tuple:
    if len(args) != size:
        raise TypeError(f"{name} takes {size} values, got {len(args)}")
    return args


def _vertex_variant(name: str, size: int, suffix: str, vector: bool) -> Callable[..., None]:
    padding = (0.0, 1.0)[size - 2 :] if size < 4 else ()  # to (x, y, z, w): z = 0, w = 1
    values_of = _values_of(name, size, suffix, False, vector)

    def vertex(*args: Any) -> None:
        values = values_of(*args)
        sink = _current.sink
        if sink is not None:
            sink.positions.extend(values + padding)

    vertex.__name__ = vertex.__qualname__ = name
    return vertex


def _attribute_variant(
    name: str, attribute: str, size: int, suffix: str, vector: bool, fill: tuple
) -> Callable[..., None]:
    """glColor3ub & co.: convert, pad to the attribute's full size, set as current (as
    glColor3f does; the current value's numbers are floats)."""
    values_of = _values_of(name, size, suffix, attribute in ("color", "normal"), vector)

    def set_attribute(*args: Any) -> None:
        values = values_of(*args)
        sink = _current.sink
        if sink is None:
            setattr(_current.context.current, attribute, tuple(map(float, values)) + fill)
        else:
            getattr(sink, attribute).extend((len(sink.positions),) + values + fill)

    set_attribute.__name__ = set_attribute.__qualname__ = name
    return set_attribute


def _variants() -> dict[str, Callable[..., None]]:
    """Every typed form of glVertex, glColor, glNormal and glTexCoord."""
    table: dict[str, Callable[..., None]] = {}
    numeric = ("s", "i", "f", "d")
    for size in (2, 3, 4):
        for suffix in numeric:
            for vector in (False, True):
                name = f"glVertex{size}{suffix}{'v' if vector else ''}"
                table[name] = _vertex_variant(name, size, suffix, vector)
    for size in (1, 2, 3, 4):
        for suffix in numeric:
            for vector in (False, True):
                name = f"glTexCoord{size}{suffix}{'v' if vector else ''}"
                fill = (0.0, 0.0, 1.0)[size - 1 :] if size < 4 else ()
                table[name] = _attribute_variant(name, "texcoord", size, suffix, vector, fill)
    for size in (3, 4):
        for suffix in TYPE_SUFFIXES:
            for vector in (False, True):
                name = f"glColor{size}{suffix}{'v' if vector else ''}"
                fill = (1.0,) if size == 3 else ()
                table[name] = _attribute_variant(name, "color", size, suffix, vector, fill)
    for suffix in ("b", "s", "i", "f", "d"):
        for vector in (False, True):
            name = f"glNormal3{suffix}{'v' if vector else ''}"
            table[name] = _attribute_variant(name, "normal", 3, suffix, vector, ())
    # The hand-written fast paths replace their generic twins.
    table.update(
        glVertex2f=glVertex2f,
        glVertex3f=glVertex3f,
        glVertex4f=glVertex4f,
        glColor3f=glColor3f,
        glColor4f=glColor4f,
        glColor3ub=glColor3ub,
        glNormal3f=glNormal3f,
        glTexCoord2f=glTexCoord2f,
        glEdgeFlag=glEdgeFlag,
        glEdgeFlagv=glEdgeFlagv,
    )
    return table


VARIANTS = _variants()


# -- glRect ------------------------------------------------------------------------------


def _rect_variant(name: str, suffix: str, vector: bool) -> Callable[..., None]:
    """glRect: a GL_POLYGON of four vertices, counter-clockwise from (x1, y1) (GL 2.1 2.10)."""

    def rect(*args: Any) -> None:
        if vector:
            x1, y1 = components(args[0], 2, name)
            x2, y2 = components(args[1], 2, name)
        else:
            x1, y1, x2, y2 = args
        x1, y1, x2, y2 = floats(suffix, (x1, y1, x2, y2))
        _draw_rect(x1, y1, x2, y2)

    rect.__name__ = rect.__qualname__ = name
    return rect


@gl_command("glRect", convert=lambda *corners: tuple(float(c) for c in corners))
def _draw_rect(ctx: Context, x1: float, y1: float, x2: float, y2: float) -> None:
    batch = VertexBatch()
    batch.positions.extend((x1, y1, 0.0, 1.0, x2, y1, 0.0, 1.0, x2, y2, 0.0, 1.0, x1, y2, 0.0, 1.0))
    draw(ctx, E.GL_POLYGON, batch.resolve(ctx.current_values()))


VARIANTS.update(
    {
        f"glRect{suffix}{'v' if vector else ''}": _rect_variant(
            f"glRect{suffix}{'v' if vector else ''}", suffix, vector
        )
        for suffix in ("s", "i", "f", "d")
        for vector in (False, True)
    }
)

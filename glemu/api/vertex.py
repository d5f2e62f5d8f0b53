"""Immediate mode: glBegin/glEnd, glVertex and the current attributes (GL 2.1 section 2.6-2.7).

``glVertex*`` and the attribute commands are the hot path of legacy programs, so they are not
generic ops: they append straight into the context's vertex sink (the batch between glBegin
and glEnd, or the list's vertex batch while compiling, which records them as one op).
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import enums as E
from ..core.context import CURRENT, Context
from ..core.dirty import Dirty
from ..primitive.draw import begin_primitive, draw, end_primitive
from ..vertex.batch import VertexBatch, texcoord_attribute
from .command import gl_command
from .convert import (
    SUFFIX_C_TYPES,
    TYPE_SUFFIXES,
    Signature,
    c_dtype,
    check_variadic,
    floats,
    sized_array,
    to_float,
)
from .flush import flush_current
from .list_ops import PRIMITIVE_MODES


@gl_command("glBegin", "enum", brackets="begin", exact=True, dirties=Dirty.NONE, validates=True)
def begin(ctx: Context, mode: int) -> None:
    if mode not in PRIMITIVE_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    # GL_COLOR_MATERIAL lights a primitive whose vertices take no glColor with the material
    # (api/flush.py), so a glColor given between primitives starts a new run, whose color
    # the draw tells from a color given in the primitive (primitive/triangles.py).
    new_run = (
        ctx.current.color is not ctx.waiting.flushed_color
        and ctx.enabled[E.GL_COLOR_MATERIAL]
        and ctx.enabled[E.GL_LIGHTING]
    )
    # Executed, glBegin flushes: the program's, a list's, and the one GL_COMPILE_AND_EXECUTE
    # runs while compiling (vbo_save replays its primitives through vbo_exec's glBegin).
    flush_current(ctx)
    ctx.primitive_mode = mode
    # Only the program's own primitives continue a run: a list's are resolved once and
    # replayed (batch.Segment.resolve), which a run of them would undo.
    continuable = ctx.compiling is None and ctx.list_depth == 0
    run = begin_primitive(ctx, mode, continuable, new_run)
    ctx.open_run = run
    ctx.batch = run.batch
    if ctx.compiling is None:
        ctx.vertex_sink = run.batch


@gl_command("glEnd", allowed_in_begin=True, brackets="end", exact=True, dirties=Dirty.NONE)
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


# -- the hot path ------------------------------------------------------------------------
#
# Each call reads the calling thread's current context's vertex sink afresh from
# ``CURRENT.sink`` (a slot while one thread has made contexts current, a thread-local read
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
#
# PyOpenGL calls these through ctypes, which passes an argument past the C ones on as a C
# variadic call's (convert.check_variadic) and the command ignores it: glColor3f(r, g, b, 1)
# works. The fast forms take one such argument, as a default that costs nothing when it is
# not given (a ``*args`` tail would: CPython does not specialize calls of such functions).


def glVertex2f(x: float, y: float, extra: Any = None) -> None:  # noqa: N802 - GL's names
    if extra is not None:
        check_variadic((extra,), 2)
    sink = CURRENT.sink
    if sink is not None:
        sink.positions.extend((x, y, 0.0, 1.0))


def glVertex3f(x: float, y: float, z: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 3)
    sink = CURRENT.sink
    if sink is not None:
        sink.positions.extend((x, y, z, 1.0))


def glVertex4f(x: float, y: float, z: float, w: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 4)
    sink = CURRENT.sink
    if sink is not None:
        sink.positions.extend((x, y, z, w))


def glNormal3f(x: float, y: float, z: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 3)
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.normal = (float(x), float(y), float(z))
    else:
        sink.normal.extend((len(sink.positions), float(x), float(y), float(z)))


def glColor3f(r: float, g: float, b: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 3)
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.color = (float(r), float(g), float(b), 1.0)
    else:
        sink.color.extend((len(sink.positions), float(r), float(g), float(b), 1.0))


def glColor4f(r: float, g: float, b: float, a: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 4)
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.color = (float(r), float(g), float(b), float(a))
    else:
        sink.color.extend((len(sink.positions), float(r), float(g), float(b), float(a)))


# convert.to_float's "ub" conversion (Mesa's UBYTE_TO_FLOAT) of every byte.
_UBYTE_TO_FLOAT = tuple(to_float("ub", c, True) for c in range(256))
_UBYTE = np.dtype(np.uint8)


def glColor3ub(r: int, g: int, b: int, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 3)
    # Wrapped to a byte as ctypes wraps it (which takes no float), then looked up.
    table = _UBYTE_TO_FLOAT
    try:
        red, green, blue = (
            table[operator.index(r) & 0xFF],
            table[operator.index(g) & 0xFF],
            table[operator.index(b) & 0xFF],
        )
    except TypeError:
        red, green, blue = (table[c] for c in _C_UBYTES((r, g, b)))
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.color = (red, green, blue, 1.0)
    else:
        sink.color.extend((len(sink.positions), red, green, blue, 1.0))


_C_UBYTES = Signature("glColor3ub", "ubyte ubyte ubyte")  # raises ctypes' ArgumentError


def glTexCoord2f(s: float, t: float, extra: Any = None) -> None:  # noqa: N802
    if extra is not None:
        check_variadic((extra,), 2)
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.texcoord = (float(s), float(t), 0.0, 1.0)
    else:
        sink.texcoord.extend((len(sink.positions), float(s), float(t), 0.0, 1.0))


def edge_flag_value(byte: int) -> float:
    """The edge flag a GLboolean byte sets: Mesa keeps the float of the byte and takes it as
    "edge" only when it is 1.0 (for GL_EDGE_FLAG and when drawing), so any byte other than 1
    is false. Kept as 1.0 or 0.0, which nothing tells apart from Mesa's float."""
    return 1.0 if byte == 1 else 0.0


_EDGE_FLAG = Signature("glEdgeFlag", "boolean")
_EDGE_FLAGV = Signature("glEdgeFlagv", "boolean[1]")


def _set_edge_flag(value: float) -> None:
    sink = CURRENT.sink
    if sink is None:
        CURRENT.context.current.edge_flag = (value,)
    else:
        sink.edge_flag.extend((len(sink.positions), value))


def glEdgeFlag(flag: Any, extra: Any = None) -> None:  # noqa: N802
    if type(flag) is not int or extra is not None:
        (flag,) = _EDGE_FLAG((flag,) if extra is None else (flag, extra))
    _set_edge_flag(1.0 if flag & 0xFF == 1 else 0.0)  # the GLboolean byte: see edge_flag_value


def glEdgeFlagv(*args: Any) -> None:  # noqa: N802
    (flag,) = _EDGE_FLAGV(args)
    _set_edge_flag(edge_flag_value(int(flag[0])))


# -- every other form --------------------------------------------------------------------

# Python floats and bools (and the numbers of numeric numpy arrays) convert to float64 in
# the batch exactly as float() converts them, so the float forms keep them as given and call
# float() now on anything else: numpy scalars, strings, Python ints (which may be too large
# for a float: the OverflowError comes from the call), or what float() refuses.
_PLAIN_NUMBERS = frozenset((float, bool))


def _float_components(values: Any, size: int, dtype: np.dtype) -> tuple:
    """A float v-form's components as PyOpenGL's size-checked array of ``size`` values of
    ``dtype`` gives them (convert.sized_array), without numpy's round trip for a tuple or
    list of floats or a 1-D numeric array of that size."""
    kind = type(values)
    if kind is tuple or kind is list:
        if len(values) == size and _PLAIN_NUMBERS.issuperset(map(type, values)):
            return tuple(values)
    elif kind is np.ndarray and values.ndim == 1 and len(values) == size:
        if values.dtype.kind in "fiub":
            return tuple(values.tolist())
    return tuple(sized_array(values, dtype, size).tolist())


def _values_of(name: str, size: int, suffix: str, normalized: bool, vector: bool):
    """The function giving a form's values from its arguments (as PyOpenGL converts them:
    a vector form is a Wrapper's, a scalar one ctypes'): numbers float64 converts as
    convert.floats(suffix, values, normalized) would."""
    c_type = SUFFIX_C_TYPES[suffix]
    if vector:
        signature = Signature(name, f"{c_type}[{size}]")
        if suffix in ("f", "d"):
            dtype = c_dtype(c_type)

            def components(*args: Any) -> tuple:
                if len(args) == 1:
                    return _float_components(args[0], size, dtype)
                return tuple(signature(args)[0].tolist())  # extras dropped, too few refused

            return components
        return lambda *args: floats(suffix, tuple(signature(args)[0].tolist()), normalized)

    signature = Signature(name, " ".join([c_type] * size))
    if suffix in ("f", "d"):

        def arguments(*args: Any) -> tuple:
            if len(args) == size and _PLAIN_NUMBERS.issuperset(map(type, args)):
                return args
            return signature(args)

        return arguments

    info = np.iinfo(c_dtype(c_type))
    low, high = int(info.min), int(info.max)

    def integers(*args: Any) -> tuple:
        if len(args) == size and _INTS.issuperset(map(type, args)):
            if not normalized and low <= min(args) and max(args) <= high:
                return tuple(map(float, args))  # ints the type holds, as they are
            return floats(suffix, args, normalized)  # (which wraps them as ctypes does)
        return floats(suffix, signature(args), normalized)

    return integers


_INTS = frozenset((int, bool))


def _vertex_variant(name: str, size: int, suffix: str, vector: bool) -> Callable[..., None]:
    padding = (0.0, 1.0)[size - 2 :] if size < 4 else ()  # to (x, y, z, w): z = 0, w = 1
    values_of = _values_of(name, size, suffix, False, vector)

    def vertex(*args: Any) -> None:
        values = values_of(*args)
        sink = CURRENT.sink
        if sink is not None:
            sink.positions.extend(values + padding)

    vertex.__name__ = vertex.__qualname__ = name
    return vertex


def _set_attribute(attribute: str, values: tuple, fill: tuple) -> None:
    """``values`` padded by ``fill`` as the current value of ``attribute`` (as glColor3f
    sets it: the current value's numbers are floats), or its event in the vertex sink."""
    sink = CURRENT.sink
    if sink is None:
        setattr(CURRENT.context.current, attribute, tuple(map(float, values)) + fill)
    else:
        getattr(sink, attribute).extend((len(sink.positions),) + values + fill)


def _attribute_variant(
    name: str, attribute: str, size: int, suffix: str, vector: bool, fill: tuple
) -> Callable[..., None]:
    """glColor3ub & co.: convert, pad to the attribute's full size, set as current."""
    normalized = attribute in ("color", "normal", "secondary_color")
    values_of = _values_of(name, size, suffix, normalized, vector)

    def set_attribute(*args: Any) -> None:
        _set_attribute(attribute, values_of(*args), fill)

    set_attribute.__name__ = set_attribute.__qualname__ = name
    return set_attribute


# glMultiTexCoord's unit: Mesa's vbo takes it from the target's low 3 bits, whatever the
# target (no error; GL_TEXTURE9 sets unit 1's, measured).
_UNIT_ATTRIBUTES = tuple(texcoord_attribute(unit) for unit in range(8))
_TARGET = Signature("glMultiTexCoord", "enum")


def _multi_texcoord_variant(
    name: str, size: int, suffix: str, vector: bool, fill: tuple
) -> Callable[..., None]:
    """glMultiTexCoord{1234}{sifd}[v]: glTexCoord's forms for the unit ``target`` names. A
    refused call is checked again whole, so that the error numbers its arguments (and
    counts them) as PyOpenGL's does, the target first."""
    values_of = _values_of(name, size, suffix, False, vector)
    c_type = SUFFIX_C_TYPES[suffix]
    spec = f"{c_type}[{size}]" if vector else " ".join([c_type] * size)
    whole = Signature(name, f"enum {spec}")

    def set_texcoord(*args: Any) -> None:
        try:
            target, values = args[0], values_of(*args[1:])
            if type(target) is not int:
                (target,) = _TARGET((target,))
        except Exception:
            whole(args)
            raise  # (what the whole call's check takes)
        _set_attribute(_UNIT_ATTRIBUTES[target & 7], values, fill)

    set_texcoord.__name__ = set_texcoord.__qualname__ = name
    return set_texcoord


def _variants() -> dict[str, Callable[..., None]]:
    """Every typed form of glVertex, glColor, glNormal, glTexCoord, glFogCoord,
    glSecondaryColor and glIndex."""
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
                name = f"glMultiTexCoord{size}{suffix}{'v' if vector else ''}"
                table[name] = _multi_texcoord_variant(name, size, suffix, vector, fill)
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
    for suffix in ("f", "d"):
        for vector in (False, True):
            name = f"glFogCoord{suffix}{'v' if vector else ''}"
            table[name] = _attribute_variant(name, "fog_coord", 1, suffix, vector, ())
    for suffix in TYPE_SUFFIXES:
        for vector in (False, True):
            name = f"glSecondaryColor3{suffix}{'v' if vector else ''}"
            table[name] = _attribute_variant(name, "secondary_color", 3, suffix, vector, (1.0,))
    for suffix in ("s", "i", "f", "d", "ub"):  # the value as it is (ub 255 is 255.0)
        for vector in (False, True):
            name = f"glIndex{suffix}{'v' if vector else ''}"
            table[name] = _attribute_variant(name, "index", 1, suffix, vector, ())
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


def _rect_corners(*corners: Any) -> tuple:
    if len(corners) == 2:  # the v form's two arrays
        corners = (*corners[0].tolist(), *corners[1].tolist())
    return tuple(float(c) for c in corners)


def _draw_rect(ctx: Context, x1: float, y1: float, x2: float, y2: float) -> None:
    """glRect: a GL_POLYGON of four vertices, counter-clockwise from (x1, y1) (GL 2.1 2.10)."""
    flush_current(ctx)
    batch = VertexBatch()
    batch.positions.extend((x1, y1, 0.0, 1.0, x2, y1, 0.0, 1.0, x2, y2, 0.0, 1.0, x1, y2, 0.0, 1.0))
    draw(ctx, E.GL_POLYGON, batch.resolve(ctx.current_values()))


for _suffix in ("s", "i", "f", "d"):
    _c_type = SUFFIX_C_TYPES[_suffix]
    for _params, _name in (
        (" ".join([_c_type] * 4), f"glRect{_suffix}"),
        (f"{_c_type}[2] {_c_type}[2]", f"glRect{_suffix}v"),
    ):
        VARIANTS[_name] = gl_command(
            _name, _params, convert=_rect_corners, dirties=Dirty.NONE, validates=True
        )(_draw_rect)

"""Immediate mode: glBegin/glEnd, glVertex and the current attributes (GL 2.1 section 2.6-2.7).

``glVertex*`` and the attribute commands are the hot path of legacy programs, so they are not
generic ops: they append straight into the context's vertex sink (the batch between glBegin
and glEnd, or the list's vertex batch while compiling, which records them as one op).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .. import enums as E
from ..batch import VertexBatch
from ..context import Context, _current, current_context
from ..lighting import apply_material_change, packed_materials
from ..pipeline import draw
from .command import Command, gl_command
from .convert import TYPE_SUFFIXES, components, floats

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


def _context() -> Context:
    return _current.context or current_context()


@gl_command("glBegin", convert=lambda mode: (int(mode),), brackets="begin")
def begin(ctx: Context, mode: int) -> None:
    if mode not in PRIMITIVE_MODES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.primitive_mode = mode
    ctx.batch = VertexBatch()
    ctx.batch_initial = ctx.current_values()
    ctx.batch_material = packed_materials(ctx.lighting)
    if ctx.compiling is None:
        ctx.vertex_sink = ctx.batch


@gl_command("glEnd", allowed_in_begin=True, brackets="end")
def end(ctx: Context) -> None:
    mode, batch = ctx.primitive_mode, ctx.batch
    if mode is None or batch is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    ctx.primitive_mode = None
    ctx.batch = None
    if ctx.compiling is None:
        ctx.vertex_sink = None
    vertices = batch.resolve(ctx.batch_initial, ctx.batch_material)
    if len(vertices):
        draw(ctx, mode, vertices)


def _append_segment(ctx: Context, segment: Any) -> None:
    """Replay vertices and attribute changes recorded in a display list."""
    if ctx.batch is not None:
        ctx.batch.add_segment(segment)
    for name, values in segment.last_values().items():
        setattr(ctx.current, name, values)
    for change in segment.material_changes():
        apply_material_change(ctx.lighting, change)


APPEND_SEGMENT = Command("vertices", _append_segment, allowed_in_begin=True)


# -- glVertex ----------------------------------------------------------------------------


def glVertex2f(x: float, y: float) -> None:  # noqa: N802 - GL's names
    sink = _context().vertex_sink
    if sink is not None:
        sink.positions.extend((x, y, 0.0, 1.0))


def glVertex3f(x: float, y: float, z: float) -> None:  # noqa: N802
    sink = _context().vertex_sink
    if sink is not None:
        sink.positions.extend((x, y, z, 1.0))


def glVertex4f(x: float, y: float, z: float, w: float) -> None:  # noqa: N802
    sink = _context().vertex_sink
    if sink is not None:
        sink.positions.extend((x, y, z, w))


def _vertex_variant(name: str, size: int, suffix: str, vector: bool) -> Callable[..., None]:
    padding = (0.0, 1.0)[size - 2 :] if size < 4 else ()  # to (x, y, z, w): z = 0, w = 1

    def vertex(*args: Any) -> None:
        values = components(args[0], size, name) if vector else args
        if len(values) != size:
            raise TypeError(f"{name} takes {size} coordinates, got {len(values)}")
        sink = _context().vertex_sink
        if sink is not None:
            sink.positions.extend(floats(suffix, values) + padding)

    vertex.__name__ = vertex.__qualname__ = name
    return vertex


# -- attributes --------------------------------------------------------------------------


def _attribute_variant(
    name: str, attribute: str, size: int, suffix: str, vector: bool, fill: tuple
) -> Callable[..., None]:
    """glColor3ub & co.: convert, pad to the attribute's full size, set as current."""
    normalized = attribute in ("color", "normal")

    def set_attribute(*args: Any) -> None:
        values = components(args[0], size, name) if vector else args
        if len(values) != size:
            raise TypeError(f"{name} takes {size} components, got {len(values)}")
        _context().set_current(attribute, floats(suffix, values, normalized) + fill)

    set_attribute.__name__ = set_attribute.__qualname__ = name
    return set_attribute


def glColor3f(r: float, g: float, b: float) -> None:  # noqa: N802
    _context().set_current("color", (float(r), float(g), float(b), 1.0))


def glColor4f(r: float, g: float, b: float, a: float) -> None:  # noqa: N802
    _context().set_current("color", (float(r), float(g), float(b), float(a)))


def glNormal3f(x: float, y: float, z: float) -> None:  # noqa: N802
    _context().set_current("normal", (float(x), float(y), float(z)))


def glEdgeFlag(flag: Any) -> None:  # noqa: N802
    # A GLboolean byte, kept as Mesa keeps it: a float that means "edge" only when 1.0.
    _context().set_current("edge_flag", (float(int(flag) & 0xFF),))


def glEdgeFlagv(flag: Any) -> None:  # noqa: N802
    glEdgeFlag(components(flag, 1, "glEdgeFlagv")[0])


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
        glNormal3f=glNormal3f,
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

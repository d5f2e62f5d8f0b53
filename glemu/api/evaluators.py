"""Evaluators (GL 2.1 section 5.1): glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint,
glEvalMesh and glGetMap, as Mesa 22.3 does them (``main/eval.c``, ``vbo/vbo_exec_eval.c``,
``vbo_exec_api.c``, the glEvalMesh of ``main/draw.c``).

A map keeps float32 copies of its control points. An evaluated vertex goes into the
primitive being collected (``ctx.batch``) as glVertex does, with the evaluated color,
normal and texture coordinates as attribute events before it; after it the attributes'
values before the evaluation are given back, as vbo_exec saves its vertex and restores it
around the evaluation: the current values are not changed. Outside glBegin/glEnd an
evaluation does nothing. Mesa evaluates no color index map (GL_MAP*_INDEX is state only).

Run from a display list, glMap takes the control points Mesa's save_Map1/save_Map2 copied
when it was compiled (the points as given, read with the given stride), called with the
map's own stride: no stride error then, and glMap1 of a target of no components finds no
points (GL_INVALID_VALUE, not GL_INVALID_ENUM).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from ..vertex import evaluators as V
from .command import gl_command
from .convert import c_array
from .queries import round_half_away
from .vertex import begin, end

F32 = np.float32
_FLOAT_TYPES = {"f": "float", "d": "double"}

# The maps of an attribute, first the one that wins when several are enabled
# (vbo_exec_eval_update); the vertex maps, 4 before 3.
_ATTRIBUTE_MAPS = (
    ("color", 4, (E.GL_MAP1_COLOR_4,)),
    (
        "texcoord",
        4,
        tuple(range(E.GL_MAP1_TEXTURE_COORD_4, E.GL_MAP1_TEXTURE_COORD_1 - 1, -1)),
    ),
    ("normal", 3, (E.GL_MAP1_NORMAL,)),
)
_VERTEX_MAPS = (E.GL_MAP1_VERTEX_4, E.GL_MAP1_VERTEX_3)
_TO_MAP2 = E.GL_MAP2_COLOR_4 - E.GL_MAP1_COLOR_4


def _points(values: Any, dtype: str) -> tuple:
    """The control points as the C array PyOpenGL makes (a float32 copy: Mesa copies a
    glMap1d's doubles into floats); None for NULL."""
    if values is None:
        return (None,)
    with np.errstate(all="ignore"):  # (a double beyond the float range is infinite)
        return (np.array(c_array(values, np.dtype(dtype)), np.float64).astype(F32).reshape(-1),)


def _read(points: np.ndarray, index: np.ndarray) -> np.ndarray:
    """``points[index]``, zeros past the end (what Mesa would read there is not known)."""
    inside = (index >= 0) & (index < len(points))
    values = np.zeros(index.shape, F32)
    values[inside] = points[index[inside]]
    return values


def _reciprocal(low: float, high: float) -> float:
    with np.errstate(all="ignore"):
        return float(F32(1.0) / (F32(high) - F32(low)))


def _not_unit_0(ctx: Context) -> bool:
    """GL 1.3 section F.2.13, as Mesa's map1 and map2 check it: a map is defined only while
    texture unit 0 is active (GL_INVALID_OPERATION otherwise, whatever the target)."""
    if ctx.active_texture == 0:
        return False
    ctx.set_error(E.GL_INVALID_OPERATION)
    return True


def _map1(
    ctx: Context, target: int, u1: float, u2: float, stride: int, order: int, points: Any
) -> None:
    """Mesa's map1, its checks in its order."""
    replayed = ctx.list_depth > 0
    if u1 == u2 or not 1 <= order <= S.MAX_EVAL_ORDER:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    k = S.MAP1_TARGETS.get(target, S.MAP2_TARGETS.get(target, 0))
    if points is None or (replayed and k == 0):  # (save_Map1 copied no points for it)
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if k == 0:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if stride < k and not replayed:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if _not_unit_0(ctx):
        return
    if target not in S.MAP1_TARGETS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    index = np.arange(order)[:, None] * stride + np.arange(k)
    ctx.eval_maps[target] = S.EvalMap(
        orders=(order, 1),
        domain=(u1, u2, 0.0, 1.0),
        reciprocals=(_reciprocal(u1, u2), 0.0),
        points=_read(points, index).reshape(order, 1, k),
    )


def _map2(
    ctx: Context,
    target: int,
    u1: float,
    u2: float,
    ustride: int,
    uorder: int,
    v1: float,
    v2: float,
    vstride: int,
    vorder: int,
    points: Any,
) -> None:
    """Mesa's map2, its checks in its order."""
    replayed = ctx.list_depth > 0
    if u1 == u2 or v1 == v2:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if not (1 <= uorder <= S.MAX_EVAL_ORDER and 1 <= vorder <= S.MAX_EVAL_ORDER):
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if points is None:  # NULL: Mesa's map2 copies from it and crashes; refused as glMap1 does
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    k = S.MAP1_TARGETS.get(target, S.MAP2_TARGETS.get(target, 0))
    if k == 0:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if (ustride < k or vstride < k) and not replayed:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if _not_unit_0(ctx):
        return
    if target not in S.MAP2_TARGETS:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    index = (
        np.arange(uorder)[:, None, None] * ustride
        + np.arange(vorder)[None, :, None] * vstride
        + np.arange(k)
    )
    ctx.eval_maps[target] = S.EvalMap(
        orders=(uorder, vorder),
        domain=(u1, u2, v1, v2),
        reciprocals=(_reciprocal(u1, u2), _reciprocal(v1, v2)),
        points=_read(points, index),
    )


def _float32s(*values: float) -> tuple:
    with np.errstate(all="ignore"):  # (a double beyond the float range is infinite)
        return tuple(float(F32(value)) for value in values)


for _t, _c in _FLOAT_TYPES.items():
    globals()[f"glMap1{_t}"] = gl_command(
        f"glMap1{_t}",
        f"enum {_c} {_c} int int {_c}[]?",
        convert=lambda target, u1, u2, stride, order, points, _c=_c: (
            target,
            *_float32s(u1, u2),
            stride,
            order,
            *_points(points, _c),
        ),
        dirties=Dirty.NONE,
    )(_map1)
    globals()[f"glMap2{_t}"] = gl_command(
        f"glMap2{_t}",
        f"enum {_c} {_c} int int {_c} {_c} int int {_c}[]?",
        convert=lambda target, u1, u2, us, uo, v1, v2, vs, vo, points, _c=_c: (
            target,
            *_float32s(u1, u2),
            us,
            uo,
            *_float32s(v1, v2),
            vs,
            vo,
            *_points(points, _c),
        ),
        dirties=Dirty.NONE,
    )(_map2)


def _grid1(ctx: Context, un: int, u1: float, u2: float) -> None:
    if un < 1:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.evaluation.grid1 = (un, u1, u2)
    ctx.evaluation.grid1_step = _step(u1, u2, un)


def _grid2(ctx: Context, un: int, u1: float, u2: float, vn: int, v1: float, v2: float) -> None:
    if un < 1 or vn < 1:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.evaluation.grid2 = (un, u1, u2, vn, v1, v2)
    ctx.evaluation.grid2_steps = (_step(u1, u2, un), _step(v1, v2, vn))


def _step(low: float, high: float, n: int) -> float:
    """(u2 - u1) / (GLfloat) un in float, as Mesa's glMapGrid and glEvalPoint compute it."""
    with np.errstate(all="ignore"):
        return float((F32(high) - F32(low)) / F32(n))


for _t, _c in _FLOAT_TYPES.items():
    globals()[f"glMapGrid1{_t}"] = gl_command(
        f"glMapGrid1{_t}",
        f"int {_c} {_c}",
        convert=lambda un, u1, u2: (un, *_float32s(u1, u2)),
        dirties=Dirty.NONE,
    )(_grid1)
    globals()[f"glMapGrid2{_t}"] = gl_command(
        f"glMapGrid2{_t}",
        f"int {_c} {_c} int {_c} {_c}",
        convert=lambda un, u1, u2, vn, v1, v2: (un, *_float32s(u1, u2), vn, *_float32s(v1, v2)),
        dirties=Dirty.NONE,
    )(_grid2)


# -- evaluation ---------------------------------------------------------------------------


def _enabled_map(ctx: Context, targets: tuple, dimension: int) -> int | None:
    offset = _TO_MAP2 if dimension == 2 else 0
    for target in targets:
        if ctx.enabled[target + offset]:
            return target + offset
    return None


def _parameter(value: np.ndarray, low: float, reciprocal: float) -> np.ndarray:
    """(u - u1) * (1 / (u2 - u1)) in float32."""
    with np.errstate(all="ignore"):
        return (value - F32(low)) * F32(reciprocal)


def _evaluate(
    ctx: Context, u: np.ndarray, v: np.ndarray | None
) -> tuple[dict[str, np.ndarray], np.ndarray] | None:
    """The attributes and positions evaluated at the parameters (float32, (n, 1); ``v``
    None for the 1D maps), or None when no vertex map is enabled (then Mesa's evaluation
    gives nothing: the attributes it evaluates are restored)."""
    dimension = 1 if v is None else 2
    vertex_target = _enabled_map(ctx, _VERTEX_MAPS, dimension)
    if vertex_target is None:
        return None
    with np.errstate(all="ignore"):
        attributes = {}
        for name, size, targets in _ATTRIBUTE_MAPS:
            target = _enabled_map(ctx, targets, dimension)
            if target is not None:
                values = _evaluate_map(ctx.eval_maps[target], u, v)
                padded = np.tile(np.array((0.0, 0.0, 0.0, 1.0), F32)[:size], (len(u), 1))
                padded[:, : values.shape[1]] = values
                attributes[name] = padded
        vertex_map = ctx.eval_maps[vertex_target]
        if v is not None and ctx.enabled[E.GL_AUTO_NORMAL]:
            uu, vv = _parameters(vertex_map, u, v)
            vertex, du, dv = V.casteljau_patch(vertex_map.points, uu, vv)
            attributes["normal"] = V.auto_normal(vertex, du, dv)
        else:
            vertex = _evaluate_map(vertex_map, u, v)
    positions = np.tile(np.array((0.0, 0.0, 0.0, 1.0), F32), (len(u), 1))
    positions[:, : vertex.shape[1]] = vertex
    return attributes, positions


def _parameters(evaluator: S.EvalMap, u: np.ndarray, v: np.ndarray) -> tuple:
    u1, _, v1, _ = evaluator.domain
    return (
        _parameter(u, u1, evaluator.reciprocals[0]),
        _parameter(v, v1, evaluator.reciprocals[1]),
    )


def _evaluate_map(evaluator: S.EvalMap, u: np.ndarray, v: np.ndarray | None) -> np.ndarray:
    if v is None:
        uu = _parameter(u, evaluator.domain[0], evaluator.reciprocals[0])
        return V.horner_curve(evaluator.points[:, 0], uu)
    return V.horner_patch(evaluator.points, *_parameters(evaluator, u, v))


def _emit(ctx: Context, attributes: dict[str, np.ndarray], positions: np.ndarray) -> None:
    """Evaluated vertices into the primitive being collected, then the attributes'
    values before them again."""
    batch = ctx.batch
    if batch is None:
        return
    sizes = {name: size for name, size, _ in _ATTRIBUTE_MAPS}
    before = {}
    for name in attributes:
        last = batch.last_value(name, sizes[name])
        before[name] = last if last is not None else getattr(ctx.current, name)
    rows = {name: values.tolist() for name, values in attributes.items()}
    channels = {name: getattr(batch, name) for name in attributes}
    vertices = batch.positions
    for i, position in enumerate(positions.tolist()):
        for name, channel in channels.items():
            channel.extend((len(vertices), *rows[name][i]))
        vertices.extend(position)
    for name, channel in channels.items():
        channel.extend((len(vertices), *before[name]))


def _column(values: list) -> np.ndarray:
    return np.array(values, F32).reshape(-1, 1)


def _eval_coord1(ctx: Context, u: float) -> None:
    evaluated = _evaluate(ctx, _column([u]), None)
    if evaluated is not None:
        _emit(ctx, *evaluated)


def _eval_coord2(ctx: Context, u: float, v: float) -> None:
    evaluated = _evaluate(ctx, _column([u]), _column([v]))
    if evaluated is not None:
        _emit(ctx, *evaluated)


for _t, _c in _FLOAT_TYPES.items():
    for _vector in ("", "v"):
        _params1 = f"{_c}[1]" if _vector else _c
        _params2 = f"{_c}[2]" if _vector else f"{_c} {_c}"
        globals()[f"glEvalCoord1{_t}{_vector}"] = gl_command(
            f"glEvalCoord1{_t}{_vector}",
            _params1,
            convert=(lambda u: _float32s(*u)) if _vector else (lambda u: _float32s(u)),
            allowed_in_begin=True,
            dirties=Dirty.NONE,
        )(_eval_coord1)
        globals()[f"glEvalCoord2{_t}{_vector}"] = gl_command(
            f"glEvalCoord2{_t}{_vector}",
            _params2,
            convert=(lambda uv: _float32s(*uv)) if _vector else (lambda u, v: _float32s(u, v)),
            allowed_in_begin=True,
            dirties=Dirty.NONE,
        )(_eval_coord2)


@gl_command("glEvalPoint1", "int", allowed_in_begin=True, dirties=Dirty.NONE)
def eval_point1(ctx: Context, i: int) -> None:
    un, u1, u2 = ctx.evaluation.grid1
    _eval_coord1(ctx, _grid_point(i, u1, u2, un))


@gl_command("glEvalPoint2", "int int", allowed_in_begin=True, dirties=Dirty.NONE)
def eval_point2(ctx: Context, i: int, j: int) -> None:
    un, u1, u2, vn, v1, v2 = ctx.evaluation.grid2
    _eval_coord2(ctx, _grid_point(i, u1, u2, un), _grid_point(j, v1, v2, vn))


def _grid_point(i: int, low: float, high: float, n: int) -> float:
    """i * du + u1 in float, du computed afresh as glEvalPoint does."""
    with np.errstate(all="ignore"):
        return float(F32(i) * F32(_step(low, high, n)) + F32(low))


def _steps(start: float, step: float, count: int) -> list:
    """``count`` values from ``start``, each the last plus ``step`` in float (Mesa's
    ``u += du``)."""
    values, value, step32 = [], F32(start), F32(step)
    with np.errstate(all="ignore"):
        for _ in range(count):
            values.append(value)
            value = value + step32
    return values


def _draw(ctx: Context, primitives: list[tuple[int, list, list | None]]) -> None:
    """Each primitive (mode, its u and v parameters) as glBegin, the evaluated vertices and
    glEnd, as glEvalMesh calls them; the points evaluated together."""
    u = _column([p for _, us, _ in primitives for p in us])
    v = None if primitives[0][2] is None else _column([p for _, _, vs in primitives for p in vs])
    evaluated = _evaluate(ctx, u, v)
    if evaluated is None:
        return
    attributes, positions = evaluated
    start = 0
    for mode, us, _ in primitives:
        stop = start + len(us)
        begin.command.execute(ctx, (mode,))
        _emit(ctx, {n: a[start:stop] for n, a in attributes.items()}, positions[start:stop])
        end.command.execute(ctx, ())
        start = stop


@gl_command("glEvalMesh1", "enum int int", dirties=Dirty.NONE)
def eval_mesh1(ctx: Context, mode: int, i1: int, i2: int) -> None:
    if mode not in (E.GL_POINT, E.GL_LINE):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if _enabled_map(ctx, _VERTEX_MAPS, 1) is None:
        return
    _, u1, _ = ctx.evaluation.grid1
    du = ctx.evaluation.grid1_step
    start = float(F32(u1) + F32(i1) * F32(du))
    us = _steps(start, du, max(i2 - i1 + 1, 0))
    _draw(ctx, [(E.GL_POINTS if mode == E.GL_POINT else E.GL_LINE_STRIP, us, None)])


@gl_command("glEvalMesh2", "enum int int int int", dirties=Dirty.NONE)
def eval_mesh2(ctx: Context, mode: int, i1: int, i2: int, j1: int, j2: int) -> None:
    if mode not in (E.GL_POINT, E.GL_LINE, E.GL_FILL):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if _enabled_map(ctx, _VERTEX_MAPS, 2) is None:
        return
    _, u1, _, _, v1, _ = ctx.evaluation.grid2
    du, dv = ctx.evaluation.grid2_steps
    with np.errstate(all="ignore"):
        v_start = float(F32(v1) + F32(j1) * F32(dv))
        u_start = float(F32(u1) + F32(i1) * F32(du))
    columns = max(i2 - i1 + 1, 0)
    rows = max(j2 - j1 + 1, 0)
    us, vs = _steps(u_start, du, columns), _steps(v_start, dv, rows)
    if mode == E.GL_POINT:
        grid = [(u, v) for v in vs for u in us]
        _draw(ctx, [(E.GL_POINTS, [u for u, _ in grid], [v for _, v in grid])])
    elif mode == E.GL_LINE:
        primitives = [(E.GL_LINE_STRIP, us, [v] * columns) for v in vs]
        primitives += [(E.GL_LINE_STRIP, [u] * rows, vs) for u in us]
        _draw(ctx, primitives)
    else:
        primitives = []
        with np.errstate(all="ignore"):
            for v in vs[: max(j2 - j1, 0)]:
                above = v + F32(dv)
                strip_u = [u for u in us for _ in (0, 1)]
                primitives.append((E.GL_TRIANGLE_STRIP, strip_u, [v, above] * columns))
        _draw(ctx, primitives)


# -- glGetMap ------------------------------------------------------------------------------


def _map_values(ctx: Context, target: int, query: int) -> np.ndarray | None:
    """What glGetMap*v writes (float32 values), or None (and the error Mesa sets)."""
    evaluator = ctx.eval_maps.get(target)
    if evaluator is None:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    two = target in S.MAP2_TARGETS
    if query == E.GL_COEFF:
        return evaluator.points.reshape(-1)
    if query == E.GL_ORDER:
        return np.array(evaluator.orders[: 1 + two], F32)
    if query == E.GL_DOMAIN:
        return np.array(evaluator.domain[: 2 + 2 * two], F32)
    ctx.set_error(E.GL_INVALID_ENUM)
    return None


def _get_map(as_type: str):
    def get(ctx: Context, target: int, query: int) -> np.ndarray | None:
        values = _map_values(ctx, target, query)
        if values is None:
            return None
        if as_type == "double":
            return values.astype(np.float64)
        if as_type == "float":
            return values.copy()
        if query == E.GL_ORDER:
            return values.astype(np.int32)
        rounded = [round_half_away(float(value)) for value in values]  # lroundf
        return np.array(rounded, np.int64).astype(np.int32)  # (the long's low 32 bits)

    return get


for _suffix, _type in (("d", "double"), ("f", "float"), ("i", "int")):
    globals()[f"glGetMap{_suffix}v"] = gl_command(
        f"glGetMap{_suffix}v",
        f"enum enum ptr:{_type}",
        convert=lambda target, query, _v: (target, query),
        compiled=False,
        dirties=Dirty.NONE,
    )(_get_map("int" if _suffix == "i" else _type))

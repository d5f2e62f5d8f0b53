"""The evaluators' arithmetic (GL 2.1 section 5.1), as Mesa's ``math/m_eval.c`` computes it:
Horner's scheme for a Bezier curve or patch, and de Casteljau's for a patch whose partial
derivatives GL_AUTO_NORMAL needs; float32 throughout, each operation in Mesa's order, so
the points round as Mesa's do.

Every function takes its parameters as float32 arrays of shape (n, 1) and gives (n,
components): one call evaluates all the points of a glEvalMesh.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..core.state import MAX_EVAL_ORDER

F32 = np.float32
# Mesa's inv_tab: 1.0F / i in float.
_INVERSES = (F32(0.0),) + tuple(F32(1.0) / F32(i) for i in range(1, MAX_EVAL_ORDER))


def horner_curve(points: Sequence[np.ndarray], t: np.ndarray) -> np.ndarray:
    """The Bezier curve of ``points`` (each (components,) or (n, components)) at ``t``:
    Mesa's _math_horner_bezier_curve."""
    order = len(points)
    if order < 2:  # a constant curve
        return np.broadcast_to(points[0], (len(t), points[0].shape[-1])).astype(F32)
    coefficient = F32(order - 1)
    s = F32(1.0) - t
    out = s * points[0] + (coefficient * t) * points[1]
    power = t * t
    for i in range(2, order):
        coefficient = coefficient * F32(order - i)
        coefficient = coefficient * _INVERSES[i]
        out = s * out + (coefficient * power) * points[i]
        power = power * t
    return out


def horner_patch(points: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The Bezier patch of ``points`` ((uorder, vorder, components)) at (u, v): Mesa's
    _math_horner_bezier_surf, which evaluates the direction of the larger order last."""
    uorder, vorder = points.shape[:2]
    if vorder > uorder:
        if uorder < 2:
            return horner_curve(points[0], v)
        column = [horner_curve(points[:, j], u) for j in range(vorder)]
        return horner_curve(column, v)
    if vorder < 2:
        return horner_curve(points[:, 0], u)
    row = [horner_curve(points[i], v) for i in range(uorder)]
    return horner_curve(row, u)


def casteljau_patch(
    points: np.ndarray, u: np.ndarray, v: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The point of the patch at (u, v) and its partial derivatives' directions (du, dv):
    Mesa's _math_de_casteljau_surf, branch by branch. A patch of order 1 in u or v makes
    Mesa read past its control points (memory it never wrote); here that reads zeros."""
    uorder, vorder, _ = points.shape
    zero = np.zeros(points.shape[2], F32)

    def cn(i: int, j: int) -> np.ndarray:
        return points[i, j] if i < uorder and j < vorder else zero

    us, vs = F32(1.0) - u, F32(1.0) - v
    low = min(uorder, vorder)
    d = _Scratch(zero)
    if low < 3 and uorder == vorder:
        du = vs * (cn(1, 0) - cn(0, 0)) + v * (cn(1, 1) - cn(0, 1))
        dv = us * (cn(0, 1) - cn(0, 0)) + u * (cn(1, 1) - cn(1, 0))
        out = us * (vs * cn(0, 0) + v * cn(0, 1)) + u * (vs * cn(1, 0) + v * cn(1, 1))
        return out, du, dv
    if low < 3 and low == uorder:
        d[1, 0] = cn(1, 0) - cn(0, 0)
        d[0, 0] = us * cn(0, 0) + u * cn(1, 0)
        for j in range(vorder - 1):
            d[1, j + 1] = cn(1, j + 1) - cn(0, j + 1)
            d[1, j] = vs * d[1, j] + v * d[1, j + 1]
            d[0, j + 1] = us * cn(0, j + 1) + u * cn(1, j + 1)
            d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        _steps_in_v(d, (0, 1), low, vorder, v, vs)
        return vs * d[0, 0] + v * d[0, 1], vs * d[1, 0] + v * d[1, 1], d[0, 1] - d[0, 0]
    if low < 3:  # low == vorder
        d[0, 1] = cn(0, 1) - cn(0, 0)
        d[0, 0] = vs * cn(0, 0) + v * cn(0, 1)
        for i in range(uorder - 1):
            d[i + 1, 1] = cn(i + 1, 1) - cn(i + 1, 0)
            d[i, 1] = us * d[i, 1] + u * d[i + 1, 1]
            d[i + 1, 0] = vs * cn(i + 1, 0) + v * cn(i + 1, 1)
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
        _steps_in_u(d, (0, 1), low, uorder, u, us)
        return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 1] + u * d[1, 1]
    # Orders of 3 and more: bilinear steps down to the last but one.
    for i in range(uorder - 1):
        d[i, 0] = us * cn(i, 0) + u * cn(i + 1, 0)
        for j in range(vorder - 1):
            d[i, j + 1] = us * cn(i, j + 1) + u * cn(i + 1, j + 1)
            d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    for h in range(2, low - 1):
        for i in range(uorder - h):
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
            for j in range(vorder - h):
                d[i, j + 1] = us * d[i, j + 1] + u * d[i + 1, j + 1]
                d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    if uorder == vorder:
        du = vs * (d[1, 0] - d[0, 0]) + v * (d[1, 1] - d[0, 1])
        dv = us * (d[0, 1] - d[0, 0]) + u * (d[1, 1] - d[1, 0])
        out = us * (vs * d[0, 0] + v * d[0, 1]) + u * (vs * d[1, 0] + v * d[1, 1])
        return out, du, dv
    if low == uorder:
        d[2, 0] = d[1, 0] - d[0, 0]
        d[0, 0] = us * d[0, 0] + u * d[1, 0]
        for j in range(vorder - 1):
            d[2, j + 1] = d[1, j + 1] - d[0, j + 1]
            d[2, j] = vs * d[2, j] + v * d[2, j + 1]
            d[0, j + 1] = us * d[0, j + 1] + u * d[1, j + 1]
            d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        _steps_in_v(d, (0, 2), low, vorder, v, vs)
        return vs * d[0, 0] + v * d[0, 1], vs * d[2, 0] + v * d[2, 1], d[0, 1] - d[0, 0]
    d[0, 2] = d[0, 1] - d[0, 0]
    d[0, 0] = vs * d[0, 0] + v * d[0, 1]
    for i in range(uorder - 1):
        d[i + 1, 2] = d[i + 1, 1] - d[i + 1, 0]
        d[i, 2] = us * d[i, 2] + u * d[i + 1, 2]
        d[i + 1, 0] = vs * d[i + 1, 0] + v * d[i + 1, 1]
        d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
    _steps_in_u(d, (0, 2), low, uorder, u, us)
    return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 2] + u * d[1, 2]


class _Scratch(dict):
    """Mesa's de Casteljau scratch (DCN): the last step of two orders of 3 or more reads a
    row (or column) past the points the first step wrote, into values no later step reads;
    such an entry reads as zeros here."""

    def __init__(self, zero: np.ndarray) -> None:
        super().__init__()
        self.zero = zero

    def __missing__(self, key: tuple[int, int]) -> np.ndarray:
        return self.zero


def _steps_in_v(d: dict, rows: tuple, low: int, vorder: int, v: np.ndarray, vs: np.ndarray) -> None:
    """The linear steps in v until the last but one, of the point's row and the derivative's."""
    point, derivative = rows
    for h in range(low, vorder - 1):
        for j in range(vorder - h):
            d[derivative, j] = vs * d[derivative, j] + v * d[derivative, j + 1]
            d[point, j] = vs * d[point, j] + v * d[point, j + 1]


def _steps_in_u(
    d: dict, columns: tuple, low: int, uorder: int, u: np.ndarray, us: np.ndarray
) -> None:
    """The linear steps in u until the last but one, of the point's column and the derivative's."""
    point, derivative = columns
    for h in range(low, uorder - 1):
        for i in range(uorder - h):
            d[i, derivative] = us * d[i, derivative] + u * d[i + 1, derivative]
            d[i, point] = us * d[i, point] + u * d[i + 1, point]


def auto_normal(vertex: np.ndarray, du: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """GL_AUTO_NORMAL's normal, as vbo_exec_do_EvalCoord2f computes it: for a rational
    map the derivatives of the projected point (times w^2), then their cross product,
    normalized (Mesa's CROSS3 and NORMALIZE_3FV)."""
    if vertex.shape[1] == 4:
        w = vertex[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * vertex[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * vertex[:, :3]
    a, b = du[:, :3], dv[:, :3]
    normal = np.stack(
        (
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ),
        axis=1,
    )
    length = normal[:, 0] * normal[:, 0] + normal[:, 1] * normal[:, 1]
    length = length + normal[:, 2] * normal[:, 2]
    nonzero = length != 0
    scale = np.ones_like(length)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale[nonzero] = F32(1.0) / np.sqrt(length[nonzero])
    normal[nonzero] = normal[nonzero] * scale[nonzero, None]
    return normal

"""Matrices as Mesa computes them: float32, with the operations in Mesa's order
(``src/mesa/math/m_matrix.c``), so that matrices read back with glGet and the vertices they
transform round as Mesa's do.

Matrices are 4 x 4 float32 arrays in mathematical layout, ``M[row, col]``, transforming
column vectors; GL's column-major array is ``M.T.reshape(16)``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from typing import Any, TypeVar

import numba as nb
import numpy as np

f32 = np.float32
T = TypeVar("T")

# Infinite or NaN arguments give GL's undefined results; they never raise numpy warnings
# (which a program running with warnings as errors would die of).
_QUIET = {"over": "ignore", "invalid": "ignore", "divide": "ignore"}


def _quietly(function: Callable[..., T]) -> Callable[..., T]:
    @functools.wraps(function)
    def quiet(*args: Any) -> T:
        with np.errstate(**_QUIET):
            return function(*args)

    return quiet


def identity() -> np.ndarray:
    return np.eye(4, dtype=np.float32)


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b, each element summed left to right in float32 (Mesa's matmul4)."""
    a, b = a.astype(np.float32), b.astype(np.float32)
    with np.errstate(**_QUIET):
        product = a[:, 0:1] * b[0:1, :]
        for k in range(1, 4):
            product = product + a[:, k : k + 1] * b[k : k + 1, :]
    return product


def transform_points(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """m x p for rows p (n, 4): ((x m0 + y m1) + z m2) + w m3 per row of m, in float32."""
    return _transform_points(
        np.ascontiguousarray(m, np.float32), np.ascontiguousarray(points, np.float32)
    )


@nb.njit(cache=True)
def _transform_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    # float32 operations, each rounded (no fused multiply-add: Mesa's C code has none).
    out = np.empty((p.shape[0], 4), np.float32)
    for i in range(p.shape[0]):
        x, y, z, w = p[i, 0], p[i, 1], p[i, 2], p[i, 3]
        for r in range(4):
            out[i, r] = x * m[r, 0] + y * m[r, 1] + z * m[r, 2] + w * m[r, 3]
    return out


def translate(m: np.ndarray, x: float, y: float, z: float) -> np.ndarray:
    out = m.copy()
    with np.errstate(**_QUIET):
        out[:, 3] = m[:, 0] * f32(x) + m[:, 1] * f32(y) + m[:, 2] * f32(z) + m[:, 3]
    return out


def scale(m: np.ndarray, x: float, y: float, z: float) -> np.ndarray:
    out = m.copy()
    with np.errstate(**_QUIET):
        out[:, 0] *= f32(x)
        out[:, 1] *= f32(y)
        out[:, 2] *= f32(z)
    return out


@_quietly
def rotation(angle: float, x: float, y: float, z: float) -> np.ndarray | None:
    """The rotation of ``angle`` degrees about (x, y, z) (GL 2.1 equation 2.8), or None for
    an angle that is 0 as a float or a near-zero axis, which leave the matrix unchanged as in
    Mesa (``matrix_rotate`` skips angle 0, so a matrix holding infinities is not multiplied
    into NaNs). Rotations about a coordinate axis take Mesa's exact shortcut (only the
    axis' sign matters)."""
    if f32(angle) == 0:
        return None
    radians = f32(angle) * f32(math.pi / 180.0)
    if not math.isfinite(radians):  # C's sinf and cosf: NaN, where math.sin raises
        s = c = f32(math.nan)
    else:
        s, c = f32(math.sin(radians)), f32(math.cos(radians))
    x, y, z = f32(x), f32(y), f32(z)
    m = identity()
    if x == 0 and y == 0 and z != 0:
        sign = -1 if z < 0 else 1
        m[0, 0] = m[1, 1] = c
        m[0, 1], m[1, 0] = -sign * s, sign * s
        return m
    if x == 0 and z == 0 and y != 0:
        sign = -1 if y < 0 else 1
        m[0, 0] = m[2, 2] = c
        m[0, 2], m[2, 0] = sign * s, -sign * s
        return m
    if y == 0 and z == 0 and x != 0:
        sign = -1 if x < 0 else 1
        m[1, 1] = m[2, 2] = c
        m[1, 2], m[2, 1] = -sign * s, sign * s
        return m
    magnitude = f32(math.sqrt(f32(f32(x * x) + f32(y * y)) + f32(z * z)))
    if magnitude <= f32(1.0e-4):
        return None
    x, y, z = x / magnitude, y / magnitude, z / magnitude
    one_c = f32(1.0) - c
    xs, ys, zs = x * s, y * s, z * s
    m[0, 0], m[0, 1], m[0, 2] = one_c * (x * x) + c, one_c * (x * y) - zs, one_c * (z * x) + ys
    m[1, 0], m[1, 1], m[1, 2] = one_c * (x * y) + zs, one_c * (y * y) + c, one_c * (y * z) - xs
    m[2, 0], m[2, 1], m[2, 2] = one_c * (z * x) - ys, one_c * (y * z) + xs, one_c * (z * z) + c
    return m


@_quietly
def frustum(l: float, r: float, b: float, t: float, n: float, f: float) -> np.ndarray:  # noqa: E741
    l, r, b, t, n, f = (f32(v) for v in (l, r, b, t, n, f))  # noqa: E741
    m = np.zeros((4, 4), np.float32)
    m[0, 0] = (n + n) / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = (n + n) / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -(f32(2.0) * f * n) / (f - n)
    m[3, 2] = -1.0
    return m


@_quietly
def ortho(l: float, r: float, b: float, t: float, n: float, f: float) -> np.ndarray:  # noqa: E741
    l, r, b, t, n, f = (f32(v) for v in (l, r, b, t, n, f))  # noqa: E741
    m = identity()
    m[0, 0] = f32(2.0) / (r - l)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 1] = f32(2.0) / (t - b)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 2] = f32(-2.0) / (f - n)
    m[2, 3] = -(f + n) / (f - n)
    return m

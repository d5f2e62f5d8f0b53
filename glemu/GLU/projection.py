"""GLU's matrices and projections as SGI libGLU 9.0 (``libutil/project.c``) computes them.

The matrix commands are functions of a GL namespace and make libGLU's GL calls with its
values: gluPerspective builds its matrix in double and multiplies with glMultMatrixd,
gluLookAt works in float and multiplies with glMultMatrixf, then glTranslated. gluProject
and gluUnProject compute in double, summing in libGLU's order. Every division is IEEE's
(inf or NaN, never ZeroDivisionError), as in C.
"""

from __future__ import annotations

import ctypes
import math
from typing import Any

import numpy as np


def _sin_cos(angle: float) -> tuple[float, float]:
    if not math.isfinite(angle):
        return math.nan, math.nan
    return math.sin(angle), math.cos(angle)


def perspective(gl: Any, fovy: float, aspect: float, near: float, far: float) -> None:
    radians = fovy / 2 * math.pi / 180
    depth = far - near
    sine, cosine = _sin_cos(radians)
    if depth == 0 or sine == 0 or aspect == 0:  # libGLU ignores these silently
        return
    cotangent = cosine / sine
    m = np.eye(4)  # m[column][row], as glMultMatrixd reads it
    m[0, 0] = cotangent / aspect
    m[1, 1] = cotangent
    m[2, 2] = -(far + near) / depth
    m[2, 3] = -1.0
    m[3, 2] = -2 * near * far / depth
    m[3, 3] = 0.0
    gl.glMultMatrixd(m.reshape(-1))


def _normalized(v: np.ndarray) -> np.ndarray:
    r = np.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return v if r == 0.0 else v / r


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]],
        dtype=np.float32,
    )


Vector = tuple[float, float, float]


def look_at(gl: Any, eye: Vector, center: Vector, up: Vector) -> None:
    with np.errstate(all="ignore"):
        forward = _normalized(
            np.array([c - e for c, e in zip(center, eye, strict=True)], np.float32)
        )
        side = _normalized(_cross(forward, np.array(up, np.float32)))
        true_up = _cross(side, forward)
        m = np.eye(4, dtype=np.float32)  # m[column][row]
        m[:3, 0], m[:3, 1], m[:3, 2] = side, true_up, -forward
    gl.glMultMatrixf(m.reshape(-1))
    gl.glTranslated(-eye[0], -eye[1], -eye[2])


def viewport_values(viewport: Any, name: str) -> list[int]:
    """Four GLints (x, y, width, height) from any PyOpenGL argument form."""
    values = np.asarray(viewport).reshape(-1)
    if values.size < 4:
        raise ValueError(f"{name}: expected a viewport of 4 integers, got {viewport!r}")
    return [ctypes.c_int32(int(v)).value for v in values[:4].tolist()]


def pick_matrix(
    gl: Any, x: float, y: float, width: float, height: float, viewport: list[int]
) -> None:
    if width <= 0 or height <= 0:  # ignored silently, as libGLU does
        return
    vx, vy, vw, vh = (np.float64(v) for v in viewport)
    with np.errstate(all="ignore"):
        shift = np.float32([(vw - 2 * (x - vx)) / width, (vh - 2 * (y - vy)) / height])
        scale = np.float32([vw / width, vh / height])
    gl.glTranslatef(float(shift[0]), float(shift[1]), 0.0)
    gl.glScalef(float(scale[0]), float(scale[1]), 1.0)


# -- gluProject and gluUnProject ----------------------------------------------------------


def matrix_values(matrix: Any, name: str) -> list[float]:
    """16 doubles in GL's order (PyOpenGL's 4 x 4 arrays flatten to it)."""
    values = np.asarray(matrix, dtype=np.float64).reshape(-1)
    if values.size < 16:
        raise ValueError(f"{name}: expected a matrix of 16 values, got {matrix!r}")
    return [np.float64(v) for v in values[:16]]


def _transform(m: list, v: list) -> list:
    """m x v, m in GL's column-major order, each sum taken left to right."""
    return [v[0] * m[i] + v[1] * m[4 + i] + v[2] * m[8 + i] + v[3] * m[12 + i] for i in range(4)]


def _product(a: list, b: list) -> list:
    """libGLU's a * b on flat row-major arrays, which is b x a in GL's column-major terms."""
    return [
        a[4 * i] * b[j]
        + a[4 * i + 1] * b[4 + j]
        + a[4 * i + 2] * b[8 + j]
        + a[4 * i + 3] * b[12 + j]
        for i in range(4)
        for j in range(4)
    ]


def _cofactor(m: list, r: int, c: int) -> Any:
    """The cofactor of m[4r + c], expanded as libGLU writes it out (Mesa bug 6748's
    inverse): along the first column left, each remaining row's entry times its 2 x 2
    minor, as six products summed left to right."""
    rows = [k for k in range(4) if k != r]
    c1, c2, c3 = (k for k in range(4) if k != c)
    total = None
    for k, row in enumerate(rows):
        a, b = (x for x in rows if x != row)
        sign = 1 if k % 2 == 0 else -1
        for term, term_sign in (
            (m[4 * row + c1] * m[4 * a + c2] * m[4 * b + c3], sign),
            (m[4 * row + c1] * m[4 * a + c3] * m[4 * b + c2], -sign),
        ):
            if total is None:
                total = term_sign * term
            else:
                total = total + term if term_sign > 0 else total - term
    # libGLU negates the first product instead: the same, as IEEE rounding is symmetric.
    return total if (r + c) % 2 == 0 else -total


def _inverse(m: list) -> list | None:
    """The inverse as libGLU computes it, or None when its determinant is exactly 0."""
    adjugate = [_cofactor(m, j, i) for i in range(4) for j in range(4)]
    det = m[0] * adjugate[0] + m[1] * adjugate[4] + m[2] * adjugate[8] + m[3] * adjugate[12]
    if det == 0:
        return None
    scale = 1.0 / det
    return [value * scale for value in adjugate]


def project(
    point: tuple[float, float, float], model: list, proj: list, viewport: list[int]
) -> tuple[float, float, float] | None:
    """Window coordinates of an object point, or None where libGLU returns GL_FALSE."""
    with np.errstate(all="ignore"):
        clip = _transform(proj, _transform(model, [np.float64(c) for c in (*point, 1.0)]))
        if clip[3] == 0.0:
            return None
        ndc = [clip[k] / clip[3] * 0.5 + 0.5 for k in range(3)]
        x = ndc[0] * viewport[2] + viewport[0]
        y = ndc[1] * viewport[3] + viewport[1]
    return float(x), float(y), float(ndc[2])


def unproject(
    window: tuple[float, ...],
    model: list,
    proj: list,
    viewport: list[int],
    depth_range: tuple[float, float] | None = None,
) -> tuple[float, ...] | None:
    """Object coordinates of a window point (x, y, z), or with ``depth_range`` of
    (x, y, z, clip w) as gluUnProject4 takes them: None where libGLU returns GL_FALSE."""
    with np.errstate(all="ignore"):
        inverse = _inverse(_product(model, proj))
        if inverse is None:
            return None
        x, y, z = (np.float64(c) for c in window[:3])
        w = np.float64(window[3]) if depth_range is not None else np.float64(1.0)
        if depth_range is not None:
            near, far = depth_range
            z = (z - near) / (np.float64(far) - near)
        v = [
            (x - viewport[0]) / np.float64(viewport[2]) * 2 - 1,
            (y - viewport[1]) / np.float64(viewport[3]) * 2 - 1,
            z * 2 - 1,
            w,
        ]
        out = _transform(inverse, v)
        if out[3] == 0.0:
            return None
        if depth_range is not None:
            return tuple(float(c) for c in out)
        return tuple(float(out[k] / out[3]) for k in range(3))

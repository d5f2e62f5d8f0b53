"""Matrices as Mesa computes them: float32, with the operations in Mesa's order
(``src/mesa/math/m_matrix.c``), so that matrices read back with glGet and the vertices they
transform round as Mesa's do.

Matrices are 4 x 4 float32 arrays in mathematical layout, ``M[row, col]``, transforming
column vectors; GL's column-major array is ``M.T.reshape(16)``.

The matrices of the stacks are :class:`Matrix` arrays that also carry Mesa's bookkeeping
(``GLmatrix``'s flags, type and inverse). It decides what is visible beyond the values
themselves: a product of two matrices whose flags say "affine" is Mesa's 3 x 4 one (so
infinities make no NaNs in the bottom row), and glClipPlane (and the normals) take the
inverse Mesa's analysis computed for the matrix's type, the identity when it found it
singular. Every command returns a new Matrix (the pipeline keeps the ones it was given);
:func:`analyse` updates only the bookkeeping, in place, as Mesa's state validation does.
"""

from __future__ import annotations

import ctypes
import ctypes.util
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


# GLmatrix::flags (m_matrix.c's MAT_FLAG_* and MAT_DIRTY_*).
GENERAL, ROTATION, TRANSLATION = 0x1, 0x2, 0x4
UNIFORM_SCALE, GENERAL_SCALE, GENERAL_3D = 0x8, 0x10, 0x20
PERSPECTIVE, SINGULAR = 0x40, 0x80
DIRTY_TYPE, DIRTY_FLAGS, DIRTY_INVERSE = 0x100, 0x200, 0x400
_GEOMETRY = 0xFF  # every flag above the dirty ones, SINGULAR included
_AFFINE = ROTATION | TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE | GENERAL_3D  # MAT_FLAGS_3D
_ANGLE_PRESERVING = ROTATION | TRANSLATION | UNIFORM_SCALE
DIRTY = DIRTY_TYPE | DIRTY_FLAGS | DIRTY_INVERSE

# GLmatrix::type (enum GLmatrixtype), which picks the inversion.
(
    TYPE_GENERAL,
    TYPE_IDENTITY,
    TYPE_3D_NO_ROT,
    TYPE_PERSPECTIVE,
    TYPE_2D,
    TYPE_2D_NO_ROT,
    TYPE_3D,
) = range(7)


def _only(flags: int, allowed: int) -> bool:
    """Mesa's TEST_MAT_FLAGS: no geometry flag outside ``allowed`` is set."""
    return flags & _GEOMETRY & ~allowed == 0


def length_preserving(m: Matrix) -> bool:
    """Mesa's _math_matrix_is_length_preserving: only rotations and translations."""
    return _only(m.mesa_flags, ROTATION | TRANSLATION)


class Matrix(np.ndarray):
    """A stack's 4 x 4 float32 matrix with Mesa's bookkeeping: ``mesa_flags``,
    ``mesa_type`` and ``inverse`` (valid once :func:`analyse` has cleared the dirty flags).
    Arrays derived from one by numpy (views, products) are Matrix too but carry nothing
    meaningful; only the functions of this module make stack matrices."""

    mesa_flags: int
    mesa_type: int
    inverse: np.ndarray


def _matrix(values: np.ndarray, flags: int, kind: int, inverse: np.ndarray) -> Matrix:
    out = np.array(values, dtype=np.float32).view(Matrix)
    out.mesa_flags, out.mesa_type, out.inverse = flags, kind, inverse
    return out


_EYE = np.eye(4, dtype=np.float32)
_EYE.flags.writeable = False


def identity() -> Matrix:
    """A stack's initial matrix (_math_matrix_ctr)."""
    return _matrix(_EYE, 0, TYPE_IDENTITY, _EYE.copy())


def copied(m: Matrix) -> Matrix:
    """glPushMatrix's copy: Mesa analyses a dirty matrix first (_math_matrix_push_copy)."""
    analyse(m)
    return _matrix(m, m.mesa_flags, m.mesa_type, m.inverse)


def same_glmatrix(a: Matrix, b: Matrix) -> bool:
    """Mesa's memcmp of two GLmatrix: the same float bits, inverse, flags and type."""
    return (
        a.mesa_flags == b.mesa_flags
        and a.mesa_type == b.mesa_type
        and np.asarray(a, np.float32).tobytes() == np.asarray(b, np.float32).tobytes()
        and a.inverse.tobytes() == b.inverse.tobytes()
    )


def load_identity(m: Matrix) -> Matrix:
    """glLoadIdentity (_math_matrix_set_identity): the identity, its type and inverse, the
    dirty flags cleared, but the geometry flags kept as they were."""
    eye = _EYE.copy()
    return _matrix(eye, m.mesa_flags & ~DIRTY, TYPE_IDENTITY, eye)


def loaded(m: Matrix, values: np.ndarray) -> Matrix:
    """glLoadMatrix over ``m`` (_math_matrix_loadf): general, everything to be analysed
    afresh (the type and the inverse are m's until then)."""
    return _matrix(values, GENERAL | DIRTY, m.mesa_type, m.inverse)


def multiplied(m: Matrix, values: np.ndarray) -> Matrix:
    """glMultMatrix (_math_matrix_mul_floats): the 4 x 4 product, flagged general."""
    return _matrix(multiply(m, values), m.mesa_flags | GENERAL | DIRTY, m.mesa_type, m.inverse)


def multiplied_by(m: Matrix, factor: np.ndarray, flags: int) -> Matrix:
    """m x factor, where ``flags`` say what the factor is (matrix_multf): the 3 x 4 product
    when both are affine by their flags, else the 4 x 4 one (glRotate, glOrtho, glFrustum)."""
    flags = m.mesa_flags | flags | DIRTY_TYPE | DIRTY_INVERSE
    product = np.empty((4, 4), np.float32)
    _product(_float32(m), _float32(factor), _only(flags, _AFFINE), product)
    return _matrix(product, flags, m.mesa_type, m.inverse)


# The matrix commands' arithmetic is in Numba: numpy's dozen calls on 4 x 4 arrays cost more
# than the arithmetic. Each operation is rounded to float32 as in Mesa's C (Numba fuses no
# multiply-add), and gives infinities and NaNs without warnings. These kernels write into
# arrays made here: making one inside a kernel adds to each kernel's compile.


def _float32(m: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(m, np.float32)


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b, each element summed left to right in float32 (Mesa's matmul4)."""
    product = np.empty((4, 4), np.float32)
    _product(_float32(a), _float32(b), False, product)
    return product


@nb.njit(cache=True)
def _product(a: np.ndarray, b: np.ndarray, affine: bool, out: np.ndarray) -> None:
    """out = a x b: Mesa's matmul4, or with ``affine`` its matmul34 (the top three rows
    only, b's bottom row taken as (0, 0, 0, 1))."""
    for r in range(4):
        for c in range(4):
            if not affine:
                out[r, c] = (
                    a[r, 0] * b[0, c] + a[r, 1] * b[1, c] + a[r, 2] * b[2, c] + a[r, 3] * b[3, c]
                )
            elif r == 3:
                out[r, c] = 1.0 if c == 3 else 0.0
            elif c == 3:
                out[r, c] = a[r, 0] * b[0, 3] + a[r, 1] * b[1, 3] + a[r, 2] * b[2, 3] + a[r, 3]
            else:
                out[r, c] = a[r, 0] * b[0, c] + a[r, 1] * b[1, c] + a[r, 2] * b[2, c]


def transform_points(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """m x p for rows p (n, 4): ((x m0 + y m1) + z m2) + w m3 per row of m, in float32."""
    return transform_spans([m], [len(points)], points)


def transform_spans(
    matrices: list[np.ndarray], counts: list[int], points: np.ndarray
) -> np.ndarray:
    """Rows of ``points`` by a matrix each, as ``transform_points``: the first ``counts[0]``
    by ``matrices[0]``, and so on (one call for a batch's modelviews: a call per span cost
    more than its arithmetic)."""
    if len(matrices) == 1:  # (np.stack and np.cumsum are most of a small draw's transform)
        stacked = _float32(matrices[0]).reshape(1, 4, 4)
        ends = np.array(counts, np.int64)
    else:
        stacked = _float32(np.stack(matrices))
        ends = np.cumsum(np.asarray(counts, np.int64))
    if ends[-1] != len(points):  # the kernel writes row by row, unchecked
        raise ValueError(f"spans of {ends[-1]} points for {len(points)}")
    return _transform_spans(stacked, ends, _float32(points))


@nb.njit(cache=True)
def _transform_spans(ms: np.ndarray, ends: np.ndarray, p: np.ndarray) -> np.ndarray:
    # float32 operations, each rounded (no fused multiply-add: Mesa's C code has none).
    out = np.empty((p.shape[0], 4), np.float32)
    start = 0
    for s in range(ms.shape[0]):
        m = ms[s]
        for i in range(start, ends[s]):
            x, y, z, w = p[i, 0], p[i, 1], p[i, 2], p[i, 3]
            for r in range(4):
                out[i, r] = x * m[r, 0] + y * m[r, 1] + z * m[r, 2] + w * m[r, 3]
        start = ends[s]
    return out


def translate(m: Matrix, x: float, y: float, z: float) -> Matrix:
    """glTranslate (_math_matrix_translate): the last column, in place in Mesa."""
    out = np.array(m, np.float32)
    _translate(out, f32(x), f32(y), f32(z))
    flags = m.mesa_flags | TRANSLATION | DIRTY_TYPE | DIRTY_INVERSE
    return _matrix(out, flags, m.mesa_type, m.inverse)


@nb.njit(cache=True)
def _translate(m: np.ndarray, x: np.float32, y: np.float32, z: np.float32) -> None:
    for r in range(4):
        m[r, 3] = m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + m[r, 3]


def scale(m: Matrix, x: float, y: float, z: float) -> Matrix:
    """glScale (_math_matrix_scale): uniform when the factors agree within 1e-8."""
    out = np.array(m, np.float32)
    uniform = _scale(out, f32(x), f32(y), f32(z))
    flags = m.mesa_flags | (UNIFORM_SCALE if uniform else GENERAL_SCALE)
    return _matrix(out, flags | DIRTY_TYPE | DIRTY_INVERSE, m.mesa_type, m.inverse)


@nb.njit(cache=True)
def _scale(m: np.ndarray, x: np.float32, y: np.float32, z: np.float32) -> bool:
    """Scale m's columns in place; whether the factors agree within 1e-8."""
    for r in range(4):
        m[r, 0] = m[r, 0] * x
        m[r, 1] = m[r, 1] * y
        m[r, 2] = m[r, 2] * z
    tolerance = np.float32(1e-8)
    return abs(x - y) < tolerance and abs(x - z) < tolerance


@_quietly
def _libm_float(name: str, fallback: Callable[[float], float]) -> Callable[[float], float]:
    """The C library's float function ``name`` (sinf, cosf), or ``fallback`` without one."""
    path = ctypes.util.find_library("m")
    function = getattr(ctypes.CDLL(path), name, None) if path else None
    if function is None:
        return fallback
    function.argtypes, function.restype = [ctypes.c_float], ctypes.c_float
    return function


_sinf, _cosf = _libm_float("sinf", math.sin), _libm_float("cosf", math.cos)


def rotation(angle: float, x: float, y: float, z: float) -> np.ndarray | None:
    """The rotation of ``angle`` degrees about (x, y, z) (GL 2.1 equation 2.8), or None for
    an angle that is 0 as a float or a near-zero axis, which leave the matrix unchanged as in
    Mesa (``matrix_rotate`` skips angle 0, so a matrix holding infinities is not multiplied
    into NaNs). Rotations about a coordinate axis take Mesa's exact shortcut (only the
    axis' sign matters)."""
    if f32(angle) == 0:
        return None
    # Mesa's sinf(angle * M_PI / 180.0): the product and quotient in double, their float
    # the argument, and the C library's sinf and cosf (measured: a float32 product, or the
    # double sine rounded, differ by a rounding for some angles).
    radians = f32(float(f32(angle)) * math.pi / 180.0)
    if not math.isfinite(radians):  # C's sinf and cosf: NaN, where math.sin raises
        s = c = f32(math.nan)
    else:
        s, c = f32(_sinf(radians)), f32(_cosf(radians))
    m = _EYE.copy()
    return m if _rotation(s, c, f32(x), f32(y), f32(z), m) else None


@nb.njit(cache=True)
def _rotation(
    s: np.float32, c: np.float32, x: np.float32, y: np.float32, z: np.float32, m: np.ndarray
) -> bool:
    """``rotation``'s matrix into the identity ``m`` from the angle's sine and cosine, in
    float32; whether it rotates (not about a near-zero axis)."""
    if x == 0 and y == 0 and z != 0:
        m[0, 0] = m[1, 1] = c
        m[0, 1], m[1, 0] = (s, -s) if z < 0 else (-s, s)
        return True
    if x == 0 and z == 0 and y != 0:
        m[0, 0] = m[2, 2] = c
        m[0, 2], m[2, 0] = (-s, s) if y < 0 else (s, -s)
        return True
    if y == 0 and z == 0 and x != 0:
        m[1, 1] = m[2, 2] = c
        m[1, 2], m[2, 1] = (s, -s) if x < 0 else (-s, s)
        return True
    magnitude = np.sqrt(x * x + y * y + z * z)
    if magnitude <= np.float32(1.0e-4):
        return False
    x, y, z = x / magnitude, y / magnitude, z / magnitude
    one_c = np.float32(1.0) - c
    xs, ys, zs = x * s, y * s, z * s
    m[0, 0], m[0, 1], m[0, 2] = one_c * (x * x) + c, one_c * (x * y) - zs, one_c * (z * x) + ys
    m[1, 0], m[1, 1], m[1, 2] = one_c * (x * y) + zs, one_c * (y * y) + c, one_c * (y * z) - xs
    m[2, 0], m[2, 1], m[2, 2] = one_c * (z * x) - ys, one_c * (y * z) + xs, one_c * (z * z) + c
    return True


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


# -- Mesa's analysis and inverses (_math_matrix_analyse) ------------------------------------
#
# The arithmetic is float32 as in m_matrix.c: every operand below is a numpy float32 scalar
# (a Python float would make numpy compute in double).


def analyse(m: Matrix) -> None:
    """Mesa's _math_matrix_analyse, run where Mesa runs it (state validation for a draw,
    glClipPlane, glPushMatrix, glLight(GL_SPOT_DIRECTION)): a dirty type is found from the
    values (after glLoadMatrix/glMultMatrix) or from the flags, a dirty inverse is
    computed for the type (the identity, and SINGULAR, when that fails)."""
    flags = m.mesa_flags
    if not flags & DIRTY:
        return
    kind = m.mesa_type
    with np.errstate(**_QUIET):
        column_major = np.asarray(m, np.float32).T.reshape(16)
        if flags & DIRTY_TYPE:
            if flags & DIRTY_FLAGS:
                flags, kind = _analyse_from_scratch(column_major, flags)
            else:
                kind = _analyse_from_flags(column_major, flags)
        inverse = m.inverse
        if flags & DIRTY_INVERSE:
            # Into a copy of the previous inverse: the affine inversions leave its bottom
            # row as it was, as Mesa's do in GLmatrix::inv.
            inverse = m.inverse.copy()
            if _INVERSES[kind](np.asarray(m, np.float32), flags, inverse):
                flags &= ~SINGULAR
            else:
                flags |= SINGULAR
                inverse = np.eye(4, dtype=np.float32)
    m.mesa_flags, m.mesa_type, m.inverse = flags & ~DIRTY, kind, inverse


def analysed_inverse(m: Matrix) -> np.ndarray:
    """The inverse Mesa uses for ``m`` (GLmatrix::inv), analysing it first if dirty."""
    analyse(m)
    return m.inverse


def _mask(c: np.ndarray) -> int:
    """analyse_from_scratch's mask: bit i for c[i] == 0, bit 16 + i for a diagonal 1."""
    mask = 0
    for i in range(16):
        if c[i] == 0:
            mask |= 1 << i
    for i in (0, 5, 10, 15):
        if c[i] == 1:
            mask |= 1 << (16 + i)
    return mask


def _bits(zeros: tuple = (), ones: tuple = ()) -> int:
    return sum(1 << i for i in zeros) | sum(1 << (16 + i) for i in ones)


_MASK_NO_TRANSLATION = _bits(zeros=(12, 13, 14))
_MASK_NO_2D_SCALE = _bits(ones=(0, 5))
_MASK_IDENTITY = _bits(zeros=(1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14), ones=(0, 5, 10, 15))
_MASK_2D_NO_ROT = _bits(zeros=(1, 2, 3, 4, 6, 7, 8, 9, 11, 14), ones=(10, 15))
_MASK_2D = _bits(zeros=(2, 3, 6, 7, 8, 9, 11, 14), ones=(10, 15))
_MASK_3D_NO_ROT = _bits(zeros=(1, 2, 3, 4, 6, 7, 8, 9, 11), ones=(15,))
_MASK_3D = _bits(zeros=(3, 7, 11), ones=(15,))
_MASK_PERSPECTIVE = _bits(zeros=(1, 2, 3, 4, 6, 7, 12, 13, 15))
_TINY = f32(1e-6) * f32(1e-6)  # SQ(1e-6F)


def _sq(x: np.float32) -> np.float32:
    return x * x


def _analyse_from_scratch(c: np.ndarray, flags: int) -> tuple[int, int]:
    mask = _mask(c)
    flags &= ~_GEOMETRY
    if mask & _MASK_NO_TRANSLATION != _MASK_NO_TRANSLATION:
        flags |= TRANSLATION
    one = f32(1.0)
    if mask == _MASK_IDENTITY:
        return flags, TYPE_IDENTITY
    if mask & _MASK_2D_NO_ROT == _MASK_2D_NO_ROT:
        if mask & _MASK_NO_2D_SCALE != _MASK_NO_2D_SCALE:
            flags |= GENERAL_SCALE
        return flags, TYPE_2D_NO_ROT
    if mask & _MASK_2D == _MASK_2D:
        mm = c[0] * c[0] + c[1] * c[1]
        m4m4 = c[4] * c[4] + c[5] * c[5]
        mm4 = c[0] * c[4] + c[1] * c[5]
        if _sq(mm - one) > _TINY or _sq(m4m4 - one) > _TINY:
            flags |= GENERAL_SCALE
        flags |= GENERAL_3D if _sq(mm4) > _TINY else ROTATION
        return flags, TYPE_2D
    if mask & _MASK_3D_NO_ROT == _MASK_3D_NO_ROT:
        if _sq(c[0] - c[5]) < _TINY and _sq(c[0] - c[10]) < _TINY:
            if _sq(c[0] - one) > _TINY:
                flags |= UNIFORM_SCALE
        else:
            flags |= GENERAL_SCALE
        return flags, TYPE_3D_NO_ROT
    if mask & _MASK_3D == _MASK_3D:
        c1 = (c[0] * c[0] + c[1] * c[1]) + c[2] * c[2]
        c2 = (c[4] * c[4] + c[5] * c[5]) + c[6] * c[6]
        c3 = (c[8] * c[8] + c[9] * c[9]) + c[10] * c[10]
        d1 = (c[0] * c[4] + c[1] * c[5]) + c[2] * c[6]
        if _sq(c1 - c2) < _TINY and _sq(c1 - c3) < _TINY:
            if _sq(c1 - one) > _TINY:
                flags |= UNIFORM_SCALE
        else:
            flags |= GENERAL_SCALE
        if _sq(d1) < _TINY:
            # The cross product of the first two columns, minus the third.
            cp = (
                (c[1] * c[6] - c[2] * c[5]) - c[8],
                (c[2] * c[4] - c[0] * c[6]) - c[9],
                (c[0] * c[5] - c[1] * c[4]) - c[10],
            )
            length = (cp[0] * cp[0] + cp[1] * cp[1]) + cp[2] * cp[2]
            flags |= ROTATION if length < _TINY else GENERAL_3D
        else:
            flags |= GENERAL_3D  # shear
        return flags, TYPE_3D
    if mask & _MASK_PERSPECTIVE == _MASK_PERSPECTIVE and c[11] == -1:
        return flags | GENERAL, TYPE_PERSPECTIVE
    return flags | GENERAL, TYPE_GENERAL


def _analyse_from_flags(c: np.ndarray, flags: int) -> int:
    if _only(flags, 0):
        return TYPE_IDENTITY
    if _only(flags, TRANSLATION | UNIFORM_SCALE | GENERAL_SCALE):
        return TYPE_2D_NO_ROT if c[10] == 1 and c[14] == 0 else TYPE_3D_NO_ROT
    if _only(flags, _AFFINE):
        flat = c[8] == 0 and c[9] == 0 and c[2] == 0 and c[6] == 0
        return TYPE_2D if flat and c[10] == 1 and c[14] == 0 else TYPE_3D
    zeros = all(c[i] == 0 for i in (1, 2, 3, 4, 6, 7, 12, 13, 15))
    return TYPE_PERSPECTIVE if zeros and c[11] == -1 else TYPE_GENERAL


# The inversions of inv_mat_tab: each writes ``out`` (the previous inverse) as Mesa's
# writes GLmatrix::inv, and is false for a matrix it takes as singular.


def _invert_identity(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    out[:] = np.eye(4)
    return True


def _inverse_translation(m: np.ndarray, out: np.ndarray) -> None:
    """The last column of an affine inverse: -(upper inverse x translation)."""
    for r in range(3):
        out[r, 3] = -((m[0, 3] * out[r, 0] + m[1, 3] * out[r, 1]) + m[2, 3] * out[r, 2])


def _invert_3d_general(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    """invert_matrix_3d_general: the upper 3 x 3 by its adjugate over the determinant."""
    terms = (
        m[0, 0] * m[1, 1] * m[2, 2],
        m[1, 0] * m[2, 1] * m[0, 2],
        m[2, 0] * m[0, 1] * m[1, 2],
        -m[2, 0] * m[1, 1] * m[0, 2],
        -m[1, 0] * m[0, 1] * m[2, 2],
        -m[0, 0] * m[2, 1] * m[1, 2],
    )
    positive = negative = f32(0.0)
    for t in terms:  # "if (t >= 0.0F) pos += t; else neg += t;": NaN goes to neg
        if t >= 0:
            positive = positive + t
        else:
            negative = negative + t
    det = positive + negative
    if abs(det) < f32(1e-25):
        return False
    det = f32(1.0) / det
    out[0, 0] = (m[1, 1] * m[2, 2] - m[2, 1] * m[1, 2]) * det
    out[0, 1] = -(m[0, 1] * m[2, 2] - m[2, 1] * m[0, 2]) * det
    out[0, 2] = (m[0, 1] * m[1, 2] - m[1, 1] * m[0, 2]) * det
    out[1, 0] = -(m[1, 0] * m[2, 2] - m[2, 0] * m[1, 2]) * det
    out[1, 1] = (m[0, 0] * m[2, 2] - m[2, 0] * m[0, 2]) * det
    out[1, 2] = -(m[0, 0] * m[1, 2] - m[1, 0] * m[0, 2]) * det
    out[2, 0] = (m[1, 0] * m[2, 1] - m[2, 0] * m[1, 1]) * det
    out[2, 1] = -(m[0, 0] * m[2, 1] - m[2, 0] * m[0, 1]) * det
    out[2, 2] = (m[0, 0] * m[1, 1] - m[1, 0] * m[0, 1]) * det
    _inverse_translation(m, out)
    return True


def _invert_3d(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    """invert_matrix_3d: angle-preserving matrices by their transpose (scaled)."""
    if not _only(flags, _ANGLE_PRESERVING):
        return _invert_3d_general(m, flags, out)
    if flags & UNIFORM_SCALE:
        scale = (m[0, 0] * m[0, 0] + m[0, 1] * m[0, 1]) + m[0, 2] * m[0, 2]
        if scale == 0:
            return False
        out[:3, :3] = (f32(1.0) / scale) * m[:3, :3].T
    elif flags & ROTATION:
        out[:3, :3] = m[:3, :3].T
    else:  # a translation only
        out[:] = np.eye(4)
        out[:3, 3] = -m[:3, 3]
        return True
    if flags & TRANSLATION:
        _inverse_translation(m, out)
    else:
        out[:3, 3] = 0.0
    return True


def _invert_scales(m: np.ndarray, flags: int, out: np.ndarray, size: int) -> bool:
    """invert_matrix_3d_no_rot (size 3) and invert_matrix_2d_no_rot (size 2)."""
    if any(m[i, i] == 0 for i in range(size)):
        return False
    out[:] = np.eye(4)
    for i in range(size):
        out[i, i] = f32(1.0) / m[i, i]
        if flags & TRANSLATION:
            out[i, 3] = -(m[i, 3] * out[i, i])
    return True


def _invert_3d_no_rot(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    return _invert_scales(m, flags, out, 3)


def _invert_2d_no_rot(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    return _invert_scales(m, flags, out, 2)


def _invert_general(m: np.ndarray, flags: int, out: np.ndarray) -> bool:
    """util_invert_mat4x4 (Mesa's invert_matrix_general): Gauss-Jordan with partial
    pivoting on [M | I], failing only on a pivot that is exactly 0 (NaNs go through)."""
    rows = [np.concatenate((m[r], np.eye(4, dtype=np.float32)[r])) for r in range(4)]
    zero = f32(0.0)
    # Forward elimination: each column's pivot is chosen by bubbling the largest |value|
    # up from the bottom rows, as the unrolled C code does; row operations skip the
    # identity half's zero entries of the pivot row ("if (s != 0.0F)").
    for k in range(3):
        for r in range(3, k, -1):
            if abs(rows[r][k]) > abs(rows[r - 1][k]):
                rows[r], rows[r - 1] = rows[r - 1], rows[r]
        if rows[k][k] == zero:
            return False
        pivot = rows[k]
        factors = [rows[r][k] / pivot[k] for r in range(k + 1, 4)]
        for j in range(k + 1, 8):
            s = pivot[j]
            if j >= 4 and s == zero and k < 2:
                continue
            for i, r in enumerate(range(k + 1, 4)):
                rows[r][j] = rows[r][j] - factors[i] * s
    if rows[3][3] == zero:
        return False
    r0, r1, r2, r3 = rows
    s = f32(1.0) / r3[3]
    r3[4:] = r3[4:] * s
    m2, s = r2[3], f32(1.0) / r2[2]
    r2[4:] = s * (r2[4:] - r3[4:] * m2)
    r1[4:] = r1[4:] - r3[4:] * r1[3]
    r0[4:] = r0[4:] - r3[4:] * r0[3]
    m1, s = r1[2], f32(1.0) / r1[1]
    r1[4:] = s * (r1[4:] - r2[4:] * m1)
    r0[4:] = r0[4:] - r2[4:] * r0[2]
    m0, s = r0[1], f32(1.0) / r0[0]
    r0[4:] = s * (r0[4:] - r1[4:] * m0)
    out[:] = np.array([r0[4:], r1[4:], r2[4:], r3[4:]])
    return True


# inv_mat_tab, by type; perspective matrices take the general inversion.
_INVERSES = (
    _invert_general,
    _invert_identity,
    _invert_3d_no_rot,
    _invert_general,
    _invert_3d,
    _invert_2d_no_rot,
    _invert_3d,
)

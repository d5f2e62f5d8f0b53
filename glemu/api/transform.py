"""Matrix stacks, the viewport and the depth range (GL 2.1 sections 2.11.1-2.11.2)."""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import MATRICES, Dirty
from ..vertex import matrices as M
from .command import gl_command

_STACK_LIMITS = {
    E.GL_MODELVIEW: S.MAX_MODELVIEW_STACK_DEPTH,
    E.GL_PROJECTION: S.MAX_PROJECTION_STACK_DEPTH,
    E.GL_TEXTURE: S.MAX_TEXTURE_STACK_DEPTH,
}


def _stack(ctx: Context) -> list[np.ndarray]:
    return ctx.stacks[ctx.transform.matrix_mode]


def _multiply_by(ctx: Context, factor: np.ndarray, flags: int) -> None:
    stack = _stack(ctx)
    stack[-1] = M.multiplied_by(stack[-1], factor, flags)
    _flag(ctx)


def _flag(ctx: Context) -> None:
    """The command sets Mesa's _NEW_TEXTURE_MATRIX when it works on the texture stack, so
    the next validation decides again whether the texture matrix applies
    (``ops.validate_state``)."""
    if ctx.transform.matrix_mode == E.GL_TEXTURE:
        ctx.texture_matrix_flagged = True


@gl_command("glMatrixMode", "enum", dirties=Dirty.NONE)  # no state a batch is drawn with
def matrix_mode(ctx: Context, mode: int) -> None:
    if mode not in ctx.stacks:
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.transform.matrix_mode = mode


@gl_command("glLoadIdentity", dirties=MATRICES)
def load_identity(ctx: Context) -> None:
    stack = _stack(ctx)
    stack[-1] = M.load_identity(stack[-1])
    _flag(ctx)


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Mesa's memcmp of two GLfloat matrices (so -0.0 is not 0.0; NaNs may be equal)."""
    return np.asarray(a, np.float32).tobytes() == np.asarray(b, np.float32).tobytes()


def _load_matrix(ctx: Context, matrix: np.ndarray) -> None:
    stack = _stack(ctx)
    with np.errstate(over="ignore"):
        matrix = matrix.astype(np.float32)
    if not _same_bits(matrix, stack[-1]):  # Mesa ignores a load of the same bits
        stack[-1] = M.loaded(stack[-1], matrix)
        _flag(ctx)


def _mult_matrix(ctx: Context, matrix: np.ndarray) -> None:
    with np.errstate(over="ignore"):
        matrix = matrix.astype(np.float32)
    if _same_bits(matrix, np.eye(4)):  # Mesa skips the identity (matrix_mult)
        return
    stack = _stack(ctx)
    stack[-1] = M.multiplied(stack[-1], matrix)
    _flag(ctx)


def _both_precisions(stem: str, impl, params: str, convert=None) -> tuple:
    """The ``f`` and ``d`` forms of a command: the same op, only the C type differs
    (``params`` with ``real`` for it)."""
    return tuple(
        gl_command(f"{stem}{s}", params.replace("real", c), convert=convert, dirties=MATRICES)(impl)
        for s, c in (("f", "float"), ("d", "double"))
    )


def _matrix_from_gl(values: np.ndarray) -> tuple:
    """The 4x4 matrix of GL's column-major 16 values."""
    return (values.astype(np.float64).reshape(4, 4).T.copy(),)


glLoadMatrixf, glLoadMatrixd = _both_precisions(
    "glLoadMatrix", _load_matrix, "real[16]", _matrix_from_gl
)
glMultMatrixf, glMultMatrixd = _both_precisions(
    "glMultMatrix", _mult_matrix, "real[16]", _matrix_from_gl
)


def _matrix_from_rows(values: np.ndarray) -> tuple:
    """The 4x4 matrix of 16 values in row-major order (GL 1.3's transpose commands, which
    Mesa runs as glLoadMatrixf and glMultMatrixf of the transpose)."""
    return (values.astype(np.float64).reshape(4, 4).copy(),)


glLoadTransposeMatrixf, glLoadTransposeMatrixd = _both_precisions(
    "glLoadTransposeMatrix", _load_matrix, "real[16]", _matrix_from_rows
)
glMultTransposeMatrixf, glMultTransposeMatrixd = _both_precisions(
    "glMultTransposeMatrix", _mult_matrix, "real[16]", _matrix_from_rows
)


def _translate(ctx: Context, x: float, y: float, z: float) -> None:
    stack = _stack(ctx)
    stack[-1] = M.translate(stack[-1], x, y, z)
    _flag(ctx)


def _scale(ctx: Context, x: float, y: float, z: float) -> None:
    stack = _stack(ctx)
    stack[-1] = M.scale(stack[-1], x, y, z)
    _flag(ctx)


def _rotate(ctx: Context, angle: float, x: float, y: float, z: float) -> None:
    rotation = M.rotation(angle, x, y, z)
    if rotation is not None:
        _multiply_by(ctx, rotation, M.ROTATION)
    elif np.float32(angle) != 0:  # Mesa flags the state before it finds a null axis
        _flag(ctx)


glTranslatef, glTranslated = _both_precisions("glTranslate", _translate, "real real real")
glScalef, glScaled = _both_precisions("glScale", _scale, "real real real")
glRotatef, glRotated = _both_precisions("glRotate", _rotate, "real real real real")


@gl_command("glFrustum", "double double double double double double", dirties=MATRICES)
def gl_frustum(ctx: Context, l: float, r: float, b: float, t: float, n: float, f: float) -> None:  # noqa: E741
    if n <= 0.0 or f <= 0.0 or l == r or b == t or n == f:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    _multiply_by(ctx, M.frustum(l, r, b, t, n, f), M.PERSPECTIVE)


@gl_command("glOrtho", "double double double double double double", dirties=MATRICES)
def gl_ortho(ctx: Context, l: float, r: float, b: float, t: float, n: float, f: float) -> None:  # noqa: E741
    if l == r or b == t or n == f:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    _multiply_by(ctx, M.ortho(l, r, b, t, n, f), M.GENERAL_SCALE | M.TRANSLATION)


@gl_command("glPushMatrix", dirties=MATRICES)
def push_matrix(ctx: Context) -> None:
    stack = _stack(ctx)
    if len(stack) >= _STACK_LIMITS[ctx.transform.matrix_mode]:
        ctx.set_error(E.GL_STACK_OVERFLOW)
        return
    stack.append(M.copied(stack[-1]))


@gl_command("glPopMatrix", dirties=MATRICES)
def pop_matrix(ctx: Context) -> None:
    stack = _stack(ctx)
    if len(stack) <= 1:
        ctx.set_error(E.GL_STACK_UNDERFLOW)
        return
    popped = stack.pop()
    if not M.same_glmatrix(popped, stack[-1]):  # Mesa's pop_matrix: else no state change
        _flag(ctx)


@gl_command("glViewport", "int int sizei sizei", dirties=Dirty.VIEWPORT)
def viewport(ctx: Context, x: int, y: int, width: int, height: int) -> None:
    if width < 0 or height < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    low, high = S.VIEWPORT_BOUNDS
    vp = ctx.viewport
    vp.x, vp.y = min(max(x, low), high), min(max(y, low), high)
    vp.width, vp.height = min(width, S.MAX_VIEWPORT_DIMS), min(height, S.MAX_VIEWPORT_DIMS)


@gl_command("glDepthRange", "clampd clampd", dirties=Dirty.VIEWPORT)
def depth_range(ctx: Context, near: float, far: float) -> None:
    ctx.viewport.near = min(max(near, 0.0), 1.0)
    ctx.viewport.far = min(max(far, 0.0), 1.0)

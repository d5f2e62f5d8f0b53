"""User clip planes: glClipPlane and glGetClipPlane (GL 2.1 section 2.12).

A plane is stored in eye space, multiplied by the inverse of the modelview current at the
call as Mesa does it (``_mesa_transform_vector`` in GLfloat, by the inverse Mesa's matrix
analysis keeps: ``matrices.analysed_inverse``, the identity for a matrix it finds
singular); the pipeline takes it to clip space with the projection's inverse when it draws
(``clip_space_planes``).
"""

from __future__ import annotations

import numpy as np

from .. import enums as E
from .. import matrices as M
from .. import state as S
from ..context import Context
from .command import gl_command


def _plane_index(ctx: Context, plane: int) -> int | None:
    index = plane - E.GL_CLIP_PLANE0
    if not 0 <= index < S.MAX_CLIP_PLANES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    return index


def row_times_matrix(plane: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """plane^T M in float32, summed left to right as Mesa's _mesa_transform_vector does."""
    p = plane.astype(np.float32)
    m = matrix.astype(np.float32)
    with np.errstate(all="ignore"):
        return ((p[0] * m[0] + p[1] * m[1]) + p[2] * m[2]) + p[3] * m[3]


@gl_command("glClipPlane", "enum double[4]")
def clip_plane(ctx: Context, plane: int, equation: np.ndarray) -> None:
    index = _plane_index(ctx, plane)
    if index is None:
        return
    with np.errstate(over="ignore"):
        given = equation.astype(np.float32)
    eye = row_times_matrix(given, M.analysed_inverse(ctx.modelview))
    ctx.transform.clip_planes[index] = tuple(float(v) for v in eye)


@gl_command(
    "glGetClipPlane",
    "enum out",
    convert=lambda plane, *_: (plane,),
    compiled=False,
    output=lambda *_: np.zeros(4),
)
def get_clip_plane(ctx: Context, plane: int) -> np.ndarray | None:
    index = _plane_index(ctx, plane)
    if index is None:
        return None
    return np.array(ctx.transform.clip_planes[index], np.float64)


_NO_PLANES = np.empty((0, 4))
_NO_PLANES.flags.writeable = False


def clip_space_planes(ctx: Context, projection: M.Matrix) -> np.ndarray:
    """(k, 4) the enabled planes, in index order, in clip space: the eye plane times Mesa's
    inverse of the projection the primitives were given (its _ClipUserPlane)."""
    inverse = M.analysed_inverse(projection)
    planes = [
        row_times_matrix(np.array(plane), inverse)
        for i, plane in enumerate(ctx.transform.clip_planes)
        if ctx.enabled[E.GL_CLIP_PLANE0 + i]
    ]
    return np.array(planes, np.float64).reshape(-1, 4) if planes else _NO_PLANES

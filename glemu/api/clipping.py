"""User clip planes: glClipPlane and glGetClipPlane (GL 2.1 section 2.12).

A plane is stored in eye space, multiplied by the inverse of the modelview current at the
call as Mesa does it (``_mesa_transform_vector`` in GLfloat, by the inverse Mesa's matrix
analysis keeps: ``matrices.analysed_inverse``, the identity for a matrix it finds
singular); the pipeline takes it to clip space with the projection's inverse when it draws
(``primitive.clip.clip_space_planes``).
"""

from __future__ import annotations

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from ..primitive.clip import row_times_matrix
from ..vertex import matrices as M
from .command import gl_command


def _plane_index(ctx: Context, plane: int) -> int | None:
    index = plane - E.GL_CLIP_PLANE0
    if not 0 <= index < S.MAX_CLIP_PLANES:
        ctx.set_error(E.GL_INVALID_ENUM)
        return None
    return index


@gl_command("glClipPlane", "enum double[4]", dirties=Dirty.TRANSFORM)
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
    dirties=Dirty.NONE,
    output=lambda *_: np.zeros(4),
)
def get_clip_plane(ctx: Context, plane: int) -> np.ndarray | None:
    index = _plane_index(ctx, plane)
    if index is None:
        return None
    return np.array(ctx.transform.clip_planes[index], np.float64)

"""Rasterization state: glLineWidth and glPointSize (GL 2.1 sections 3.3 and 3.4).

Mesa 22.3 rejects a width or size that is <= 0 with GL_INVALID_VALUE and keeps any other
float, NaN and infinity included: glGet reads back what was set, and the rasterizer clamps
it to the supported range when it draws (see ``glemu.raster_lines``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import enums as E
from ..context import Context
from .command import gl_command


def _glfloat(value: Any) -> tuple:
    # The GLfloat the C call receives: too large a double becomes infinity.
    with np.errstate(over="ignore"):
        return (float(np.float32(float(value))),)


@gl_command("glLineWidth", convert=_glfloat)
def line_width(ctx: Context, width: float) -> None:
    if width <= 0.0:  # false for NaN, which Mesa keeps
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.line.width = width


@gl_command("glPointSize", convert=_glfloat)
def point_size(ctx: Context, size: float) -> None:
    if size <= 0.0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    ctx.point.size = size

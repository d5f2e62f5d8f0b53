"""When the texture matrix applies, as Mesa 22.3's state validation decides it
(api/ops.py: validate_state): a texture matrix already analysed (by glPushMatrix, or by a
draw) when a matrix command is next validated is not applied, until the texture state
changes (same values are no change) or the matrix does: after glPushMatrix, or a
glPopMatrix back to such a matrix.

Each 16-pixel cell of ``after_pop`` draws a 4 x 4 checkerboard over a square after
glLoadIdentity, glScalef(3, 3, 1), glPushMatrix, glPopMatrix on the texture stack and
then one more call (``AFTER_POP``): the checks are 4 texels wide where the matrix
applies, 16 where it does not.
"""

from __future__ import annotations

import numpy as np
from scenekit import scene_registry

SCENES, scene = scene_registry(64, 16)
CELL = 16


def _checkerboard():
    rows, columns = np.mgrid[0:16, 0:16] // 4
    odd = ((rows + columns) % 2 == 1)[..., None]
    return np.where(odd, np.uint8([40, 40, 160, 255]), np.uint8([255, 255, 255, 255]))


def _square(gl):
    gl.glBegin(gl.GL_QUADS)
    for x, y in [(0, 0), (1, 0), (1, 1), (0, 1)]:
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(2 * x - 1, 2 * y - 1)
    gl.glEnd()


def _after_pop(gl, name, image):
    """The calls after the pop, a cell each: whether Mesa sees the texture state change
    (the matrix then applies) or not."""
    return [
        lambda: None,  # none, but the texture was made since the last draw: applied
        lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, name),  # the same binding: none
        lambda: gl.glEnable(gl.GL_TEXTURE_2D),  # already enabled: none
        lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT),
        lambda: (gl.glPushAttrib(gl.GL_TEXTURE_BIT), gl.glPopAttrib()),  # unchanged: none
        lambda: gl.glTexImage2D(
            gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
        ),  # a change: applied
        lambda: gl.glTexSubImage2D(
            gl.GL_TEXTURE_2D, 0, 0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image[:4, :4].copy()
        ),
        lambda: (  # changed and changed back: Mesa saw the change
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP),
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_REPEAT),
        ),
        lambda: gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY, 0.5),
    ]


AFTER_POP = 10


@scene(CELL * (AFTER_POP + 4), CELL)
def after_pop(gl):
    gl.glClearColor(0, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    image = _checkerboard()
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(
        gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image
    )
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)

    def cell(k, *texture_calls):
        """The calls on the texture stack, then the square drawn in cell k."""
        gl.glMatrixMode(gl.GL_TEXTURE)
        for call, *args in texture_calls:
            call(*args)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glViewport(CELL * k, 0, CELL, CELL)
        _square(gl)

    scaled = ((gl.glLoadIdentity,), (gl.glScalef, 3, 3, 1))
    push, pop = (gl.glPushMatrix,), (gl.glPopMatrix,)
    for k, action in enumerate(_after_pop(gl, name, image)):
        cell(k, *scaled, push, pop, (action,))
    # A draw, then a push and pop alone: Mesa's pop of an unchanged matrix changes no state,
    # so the matrix, applied at that draw, still is; a pop of a changed copy is a change.
    cell(AFTER_POP, *scaled)
    cell(AFTER_POP + 1, push, (gl.glRotatef, 45, 0, 0, 1), pop)
    # A push after a change, then a draw: the push analysed the matrix, so the draw finds
    # the copy on top clean and does not apply it; nor after the pop of that copy.
    cell(AFTER_POP + 2, *scaled, push)
    cell(AFTER_POP + 3, pop)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)

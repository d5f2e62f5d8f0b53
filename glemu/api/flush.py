"""Mesa's vbo vertex: the current color and the glMaterial values given outside glBegin/glEnd
wait there until a command flushes them into the current state (Mesa's ``FLUSH_CURRENT``,
``vbo_exec_copy_to_current``).

glemu keeps the values current at once (queries flush in Mesa too, so they read the same);
what the wait changes is GL_COLOR_MATERIAL's copy of the color into the material. Mesa copies
it when GL_COLOR_MATERIAL is enabled or its tracking changes (the color as last flushed), and
at a flush only when the flushed color changed; the flush writes the waiting glMaterial
values again first, over a copy made since. So the Red Book's glMaterial, glColorMaterial,
glEnable(GL_COLOR_MATERIAL) draws with the material's value until the color changes
(``conformance/MESA_DEVIATIONS.md``: color-material-enable-after-material), and a draw under
one color lights with the material (``vertex.stage.vertex_stage``). The commands that flush are
those measured on Mesa 22.3 (``tests/differential/tracking.py``, ``tests/probes_lighting.py:
color_material_waits_for_a_flush``): glBegin, glDrawArrays, glDrawElements, glRect,
glNewList, glCallList, glGetMaterial, a glGet of a current value, glPushAttrib of
GL_CURRENT_BIT or GL_LIGHTING_BIT, glColorMaterial while GL_COLOR_MATERIAL is on, and
glEnable and glDisable of GL_COLOR_MATERIAL that change it (``api/modes.py``); not
glPopAttrib. A display list's primitives and draws flush when they run, as vbo_save's
playback does first (``FLUSH_FOR_DRAW``): their glBegin, also the one GL_COMPILE_AND_EXECUTE
runs, the op of a run of them (``api/list_batches.py``), and a compiled draw
(``api/list_ops.py``, ``api/command.py: STORE_WITHOUT_CURRENT_UPDATE``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..core import enums as E
from ..core.context import Context
from ..vertex.lighting import FACES, MATERIAL_WIDTH, apply_material_change, packed_materials

_TERM_NAMES = {
    E.GL_AMBIENT: "ambient",
    E.GL_DIFFUSE: "diffuse",
    E.GL_SPECULAR: "specular",
    E.GL_EMISSION: "emission",
}


def tracked_terms(mode: int) -> tuple:
    """The material terms ``glColorMaterial``'s mode names."""
    return (E.GL_AMBIENT, E.GL_DIFFUSE) if mode == E.GL_AMBIENT_AND_DIFFUSE else (mode,)


def copy_color_to_material(ctx: Context, color: tuple) -> None:
    """Mesa's ``_mesa_update_color_material``: ``color`` into the terms GL_COLOR_MATERIAL
    tracks."""
    lighting = ctx.lighting
    terms = dict.fromkeys(
        (_TERM_NAMES[t] for t in tracked_terms(lighting.color_material_mode)), tuple(color)
    )
    for f in FACES[lighting.color_material_face]:
        lighting.materials[f] = replace(lighting.materials[f], **terms)


def flush_current(ctx: Context) -> None:
    """The waiting values reach the current state: GL_COLOR_MATERIAL on, a color that
    changed since the last flush is copied into the tracked terms; then the glMaterial values
    that differ from the material are written (so they win over that copy: measured)."""
    waiting = ctx.waiting
    color = ctx.current.color
    if color is not waiting.flushed_color:
        if color != waiting.flushed_color and ctx.enabled[E.GL_COLOR_MATERIAL]:
            copy_color_to_material(ctx, color)
        waiting.flushed_color = color
    if waiting.materials:
        for change in waiting.materials:
            if _differs(ctx, change):
                apply_material_change(ctx.lighting, change)
        waiting.materials.clear()


def _differs(ctx: Context, change: tuple) -> bool:
    """Whether a material change gives a value the material does not hold (Mesa writes an
    attribute only then, and glemu keeps Material objects that do not change)."""
    flags = 2 * MATERIAL_WIDTH
    given = np.asarray(change[flags:]) > 0
    return bool((np.asarray(change[:flags])[given] != packed_materials(ctx.lighting)[given]).any())

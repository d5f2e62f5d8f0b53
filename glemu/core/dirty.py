"""Dirty bits: which state a command changes, as Mesa's ``_NEW_*`` flags say it.

Every command declares the bits it sets where it is defined (``api.command.gl_command(...,
dirties=...)``); executing it ORs them into the context's ``Derived.stale``. What is derived
from state (the packed lights, the fragment stage's uniforms, the matrices' analysis) is
computed again only when one of its bits is stale, and triangle batches waiting to be drawn
together are drawn first only by a command that changes state they are drawn with.
"""

from __future__ import annotations

from collections.abc import Callable
from enum import IntFlag
from typing import Any


class Dirty(IntFlag):
    """State groups, after GL's attribute groups (GL 2.1 table 6.x)."""

    NONE = 0
    MODELVIEW = 1 << 0  # the modelview matrix (each waiting batch keeps its own)
    PROJECTION = 1 << 1  # the projection matrix (each waiting batch keeps its own)
    MATERIAL = 1 << 2  # glMaterial's values (each waiting batch keeps its own)
    LIGHTING = 1 << 3  # lights, the light model, color material, the shade model
    ENABLE = 1 << 4  # a capability (glEnable, glDisable): any group may read it
    DEPTH = 1 << 5  # the depth function, write mask and clear value
    COLOR = 1 << 6  # the color write mask and clear color
    STENCIL = 1 << 7  # the stencil test, its ops and masks, the clear value
    POLYGON = 1 << 8  # culling, front face, polygon modes and offset, the polygon stipple
    LINE = 1 << 9  # line width and stipple
    POINT = 1 << 10  # point size
    VIEWPORT = 1 << 11  # the viewport and the depth range
    SCISSOR = 1 << 12  # the scissor box
    TRANSFORM = 1 << 13  # user clip planes
    HINT = 1 << 14
    LIST = 1 << 15  # display lists: made, deleted, the list base
    CURRENT = 1 << 16  # current values set outside glBegin/glEnd by a command op
    FRAMEBUFFER = 1 << 17  # the buffers' contents (glClear; glFlush and glFinish draw)
    FOG = 1 << 18  # the fog's mode, parameters, color and coordinate source
    TEXTURE = 1 << 19  # texture objects, images, parameters, environment, texgen, matrix
    QUERY = 1 << 20  # an occlusion query begun or ended: the draws before count apart
    ALL = (1 << 21) - 1


MATRICES = Dirty.MODELVIEW | Dirty.PROJECTION

# What each waiting triangle batch keeps of its own (primitive/deferred.py): commands that
# change only these leave the batches waiting.
KEPT_WITH_BATCHES = MATRICES | Dirty.MATERIAL

# The bits each derived value is computed from.
LIGHTS_STATE = Dirty.LIGHTING | Dirty.ENABLE
FRAGMENT_STATE = (
    Dirty.DEPTH
    | Dirty.STENCIL
    | Dirty.COLOR
    | Dirty.POLYGON
    | Dirty.FOG
    | Dirty.TEXTURE
    | Dirty.ENABLE
)


class Derived:
    """Values computed from a context's state, each kept until a command sets one of the
    dirty bits it was computed from."""

    __slots__ = ("_kept",)

    def __init__(self) -> None:
        self._kept: dict[str, tuple[int, Any]] = {}

    def mark(self, dirty: int) -> None:
        """A command changed the state of ``dirty``: the values read from it go."""
        if dirty:
            for name in [name for name, (bits, _) in self._kept.items() if bits & dirty]:
                del self._kept[name]

    def get(self, name: str, bits: int, compute: Callable[[], Any]) -> Any:
        """The value called ``name``, computed from the state of ``bits`` when it is not
        kept."""
        kept = self._kept.get(name)
        if kept is None:
            kept = self._kept[name] = (bits, compute())
        return kept[1]

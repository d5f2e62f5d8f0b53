"""What every GL command is: an op (``Command``) that is executed, or recorded into a
display list and executed when the list is (``api.command`` makes the entry points)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..core import enums as E
from ..core.context import Context
from ..vertex import matrices as M

# The commands that leave triangle batches waiting to be drawn together (Context.
# deferred_batches): they change no state a waiting batch is drawn with. Matrices and
# materials are kept with each batch (primitive/deferred.py), so matrix commands and glMaterial
# wait too; a list's own commands finish the drawing themselves when they must. Every other
# command may change state, so the waiting batches are drawn first.
_KEEP_BATCHES_WAITING = frozenset(
    {
        "glBegin",
        "glEnd",
        "vertices",
        "vertex arrays",
        "batch run",
        "store without current update",
        "glDrawArrays",
        "glDrawElements",
        "glCallList",
        "glCallLists",
        "glMaterial",
        "glMatrixMode",
        "glLoadIdentity",
        "glPushMatrix",
        "glPopMatrix",
        "glFrustum",
        "glOrtho",
        *(
            f"gl{stem}{suffix}"
            for stem in ("LoadMatrix", "MultMatrix", "Translate", "Scale", "Rotate")
            for suffix in "fd"
        ),
    }
)


# The commands that begin with Mesa's state validation whatever their arguments (a glBegin,
# and a list's primitives and arrays played back); glDrawArrays, glDrawElements and
# glReadPixels call validate_state themselves, where Mesa does (glClear does not).
_VALIDATE_STATE = frozenset({"glBegin", "glRect", "vertex arrays", "batch run"})


def validate_state(ctx: Context) -> None:
    """What Mesa's state validation (``_mesa_update_state``) does that can be seen: it
    analyses the matrix on top of each stack (matrices.analyse)."""
    for stack in ctx.stacks.values():
        top = stack[-1]
        if top.mesa_flags & M.DIRTY:  # (analyse does nothing to a clean matrix)
            M.analyse(top)


class Command:
    """One GL command: its name, implementation and where it may be called."""

    __slots__ = ("name", "impl", "allowed_in_begin", "keeps_batches_waiting", "validates")

    def __init__(self, name: str, impl: Callable[..., Any], allowed_in_begin: bool) -> None:
        self.name = name
        self.impl = impl
        self.allowed_in_begin = allowed_in_begin
        self.keeps_batches_waiting = name in _KEEP_BATCHES_WAITING
        self.validates = name in _VALIDATE_STATE

    def execute(self, ctx: Context, args: tuple) -> Any:
        if ctx.deferred_batches and not self.keeps_batches_waiting:
            ctx.finish_drawing()
        if ctx.primitive_mode is not None and not self.allowed_in_begin:
            ctx.set_error(E.GL_INVALID_OPERATION)
            return None
        if self.validates:
            validate_state(ctx)
        return self.impl(ctx, *args)

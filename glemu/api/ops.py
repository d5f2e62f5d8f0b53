"""What every GL command is: an op (``Command``) that is executed, or recorded into a
display list and executed when the list is (``api.command`` makes the entry points)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..core import enums as E
from ..core.context import Context
from ..core.dirty import KEPT_WITH_BATCHES, MATRICES, Dirty
from ..vertex import matrices as M


def validate_state(ctx: Context) -> None:
    """What Mesa's state validation (``_mesa_update_state``) does that can be seen, when a
    matrix command ran since the last: it analyses the matrix on top of each stack
    (matrices.analyse)."""
    ctx.derived.get("matrices analysed", MATRICES, lambda: _analyse_tops(ctx))


def _analyse_tops(ctx: Context) -> None:
    for stack in ctx.stacks.values():
        top = stack[-1]
        if top.mesa_flags & M.DIRTY:  # (analyse does nothing to a clean matrix)
            M.analyse(top)


class Command:
    """One GL command: its name, implementation, where it may be called, the state it
    changes (``dirties``: waiting triangle batches are drawn first when that is state they
    are drawn with, and what is derived from it is computed again), and whether it begins
    with Mesa's state validation whatever its arguments (a glBegin, a glRect, a list's
    primitives and arrays played back; glDrawArrays, glDrawElements and glReadPixels call
    validate_state themselves, where Mesa does, and glClear does not)."""

    __slots__ = (
        "name", "impl", "allowed_in_begin", "dirties", "validates", "draws_waiting",
        "matrix_command",
    )  # fmt: skip

    def __init__(
        self,
        name: str,
        impl: Callable[..., Any],
        allowed_in_begin: bool,
        *,
        dirties: Dirty,
        validates: bool = False,
    ) -> None:
        self.name = name
        self.impl = impl
        self.allowed_in_begin = allowed_in_begin
        self.dirties = dirties
        self.validates = validates
        self.draws_waiting = bool(dirties & ~KEPT_WITH_BATCHES)
        # Waiting batches keep their modelview and projection, not the texture matrix.
        self.matrix_command = bool(dirties & MATRICES)

    def execute(self, ctx: Context, args: tuple) -> Any:
        if ctx.deferred_batches and (
            self.draws_waiting
            or (self.matrix_command and ctx.transform.matrix_mode == E.GL_TEXTURE)
        ):
            ctx.finish_drawing()
        if ctx.primitive_mode is not None and not self.allowed_in_begin:
            ctx.set_error(E.GL_INVALID_OPERATION)
            return None
        if self.validates:
            validate_state(ctx)
        if not self.dirties:
            return self.impl(ctx, *args)
        try:
            return self.impl(ctx, *args)
        finally:
            ctx.derived.mark(self.dirties)

"""What every GL command is: an op (``Command``) that is executed, or recorded into a
display list and executed when the list is (``api.command`` makes the entry points)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import KEPT_WITH_BATCHES, MATRICES, Dirty
from ..vertex import matrices as M


def validate_state(ctx: Context) -> None:
    """What Mesa's state validation (``_mesa_update_state``) does that can be seen: when a
    matrix command ran since the last, it analyses the matrix on top of each stack
    (matrices.analyse); then it decides whether each unit's texture matrix applies."""
    dirty_tops = [bool(stack[-1].mesa_flags & M.DIRTY) for stack in ctx.texture_stacks]
    ctx.derived.get("matrices analysed", MATRICES, lambda: _analyse_tops(ctx))
    _decide_texture_matrices(ctx, dirty_tops)


def _analyse_tops(ctx: Context) -> None:
    for stack in (ctx.stacks[E.GL_MODELVIEW], ctx.stacks[E.GL_PROJECTION], *ctx.texture_stacks):
        top = stack[-1]
        if top.mesa_flags & M.DIRTY:  # (analyse does nothing to a clean matrix)
            M.analyse(top)


def _decide_texture_matrices(ctx: Context, dirty_tops: list[bool]) -> None:
    """Mesa 22.3's _TexMatEnabled, a bit per unit. After a texture matrix command of any
    unit (_mesa_update_texture_matrices) a unit's matrix applies only if it was dirty, and
    is not the identity; after a change of the texture state (_mesa_update_texture_state,
    run next) whenever it is not the identity. Both only while the unit applies a texture.
    So a glPopMatrix back to a matrix already analysed (by a draw, or by the glPushMatrix)
    leaves it unapplied until the next change of either (measured;
    conformance/MESA_DEVIATIONS.md)."""
    state = ctx.derived.get("texture state seen", _TEXTURE_STATE, lambda: _texture_state(ctx))
    if not ctx.texture_matrix_flagged and state is ctx.texture_state_seen:
        return
    applies = [
        ctx.applied_texture(unit) is not None and stack[-1].mesa_type != M.TYPE_IDENTITY
        for unit, stack in enumerate(ctx.texture_stacks)
    ]
    if ctx.texture_matrix_flagged:
        ctx.texture_matrix_applied = [a and d for a, d in zip(applies, dirty_tops, strict=True)]
        ctx.texture_matrix_flagged = False
    if state != ctx.texture_state_seen:
        ctx.texture_matrix_applied = applies
    ctx.texture_state_seen = state


# What Mesa's _NEW_TEXTURE_OBJECT and _NEW_TEXTURE_STATE follow.
_TEXTURE_STATE = Dirty.TEXTURE | Dirty.ENABLE


def _texture_state(ctx: Context) -> tuple:
    """The texture state as Mesa's validation sees it change (_NEW_TEXTURE_OBJECT,
    _NEW_TEXTURE_STATE): each unit's enables, bindings, environment and texgen, and the
    bound objects' versions, which count each change of their images and parameters. Mesa
    flags each change as it is made, so it also sees one undone before the draw, which this
    sees only in the objects' parameters and images."""
    return tuple(_unit_state(ctx, unit) for unit in ctx.texture_units)


def _unit_state(ctx: Context, texture: S.TextureState) -> tuple:
    objects = tuple(
        (ctx.textures.get(name) if name else ctx.default_textures[target])
        for target, name in texture.bound.items()
    )
    return (
        tuple(texture.enables.values()),
        tuple(texture.bound.values()),
        tuple(None if t is None else t.version for t in objects),
        texture.env_mode, texture.env_color, texture.lod_bias, texture.combine,
        tuple(texture.gen_modes), tuple(texture.object_planes), tuple(texture.eye_planes),
    )  # fmt: skip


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

"""glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (GL 2.1 section 6.1.14).

Each attribute bit names whole state groups of the Context (``state.py`` keeps them as the
spec's tables group them) and the capabilities that belong to the group; a push copies
them, a pop puts the copies back.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from .buffer_objects import bind as bind_buffer_name
from .command import gl_command
from .flush import flush_current
from .textures import bound_texture

MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16

_LIGHTS = tuple(E.GL_LIGHT0 + i for i in range(8))
_CLIP_PLANES = tuple(E.GL_CLIP_PLANE0 + i for i in range(S.MAX_CLIP_PLANES))
_NOT_RESTORED = frozenset((*_LIGHTS, E.GL_COLOR_SUM))  # by GL_ENABLE_BIT

# bit -> (Context attributes holding its groups, capabilities it saves)
_GROUPS: dict[int, tuple[tuple[str, ...], tuple[int, ...]]] = {
    E.GL_CURRENT_BIT: (("current", "raster"), ()),
    E.GL_POINT_BIT: (("point",), (E.GL_POINT_SMOOTH,)),
    E.GL_LINE_BIT: (("line",), (E.GL_LINE_SMOOTH, E.GL_LINE_STIPPLE)),
    E.GL_POLYGON_BIT: (
        ("polygon",),
        (
            E.GL_CULL_FACE,
            E.GL_POLYGON_SMOOTH,
            E.GL_POLYGON_STIPPLE,
            E.GL_POLYGON_OFFSET_FILL,
            E.GL_POLYGON_OFFSET_LINE,
            E.GL_POLYGON_OFFSET_POINT,
        ),
    ),
    E.GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    E.GL_LIGHTING_BIT: (("lighting",), (E.GL_LIGHTING, E.GL_COLOR_MATERIAL, *_LIGHTS)),
    E.GL_FOG_BIT: (("fog",), (E.GL_FOG,)),
    E.GL_DEPTH_BUFFER_BIT: (("depth",), (E.GL_DEPTH_TEST,)),
    E.GL_STENCIL_BUFFER_BIT: (("stencil",), (E.GL_STENCIL_TEST,)),
    E.GL_VIEWPORT_BIT: (("viewport",), ()),
    E.GL_TRANSFORM_BIT: (
        ("transform",),
        (E.GL_NORMALIZE, E.GL_RESCALE_NORMAL, *_CLIP_PLANES),
    ),
    E.GL_COLOR_BUFFER_BIT: (
        ("color_buffer",),
        (E.GL_ALPHA_TEST, E.GL_BLEND, E.GL_DITHER, E.GL_COLOR_LOGIC_OP, E.GL_INDEX_LOGIC_OP),
    ),
    E.GL_HINT_BIT: (("hints",), ()),
    E.GL_PIXEL_MODE_BIT: (("pixel_mode",), ()),
    E.GL_ACCUM_BUFFER_BIT: (("accum",), ()),
    E.GL_LIST_BIT: (("list_state",), ()),
    E.GL_SCISSOR_BIT: (("scissor",), (E.GL_SCISSOR_TEST,)),
    E.GL_MULTISAMPLE_BIT: (
        ("multisample",),
        (
            E.GL_MULTISAMPLE,
            E.GL_SAMPLE_ALPHA_TO_COVERAGE,
            E.GL_SAMPLE_ALPHA_TO_ONE,
            E.GL_SAMPLE_COVERAGE,
        ),
    ),
    E.GL_TEXTURE_BIT: (  # and the bound objects' parameters (_bound_parameters)
        ("texture",),
        (
            E.GL_TEXTURE_1D,
            E.GL_TEXTURE_2D,
            E.GL_TEXTURE_3D,
            E.GL_TEXTURE_CUBE_MAP,
            E.GL_TEXTURE_GEN_S,
            E.GL_TEXTURE_GEN_T,
            E.GL_TEXTURE_GEN_R,
            E.GL_TEXTURE_GEN_Q,
        ),
    ),
    E.GL_EVAL_BIT: (
        ("evaluation",),
        (
            E.GL_AUTO_NORMAL,
            *(E.GL_MAP1_COLOR_4 + i for i in range(9)),
            *(E.GL_MAP2_COLOR_4 + i for i in range(9)),
        ),
    ),
}


_VALUES = frozenset({int, float, bool, tuple, str, type(None)})


def _copied(value: Any) -> Any:
    """A state group's deep copy, made for what the groups hold: objects, lists and dicts
    (copied, recursively), numpy arrays (copied) and values (numbers, tuples of numbers:
    shared). copy.deepcopy made a glPushAttrib(GL_ALL_ATTRIB_BITS) cost a millisecond."""
    kind = type(value)
    if kind in _VALUES or issubclass(kind, tuple):  # tuples (named ones too) are values
        return value
    if kind is list:
        return [_copied(item) for item in value]
    if kind is dict:
        return {key: _copied(item) for key, item in value.items()}
    if kind is np.ndarray:
        return value.copy()
    copied = object.__new__(kind)
    copied.__dict__ = {key: _copied(item) for key, item in value.__dict__.items()}
    return copied


def _snapshot(ctx: Context, mask: int) -> list[tuple[int, dict[str, Any], dict[int, bool]]]:
    saved = []
    for bit, (groups, caps) in _GROUPS.items():
        if mask & bit:
            saved.append(
                (
                    bit,
                    {name: _copied(getattr(ctx, name)) for name in groups},
                    {cap: ctx.enabled[cap] for cap in caps},
                )
            )
    if mask & E.GL_TEXTURE_BIT:
        saved.append((_BOUND_PARAMETERS, _bound_parameters(ctx), {}))
    if mask & E.GL_ENABLE_BIT:
        # Mesa 22.3 restores the lights' enables with GL_LIGHTING_BIT only, and GL_COLOR_SUM
        # with no bit (measured; conformance/MESA_DEVIATIONS.md: enable-bit-light-enables,
        # color-sum-not-restored).
        enables = {cap: on for cap, on in ctx.enabled.items() if cap not in _NOT_RESTORED}
        saved.append((E.GL_ENABLE_BIT, {}, enables))
    return saved


# The texture objects bound when GL_TEXTURE_BIT is pushed keep their parameters in the
# stack too (GL 2.1 table 6.20), restored into the same objects (when they still exist)
# after the bindings are.
_BOUND_PARAMETERS = -1


def _restore_texture_unit(ctx: Context, groups: dict[str, Any]) -> None:
    """Mesa 22.3 restores the texture group only when a command changed it since the push
    (PopAttribState), and then sets the environment's LOD bias to 0, whatever it was
    (measured: conformance/MESA_DEVIATIONS.md, texture-bit-lod-bias)."""
    saved = groups["texture"]
    if saved.changes != ctx.texture.changes:
        saved.lod_bias = 0.0
        ctx.texture = saved


def _bound_parameters(ctx: Context) -> dict[int, tuple[int, dict]]:
    return {
        target: (name, bound_texture(ctx, target).parameters())
        for target, name in ctx.texture.bound.items()
    }


def _restore_bound_parameters(ctx: Context, saved: dict[int, tuple[int, dict]]) -> None:
    for target, (name, parameters) in saved.items():
        texture = ctx.textures.get(name) if name else ctx.default_textures[target]
        if texture is not None:
            texture.restore(parameters)


@gl_command("glPushAttrib", "bitfield", dirties=Dirty.NONE)
def push_attrib(ctx: Context, mask: int) -> None:
    if len(ctx.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        ctx.set_error(E.GL_STACK_OVERFLOW)
        return
    if mask & (E.GL_CURRENT_BIT | E.GL_LIGHTING_BIT):
        flush_current(ctx)
    ctx.attrib_stack.append(_snapshot(ctx, mask))


@gl_command("glPopAttrib", dirties=Dirty.ALL)
def pop_attrib(ctx: Context) -> None:
    if not ctx.attrib_stack:
        ctx.set_error(E.GL_STACK_UNDERFLOW)
        return
    for bit, groups, caps in ctx.attrib_stack.pop():
        if bit == _BOUND_PARAMETERS:
            _restore_bound_parameters(ctx, groups)
            continue
        if bit == E.GL_TEXTURE_BIT:
            _restore_texture_unit(ctx, groups)
            ctx.enabled.update(caps)
            continue
        for name, value in groups.items():
            setattr(ctx, name, value)
        ctx.enabled.update(caps)
        if "current" in groups:  # Mesa's current values, restored (api/flush.py)
            ctx.waiting.flushed_color = ctx.current.color


@gl_command("glPushClientAttrib", "bitfield", compiled=False, dirties=Dirty.NONE)
def push_client_attrib(ctx: Context, mask: int) -> None:
    if len(ctx.client_attrib_stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        ctx.set_error(E.GL_STACK_OVERFLOW)
        return
    saved = {}
    if mask & E.GL_CLIENT_PIXEL_STORE_BIT:
        saved["pixel_store"] = _copied(ctx.pixel_store)
    if mask & E.GL_CLIENT_VERTEX_ARRAY_BIT:
        # The arrays' data are client memory: the pointers are saved, not the data; and
        # the buffer objects the arrays and the two targets are bound to.
        saved["arrays"] = {key: copy.copy(array) for key, array in ctx.arrays.items()}
        saved["buffer_names"] = tuple(
            0 if buffer is None else buffer.name
            for buffer in (ctx.array_buffer, ctx.element_buffer)
        )
    ctx.client_attrib_stack.append(saved)


@gl_command("glPopClientAttrib", compiled=False, dirties=Dirty.NONE)
def pop_client_attrib(ctx: Context) -> None:
    if not ctx.client_attrib_stack:
        ctx.set_error(E.GL_STACK_UNDERFLOW)
        return
    saved = ctx.client_attrib_stack.pop()
    names = saved.pop("buffer_names", None)
    for name, value in saved.items():
        setattr(ctx, name, value)
    if names is not None:
        # Mesa binds the targets' buffers again by name (``restore_array_attrib``): one
        # deleted since is made again, empty, while the arrays keep the deleted object.
        for target, name in zip((E.GL_ARRAY_BUFFER, E.GL_ELEMENT_ARRAY_BUFFER), names, strict=True):
            bind_buffer_name(ctx, target, name)

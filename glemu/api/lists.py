"""Display lists (GL 2.1 section 5.4): ops recorded by ``command.gl_command``, replayed here."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from ..core import enums as E
from ..core import state as S
from ..core.context import Context
from ..core.dirty import Dirty
from ..core.interrupts import held_back
from ..vertex.batch import VertexBatch
from .command import CompilingList, flush_list_vertices, gl_command, run_compiled_primitives
from .convert import c_array
from .flush import flush_current
from .list_batches import fuse_batches
from .queries import refused_in_begin

# glCallLists' types: numpy dtypes, or the byte counts of GL_2_BYTES .. GL_4_BYTES, whose
# names are big-endian unsigned integers made of that many bytes.
_LIST_NAME_TYPES: dict[int, Any] = {
    E.GL_BYTE: np.int8,
    E.GL_UNSIGNED_BYTE: np.uint8,
    E.GL_SHORT: np.int16,
    E.GL_UNSIGNED_SHORT: np.uint16,
    E.GL_INT: np.int32,
    E.GL_UNSIGNED_INT: np.uint32,
    E.GL_FLOAT: np.float32,
    E.GL_2_BYTES: 2,
    E.GL_3_BYTES: 3,
    E.GL_4_BYTES: 4,
}


# glGenLists reserves every name it returns; a larger request is refused as out of memory
# rather than taking the process's memory.
MAX_GEN_LISTS = 1 << 20


@gl_command("glGenLists", "sizei", compiled=False, allowed_in_begin=True, dirties=Dirty.LIST)
def gen_lists(ctx: Context, count: int) -> int:
    if refused_in_begin(ctx):
        return 0
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return 0
    if count == 0:
        return 0
    if count > MAX_GEN_LISTS:
        ctx.set_error(E.GL_OUT_OF_MEMORY)
        return 0
    # As Mesa's hash table: names above the highest ever used, freed names not reused.
    first = ctx.highest_list_name + 1
    for name in range(first, first + count):
        ctx.lists[name] = []  # reserved names are empty lists, as in Mesa
    ctx.highest_list_name = first + count - 1
    return first


@gl_command("glNewList", "uint enum", compiled=False, dirties=Dirty.LIST)
def new_list(ctx: Context, name: int, mode: int) -> None:
    if ctx.compiling is not None:  # checked first, as Mesa's save_NewList does
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    flush_current(ctx)
    if name <= 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    if mode not in (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE):
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    ctx.compiling = CompilingList()
    ctx.compiling_name = name
    ctx.compile_and_execute = mode == E.GL_COMPILE_AND_EXECUTE
    ctx.list_vertices = VertexBatch()
    ctx.vertex_sink = ctx.list_vertices


@gl_command("glEndList", compiled=False, allowed_in_begin=True, dirties=Dirty.LIST)
def end_list(ctx: Context) -> None:
    if ctx.primitive_mode is not None:
        # Inside a glBegin that GL_COMPILE_AND_EXECUTE executed, Mesa's _mesa_EndList sets
        # the error and still ends the list; inside any other glBegin it does nothing.
        ctx.set_error(E.GL_INVALID_OPERATION)
        if ctx.compiling is None:
            return
    if ctx.compiling is None:
        ctx.set_error(E.GL_INVALID_OPERATION)
        return
    flush_list_vertices(ctx)
    run_compiled_primitives(ctx)
    ctx.lists[ctx.compiling_name] = fuse_batches(ctx.compiling)
    ctx.highest_list_name = max(ctx.highest_list_name, ctx.compiling_name)
    ctx.compiling = None
    ctx.compiling_name = 0
    ctx.compile_and_execute = False
    ctx.list_vertices = None
    ctx.vertex_sink = ctx.batch  # a glBegin executed by COMPILE_AND_EXECUTE may be open


def execute_list(ctx: Context, name: int) -> None:
    ops = ctx.lists.get(name)
    if not ops or ctx.list_depth >= S.MAX_LIST_NESTING:
        return  # undefined lists and calls nested too deep are ignored
    ctx.list_depth += 1
    try:
        for command, args in ops:
            command.execute(ctx, args)
    finally:
        ctx.list_depth -= 1


def _as_one_call(ctx: Context, run: Callable[..., None], *args: Any) -> None:
    """Lists called by the program run as one GL call, which Ctrl-C does not cut in two
    (glemu.interrupts); inside a list, the outermost one holds it back."""
    if ctx.list_depth:
        run(*args)
    else:
        held_back(run, *args)


@gl_command("glCallList", "uint", allowed_in_begin=True, dirties=Dirty.NONE)
def call_list(ctx: Context, name: int) -> None:
    if ctx.list_depth == 0:  # a list's own glCallList does not flush (Mesa's execute_list)
        flush_current(ctx)
    if name == 0:  # Mesa: "glCallList(list==0)"
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    _as_one_call(ctx, execute_list, ctx, name)


def _list_names(count: int, kind: int, names: Any) -> np.ndarray:
    """glCallLists' array of ``count`` names of type ``kind`` as int64."""
    if isinstance(names, str):
        names = names.encode("latin-1")
    layout = _LIST_NAME_TYPES[kind]
    if isinstance(layout, int):
        raw = np.frombuffer(bytes(names), np.uint8)[: count * layout].reshape(-1, layout)
        weights = 256 ** np.arange(layout - 1, -1, -1)
        return (raw.astype(np.int64) * weights).sum(axis=1)
    return c_array(names, np.dtype(layout)).reshape(-1)[:count].astype(np.int64)


def _convert_call_lists(count: int, kind: int, names: Any) -> tuple:
    if count < 0 or kind not in _LIST_NAME_TYPES:
        return count, kind, None
    return count, kind, _list_names(count, kind, names)


@gl_command(
    "glCallLists",
    "sizei enum pointer",
    convert=_convert_call_lists,
    allowed_in_begin=True,
    dirties=Dirty.NONE,
)
def call_lists(ctx: Context, count: int, kind: int, names: np.ndarray | None) -> None:
    if kind not in _LIST_NAME_TYPES:  # checked before the count, as Mesa does
        ctx.set_error(E.GL_INVALID_ENUM)
        return
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    _as_one_call(ctx, _execute_lists, ctx, names.tolist())  # type: ignore[union-attr]


def _execute_lists(ctx: Context, names: list[int]) -> None:
    for name in names:
        execute_list(ctx, (ctx.list_state.base + int(name)) & 0xFFFFFFFF)  # in GLuint


@gl_command("glListBase", "uint", dirties=Dirty.LIST)
def list_base(ctx: Context, base: int) -> None:
    ctx.list_state.base = base


@gl_command("glDeleteLists", "uint sizei", compiled=False, dirties=Dirty.LIST)
def delete_lists(ctx: Context, first: int, count: int) -> None:
    if count < 0:
        ctx.set_error(E.GL_INVALID_VALUE)
        return
    for name in [n for n in ctx.lists if first <= n < first + count]:
        del ctx.lists[name]


@gl_command("glIsList", "uint", compiled=False, allowed_in_begin=True, dirties=Dirty.NONE)
def is_list(ctx: Context, name: int) -> int:
    if refused_in_begin(ctx):
        return 0
    return int(name in ctx.lists)  # PyOpenGL returns GLboolean results as int

"""Stage 1's one mechanism: every GL command is an op that is executed or compiled.

``gl_command`` turns an implementation ``impl(ctx, *args)`` into a public entry point. The
entry converts its arguments to plain values (copies, so a display list keeps what it was
given), then records them into the display list being compiled or executes them, and
afterwards raises :class:`~glemu.core.errors.GLError` as PyOpenGL does when the error flag is set
(never between glBegin and glEnd, where PyOpenGL does not call glGetError either).
Display lists replay the same ``Command`` objects, so they are not a second implementation
of the API (TinyGL's op table is the model).
"""

from __future__ import annotations

import ctypes
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from threading import get_ident
from typing import Any

from ..core import enums as E
from ..core.context import CURRENT, Context, current_context
from ..core.dirty import Dirty
from ..core.errors import GLError
from ..vertex.batch import Segment
from .convert import Signature
from .flush import flush_current
from .list_ops import APPEND_SEGMENT, DRAW_COMPILED, PRIMITIVE_MODES
from .ops import Command


class Settings:
    """PyOpenGL's error checking: its switch (``OpenGL.ERROR_CHECKING``)."""

    error_checking = True


class _Calls(threading.local):
    """PyOpenGL's idea of being inside glBegin/glEnd, which follows the *calls* (from a
    glBegin call to the next glEnd call, whether or not glBegin succeeded), not GL's
    state; per thread, so that a thread's errors are raised as they would be with no
    other thread drawing (PyOpenGL's one flag serves all threads)."""

    between_begin_and_end = False
    # How many library calls (``library_calls``) the thread is inside.
    library_depth = 0


_calls = _Calls()


@contextmanager
def library_calls() -> Iterator[None]:
    """GL calls made by a library glemu implements (GLU's mipmaps), as that library's C
    calls are made: PyOpenGL checks no error inside them (it sees only the library's own
    entry point, and checks none for GLU's), so no GLError is raised there and the error
    flag keeps its error for the program's next glGetError."""
    _calls.library_depth += 1
    try:
        yield
    finally:
        _calls.library_depth -= 1


class CompilingList(list):
    """The ops of the display list being compiled, with what Mesa's vbo_save keeps of its
    primitives: whether a glBegin compiled into the list is open (``primitive_open``: the
    context is not inside glBegin/glEnd then, commands allowed there are compiled into the
    primitive and any other compiled command is an error), and where the primitives
    compiled but not yet executed start (``unexecuted``: GL_COMPILE_AND_EXECUTE runs them
    when the next command is compiled, or at glEndList, as vbo_save flushes them then)."""

    def __init__(self) -> None:
        super().__init__()
        self.primitive_open = False
        self.unexecuted: int | None = None
        # An evaluation came in the open primitive: vbo_save compiled what it had stored
        # and keeps the rest of the primitive as plain commands (``dlist_fallback``).
        self.fallen_back = False


def record(ctx: Context, command: Command, args: tuple) -> None:
    """Append an op to the list being compiled, after the vertices collected before it."""
    flush_list_vertices(ctx)
    ctx.compiling.append((command, args))  # type: ignore[union-attr]


def compile_command(ctx: Context, command: Command, args: tuple) -> bool:
    """Compile a command into the list; whether it is to be executed now."""
    ops: CompilingList = ctx.compiling  # type: ignore[assignment]
    if ops.primitive_open and not command.allowed_in_begin:
        compile_error(ctx, E.GL_INVALID_OPERATION)  # not allowed in the list's glBegin
        return False
    if ops.primitive_open and command.name.startswith(_FALLING_BACK) and not ops.fallen_back:
        _fall_back(ctx)
    if ops.primitive_open or _opens_primitive(command, args):
        compile_into_primitives(ctx, command, args)
        ops.primitive_open = command.name != "glEnd"
        ops.fallen_back = ops.fallen_back and ops.primitive_open
        return False
    if command.name == "glBegin":
        # A bad mode: Mesa's save_Begin records the error without flushing vbo_save's
        # vertices (measured); executed as compiled, glBegin sets it (and validates) too.
        record(ctx, RECORDED_ERROR, (E.GL_INVALID_ENUM,))
        return ctx.compile_and_execute
    run_compiled_primitives(ctx)
    record(ctx, command, args)
    return ctx.compile_and_execute


def compile_into_primitives(ctx: Context, command: Command, args: tuple) -> None:
    """Record an op of the list's primitives (from a glBegin to its glEnd, or a draw):
    vbo_save keeps them in one vertex store until the next command flushes it (the rest
    of a primitive fallen back are plain commands: no store)."""
    ops: CompilingList = ctx.compiling  # type: ignore[assignment]
    record(ctx, command, args)
    if ops.unexecuted is None and not ops.fallen_back:
        ops.unexecuted = len(ops) - 1


# The commands vbo_save does not store in a primitive: it compiles what it stored of the
# primitives so far (their values after the last vertex dropped, as at any flush) and
# records the rest of the primitive as display-list opcodes, replayed as called (measured:
# tests/probes_evaluators.py, attributes_before_a_compiled_evaluation). Under
# GL_COMPILE_AND_EXECUTE only the compiled store runs then (a known deviation:
# conformance/MESA_DEVIATIONS.md, evaluation-compiled-and-executed).
_FALLING_BACK = ("glEvalCoord", "glEvalPoint")


def _fall_back(ctx: Context) -> None:
    ops: CompilingList = ctx.compiling  # type: ignore[assignment]
    flush_list_vertices(ctx)
    if ops.unexecuted is not None:
        _keep_values_up_to_the_last_vertex(ops, ops.unexecuted)
    ops.unexecuted = None
    ops.fallen_back = True


def _opens_primitive(command: Command, args: tuple) -> bool:
    return command.name == "glBegin" and args[0] in PRIMITIVE_MODES


def _keep_values_up_to_the_last_vertex(ops: CompilingList, start: int) -> None:
    """The attribute and glMaterial values given after the last vertex of the primitives
    from ``start`` on (compiled one after the other, nothing flushing vbo_save's vertices
    between them) are dropped: vbo_save replays the values with the vertices, so executed
    as compiled or called, the primitives leave their last vertex's values current, and
    primitives without vertices none (Mesa 22.3, measured). A value given after a vertex
    still reaches the vertices of the next primitive, or of a draw (whose own vertices
    carry the values they had when it was compiled)."""
    for i in range(len(ops) - 1, start - 1, -1):  # back to the segment of the last vertex
        command, args = ops[i]
        if command is DRAW_COMPILED and args[0].vertex_count:
            return  # the draw's vertices are the last (their values are its own)
        if command is not APPEND_SEGMENT:
            continue
        segment = args[0]
        vertices = len(segment.positions)
        # Events are in order: only a channel whose last one follows the last vertex is cut.
        late = [n for n, (at, _) in segment.events.items() if len(at) and at[-1] >= vertices]
        if late:
            events = dict(segment.events)
            for name in late:
                at, values = events[name]
                events[name] = (at[at < vertices], values[at < vertices])
            ops[i] = (APPEND_SEGMENT, (Segment(segment.positions, events),))
        if vertices:
            return


def run_compiled_primitives(ctx: Context) -> None:
    """The primitives compiled since the last command are complete (vbo_save flushes
    them): their values after the last vertex are dropped, GL_COMPILE_AND_EXECUTE
    executes them (one without vertices only for its values), and when the last one
    begun is a draw they become one op that leaves the current values as they were."""
    ops: CompilingList = ctx.compiling  # type: ignore[assignment]
    start, ops.unexecuted = ops.unexecuted, None
    if start is None:
        return
    _keep_values_up_to_the_last_vertex(ops, start)
    run = ops[start:]
    last = _last_begun(run)
    if ctx.compile_and_execute:
        _execute_primitives(ctx, run, last)
    if last is not None and run[last][0] is DRAW_COMPILED:
        ops[start:] = [(STORE_WITHOUT_CURRENT_UPDATE, (tuple(run),))]


def _last_begun(run: list) -> int | None:
    """The index of the last primitive begun in a run of the list's primitives (its
    glBegin, or a draw), which decides what vbo_save makes of the run's end."""
    begun = [i for i, (c, _) in enumerate(run) if c is DRAW_COMPILED or c.name == "glBegin"]
    return begun[-1] if begun else None


def _execute_primitives(ctx: Context, run: list, last: int | None) -> None:
    """GL_COMPILE_AND_EXECUTE's part of a flush: vbo_save executes its store by calling
    glBegin, the attributes and glVertex of each primitive, and glEnd (a draw's too);
    ``last`` is the run's ``_last_begun``."""
    primitive: list = []
    for i, (command, args) in enumerate(run):
        if command is RECORDED_ERROR:
            continue  # set when it was compiled
        if command is DRAW_COMPILED:
            command.execute(ctx, args)
            if i == last and args[0].mode == E.GL_LINE_LOOP:  # closed by its first vertex
                for name, values in args[0].first_values.items():
                    setattr(ctx.current, name, values)
            continue
        primitive.append((command, args))
        if command.name == "glEnd":
            if not any(c is APPEND_SEGMENT and len(a[0].positions) for c, a in primitive):
                # Not drawn (no glBegin, so no state validation); its values reach the
                # next primitive's vertices unless none followed (then they were cut).
                primitive = [(c, a) for c, a in primitive if c is APPEND_SEGMENT]
            closing = None
            opened = primitive[0] if primitive else (None, None)
            if opened[0] is not None and opened[0].name == "glBegin" and last < i:
                # The last primitive begun: a line loop is closed by its first vertex.
                if opened[1] == (E.GL_LINE_LOOP,):
                    closing = _first_vertex_values(ctx, primitive)
            for op, op_args in primitive:
                op.execute(ctx, op_args)
            if closing is not None:
                for name, values in closing.items():
                    setattr(ctx.current, name, values)
            primitive = []


def _first_vertex_values(ctx: Context, primitive: list) -> dict[str, tuple]:
    """The attribute values the first vertex of a list primitive takes (the current ones
    for those not given before it), as the primitive's ops are about to run."""
    values = ctx.current_values()
    for command, args in primitive:
        if command is not APPEND_SEGMENT:
            continue
        segment = args[0]
        for name in values:
            at, given = segment.events[name]
            before = int((at == 0).sum()) if len(segment.positions) else len(at)
            if before:
                values[name] = tuple(given[before - 1].tolist())
        if len(segment.positions):
            break
    return values


def _replay_store(ctx: Context, run: tuple) -> None:
    """A list's primitives stored together whose last begun is a draw, called: Mesa's
    vbo_save keeps no current values for such a store (``no_current_update``), so the
    current values and materials stay as they were (measured) once its playback has
    flushed the values waiting from before it (FLUSH_FOR_DRAW)."""
    flush_current(ctx)
    current = ctx.current_values()
    materials = list(ctx.lighting.materials)
    flushed_color = ctx.waiting.flushed_color
    for command, args in run:
        command.execute(ctx, args)
    for name, values in current.items():
        setattr(ctx.current, name, values)
    ctx.lighting.materials[:] = materials
    # Nor does it leave a value waiting in vbo's vertex (api/flush.py), or flushed by its
    # own primitives: the color they flushed is undone with the materials.
    ctx.waiting.flushed_color = flushed_color
    ctx.waiting.materials.clear()


STORE_WITHOUT_CURRENT_UPDATE = Command(
    "store without current update", _replay_store, allowed_in_begin=True, dirties=Dirty.NONE
)


def flush_list_vertices(ctx: Context) -> None:
    """Record the vertex data collected while compiling as one op (see ``append_segment``);
    outside the list's primitives, GL_COMPILE_AND_EXECUTE executes it at once."""
    pending = ctx.list_vertices
    ops: CompilingList | None = ctx.compiling  # type: ignore[assignment]
    if pending is None or ops is None:
        return
    segment = pending.freeze()
    if len(segment.positions) or any(len(at) for at, _ in segment.events.values()):
        inside = ops.primitive_open
        if not inside:
            run_compiled_primitives(ctx)
        ops.append((APPEND_SEGMENT, (segment,)))
        if ctx.compile_and_execute and not inside:
            APPEND_SEGMENT.execute(ctx, (segment,))
    ctx.list_vertices = type(pending)()
    ctx.vertex_sink = ctx.list_vertices


def _set_error(ctx: Context, code: int) -> None:
    ctx.set_error(code)


# A recorded error (Mesa's OPCODE_ERROR): set when the list runs, inside glBegin/glEnd too.
RECORDED_ERROR = Command("error", _set_error, allowed_in_begin=True, dirties=Dirty.NONE)


def compile_error(ctx: Context, code: int) -> None:
    """An error of a command executed at once while compiling, as Mesa's
    ``_mesa_compile_error``: recorded into the list and set when it runs, and set now
    only when the list is executed as it is compiled (outside a list: set now)."""
    if ctx.compiling is not None:
        record(ctx, RECORDED_ERROR, (code,))
        if not ctx.compile_and_execute:
            return
    ctx.set_error(code)


# What a Wrapper's GLError holds for an output argument the call did not give (PyOpenGL's
# placeholder for "allocate one"; the C arguments have the array it allocated).
_NOT_GIVEN = object()


def raise_pending_error(
    ctx: Context,
    entry: Callable,
    signature: Signature,
    args: tuple,
    c_args: tuple,
    result: Any = None,
    output: Callable[..., Any] | None = None,
    passed: Callable[..., tuple] | None = None,
) -> None:
    """PyOpenGL's check after a call: read the error flag and raise what it held, with
    what PyOpenGL's GLError carries for the call ``entry(*args)``: a command ctypes calls
    has its arguments as given in ``cArguments`` and its result; a Wrapper's has the
    converted arguments in all three tuples (``c_args``, its arrays as C arrays, but a
    ctypes array as it was given: PyOpenGL's handler passes one on unconverted; an output
    array not given is ``output(*c_args)``, the one PyOpenGL makes; where the Wrapper
    passes the C function arguments of its own, ``cArgs`` and ``cArguments`` are
    ``passed(*c_args)``)
    and the C function's result, None."""
    if (
        ctx.error_flag
        and Settings.error_checking
        and not _calls.between_begin_and_end
        and not _calls.library_depth
    ):
        code, ctx.error_flag = ctx.error_flag, E.GL_NO_ERROR
        if not signature.wrapped:
            raise GLError(code, result, args, entry)
        c_args = (
            tuple(
                given if isinstance(given, ctypes.Array) else converted
                for given, converted in zip(args, c_args, strict=False)
            )
            + c_args[len(args) :]
        )
        py_args = c_args
        if output is not None and len(c_args) < signature.count:
            py_args, c_args = c_args + (_NOT_GIVEN,), c_args + (output(*c_args),)
        if passed is not None:
            c_args = passed(*c_args)
        raise GLError(code, None, c_args, entry, py_args, c_args)


def run_command(ctx: Context, command: Command, args: tuple, compiled: bool = True) -> Any:
    """Execute ``command`` with its converted arguments, or record it into the display list
    being compiled (``compiled=False``: executed at once even then)."""
    if ctx.compiling is not None:
        if compiled:
            if not compile_command(ctx, command, args):
                return None
        else:
            flush_list_vertices(ctx)
    return command.execute(ctx, args)


def _after_exception(inside: bool, ending: bool, brackets: bool) -> None:
    """A command raised: deferred.after_exception, and PyOpenGL's idea of being inside
    glBegin/glEnd follows the context's when glBegin or glEnd raised."""
    try:
        ctx = current_context()
    except RuntimeError:
        return  # no context: nothing was done
    from ..primitive.deferred import after_exception

    after_exception(ctx, inside, ending)
    if brackets:
        _calls.between_begin_and_end = ctx.primitive_mode is not None


def gl_command(
    name: str,
    params: str = "",
    *,
    convert: Callable[..., tuple] | None = None,
    allowed_in_begin: bool = False,
    compiled: bool | Callable[[tuple], bool] = True,
    brackets: str | None = None,
    exact: bool = False,
    bare: bool = False,
    output: Callable[..., Any] | None = None,
    passed: Callable[..., tuple] | None = None,
    dirties: Dirty,
    validates: bool = False,
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Make ``impl(ctx, *args)`` the GL command ``name``, which changes the state of
    ``dirties`` (``core.dirty.Dirty``; ``validates``: see ``ops.Command``).

    ``params`` is its C signature (``convert.Signature``): how PyOpenGL converts a call's
    arguments. ``convert(*c_args)`` then gives the tuple of plain arguments ``impl`` takes
    (the default passes them through). ``compiled=False`` marks the commands GL executes at
    once even while a list is compiled (GL 2.1 section 5.4: queries, client state,
    glGenLists, ...); a function of the converted arguments decides it call by call
    (a proxy glTexImage is executed, another compiled). ``brackets`` is "begin" for
    glBegin and "end" for glEnd, which PyOpenGL's checking follows; ``exact`` and ``bare``
    mark the commands PyOpenGL defines as Python functions of their C parameters and wraps
    without converters (see
    ``convert.Signature``). A query's ``output(*c_args)`` is the array PyOpenGL makes for
    its values, which a GLError shows; ``passed(*c_args)`` what a Wrapper passes the C
    function where it adds arguments of its own (the imageSize of glCompressedTexImage),
    which its GLError's ``cArgs`` and ``cArguments`` show.
    """
    opens, closes = brackets == "begin", brackets == "end"
    signature = Signature(name, params, exact, bare)

    def define(impl: Callable[..., Any]) -> Callable[..., Any]:
        command = Command(name, impl, allowed_in_begin, dirties=dirties, validates=validates)

        def entry(*args: Any) -> Any:
            try:  # first: an exception before it is one before the call
                ctx = CURRENT.context
                if ctx is None or CURRENT.owner != get_ident():  # not the one thread's
                    ctx = current_context()
                inside = ctx.primitive_mode is not None
                c_args = signature(args)
                values = c_args if convert is None else convert(*c_args)
                if opens or closes:
                    _calls.between_begin_and_end = opens
                kept = compiled if isinstance(compiled, bool) else compiled(values)
                result = run_command(ctx, command, values, kept)
                if ctx.error_flag:
                    raise_pending_error(ctx, entry, signature, args, c_args, result, output, passed)
                return result
            except BaseException:
                # Whatever raised (bad arguments, an interrupt, glemu itself, the GLError),
                # wherever: the context is left consistent (before ``inside`` is known,
                # nothing was done).
                _after_exception(locals().get("inside", True), closes, opens or closes)
                raise

        entry.__name__ = entry.__qualname__ = name
        entry.__doc__ = impl.__doc__
        entry.command = command  # type: ignore[attr-defined]
        entry.signature = signature  # type: ignore[attr-defined]
        return entry

    return define

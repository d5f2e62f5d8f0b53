"""The GL context: all state of one offscreen GL, and which context is current in each
thread (as in GL: glXMakeCurrent, OSMesaMakeCurrent)."""

from __future__ import annotations

import os
import threading
import weakref
from collections.abc import Callable
from dataclasses import fields
from operator import attrgetter
from pathlib import Path
from threading import get_ident
from typing import Any

import numpy as np

from ..framebuffer.buffers import Framebuffer
from ..jit.memory import keep_freed_memory
from ..vertex.batch import VertexBatch
from ..vertex.matrices import identity
from . import enums as E
from . import state as S
from .buffer_objects import BufferObject, NameTable, QueryObject
from .dirty import Derived
from .textures import TextureObject

MAX_CONTEXT_SIZE = 16384


class Context:
    """An offscreen GL 1.x context: RGBA8 color, 24-bit depth and 8-bit stencil buffers,
    single-buffered with no accumulation buffer, as an OSMesa context is by default.

    Commands act on the context current in the calling thread: a new context is made
    current in the thread that creates it, :meth:`make_current` makes it current again,
    ``with context:`` for a block (the one current before is restored after), and
    :meth:`release` makes none current. A context is current in one thread at a time.
    ``shading="phong"`` (or ``GLEMU_SHADING=phong``) lights
    smooth-shaded lit triangles per pixel, as ``glShadeModel(GL_PHONG_WIN)`` does, so an
    unchanged program can be switched to it. ``threads`` sets the number of row bands the
    rasterizer splits the window into (the image does not depend on it).
    ``depth_buffer=False`` makes a context without a depth buffer, ``stencil_bits=0`` one
    without a stencil buffer; ``double_buffer=True`` one with a back buffer (drawn into and
    read by default, as a GLUT_DOUBLE window's), ``accum_bits=16`` one with an accumulation
    buffer (signed 16-bit RGBA, as Mesa's).
    """

    def __init__(
        self,
        width: int,
        height: int,
        *,
        shading: str | None = None,
        threads: int | None = None,
        depth_buffer: bool = True,
        stencil_bits: int = 8,
        double_buffer: bool = False,
        accum_bits: int = 0,
    ) -> None:
        width, height = int(width), int(height)
        if stencil_bits not in (0, 8):
            raise ValueError(f"stencil_bits is 0 or 8 (llvmpipe's S8), not {stencil_bits!r}")
        if accum_bits not in (0, 16):
            raise ValueError(f"accum_bits is 0 or 16 (Mesa's RGBA16 SNORM), not {accum_bits!r}")
        if not (1 <= width <= MAX_CONTEXT_SIZE and 1 <= height <= MAX_CONTEXT_SIZE):
            raise ValueError(
                f"context size {width}x{height} is outside 1..{MAX_CONTEXT_SIZE} in each direction"
            )
        self.shading = shading or os.environ.get("GLEMU_SHADING", "").lower() or None
        if self.shading not in (None, "phong", "gouraud"):
            raise ValueError(f"shading must be 'phong' or 'gouraud', not {self.shading!r}")
        self.threads = threads  # rasterizer bands; None: as many as Numba's threads
        keep_freed_memory()  # for the frames' temporaries (glemu.jit.memory)
        # Called by glFlush and glFinish: how a single-buffered GLUT window ends a frame.
        self.on_flush: Callable[[], None] | None = None
        self._framebuffer = Framebuffer(
            width, height, double_buffer=double_buffer, accum=accum_bits > 0
        )
        self.double_buffer = double_buffer
        self.accum_bits = accum_bits
        # Triangle batches waiting to be drawn together (primitive/deferred.py): consecutive
        # glBegin/glEnd batches share all state, so they are drawn as one when a command
        # that may change state, or a read of the framebuffer, comes.
        self.deferred_batches: list = []
        self.deferred_vertices = 0  # their vertices, bounded by deferred.MAX_DEFERRED_VERTICES
        # How they are drawn: set by the pipeline as it lets them wait (primitive/deferred.py:
        # core does not import the pipeline).
        self.draw_waiting: Callable[[Context], None] | None = None
        # The pipeline's joined vertices of recent draws (primitive/triangles.py), oldest first.
        self.joined_vertices: dict = {}
        # Without a depth buffer (a GLUT window not asking for GLUT_DEPTH) the depth test
        # always passes and nothing is written (GL 2.1 section 4.1.5); GL_DEPTH_BITS is 0.
        self.has_depth_buffer = depth_buffer
        # Likewise without a stencil buffer (GLUT_STENCIL not asked for): the stencil test
        # passes and changes nothing (section 4.1.5); GL_STENCIL_BITS is 0.
        self.stencil_bits = stencil_bits
        self.stencil_max = (1 << stencil_bits) - 1
        self.error_flag = E.GL_NO_ERROR
        # What the pipeline derives from the state, kept by dirty bits (core/dirty.py).
        self.derived = Derived()

        self.current = S.CurrentState()
        self.raster = S.RasterState()
        self.waiting = S.WaitingValues()
        self.transform = S.TransformState()
        self.viewport = S.ViewportState(width=width, height=height)
        self.polygon = S.PolygonState()
        self.polygon_stipple = S.PolygonStippleState()
        self.scissor = S.ScissorState(box=(0, 0, width, height))
        self.lighting = S.LightingState()
        self.depth = S.DepthBufferState()
        initial_buffer = E.GL_BACK if double_buffer else E.GL_FRONT
        self.color_buffer = S.ColorBufferState(draw_buffer=initial_buffer)
        self.pixel_mode = S.PixelModeState(read_buffer=initial_buffer)
        self.pixel_maps = S.PixelMaps()
        self.accum = S.AccumState()
        self.multisample = S.MultisampleState()
        self.stencil = S.StencilState()
        self.fog = S.FogState()
        self.evaluation = S.EvalState()
        self.eval_maps = S.initial_eval_maps()  # by target (in no attribute group)
        # The fixed-function texture units, and past them the units glActiveTexture also
        # selects, which only bind textures (made when first selected).
        self.texture_units = [S.TextureState() for _ in range(S.MAX_TEXTURE_UNITS)]
        self.image_units: dict[int, S.TextureState] = {}
        self.active_texture = 0  # glActiveTexture's unit (GL_TEXTURE_BIT)
        self.client_active_texture = 0  # glClientActiveTexture's (client state)
        # Texture objects by name; name 0 is each target's default texture (GL 2.1 3.8.12).
        self.textures: dict[int, TextureObject] = {}
        self.default_textures = {target: TextureObject(0, target) for target in S.TEXTURE_TARGETS}
        self.proxy_textures = {
            proxy: TextureObject(0, proxy)
            for proxy in (
                E.GL_PROXY_TEXTURE_1D,
                E.GL_PROXY_TEXTURE_2D,
                E.GL_PROXY_TEXTURE_3D,
                E.GL_PROXY_TEXTURE_CUBE_MAP,
            )
        }
        self.hints = S.HintState()
        self.list_state = S.ListState()
        self.pixel_store = S.PixelStoreState()
        self.line = S.LineState()
        self.point = S.PointState()
        # glRenderMode's mode, and where primitives go outside GL_RENDER (primitive/feedback.py)
        self.render_mode = E.GL_RENDER
        self.selection = S.SelectionState()
        self.feedback = S.FeedbackState()
        self.enabled: dict[int, bool] = dict(S.INITIAL_CAPABILITIES)
        self.arrays: dict[int, S.ClientArray] = S.client_arrays()
        # Each unit's texture coordinate array; arrays[GL_TEXTURE_COORD_ARRAY] is the client
        # active unit's (``select_client_texture``).
        self.texcoord_arrays = [
            self.arrays[E.GL_TEXTURE_COORD_ARRAY],
            *(S.ClientArray(size=4) for _ in range(S.MAX_TEXTURE_UNITS - 1)),
        ]
        # Buffer objects (client state: glPushClientAttrib's vertex array bit saves the
        # bindings) and occlusion queries, with the query counting now and its samples.
        self.buffers: NameTable[BufferObject] = NameTable()
        self.array_buffer: BufferObject | None = None
        self.element_buffer: BufferObject | None = None
        self.queries: NameTable[QueryObject] = NameTable()
        self.active_query: QueryObject | None = None

        self.attrib_stack: list = []  # glPushAttrib's saved groups
        self.client_attrib_stack: list = []
        # Each unit's texture matrix stack; stacks[GL_TEXTURE] is the active unit's
        # (``select_texture``), as Mesa's CurrentStack.
        self.texture_stacks = [[identity()] for _ in range(S.MAX_TEXTURE_UNITS)]
        self.stacks: dict[int, list[np.ndarray]] = {
            E.GL_MODELVIEW: [identity()],
            E.GL_PROJECTION: [identity()],
            E.GL_TEXTURE: self.texture_stacks[0],
        }
        # Whether each unit's texture matrix applies (Mesa's _TexMatEnabled), and what the
        # state validation decides it from (api/ops.py: validate_state): a texture matrix
        # command since the last (_NEW_TEXTURE_MATRIX), the texture state it last saw.
        self.texture_matrix_applied = [False] * S.MAX_TEXTURE_UNITS
        self.texture_matrix_flagged = False
        self.texture_state_seen: tuple | None = None

        # Display lists: name -> list of (command, args); glGenLists reserves names as
        # empty lists.
        self.lists: dict[int, list] = {}
        self.highest_list_name = 0
        self.compiling: list | None = None  # the ops of the list being compiled
        self.compiling_name = 0
        self.compile_and_execute = False
        self.list_vertices: VertexBatch | None = None  # vertex data not yet recorded
        self.list_depth = 0  # nesting of glCallList being executed

        self.primitive_mode: int | None = None  # set between glBegin and glEnd
        self.batch: VertexBatch | None = None  # the open primitive's (its run's batch)
        self.open_run = (
            None  # the ImmediateRun the open primitive collects into (primitive/runs.py)
        )
        self._vertex_sink: VertexBatch | None = None
        # The state of the thread this context is current in (weakly: a thread that ends
        # releases it), or None.
        self._bound: weakref.ref[_ThreadState] | None = None

        self.make_current()

    # -- drawing -------------------------------------------------------------------------

    @property
    def framebuffer(self) -> Framebuffer:
        """The buffers, with every batch drawn so far in them (drawn by the thread this
        context is current in, if it is current in one: RuntimeError in another)."""
        if self.deferred_batches:
            thread = _thread_of(self)
            if thread is not None and thread.ident != get_ident():
                raise RuntimeError(
                    f"this glemu.Context is current in thread {thread.name!r}, which is "
                    "drawing into it: read it there, or once it is released"
                )
            self.finish_drawing()
        return self._framebuffer

    def finish_drawing(self) -> None:
        """Draw the batches that wait in ``deferred_batches``."""
        if self.deferred_batches and self.draw_waiting is not None:
            self.draw_waiting(self)

    # -- current context ---------------------------------------------------------------

    def make_current(self) -> None:
        """Make this the context GL commands act on in the calling thread (the one current
        there before is no longer current). Refused with RuntimeError while this context is
        current in another thread, as GLX refuses it (BadAccess)."""
        _make_current(self)

    def release(self) -> None:
        """Make no context current in the calling thread, if this one is current in it
        (RuntimeError if it is current in another: a thread releases its own)."""
        if _threads.state.context is self:
            _make_current(None)
        elif _thread_of(self) is not None:
            raise RuntimeError(
                f"this glemu.Context is current in thread {_thread_of(self).name!r}: "
                "release it in that thread"
            )

    def __enter__(self) -> Context:
        """``with context:`` makes it current in this thread for the block."""
        previous = _threads.state.context
        self.make_current()
        _threads.restore.append(previous)
        return self

    def __exit__(self, *exc_info: object) -> None:
        previous = _threads.restore.pop()
        if previous is None:
            _make_current(None)
        else:
            previous.make_current()

    @property
    def vertex_sink(self) -> VertexBatch | None:
        """Where glVertex & co. put their data: the batch between glBegin and glEnd, the
        list's vertex batch while compiling, None otherwise (kept with the state of the
        thread this context is current in too, which the hot path reads: api/vertex.py)."""
        return self._vertex_sink

    @vertex_sink.setter
    def vertex_sink(self, sink: VertexBatch | None) -> None:
        # (Commands change their thread's current context: this one is current here.)
        self._vertex_sink = sink
        if CURRENT.owner == get_ident():
            CURRENT.sink = sink  # the one thread's slot (its own value, once per thread)
        else:
            _threads.state.sink = sink

    # -- errors --------------------------------------------------------------------------

    def set_error(self, code: int) -> None:
        """Record ``code`` unless an earlier error is still waiting for glGetError."""
        if self.error_flag == E.GL_NO_ERROR:
            self.error_flag = code

    # -- current vertex state ------------------------------------------------------------

    def current_values(self) -> dict[str, tuple]:
        return {f.name: getattr(self.current, f.name) for f in fields(self.current)}

    def set_current(self, name: str, values: tuple) -> None:
        """A current attribute changes: glColor, glNormal, glTexCoord, glEdgeFlag."""
        sink = self.vertex_sink
        if sink is not None:
            sink.add_event(name, values)
        if self.compiling is None:
            setattr(self.current, name, values)

    # -- matrices ------------------------------------------------------------------------

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[E.GL_MODELVIEW][-1]

    # -- texture units -------------------------------------------------------------------

    @property
    def texture(self) -> S.TextureState:
        """The active texture unit's state."""
        unit = self.active_texture
        if unit < S.MAX_TEXTURE_UNITS:
            return self.texture_units[unit]
        state = self.image_units.get(unit)
        if state is None:
            state = self.image_units[unit] = S.TextureState()
        return state

    def select_texture(self, unit: int) -> None:
        """glActiveTexture's effect: ``unit`` becomes the active unit, its matrix stack the
        texture stack (past the fixed-function units, one nothing reads: Mesa's matrix
        commands there set no error, its queries do)."""
        self.active_texture = unit
        fixed = unit < S.MAX_TEXTURE_UNITS
        self.stacks[E.GL_TEXTURE] = self.texture_stacks[unit] if fixed else [identity()]

    def select_client_texture(self, unit: int) -> None:
        """glClientActiveTexture's effect: arrays[GL_TEXTURE_COORD_ARRAY] is ``unit``'s."""
        self.client_active_texture = unit
        self.arrays[E.GL_TEXTURE_COORD_ARRAY] = self.texcoord_arrays[unit]

    @property
    def texture_matrix(self) -> np.ndarray:
        return self.stacks[E.GL_TEXTURE][-1]

    def applied_texture(self, unit: int) -> TextureObject | None:
        """The texture unit ``unit`` applies (GL 2.1 section 3.8.16), as Mesa's texture
        state finds it: the first complete one bound to an enabled target, the cube map
        before 3D before 2D before 1D; None when there is none (the unit then leaves the
        fragment's color as it is)."""
        state = self.texture_units[unit]
        for target in (E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_3D, E.GL_TEXTURE_2D, E.GL_TEXTURE_1D):
            if state.enables[target]:
                name = state.bound[target]
                texture = self.textures[name] if name else self.default_textures[target]
                if texture.complete():
                    return texture
        return None

    def applied_units(self) -> list[tuple[int, TextureObject]]:
        """The units that apply a texture, in order, each with its texture."""
        applied = []
        for unit in range(S.MAX_TEXTURE_UNITS):
            texture = self.applied_texture(unit)
            if texture is not None:
                applied.append((unit, texture))
        return applied

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[E.GL_PROJECTION][-1]

    def resize(self, width: int, height: int) -> None:
        """Give the context buffers of a new size, as a window system does when its window
        is resized: what was drawn is drawn first, the new buffers are cleared to zero, and
        no GL state changes (the viewport and scissor box stay as they were, as in Mesa)."""
        width, height = int(width), int(height)
        if not (1 <= width <= MAX_CONTEXT_SIZE and 1 <= height <= MAX_CONTEXT_SIZE):
            raise ValueError(
                f"context size {width}x{height} is outside 1..{MAX_CONTEXT_SIZE} in each direction"
            )
        old = self.framebuffer  # draws the waiting batches into the old buffers
        self._framebuffer = Framebuffer(
            width, height, double_buffer=self.double_buffer, accum=old.accum is not None
        )

    # -- color buffers -------------------------------------------------------------------

    def color_buffers(self, buffer: int) -> list[np.ndarray]:
        """The color buffers a glDrawBuffer/glReadBuffer enum names (one for each of a
        single-buffered context's names, as in Mesa; none for GL_NONE)."""
        fb = self._framebuffer
        if buffer == E.GL_NONE:
            return []
        if buffer in (E.GL_FRONT, E.GL_FRONT_LEFT):
            return [fb.color]
        if buffer in (E.GL_BACK, E.GL_BACK_LEFT) or fb.back is fb.color:
            return [fb.back]
        return [fb.color, fb.back]  # GL_LEFT, GL_FRONT_AND_BACK

    def draw_colors(self) -> list[np.ndarray]:
        """The color buffers drawn into (glDrawBuffer)."""
        return self.color_buffers(self.color_buffer.draw_buffer)

    def read_color(self) -> np.ndarray | None:
        """The color buffer read from (glReadBuffer; GL_FRONT_AND_BACK and GL_LEFT read the
        front), None for GL_NONE."""
        buffers = self.color_buffers(self.pixel_mode.read_buffer)
        return buffers[0] if buffers else None

    # -- read-back -----------------------------------------------------------------------

    def shown(self) -> np.ndarray:
        """The buffer a frame shows: the back buffer of a double-buffered context (what
        glutSwapBuffers presents), else the only one."""
        fb = self.framebuffer
        return fb.back

    def read_rgba(self) -> np.ndarray:
        """The color buffer shown (``shown``) as uint8 (height, width, 4), top row first
        (a copy)."""
        return self.shown().copy()

    def read_rgb(self) -> np.ndarray:
        """The color buffer shown as uint8 (height, width, 3), top row first (a copy)."""
        return self.shown()[:, :, :3].copy()

    def save_png(self, path: str | os.PathLike) -> Path:
        """Write the color buffer as an RGB PNG (another extension: that format), whole or
        not at all (:mod:`glemu.core.files`); returns the path written."""
        from PIL import Image

        from .files import save_image

        return save_image(Image.fromarray(self.read_rgb(), "RGB"), path)


class _ThreadState:
    """What is current in one thread: its context and that context's vertex sink (while
    the thread is CURRENT's owner, the sink is kept in CURRENT's slot only). A context
    current in the thread keeps a weak reference to it, which ends with the thread."""

    __slots__ = ("context", "sink", "ident", "thread", "ref", "__weakref__")

    def __init__(self) -> None:
        self.context: Context | None = None
        self.sink: Any = _NO_CONTEXT
        self.ident = get_ident()
        self.thread = threading.current_thread()
        self.ref = weakref.ref(self)


class _PerThread(threading.local):
    """Each thread's _ThreadState and what its ``with context:`` blocks restore: made when
    the thread first asks, gone when it ends."""

    def __init__(self) -> None:
        self.state = _ThreadState()
        self.restore: list[Context | None] = []


class _CurrentHolder:
    """What the hot path reads (``CURRENT.context``, ``CURRENT.sink``): the current
    context and its vertex sink of the calling thread.

    While only one thread (``owner``) has made contexts current, these are plain slots
    holding that thread's values, read at the cost of a slot. When a second thread makes
    one current, the object becomes a _PerThreadCurrent, whose attributes look the calling
    thread's values up (through the thread-local, a little more a call), for good."""

    __slots__ = ("context", "sink", "owner", "threads")

    def __init__(self) -> None:
        self.context: Context | None = None
        self.sink: Any = _NO_CONTEXT
        self.owner: int | None = None  # the thread ident whose values the slots hold
        self.threads = _threads


def _set_sink(holder: _CurrentHolder, sink: Any) -> None:
    holder.threads.state.sink = sink  # (the calling thread's context is the one changed)


class _PerThreadCurrent(_CurrentHolder):
    __slots__ = ()
    # C-level getters, through the thread-local to the thread's state.
    context = property(attrgetter("threads.state.context"))  # type: ignore[assignment]
    sink = property(attrgetter("threads.state.sink"), _set_sink)  # type: ignore[assignment]


class _NoContextSink:
    """The vertex sink while no context is current: using it raises current_context's
    error, as a GL call without a context does."""

    __slots__ = ()

    def __getattr__(self, name: str) -> Any:
        current_context()


_CONTEXT_SLOT, _SINK_SLOT = _CurrentHolder.context, _CurrentHolder.sink
_NO_CONTEXT = _NoContextSink()
_threads = _PerThread()
CURRENT = _CurrentHolder()  # what the hot path reads: api/vertex.py, api/command.py
_lock = threading.Lock()  # making current: the check and the change together
_owner_alive: weakref.ref | None = None  # the owner's _ThreadState, to forget it when it ends


def _thread_of(context: Context) -> threading.Thread | None:
    """The thread ``context`` is current in, or None."""
    state = context._bound() if context._bound is not None else None
    return None if state is None else state.thread


def _make_current(context: Context | None) -> None:
    """Make ``context`` (None: no context) current in the calling thread."""
    with _lock:
        if context is not None and context is not _threads.state.context:
            holder = context._bound() if context._bound is not None else None
            if holder is not None:
                raise RuntimeError(
                    f"this glemu.Context is current in thread {holder.thread.name!r}; a "
                    "context is current in one thread at a time (GLX refuses it: BadAccess): "
                    "release it there first (context.release(), or make another one current)"
                )
        previous = _threads.state.context
        try:
            _bind(previous, context)
        except BaseException:
            _bind(previous, context)  # an interrupt halfway: finish the change
            raise


def _bind(previous: Context | None, context: Context | None) -> None:
    """``context`` current in the calling thread instead of ``previous`` (any number of
    times: the same change)."""
    state = _threads.state
    if previous is not None and previous is not context:
        previous._bound = None
    state.context = context
    state.sink = _NO_CONTEXT if context is None else context._vertex_sink
    if context is not None:
        context._bound = state.ref
    _publish()


def _publish() -> None:
    """The hot path's view of the change the calling thread made (under _lock)."""
    global _owner_alive
    if type(CURRENT) is not _CurrentHolder:
        return  # every thread's values are read from its own
    state = _threads.state
    context = state.context
    if CURRENT.owner is None and context is not None:
        CURRENT.owner = state.ident
        _owner_alive = weakref.ref(state, _owner_ended)
    if CURRENT.owner == state.ident:
        CURRENT.context, CURRENT.sink = context, state.sink
        if context is None:
            CURRENT.owner = None  # another thread may be the only one next
    elif context is not None:
        _per_thread()


def _per_thread() -> None:
    """From now on the hot path looks each thread's values up (under _lock)."""
    owner = _owner_alive() if _owner_alive is not None and CURRENT.owner is not None else None
    # The owner's sink, kept in the slot only so far, goes to its state as the class
    # changes, in one statement: no other thread runs between its stores (CPython lets
    # another run only at calls and backward jumps), so the owner's next change of its sink
    # goes to the one it then reads.
    if owner is not None:
        owner.sink, CURRENT.__class__ = CURRENT.sink, _PerThreadCurrent
    else:
        CURRENT.__class__ = _PerThreadCurrent
    CURRENT.owner = None
    _CONTEXT_SLOT.__set__(CURRENT, None)  # the slots, now hidden, let go of the owner's
    _SINK_SLOT.__set__(CURRENT, _NO_CONTEXT)


def _owner_ended(_: weakref.ref) -> None:
    """The owner thread ended (its state went): the slots no longer hold anyone's values
    (another thread could be given its ident)."""
    with _lock:
        if type(CURRENT) is _CurrentHolder and _owner_alive is _:
            CURRENT.owner = None
            CURRENT.context, CURRENT.sink = None, _NO_CONTEXT


def current_context() -> Context:
    """The context GL commands act on in the calling thread; an error if there is none."""
    if CURRENT.owner == get_ident():
        context = CURRENT.context
    else:
        context = _threads.state.context
    if context is None:
        if type(CURRENT) is _CurrentHolder and CURRENT.owner is not None:
            # A thread without a context uses GL while another one has a context current:
            # from now on its glVertex & co. raise too, rather than reach the other's.
            with _lock:
                if type(CURRENT) is _CurrentHolder:
                    _per_thread()
        raise RuntimeError(
            "no current glemu context in this thread: create a glemu.Context first "
            "(or make one current here: context.make_current(), with context: ...)"
        )
    return context


def release_current() -> None:
    """No context is current in the calling thread any more."""
    _make_current(None)

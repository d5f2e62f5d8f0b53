"""The GL context: all state of one offscreen GL, and which context is current."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import fields
from pathlib import Path
from typing import Any

import numpy as np

from . import enums as E
from . import state as S
from .batch import VertexBatch
from .framebuffer import Framebuffer
from .lighting import apply_material_change
from .matrices import identity
from .memory import keep_freed_memory

MAX_CONTEXT_SIZE = 16384


class Context:
    """An offscreen GL 1.x context: RGBA8 color, 24-bit depth and 8-bit stencil buffers.

    Commands act on the current context: call :meth:`make_current` first (a new context is
    made current if none is). ``shading="phong"`` (or ``GLEMU_SHADING=phong``) lights
    smooth-shaded lit triangles per pixel, as ``glShadeModel(GL_PHONG_WIN)`` does, so an
    unchanged program can be switched to it. ``threads`` sets the number of row bands the
    rasterizer splits the window into (the image does not depend on it).
    ``depth_buffer=False`` makes a context without a depth buffer.
    """

    def __init__(
        self,
        width: int,
        height: int,
        *,
        shading: str | None = None,
        threads: int | None = None,
        depth_buffer: bool = True,
    ) -> None:
        width, height = int(width), int(height)
        if not (1 <= width <= MAX_CONTEXT_SIZE and 1 <= height <= MAX_CONTEXT_SIZE):
            raise ValueError(
                f"context size {width}x{height} is outside 1..{MAX_CONTEXT_SIZE} in each direction"
            )
        self.shading = shading or os.environ.get("GLEMU_SHADING", "").lower() or None
        if self.shading not in (None, "phong", "gouraud"):
            raise ValueError(f"shading must be 'phong' or 'gouraud', not {self.shading!r}")
        self.threads = threads  # rasterizer bands; None: as many as Numba's threads
        keep_freed_memory()  # for the frames' temporaries (glemu.memory)
        # Called by glFlush and glFinish: how a single-buffered GLUT window ends a frame.
        self.on_flush: Callable[[], None] | None = None
        self._framebuffer = Framebuffer(width, height)
        # Triangle batches waiting to be drawn together (pipeline.draw): consecutive
        # glBegin/glEnd batches share all state, so they are drawn as one when a command
        # that may change state, or a read of the framebuffer, comes.
        self.deferred_batches: list = []
        self.deferred_vertices = 0  # their vertices, bounded by pipeline.MAX_DEFERRED_VERTICES
        # The pipeline's joined vertices of recent draws (pipeline._joined), oldest first.
        self.joined_vertices: dict = {}
        # Without a depth buffer (a GLUT window not asking for GLUT_DEPTH) the depth test
        # always passes and nothing is written (GL 2.1 section 4.1.5); GL_DEPTH_BITS is 0.
        self.has_depth_buffer = depth_buffer
        self.error_flag = E.GL_NO_ERROR

        self.current = S.CurrentState()
        self.waiting = S.WaitingValues()
        self.transform = S.TransformState()
        self.viewport = S.ViewportState(width=width, height=height)
        self.polygon = S.PolygonState()
        self.polygon_stipple = S.PolygonStippleState()
        self.scissor = S.ScissorState(box=(0, 0, width, height))
        self.lighting = S.LightingState()
        self.depth = S.DepthBufferState()
        self.color_buffer = S.ColorBufferState()
        self.stencil = S.StencilState()
        self.hints = S.HintState()
        self.list_state = S.ListState()
        self.pixel_store = S.PixelStoreState()
        self.line = S.LineState()
        self.point = S.PointState()
        self.enabled: dict[int, bool] = dict(S.INITIAL_CAPABILITIES)
        self.arrays: dict[int, S.ClientArray] = S._client_arrays()

        self.attrib_stack: list = []  # glPushAttrib's saved groups
        self.client_attrib_stack: list = []
        self.stacks: dict[int, list[np.ndarray]] = {
            E.GL_MODELVIEW: [identity()],
            E.GL_PROJECTION: [identity()],
            E.GL_TEXTURE: [identity()],
        }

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
        self.open_run = None  # the pipeline.ImmediateRun the open primitive collects into
        self._vertex_sink: VertexBatch | None = None

        if _current.context is None:
            self.make_current()

    # -- drawing -------------------------------------------------------------------------

    @property
    def framebuffer(self) -> Framebuffer:
        """The buffers, with every batch drawn so far in them."""
        if self.deferred_batches:
            self.finish_drawing()
        return self._framebuffer

    def finish_drawing(self) -> None:
        """Draw the batches that wait in ``deferred_batches``."""
        if self.deferred_batches:
            from .pipeline import draw_deferred  # the pipeline builds on this module

            draw_deferred(self)

    # -- current context ---------------------------------------------------------------

    def make_current(self) -> None:
        """Make this the context that GL commands act on."""
        _current.context = self
        _current.sink = self._vertex_sink

    @property
    def vertex_sink(self) -> VertexBatch | None:
        """Where glVertex & co. put their data: the batch between glBegin and glEnd, the
        list's vertex batch while compiling, None otherwise (kept in ``_current`` too for
        the current context, which the hot path reads: api/vertex.py)."""
        return self._vertex_sink

    @vertex_sink.setter
    def vertex_sink(self, sink: VertexBatch | None) -> None:
        self._vertex_sink = sink
        if _current.context is self:
            _current.sink = sink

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

    def change_material(self, change: tuple) -> None:
        """glMaterial: a masked change of the packed materials (lighting.material_change)."""
        sink = self.vertex_sink
        if sink is not None:
            sink.add_event("material", change)
        if self.compiling is None:
            apply_material_change(self.lighting, change)

    # -- matrices ------------------------------------------------------------------------

    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[E.GL_MODELVIEW][-1]

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[E.GL_PROJECTION][-1]

    # -- read-back -----------------------------------------------------------------------

    def read_rgba(self) -> np.ndarray:
        """The color buffer as uint8 (height, width, 4), top row first (a copy)."""
        return self.framebuffer.color.copy()

    def read_rgb(self) -> np.ndarray:
        """The color buffer as uint8 (height, width, 3), top row first (a copy)."""
        return self.framebuffer.color[:, :, :3].copy()

    def save_png(self, path: str | os.PathLike) -> Path:
        """Write the color buffer as an RGB PNG (another extension: that format), whole or
        not at all (:mod:`glemu.files`); returns the path written."""
        from PIL import Image

        from .files import save_image

        return save_image(Image.fromarray(self.read_rgb(), "RGB"), path)


class _CurrentHolder:
    """The one mutable cell naming the current context."""

    __slots__ = ("context", "sink")

    def __init__(self) -> None:
        self.context: Context | None = None
        self.sink: Any = _NO_CONTEXT  # the current context's vertex_sink

    def release(self) -> None:
        """No context is current any more."""
        self.context = None
        self.sink = _NO_CONTEXT


class _NoContextSink:
    """The vertex sink while no context is current: using it raises current_context's
    error, as a GL call without a context does."""

    __slots__ = ()

    def __getattr__(self, name: str) -> Any:
        current_context()


_NO_CONTEXT = _NoContextSink()
_current = _CurrentHolder()


def current_context() -> Context:
    """The context GL commands act on; an error if there is none."""
    context = _current.context
    if context is None:
        raise RuntimeError("no current glemu context: create a glemu.Context first")
    return context

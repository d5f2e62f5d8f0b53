"""The benchmark requests a worker process serves, the same for glemu's worker and Mesa's.

A session is one scene set up once in a surface (a context) of its own: ``bench_start``
makes the surface, runs the scene function (which sets the state up, compiles lists,
precomputes its geometry and returns the function that draws one frame) and the warm-up
frames; each ``bench_frames`` draws and times frames; ``bench_finish`` reads the image
and closes the surface. Several sessions can be open at once (glemu's Phong and Gouraud
sides of the same scene), so that the parent can interleave their repetitions.

A frame is timed from before the scene's draw function to after ``glFinish``: Mesa's
llvmpipe rasterizes in its own threads and is done only then (glemu draws synchronously;
its glFinish is the same call for the same program).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from ..scenes import resolve_scene


class Surface(Protocol):
    """A context to draw into: made current, read back, closed."""

    def make_current(self) -> None: ...

    def read_rgba(self) -> np.ndarray: ...  # uint8 (height, width, 4), top row first

    def close(self) -> None: ...


class _Session:
    def __init__(self, surface: Surface, draw_frame: Callable[[], None]) -> None:
        self.surface, self.draw_frame = surface, draw_frame


class BenchSessions:
    """The open benchmark sessions of one worker, keyed by the parent's names for them.

    ``gl`` is the GL namespace; ``namespaces()`` gives GLU and GLUT (None where the worker
    has none), loaded when the first session starts; ``open_surface(width, height,
    shading)`` makes a fresh current context. ``shadings`` are the shadings the worker can
    draw with (glemu's also ``"phong"``, per pixel; None is the context's default).
    """

    def __init__(
        self,
        gl: Any,
        namespaces: Callable[[], tuple[Any, Any]],
        open_surface: Callable[[int, int, str | None], Surface],
        shadings: tuple[str | None, ...] = (None,),
    ) -> None:
        self._gl = gl
        self._namespaces = namespaces
        self._open_surface = open_surface
        self._shadings = shadings
        self._sessions: dict[str, _Session] = {}

    def handlers(self) -> dict[str, Callable[..., Any]]:
        return {"bench_start": self.start, "bench_frames": self.frames, "bench_finish": self.finish}

    def start(
        self,
        key: str,
        scene: str,
        width: int,
        height: int,
        warmup: int,
        shading: str | None = None,
    ) -> None:
        """Set ``scene`` ("package.module:function") up in a fresh surface and draw the
        warm-up frames (untimed: kernel loading, caches)."""
        if key in self._sessions:
            raise ValueError(f"a benchmark session {key!r} is already open")
        if shading not in self._shadings:
            raise ValueError(f"this worker cannot shade {shading!r}; it shades {self._shadings}")
        glu, glut = self._namespaces()
        surface = self._open_surface(width, height, shading)
        try:
            draw_frame = resolve_scene(scene)(self._gl, glu, glut, width, height)
            session = _Session(surface, draw_frame)
            for _ in range(warmup):
                self._frame(session)
        except BaseException:
            surface.close()
            raise
        self._sessions[key] = session

    def frames(self, key: str, count: int) -> list[float]:
        """Draw ``count`` frames; the seconds each took."""
        session = self._sessions[key]
        session.surface.make_current()
        return [self._frame(session) for _ in range(count)]

    def finish(self, key: str) -> np.ndarray:
        """The image the last frame left, RGBA top row first; the session is closed."""
        session = self._sessions.pop(key)
        try:
            session.surface.make_current()
            return session.surface.read_rgba()
        finally:
            session.surface.close()

    def _frame(self, session: _Session) -> float:
        start = time.perf_counter()
        session.draw_frame()
        self._gl.glFinish()
        return time.perf_counter() - start

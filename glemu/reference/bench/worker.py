"""glemu's side of ``glemu bench``: a worker process (``python -m glemu.bench.worker``)
served by :func:`glemu.reference.mesa.serve`, as Mesa's side is, so that both sides start, warm up
and time frames the same way, each in a process of its own.

``NUMBA_NUM_THREADS`` (set by the parent) is the number of threads, and of the
rasterizer's row bands in every context.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..mesa import serve


class _GlemuSurface:
    def __init__(self, width: int, height: int, shading: str | None) -> None:
        from ...core.context import Context
        from ...jit.threads import thread_count

        self._context = Context(width, height, shading=shading, threads=thread_count())
        self._context.make_current()

    def make_current(self) -> None:
        self._context.make_current()

    def read_rgba(self) -> np.ndarray:
        return self._context.read_rgba()

    def close(self) -> None:
        pass  # a glemu context is only memory


def _handlers() -> dict[str, Any]:
    from ... import GL, GLU, GLUT
    from ...core.version import __version__
    from ...jit.threads import thread_count
    from .session import BenchSessions

    GLUT.SESSION.reset()
    GLUT.glutInit(["glemu-bench"])  # the teapots' glutSolidTeapot needs an initialized GLUT
    bench = BenchSessions(
        GL, lambda: (GLU, GLUT), _GlemuSurface, shadings=(None, "gouraud", "phong")
    )
    info = ("glemu", __version__, "glemu", f"{thread_count()} threads")
    return {"info": lambda: info, **bench.handlers()}


if __name__ == "__main__":
    serve(_handlers, "glemu cannot draw")

"""Mesa as the reference renderer: scenes drawn by OSMesa (llvmpipe) through PyOpenGL.

This module never renders with glemu. It runs a worker process with
``PYOPENGL_PLATFORM=osmesa`` (PyOpenGL reads the variable once, at import, so the worker
must be a process of its own) and asks it to draw scenes, which come back as RGBA arrays,
top row first, exactly as :meth:`glemu.Context.read_rgba` returns glemu's.

A scene is named ``"package.module:function"``; the function takes one argument, the GL
namespace (``OpenGL.GL`` here, ``glemu.GL`` in glemu) and draws into a fresh context whose
viewport is the whole window. A conformance scene is a file instead (see
:mod:`glemu.scenes`), drawn by :meth:`MesaRenderer.render_file`.

freeglut's shapes draw nothing without ``glutInit`` and a GLX context, so a scene file that
imports ``OpenGL.GLUT`` is drawn by a second worker instead: real PyOpenGL and freeglut on
GLX, on an Xvfb display (:mod:`glemu.xvfb`) started when the first such scene comes, with
Mesa's llvmpipe as OSMesa uses. It calls ``glutInit`` once, and for each scene creates a
double-buffered window of the scene's size (a fresh context), calls ``draw()`` in the display
callback and reads the back buffer before swapping. :meth:`MesaRenderer.info_for` says which
renderer drew a file.

For ``glemu bench`` (:mod:`glemu.bench`) both workers also keep benchmark sessions: a scene
set up once in a context of its own, frames drawn and timed on request, its image read at the
end (``bench_start``, ``bench_frames``, ``bench_finish``). glemu's side of the benchmark runs
in a process served by the same loop (:func:`serve`).

Setting ``GLEMU_NO_MESA`` (to anything non-empty) makes the worker behave as if PyOpenGL or
OSMesa were missing, to check that nothing falls back to glemu where Mesa is required.

PyOpenGL and Debian's ``libosmesa6`` (and, for GLUT scenes, ``libglut3.12`` and ``xvfb``) are
needed only here, for tests and the conformance tool.
"""

from __future__ import annotations

import os
import pickle
import struct
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, BinaryIO

import numpy as np

from .scenes import accum_bits, load_scene, resolve_scene, uses_glut
from .xvfb import Xvfb

OSMESA = "OSMesa"  # the platform of the main worker, and of references that name none


class MesaUnavailable(RuntimeError):
    """PyOpenGL or OSMesa is missing, so Mesa cannot draw the reference."""


@dataclass(frozen=True)
class MesaInfo:
    renderer: str
    version: str
    vendor: str
    platform: str = OSMESA  # how the context was made: OSMesa, or freeglut on GLX


def _send(stream: BinaryIO, obj: Any) -> None:
    data = pickle.dumps(obj)
    stream.write(struct.pack("<Q", len(data)) + data)
    stream.flush()


def _receive(stream: BinaryIO) -> Any:
    header = stream.read(8)
    if len(header) < 8:
        raise EOFError("the Mesa worker closed its pipe")
    (size,) = struct.unpack("<Q", header)
    return pickle.loads(stream.read(size))


class Worker:
    """One worker process (``python -m MODULE MODE``, this module by default) and its pipe."""

    def __init__(
        self,
        mode: str,
        env: dict[str, str],
        advice: str,
        module: str = "glemu.reference.mesa",
        renderer: str = "Mesa",  # who draws there, for the messages
    ) -> None:
        env = dict(env, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
        self._advice, self._renderer = advice, renderer
        self._process = subprocess.Popen(
            [sys.executable, "-m", module, mode],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            env=env,
        )
        self.info = MesaInfo(*self.call(("info",)))

    def call(self, request: tuple) -> Any:
        self.submit(request)
        return self.result()

    def submit(self, request: tuple) -> None:
        """Send a request without waiting for its reply (read it with :meth:`result`), so
        that the caller can work while the worker does."""
        assert self._process.stdin is not None
        try:
            _send(self._process.stdin, request)
        except BrokenPipeError as exc:
            self.close()
            raise MesaUnavailable(self._advice) from exc

    def result(self) -> Any:
        """The reply to the request sent last."""
        assert self._process.stdout is not None
        try:
            status, payload = _receive(self._process.stdout)
        except (EOFError, BrokenPipeError) as exc:
            self.close()
            raise MesaUnavailable(self._advice) from exc
        if status == "unavailable":
            self.close()
            raise MesaUnavailable(payload)
        if status == "error":
            raise RuntimeError(f"the scene failed under {self._renderer}:\n{payload}")
        return payload

    def close(self) -> None:
        if self._process.poll() is None:
            try:
                self._process.stdin.close()  # type: ignore[union-attr]
            except BrokenPipeError:
                pass
            self._process.wait(timeout=30)


class MesaRenderer:
    """A worker process that renders scenes with OSMesa, and one with freeglut on Xvfb for
    the scene files that use GLUT, started when first needed; use as a context manager."""

    def __init__(self, *, error_checking: bool = True) -> None:
        # error_checking=False is PyOpenGL's OpenGL.ERROR_CHECKING off: no GLError is raised,
        # errors are read with glGetError (which PyOpenGL decides once, at import).
        env = dict(
            os.environ,
            PYOPENGL_PLATFORM="osmesa",
            PYOPENGL_ERROR_CHECKING="1" if error_checking else "0",
        )
        self._osmesa = Worker("osmesa", env, "the OSMesa worker died; is libosmesa6 installed?")
        self.info = self._osmesa.info
        self._xvfb: Xvfb | None = None
        self._freeglut: Worker | None = None

    def _call(self, request: tuple) -> Any:
        return self._osmesa.call(request)

    def _worker_for(self, path: str | os.PathLike[str]) -> Worker:
        return self._glut_worker() if uses_glut(path) else self._osmesa

    def _glut_worker(self) -> Worker:
        if self._freeglut is None:
            try:
                self._xvfb = Xvfb()
            except RuntimeError as exc:
                raise MesaUnavailable(f"scenes that use GLUT need an X display: {exc}") from exc
            env = dict(self._xvfb.env(), PYOPENGL_PLATFORM="glx")
            advice = "the freeglut worker died; are libglut3.12 and xvfb installed?"
            try:
                self._freeglut = Worker("freeglut", env, advice)
            except BaseException:
                self._xvfb.close()
                self._xvfb = None
                raise
        return self._freeglut

    def info_for(self, path: str | os.PathLike[str]) -> MesaInfo:
        """The renderer that draws the scene file ``path``: OSMesa's, or freeglut's on GLX
        for a scene that uses GLUT."""
        return self._worker_for(path).info

    def render(self, scene: str, width: int, height: int) -> np.ndarray:
        """RGBA uint8 array (height, width, 4), top row first, drawn by Mesa."""
        return self._call(("render", scene, width, height))

    def render_file(self, path: str | os.PathLike[str]) -> np.ndarray:
        """The conformance scene in the file ``path`` drawn by Mesa at its own size, RGBA
        uint8 (HEIGHT, WIDTH, 4), top row first."""
        return self._worker_for(path).call(("render_file", os.fspath(path)))

    def run(self, probe: str, width: int = 16, height: int = 16) -> Any:
        """What the function ``probe`` returns when run on a fresh Mesa context (it must be
        picklable): for comparing errors and state queries, not pixels."""
        return self._call(("run", probe, width, height))

    def bench_worker(self, glut: bool) -> Worker:
        """The worker that benchmarks a scene: freeglut's on Xvfb for one that uses GLUT
        (its requests are :class:`glemu.reference.bench.session.BenchSessions`')."""
        return self._glut_worker() if glut else self._osmesa

    def run_each(
        self, probe: str, arguments: list[tuple], width: int = 16, height: int = 16
    ) -> list[Any]:
        """``probe(GL, *args)`` for each ``args``, each on a fresh Mesa context, in one round
        trip: what they returned, in order."""
        return self._call(("run_each", probe, arguments, width, height))

    def submit_run_each(
        self, probe: str, arguments: list[tuple], width: int = 16, height: int = 16
    ) -> None:
        """:meth:`run_each` without waiting: collect the results with :meth:`collect`."""
        self._osmesa.submit(("run_each", probe, arguments, width, height))

    def collect(self) -> Any:
        """The results of the request :meth:`submit_run_each` sent."""
        return self._osmesa.result()

    def close(self) -> None:
        self._osmesa.close()
        if self._freeglut is not None:
            self._freeglut.close()
        if self._xvfb is not None:
            self._xvfb.close()

    def __enter__(self) -> MesaRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _osmesa_handlers() -> dict[str, Callable[..., Any]]:
    """The OSMesa worker's requests: PyOpenGL on OSMesa (``PYOPENGL_PLATFORM=osmesa``)."""
    from OpenGL import GL, arrays, osmesa

    from .bench.session import BenchSessions

    def scene_run(kind: str, scene: str, width: int, height: int) -> Any:
        result, image = _run(GL, arrays, osmesa, resolve_scene(scene), width, height)
        return image if kind == "render" else result

    def namespaces() -> tuple[Any, Any]:
        from OpenGL import GLU  # only when benchmarking: libGLU is not needed otherwise

        return GLU, None

    bench = BenchSessions(GL, namespaces, lambda w, h, _: _OSMesaSurface(GL, arrays, osmesa, w, h))

    def run_each(probe: str, arguments: list[tuple], width: int, height: int) -> list[Any]:
        function = resolve_scene(probe)
        return [
            _run(GL, arrays, osmesa, lambda gl, a=args: function(gl, *a), width, height)[0]
            for args in arguments
        ]

    return {
        "info": lambda: _mesa_info(GL, arrays, osmesa),
        "run_each": run_each,
        "render_file": lambda path: _render_file(GL, arrays, osmesa, path),
        "render": lambda *args: scene_run("render", *args),
        "run": lambda *args: scene_run("run", *args),
        **bench.handlers(),
    }


def _freeglut_handlers() -> dict[str, Callable[..., Any]]:
    """The freeglut worker's requests: PyOpenGL and freeglut on GLX (``DISPLAY`` set)."""
    from OpenGL import GL, GLUT

    from .bench.session import BenchSessions

    GLUT.glutInit(["glemu-mesa"])
    GLUT.glutSetOption(GLUT.GLUT_ACTION_ON_WINDOW_CLOSE, GLUT.GLUT_ACTION_CONTINUE_EXECUTION)

    def namespaces() -> tuple[Any, Any]:
        from OpenGL import GLU

        return GLU, GLUT

    bench = BenchSessions(GL, namespaces, lambda w, h, _: _GlutSurface(GL, GLUT, w, h))
    return {
        "info": lambda: _freeglut_info(GL, GLUT),
        "render_file": lambda path: _render_glut_file(GL, GLUT, path),
        **bench.handlers(),
    }


def _worker(mode: str) -> None:
    """The Mesa worker: OSMesa's handlers, or freeglut's for ``mode == "freeglut"``."""

    def handlers() -> dict[str, Callable[..., Any]]:
        if os.environ.get("GLEMU_NO_MESA"):
            raise ImportError("GLEMU_NO_MESA is set")
        return _freeglut_handlers() if mode == "freeglut" else _osmesa_handlers()

    platform = "freeglut on GLX" if mode == "freeglut" else "OSMesa"
    serve(handlers, f"PyOpenGL with {platform} is not available")


def serve(make_handlers: Callable[[], dict[str, Callable[..., Any]]], unavailable: str) -> None:
    """A worker's loop: requests on stdin, replies on stdout, each request answered by the
    handler it names. When ``make_handlers`` raises (PyOpenGL missing, libOSMesa.so or
    libglut.so not found) every request is answered "unavailable" with ``unavailable``."""
    requests, replies = sys.stdin.buffer, sys.stdout.buffer
    sys.stdout = sys.stderr  # a scene's prints must not corrupt the pipe
    try:
        handlers = make_handlers()
    except Exception as exc:
        handlers = None
        failure = f"{unavailable}: {exc!r}"
    import traceback

    while True:
        try:
            request = _receive(requests)
        except EOFError:
            return
        if handlers is None:
            _send(replies, ("unavailable", failure))
            continue
        try:
            _send(replies, ("ok", handlers[request[0]](*request[1:])))
        except Exception:
            _send(replies, ("error", traceback.format_exc()))


class _OSMesaSurface:
    """A fresh OSMesa context (RGBA, 24 depth and 8 stencil bits, ``accum_bits`` of
    accumulation buffer) and its buffer, current."""

    def __init__(
        self, GL: Any, arrays: Any, osmesa: Any, width: int, height: int, accum_bits: int = 0
    ) -> None:
        self._GL, self._osmesa, self._size = GL, osmesa, (width, height)
        self._context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, accum_bits, None)
        if not self._context:
            raise RuntimeError("OSMesaCreateContextExt failed")
        self._buffer = arrays.GLubyteArray.zeros((height, width, 4))
        try:
            self.make_current()
        except BaseException:
            self.close()
            raise

    def make_current(self) -> None:
        if not self._osmesa.OSMesaMakeCurrent(
            self._context, self._buffer, self._GL.GL_UNSIGNED_BYTE, *self._size
        ):
            raise RuntimeError("OSMesaMakeCurrent failed")
        _tell_pyopengl("make_current", self._context)

    def read_rgba(self) -> np.ndarray:
        """The image, top row first (OSMesa's buffer holds the bottom row first, as GL
        numbers rows)."""
        return np.ascontiguousarray(np.asarray(self._buffer, dtype=np.uint8)[::-1])

    def close(self) -> None:
        _tell_pyopengl("forget_context", self._context)
        self._osmesa.OSMesaDestroyContext(self._context)


def _tell_pyopengl(event: str, context: Any) -> None:
    """Tell PyOpenGL 4.0 of a context made current or about to be destroyed
    (``OpenGL.dispatch``): it checks errors through each context's GL_KHR_debug callback
    and learns of a switch only when told, so a fresh context left untold would report
    its errors late or never. PyOpenGL 3.1 has one ``glGetError`` checker and no
    ``OpenGL.dispatch``."""
    try:
        from OpenGL import dispatch
    except ImportError:
        return
    getattr(dispatch, event)(context)


def _glut_context() -> Any:
    """The current GLUT window's GLX context, as PyOpenGL's platform reports it."""
    from OpenGL import platform

    return platform.PLATFORM.GetCurrentContext()


def _mesa_info(GL: Any, arrays: Any, osmesa: Any) -> tuple[str, str, str]:
    surface = _OSMesaSurface(GL, arrays, osmesa, 1, 1)
    try:
        return tuple(  # type: ignore[return-value]
            GL.glGetString(name).decode() for name in (GL.GL_RENDERER, GL.GL_VERSION, GL.GL_VENDOR)
        )
    finally:
        surface.close()


def _run(
    GL: Any, arrays: Any, osmesa: Any, scene: Any, width: int, height: int, accum_bits: int = 0
) -> tuple[Any, np.ndarray]:
    """Run ``scene`` on a fresh context: what it returned, and the image it left."""
    surface = _OSMesaSurface(GL, arrays, osmesa, width, height, accum_bits)
    try:
        result = scene(GL)
        GL.glFinish()
        return result, surface.read_rgba()
    finally:
        surface.close()


def _render_file(GL: Any, arrays: Any, osmesa: Any, path: str) -> np.ndarray:
    """A conformance scene file (see glemu.scenes) drawn at its own size."""
    program = load_scene(path)
    size = program.WIDTH, program.HEIGHT
    _, image = _run(GL, arrays, osmesa, lambda _: program.draw(), *size, accum_bits(program))
    return image


# -- the freeglut worker ------------------------------------------------------------------

# The window of every GLUT scene: as OSMesa's buffer, RGBA with 24 depth and 8 stencil bits.
_GLUT_MODE = ("GLUT_RGBA", "GLUT_ALPHA", "GLUT_DOUBLE", "GLUT_DEPTH", "GLUT_STENCIL")
_GLUT_VERSION = 0x01FC  # freeglut_ext.h's glutGet query, which PyOpenGL does not name
_DISPLAY_TIMEOUT = 60.0  # seconds for freeglut to call the display callback


def _open_glut_window(GLUT: Any, width: int, height: int, display: Callable[[], None]) -> int:
    """Create a window of ``width`` x ``height`` (a fresh context, current) and run
    freeglut's events until ``display`` has been called once; the window stays open."""
    mode = 0
    for name in _GLUT_MODE:
        mode |= getattr(GLUT, name)
    GLUT.glutInitDisplayMode(mode)
    GLUT.glutInitWindowPosition(0, 0)
    GLUT.glutInitWindowSize(width, height)
    window = GLUT.glutCreateWindow(b"glemu conform reference")
    _tell_pyopengl("make_current", _glut_context())
    called = []
    GLUT.glutDisplayFunc(lambda: called.append(display()))
    try:
        deadline = time.monotonic() + _DISPLAY_TIMEOUT
        while not called:
            if time.monotonic() > deadline:
                raise RuntimeError("freeglut never called the display callback")
            GLUT.glutMainLoopEvent()
    except BaseException:
        _close_glut_window(GLUT, window)
        raise
    return window


def _close_glut_window(GLUT: Any, window: int) -> None:
    GLUT.glutSetWindow(window)
    _tell_pyopengl("forget_context", _glut_context())
    GLUT.glutDestroyWindow(window)
    GLUT.glutMainLoopEvent()  # let freeglut finish with the window


def _glut_window(GLUT: Any, width: int, height: int, display: Callable[[], None]) -> None:
    """Create a window of ``width`` x ``height`` (a fresh context), run freeglut's events
    until ``display`` has been called once, and destroy the window."""
    _close_glut_window(GLUT, _open_glut_window(GLUT, width, height, display))


def _check_glut_window_size(GLUT: Any, width: int, height: int) -> None:
    size = (GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT))
    if size != (width, height):
        raise RuntimeError(f"freeglut made a {size[0]}x{size[1]} window")


def _read_back_buffer(GL: Any, width: int, height: int) -> np.ndarray:
    """The back buffer, RGBA top row first (GL reads the bottom row first)."""
    GL.glReadBuffer(GL.GL_BACK)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    rows = np.frombuffer(data, np.uint8).reshape(height, width, 4)
    return np.ascontiguousarray(rows[::-1])


class _GlutSurface:
    """A freeglut window of its own (double-buffered, as every GLUT scene's), drawn into
    outside the display callback once freeglut has shown it; read from the back buffer."""

    def __init__(self, GL: Any, GLUT: Any, width: int, height: int) -> None:
        self._GL, self._GLUT, self._size = GL, GLUT, (width, height)
        self._window = _open_glut_window(GLUT, width, height, lambda: None)
        try:
            _check_glut_window_size(GLUT, width, height)
        except BaseException:
            self.close()
            raise

    def make_current(self) -> None:
        self._GLUT.glutSetWindow(self._window)
        _tell_pyopengl("make_current", _glut_context())

    def read_rgba(self) -> np.ndarray:
        self.make_current()
        return _read_back_buffer(self._GL, *self._size)

    def close(self) -> None:
        _close_glut_window(self._GLUT, self._window)


def _freeglut_info(GL: Any, GLUT: Any) -> tuple[str, str, str, str]:
    strings: list[str] = []

    def display() -> None:
        strings.extend(
            GL.glGetString(name).decode() for name in (GL.GL_RENDERER, GL.GL_VERSION, GL.GL_VENDOR)
        )

    _glut_window(GLUT, 1, 1, display)
    version = GLUT.glutGet(_GLUT_VERSION)  # e.g. 30400 for freeglut 3.4.0
    release = f"{version // 10000}.{version // 100 % 100}.{version % 100}"
    return (*strings, f"freeglut {release} on GLX (Xvfb)")  # type: ignore[return-value]


def _render_glut_file(GL: Any, GLUT: Any, path: str) -> np.ndarray:
    """A conformance scene file that uses GLUT, drawn in a freeglut window of its size: the
    back buffer read in the display callback before swapping, top row first."""
    program = load_scene(path)
    width, height = program.WIDTH, program.HEIGHT
    drawn: dict[str, Any] = {}

    def display() -> None:
        # An exception must not escape into freeglut (ctypes would only print it).
        try:
            _check_glut_window_size(GLUT, width, height)
            program.draw()
            GL.glFinish()
            drawn["image"] = _read_back_buffer(GL, width, height)
            GLUT.glutSwapBuffers()
        except Exception as exc:
            drawn["error"] = exc

    _glut_window(GLUT, width, height, display)
    if "error" in drawn:
        raise drawn["error"]
    return drawn["image"]


if __name__ == "__main__":
    _worker(sys.argv[1] if len(sys.argv) > 1 else "osmesa")

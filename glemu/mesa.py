"""Mesa as the reference renderer: scenes drawn by OSMesa (llvmpipe) through PyOpenGL.

This module never renders with glemu. It runs a worker process with
``PYOPENGL_PLATFORM=osmesa`` (PyOpenGL reads the variable once, at import, so the worker
must be a process of its own) and asks it to draw scenes, which come back as RGBA arrays,
top row first, exactly as :meth:`glemu.Context.read_rgba` returns glemu's.

A scene is named ``"package.module:function"``; the function takes one argument, the GL
namespace (``OpenGL.GL`` here, ``glemu.GL`` in glemu) and draws into a fresh context whose
viewport is the whole window. A conformance scene is a file instead (see
:mod:`glemu.scenes`), drawn by :meth:`MesaRenderer.render_file`.

Setting ``GLEMU_NO_MESA`` (to anything non-empty) makes the worker behave as if PyOpenGL or
OSMesa were missing, to check that nothing falls back to glemu where Mesa is required.

PyOpenGL and Debian's ``libosmesa6`` are needed only here, for tests and the conformance
tool.
"""

from __future__ import annotations

import importlib
import os
import pickle
import struct
import subprocess
import sys
from dataclasses import dataclass
from typing import Any, BinaryIO

import numpy as np

from .scenes import load_scene


class MesaUnavailable(RuntimeError):
    """PyOpenGL or OSMesa is missing, so Mesa cannot draw the reference."""


@dataclass(frozen=True)
class MesaInfo:
    renderer: str
    version: str
    vendor: str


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


def resolve_scene(name: str) -> Any:
    """The function that ``"package.module:function"`` names."""
    module_name, _, function_name = name.partition(":")
    return getattr(importlib.import_module(module_name), function_name)


class MesaRenderer:
    """A worker process that renders scenes with OSMesa; use as a context manager."""

    def __init__(self) -> None:
        env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
        env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
        self._process = subprocess.Popen(
            [sys.executable, "-m", "glemu.mesa"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            env=env,
        )
        reply = self._call(("info",))
        self.info = MesaInfo(*reply)

    def _call(self, request: tuple) -> Any:
        assert self._process.stdin is not None and self._process.stdout is not None
        try:
            _send(self._process.stdin, request)
            status, payload = _receive(self._process.stdout)
        except (EOFError, BrokenPipeError) as exc:
            self.close()
            raise MesaUnavailable("the OSMesa worker died; is libosmesa6 installed?") from exc
        if status == "unavailable":
            self.close()
            raise MesaUnavailable(payload)
        if status == "error":
            raise RuntimeError(f"the scene failed under Mesa:\n{payload}")
        return payload

    def render(self, scene: str, width: int, height: int) -> np.ndarray:
        """RGBA uint8 array (height, width, 4), top row first, drawn by Mesa."""
        return self._call(("render", scene, width, height))

    def render_file(self, path: str | os.PathLike[str]) -> np.ndarray:
        """The conformance scene in the file ``path`` drawn by Mesa at its own size, RGBA
        uint8 (HEIGHT, WIDTH, 4), top row first."""
        return self._call(("render_file", os.fspath(path)))

    def run(self, probe: str, width: int = 16, height: int = 16) -> Any:
        """What the function ``probe`` returns when run on a fresh Mesa context (it must be
        picklable): for comparing errors and state queries, not pixels."""
        return self._call(("run", probe, width, height))

    def close(self) -> None:
        if self._process.poll() is None:
            self._process.stdin.close()  # type: ignore[union-attr]
            self._process.wait(timeout=30)

    def __enter__(self) -> MesaRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _worker() -> None:
    """The worker's loop: requests on stdin, replies on stdout."""
    requests, replies = sys.stdin.buffer, sys.stdout.buffer
    sys.stdout = sys.stderr  # a scene's prints must not corrupt the pipe
    try:
        if os.environ.get("GLEMU_NO_MESA"):
            raise ImportError("GLEMU_NO_MESA is set")
        from OpenGL import GL, arrays, osmesa
    except Exception as exc:  # PyOpenGL missing, or libOSMesa.so not found
        GL = None
        failure = f"PyOpenGL with OSMesa is not available: {exc!r}"
    import traceback

    while True:
        try:
            request = _receive(requests)
        except EOFError:
            return
        if GL is None:
            _send(replies, ("unavailable", failure))
            continue
        try:
            if request[0] == "info":
                payload = _mesa_info(GL, arrays, osmesa)
            elif request[0] == "render_file":
                payload = _render_file(GL, arrays, osmesa, request[1])
            else:
                kind, scene, width, height = request
                result, image = _run(GL, arrays, osmesa, resolve_scene(scene), width, height)
                payload = image if kind == "render" else result
            _send(replies, ("ok", payload))
        except Exception:
            _send(replies, ("error", traceback.format_exc()))


def _make_current(GL: Any, arrays: Any, osmesa: Any, width: int, height: int) -> tuple:
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    if not context:
        raise RuntimeError("OSMesaCreateContextExt failed")
    buffer = arrays.GLubyteArray.zeros((height, width, 4))
    if not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, width, height):
        raise RuntimeError("OSMesaMakeCurrent failed")
    return context, buffer


def _mesa_info(GL: Any, arrays: Any, osmesa: Any) -> tuple[str, str, str]:
    context, _ = _make_current(GL, arrays, osmesa, 1, 1)
    try:
        return tuple(  # type: ignore[return-value]
            GL.glGetString(name).decode() for name in (GL.GL_RENDERER, GL.GL_VERSION, GL.GL_VENDOR)
        )
    finally:
        osmesa.OSMesaDestroyContext(context)


def _run(
    GL: Any, arrays: Any, osmesa: Any, scene: Any, width: int, height: int
) -> tuple[Any, np.ndarray]:
    """Run ``scene`` on a fresh context: what it returned, and the image it left."""
    context, buffer = _make_current(GL, arrays, osmesa, width, height)
    try:
        result = scene(GL)
        GL.glFinish()
        # OSMesa's buffer holds the bottom row first, as GL numbers rows.
        return result, np.ascontiguousarray(np.asarray(buffer, dtype=np.uint8)[::-1])
    finally:
        osmesa.OSMesaDestroyContext(context)


def _render_file(GL: Any, arrays: Any, osmesa: Any, path: str) -> np.ndarray:
    """A conformance scene file (see glemu.scenes) drawn at its own size."""
    program = load_scene(path)
    _, image = _run(GL, arrays, osmesa, lambda _: program.draw(), program.WIDTH, program.HEIGHT)
    return image


if __name__ == "__main__":
    _worker()

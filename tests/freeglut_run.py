"""Run a program under real PyOpenGL + freeglut (on Mesa) and save one frame: the reference
``glemu run`` is compared with.

    DISPLAY=... python3 tests/freeglut_run.py [--keys EVENTS] OUT.png FRAME PROGRAM.py [ARGS...]

The frame is read from the buffer being finished when the FRAME-th frame ends, exactly as
``glemu run`` counts frames: the back buffer at ``glutSwapBuffers`` in a double-buffered
window, the front one at ``glFlush``/``glFinish`` in a single-buffered one. The process then
exits at once (status 0); the renderer it drew with goes to stderr. PyOpenGL's modules are
wrapped as the program imports them, so that what it sets before (``OpenGL.ERROR_CHECKING``)
is read as it would be without this script. ``--keys`` takes ``glemu run``'s events (keys and
mouse events) and delivers them as ``glemu run`` does: one after each frame, the next one at
the next pass of the main loop (a zero timer) when the one before posted no redisplay; each
calls the program's own callbacks, which are recorded as it registers them.
"""

from __future__ import annotations

import importlib.abc
import importlib.util
import os
import runpy
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

import numpy as np
from PIL import Image


class AfterImport(importlib.abc.MetaPathFinder):
    """Calls ``patch(module)`` when the named module has been imported, before the
    importer binds anything from it."""

    def __init__(self, patches: dict[str, Callable[[ModuleType], None]]) -> None:
        self.patches = patches

    def find_spec(self, name, path=None, target=None):
        if name not in self.patches:
            return None
        sys.meta_path.remove(self)  # the real module's spec
        try:
            spec = importlib.util.find_spec(name)
        finally:
            sys.meta_path.insert(0, self)
        run = spec.loader.exec_module
        patch = self.patches.pop(name)

        def exec_module(module: ModuleType) -> None:
            run(module)
            patch(module)

        spec.loader.exec_module = exec_module
        return spec


class Events:
    """Scripted events delivered to the program's GLUT callbacks between frames."""

    # The callbacks the events call, named as glemu's GLUT names them; glutPostRedisplay
    # is watched too.
    DELIVERED = ("keyboard", "keyboard_up", "special", "special_up", "mouse", "motion")
    DELIVERED += ("passive_motion",)

    def __init__(self, events: list) -> None:
        self.events = events
        self.callbacks: dict[str, Callable] = {}
        self.buttons: set[int] = set()
        self.posted = False
        self.glut: ModuleType | None = None

    def patch(self, glut: ModuleType) -> None:
        from glemu.GLUT._api import WINDOW_CALLBACKS

        self.glut = glut
        registrars = {f: n for f, n in WINDOW_CALLBACKS.items() if n in self.DELIVERED}
        for registrar, name in {**registrars, "glutPostRedisplay": None}.items():
            setattr(glut, registrar, self._recording(getattr(glut, registrar), name))

    def _recording(self, register: Callable, name: str | None) -> Callable:
        def recorded(*args):
            if name is None:
                self.posted = True
            else:
                self.callbacks[name] = args[0]
            return register(*args)

        return recorded

    def frame_ended(self) -> None:
        self.posted = False
        if self.events:
            self.glut.glutTimerFunc(0, self.deliver, 0)

    def _call(self, name: str, *args) -> None:
        if self.callbacks.get(name) is not None:
            self.callbacks[name](*args)

    def deliver(self, _value: int) -> None:
        event = self.events.pop(0)
        if event is not None and hasattr(event, "states"):  # a glemu.GLUT.MouseEvent
            if event.button is None:
                self._call("motion" if self.buttons else "passive_motion", event.x, event.y)
            for state in event.states:
                (self.buttons.add if state == 0 else self.buttons.discard)(event.button)
                self._call("mouse", event.button, state, event.x, event.y)
        elif event is not None and event.key is not None:
            self._call("keyboard", event.key, 0, 0)
            self._call("keyboard_up", event.key, 0, 0)
        elif event is not None:
            self._call("special", event.special, 0, 0)
            self._call("special_up", event.special, 0, 0)
        if self.events and not self.posted:
            self.glut.glutTimerFunc(0, self.deliver, 0)


def main() -> None:
    arguments = sys.argv[1:]
    events = Events([])
    if arguments[0] == "--keys":
        from glemu.cli.run import parse_keys

        events = Events(parse_keys(arguments[1]))
        arguments = arguments[2:]
    out, wanted, program, *args = arguments
    wanted = int(wanted)
    count = 0

    def capture(buffer: int) -> None:
        import OpenGL.GL as gl  # imported by the program by now
        import OpenGL.GLUT as glut

        width = glut.glutGet(glut.GLUT_WINDOW_WIDTH)
        height = glut.glutGet(glut.GLUT_WINDOW_HEIGHT)
        gl.glReadBuffer(buffer)
        gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
        data = gl.glReadPixels(0, 0, width, height, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
        image = np.frombuffer(data, np.uint8).reshape(height, width, 3)[::-1]
        Image.fromarray(image).save(out)
        renderer = gl.glGetString(gl.GL_RENDERER).decode()
        print(f"freeglut frame {wanted} by {renderer}", file=sys.stderr)
        sys.stderr.flush()
        os._exit(0)

    def frame_ended(buffer: int) -> None:
        nonlocal count
        count += 1
        if count == wanted:
            capture(buffer)
        events.frame_ended()

    def patch_glut(glut: ModuleType) -> None:
        swap = glut.glutSwapBuffers

        def glutSwapBuffers() -> None:  # noqa: N802
            if glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER):
                frame_ended(0x0405)  # GL_BACK
            swap()

        glut.glutSwapBuffers = glutSwapBuffers
        events.patch(glut)

    def patch_gl(gl: ModuleType) -> None:
        def at_flush(command):
            def flushed() -> None:
                import OpenGL.GLUT as glut

                command()
                if not glut.glutGet(glut.GLUT_WINDOW_DOUBLEBUFFER):
                    frame_ended(gl.GL_FRONT)

            return flushed

        gl.glFlush, gl.glFinish = at_flush(gl.glFlush), at_flush(gl.glFinish)

    patches = {"OpenGL.GLUT": patch_glut, "OpenGL.GL": patch_gl}
    for name in [name for name in patches if name in sys.modules]:  # imported by a prelude
        patches.pop(name)(sys.modules[name])
    sys.meta_path.insert(0, AfterImport(patches))
    sys.argv = [program, *args]
    sys.path.insert(0, str(Path(program).resolve().parent))
    runpy.run_path(program, run_name="__main__")
    print(f"the program ended before frame {wanted}", file=sys.stderr)
    sys.exit(1)


if __name__ == "__main__":
    main()

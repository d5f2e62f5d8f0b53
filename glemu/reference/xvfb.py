"""A virtual X display (Debian's xvfb) for running real freeglut with Mesa's llvmpipe.

freeglut needs a window, hence a display. The tests, and ``glemu conform`` for the scenes
that use GLUT (:mod:`glemu.reference.mesa`), start an Xvfb of their own and give its environment to
the reference processes: Mesa's software GL (llvmpipe, as OSMesa uses) through PyOpenGL's
GLX platform. Debian's ``xvfb`` is needed only for those.
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import time

SCREEN = "1280x1024x24"  # glemu.GLUT reports this screen size too


class Xvfb:
    """An Xvfb server on a free display number; use as a context manager."""

    def __init__(self) -> None:
        if shutil.which("Xvfb") is None:
            raise RuntimeError("Xvfb is missing: apt-get install -y xvfb (.ci/run does)")
        # The server picks the number (-displayfd), taking the first whose lock it can
        # create: several processes starting one at once (pytest-xdist's workers, the
        # corpus's programs, other users' tests) each get their own. Choosing by the lock
        # files here and starting the server afterwards let two take the same number; the
        # one whose server failed then waited for the other's socket and used its display.
        ready, writer = os.pipe()
        try:
            self._process = subprocess.Popen(
                ["Xvfb", "-displayfd", str(writer), "-screen", "0", SCREEN, "-nolisten", "tcp"],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                pass_fds=(writer,),
            )
        finally:
            os.close(writer)
        try:
            number = self._display_number(ready)
        finally:
            os.close(ready)
        if number is None:
            self.close()
            raise RuntimeError("Xvfb did not start")
        self.display = f":{number}"

    def _display_number(self, ready: int) -> str | None:
        """The number the server writes once it accepts connections (None: it ended, or
        took more than 10 s)."""
        text = b""
        deadline = time.monotonic() + 10
        while not text.endswith(b"\n"):
            wait = deadline - time.monotonic()
            if wait <= 0 or not select.select([ready], [], [], wait)[0]:
                return None
            chunk = os.read(ready, 16)
            if not chunk:  # the server ended without a number
                return None
            text += chunk
        return text.decode().strip() or None

    def env(self) -> dict[str, str]:
        """The environment of a process that draws with real freeglut on this display."""
        env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
        env.update(DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE="1", GALLIUM_DRIVER="llvmpipe")
        return env

    def close(self) -> None:
        if self._process.poll() is None:
            self._process.terminate()
            self._process.wait(timeout=10)

    def __enter__(self) -> Xvfb:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

"""A virtual X display (Debian's xvfb) for running real freeglut with Mesa's llvmpipe.

freeglut needs a window, hence a display. The tests, and ``glemu conform`` for the scenes
that use GLUT (:mod:`glemu.reference.mesa`), start an Xvfb of their own and give its environment to
the reference processes: Mesa's software GL (llvmpipe, as OSMesa uses) through PyOpenGL's
GLX platform. Debian's ``xvfb`` is needed only for those.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

SCREEN = "1280x1024x24"  # glemu.GLUT reports this screen size too


class Xvfb:
    """An Xvfb server on a free display number; use as a context manager."""

    def __init__(self) -> None:
        if shutil.which("Xvfb") is None:
            raise RuntimeError("Xvfb is missing: apt-get install -y xvfb (.ci/run does)")
        for number in range(90, 200):
            if not Path(f"/tmp/.X{number}-lock").exists():
                break
        self.display = f":{number}"
        self._process = subprocess.Popen(
            ["Xvfb", self.display, "-screen", "0", SCREEN, "-nolisten", "tcp"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        socket = Path(f"/tmp/.X11-unix/X{number}")
        deadline = time.monotonic() + 10
        while not socket.exists():
            if self._process.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise RuntimeError(f"Xvfb did not start on {self.display}")
            time.sleep(0.05)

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

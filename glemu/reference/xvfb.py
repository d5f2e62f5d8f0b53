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
        # Several processes may start one at once (pytest-xdist's workers, other users'
        # tests): two can find the same number free. The server that comes second exits
        # (the lock is taken); it must not take the first one's socket for its own, so a
        # server is ours once its socket is there *and* the lock file holds its pid.
        for number in range(90, 200):
            if Path(f"/tmp/.X{number}-lock").exists():
                continue
            self._process = subprocess.Popen(
                ["Xvfb", f":{number}", "-screen", "0", SCREEN, "-nolisten", "tcp"],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            started = self._started(number)
            if started:
                self.display = f":{number}"
                return
            self.close()
            if started is None:
                raise RuntimeError(f"Xvfb did not start on :{number} within 10 s")
            # another server has this number: the next one
        raise RuntimeError("Xvfb did not start on any display from :90 to :199")

    def _started(self, number: int) -> bool | None:
        """True once this server accepts connections on ``number``; False when it ended
        (the number is another server's); None after 10 s of neither."""
        socket, lock = Path(f"/tmp/.X11-unix/X{number}"), Path(f"/tmp/.X{number}-lock")
        deadline = time.monotonic() + 10
        while self._process.poll() is None and time.monotonic() < deadline:
            if socket.exists():
                try:
                    if int(lock.read_text().strip()) == self._process.pid:
                        return True
                except (OSError, ValueError):  # not written yet
                    pass
            time.sleep(0.05)
        return False if self._process.poll() is not None else None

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

"""GLUT's state and main loop, offscreen: windows are glemu contexts, time is program time.

A window is a :class:`glemu.Context` of the window's size with GLUT's bookkeeping (title,
position, display mode, callbacks, pending work). The main loop follows freeglut 3.4's
``glutMainLoop``: each pass runs the due timers, then each window's pending work (the first
reshape, visibility, display when posted), then the idle callback; with nothing to do it
would sleep until the next timer, and here it moves program time forward instead.

*Program time* is what ``glutGet(GLUT_ELAPSED_TIME)`` reports: milliseconds of
``time.monotonic()`` since ``glutInit`` plus the waits that were skipped.

Frames end at ``glutSwapBuffers`` in a double-buffered window and at ``glFlush``/``glFinish``
in a single-buffered one (:func:`end_frame`). What happens then is the :class:`Policy`'s
business (``glemu run`` sets one): it sees each frame, may deliver scripted key events
between frames, and stops the program (:class:`ProgramStopped`) after the last frame it
wants or when the program goes on too long in program time without ending one.
"""

from __future__ import annotations

import heapq
import itertools
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..core.context import Context, release_current
from ..core.errors import GLUTError
from . import constants as C

SCREEN_SIZE = (1280, 1024)  # what glutGet(GLUT_SCREEN_WIDTH/HEIGHT) reports
SCREEN_MM = (339, 271)  # the same at 96 dpi
FREEGLUT_VERSION = 30400  # glutGet(GLUT_VERSION): freeglut 3.4.0
GLUT_VERSION = 0x01FC  # freeglut_ext.h; PyOpenGL does not export it


class ProgramStopped(BaseException):  # noqa: N818 - a stop, not an error of the program
    """Raised out of the program to stop it (a BaseException, so that the program's own
    ``except Exception`` does not swallow it). ``status`` is the exit status ``glemu run``
    gives; ``message`` says why, for the user."""

    def __init__(self, message: str, status: int) -> None:
        super().__init__(message)
        self.message = message
        self.status = status


@dataclass(frozen=True)
class KeyEvent:
    """A scripted key press: an ASCII key for the keyboard callbacks (``key`` is bytes) or
    a GLUT_KEY_* code for the special callbacks (``special``)."""

    key: bytes | None = None
    special: int | None = None


@dataclass(frozen=True)
class MouseEvent:
    """A scripted mouse event at window coordinates (x right and y down from the top left
    corner, as GLUT gives them): ``button`` (GLUT_LEFT_BUTTON, ...) going through ``states``
    (GLUT_DOWN, GLUT_UP, or both for a click), or with ``button`` None a motion (the motion
    callback while a button is down, else the passive one)."""

    x: int
    y: int
    button: int | None = None
    states: tuple[int, ...] = ()


@dataclass
class Policy:
    """What a headless run does with frames.

    ``frames``: stop (status 0) once this many frames have ended; None runs on.
    ``on_frame(window, number)`` is called at the end of each frame (numbered from 1),
    with the window's context current. ``keys``: one event (key or mouse) delivered after
    each frame.
    ``max_frame_time``: seconds of program time a frame may take before the program is
    stopped as looping without ending frames (each pass of the main loop counts at least
    a millisecond, so a busy idle callback is caught as well).
    """

    frames: int | None = None
    on_frame: Callable[[Window, int], None] | None = None
    keys: list[KeyEvent | MouseEvent | None] = field(default_factory=list)
    max_frame_time: float = 30.0


@dataclass
class Window:
    id: int
    title: str
    context: Context
    x: int
    y: int
    display_mode: int
    parent: int = 0
    callbacks: dict[str, Callable[..., Any] | None] = field(default_factory=dict)
    redisplay: bool = True  # an Expose follows the first map, as on X11
    reshape_pending: bool = True
    mapped: bool = False
    cursor: int = C.GLUT_CURSOR_INHERIT
    data: Any = None

    @property
    def width(self) -> int:
        return self.context.framebuffer.width

    @property
    def height(self) -> int:
        return self.context.framebuffer.height

    @property
    def double_buffered(self) -> bool:
        return bool(self.display_mode & C.GLUT_DOUBLE)


@dataclass
class Menu:
    id: int
    callback: Callable[[int], Any] | None
    entries: list[tuple[str, int, bool]] = field(default_factory=list)  # label, value, submenu


class Session:
    """All of GLUT's state in one process (freeglut's fgState and fgStructure)."""

    def __init__(self) -> None:
        self.policy = Policy()
        self.size_override: tuple[int, int] | None = None
        self.reset()

    def reset(self) -> None:
        self.initialized = False
        self.program_name = ""  # glutInit's argv[0], which freeglut's warnings name
        self.start = 0.0
        self.skipped_ms = 0.0
        self.init_size = (300, 300)
        self.init_position = (-1, -1)
        self.init_mode = C.GLUT_RGBA | C.GLUT_SINGLE | C.GLUT_DEPTH
        self.windows: dict[int, Window] = {}
        self.window_ids = itertools.count(1)
        self.current: Window | None = None
        self.idle: Callable[[], Any] | None = None
        self.timers: list[tuple[float, int, Callable[[int], Any], int]] = []
        self.timer_order = itertools.count()
        self.menus: dict[int, Menu] = {}
        self.menu_ids = itertools.count(1)
        self.current_menu: Menu | None = None
        self.menu_status: Callable[..., Any] | None = None
        self.options: dict[int, int] = {C.GLUT_ACTION_ON_WINDOW_CLOSE: C.GLUT_ACTION_EXIT}
        self.running = False
        self.frames = 0
        self.frame_started_ms = 0.0
        self.passes_since_frame = 0
        self.key_due = False
        self.keys: list[KeyEvent | MouseEvent | None] = []
        self.buttons_down: set[int] = set()  # the scripted mouse buttons held
        self.focus: Window | None = None

    # -- time ---------------------------------------------------------------------------

    def now_ms(self) -> float:
        """Program time in milliseconds since glutInit."""
        return (time.monotonic() - self.start) * 1000.0 + self.skipped_ms

    # -- checks -------------------------------------------------------------------------

    def require_init(self, name: str) -> None:
        if not self.initialized:
            raise GLUTError(f"Function <{name}> called without first calling 'glutInit'.")

    def warning(self, message: str) -> None:
        """freeglut's fgWarning, as Debian's freeglut prints it (on stderr; the program goes
        on): ``freeglut (PROGRAM): MESSAGE``, then the blank line its messages end with."""
        name = f"({self.program_name}): " if self.program_name else ""
        print(f"freeglut {name}{message}\n", file=sys.stderr)

    def require_window(self, name: str) -> Window:
        self.require_init(name)
        if self.current is None:
            raise GLUTError(f"Function <{name}> called with no current window defined.")
        return self.current

    # -- windows ------------------------------------------------------------------------

    def create_window(self, title: str, parent: int = 0, geometry: tuple | None = None) -> int:
        x, y, width, height = geometry or (*self.init_position, *self.init_size)
        if self.size_override is not None:
            width, height = self.size_override
        window = Window(
            id=next(self.window_ids),
            title=title,
            context=Context(
                max(1, width),
                max(1, height),
                depth_buffer=bool(self.init_mode & C.GLUT_DEPTH),
                stencil_bits=8 if self.init_mode & C.GLUT_STENCIL else 0,
                double_buffer=bool(self.init_mode & C.GLUT_DOUBLE),
                # freeglut on Xvfb's llvmpipe finds no visual with one and exits; a
                # program asking for it wants one
                accum_bits=16 if self.init_mode & C.GLUT_ACCUM else 0,
            ),
            x=max(x, 0),
            y=max(y, 0),
            display_mode=self.init_mode,
            parent=parent,
        )
        self.windows[window.id] = window
        if not window.double_buffered:
            # A single-buffered GLUT program's frame ends when it flushes its window.
            window.context.on_flush = lambda: self.end_frame(window)
        if self.focus is None:
            self.focus = window
        self.make_current(window)
        return window.id

    def make_current(self, window: Window) -> None:
        self.current = window
        window.context.make_current()

    def destroy_window(self, window: Window) -> None:
        for child in [w for w in self.windows.values() if w.parent == window.id]:
            self.destroy_window(child)
        self.windows.pop(window.id, None)
        if self.current is window:
            self.current = None
            release_current()
        if self.focus is window:
            self.focus = next(iter(self.windows.values()), None)

    # -- frames -------------------------------------------------------------------------

    def end_frame(self, window: Window) -> None:
        """A frame of ``window`` is complete: show it to the policy, and stop the program
        when it was the last one wanted."""
        self.frames += 1
        self.frame_started_ms = self.now_ms()
        self.passes_since_frame = 0
        self.key_due = True
        self.focus = window
        policy = self.policy
        if policy.on_frame is not None:
            policy.on_frame(window, self.frames)
        if policy.frames is not None and self.frames >= policy.frames:
            raise ProgramStopped(f"stopped after frame {self.frames}", 0)

    # -- the main loop ------------------------------------------------------------------

    def call(self, window: Window, name: str, *args: Any) -> bool:
        """Run ``window``'s callback ``name`` with the window current; False if unset."""
        callback = window.callbacks.get(name)
        if callback is None:
            return False
        self.make_current(window)
        callback(*args)
        return True

    def main_loop(self) -> None:
        self.require_init("glutMainLoop")
        for window in self.windows.values():
            if window.callbacks.get("display") is None:
                raise GLUTError(f"No display callback registered for window {window.id}")
        self.keys = list(self.policy.keys)
        self.frame_started_ms = self.now_ms()
        self.running = True
        while self.running:
            self.loop_event()
            if not self.windows or not self.running:
                break
            if self.idle is not None:
                self.idle()
            else:
                self.wait_for_events()
        self.running = False
        if self.options.get(C.GLUT_ACTION_ON_WINDOW_CLOSE) == C.GLUT_ACTION_EXIT:
            raise SystemExit(0)  # freeglut calls exit(0) when the loop ends

    def loop_event(self) -> None:
        """One pass: scripted input, due timers, each window's pending work."""
        self.check_frame_limit()
        if self.key_due and self.keys:
            self.deliver_key()
        now = self.now_ms()
        while self.timers and self.timers[0][0] <= now:
            _, _, callback, value = heapq.heappop(self.timers)
            callback(value)
        for window in list(self.windows.values()):
            if window.id in self.windows:
                self.process_work(window)

    def process_work(self, window: Window) -> None:
        if window.reshape_pending:
            window.reshape_pending = False
            if not self.call(window, "reshape", window.width, window.height):
                self.make_current(window)
                from .. import GL

                GL.glViewport(0, 0, window.width, window.height)
        if not window.mapped:
            window.mapped = True
            self.call(window, "visibility", C.GLUT_VISIBLE)
            self.call(window, "window_status", C.GLUT_FULLY_RETAINED)
        if window.redisplay and window.callbacks.get("display") is not None:
            window.redisplay = False
            self.call(window, "display")

    def wait_for_events(self) -> None:
        """Nothing is running: what a real loop would sleep for happens at once."""
        if any(w.redisplay for w in self.windows.values()):
            return
        if self.keys:
            self.key_due = True
            return
        if self.timers:
            wait = self.timers[0][0] - self.now_ms()
            if wait > 0:
                self.skipped_ms += wait
            return
        wanted = self.policy.frames
        if wanted is None or self.frames < wanted:
            raise ProgramStopped(
                f"the program waits for input that will never come, after {self.frames} "
                f"frame(s)" + (f" of the {wanted} asked for" if wanted else ""),
                1,
            )

    def check_frame_limit(self) -> None:
        self.passes_since_frame += 1
        spent = max(self.now_ms() - self.frame_started_ms, float(self.passes_since_frame))
        if spent > self.policy.max_frame_time * 1000.0:
            raise ProgramStopped(
                f"frame {self.frames + 1} did not end within {self.policy.max_frame_time:g} s "
                "of program time: the program loops without calling glutSwapBuffers "
                "(or glFlush/glFinish in a single-buffered window)",
                1,
            )

    def deliver_key(self) -> None:
        self.key_due = False
        event = self.keys.pop(0)
        window = self.focus if self.focus is not None and self.focus.id in self.windows else None
        if event is None or window is None:
            return
        if isinstance(event, MouseEvent):
            if event.button is None:
                motion = "motion" if self.buttons_down else "passive_motion"
                self.call(window, motion, event.x, event.y)
            for state in event.states:
                if state == C.GLUT_DOWN:
                    self.buttons_down.add(event.button)
                else:
                    self.buttons_down.discard(event.button)
                self.call(window, "mouse", event.button, state, event.x, event.y)
        elif event.key is not None:
            self.call(window, "keyboard", event.key, 0, 0)
            self.call(window, "keyboard_up", event.key, 0, 0)
        else:
            self.call(window, "special", event.special, 0, 0)
            self.call(window, "special_up", event.special, 0, 0)


SESSION = Session()

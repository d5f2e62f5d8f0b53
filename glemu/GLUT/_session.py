"""GLUT's state and main loop: windows are glemu contexts, offscreen or on the desktop.

A window is a :class:`glemu.Context` of the window's size with GLUT's bookkeeping (title,
position, display mode, callbacks, pending work). The main loop follows freeglut 3.4's
``glutMainLoop``: each pass runs the due timers, then each window's pending work (the first
reshape, visibility, display when posted), then the idle callback; with nothing to do it
would sleep until the next timer, and offscreen it moves program time forward instead.

*Program time* is what ``glutGet(GLUT_ELAPSED_TIME)`` reports: milliseconds of
``time.monotonic()`` since ``glutInit`` plus the waits that were skipped.

On the desktop (:attr:`Session.desktop`, :mod:`._desktop`: ``glemu run --window``,
``GLEMU_WINDOW=1``) time is wall time and nothing is skipped: each pass first delivers the
window system's events (:mod:`._x11_input`), the wait sleeps until an event or the next
timer, each frame is shown as it ends, and the program runs until its windows are closed.

Frames end at ``glutSwapBuffers`` in a double-buffered window and at ``glFlush``/``glFinish``
in a single-buffered one (:func:`end_frame`). What happens then is the :class:`Policy`'s
business (``glemu run`` sets one): it sees each frame, may deliver scripted key events
between frames, and stops the program (:class:`ProgramStopped`) after the last frame it
wants or when the program goes on too long in program time without ending one.
"""

from __future__ import annotations

import heapq
import itertools
import os
import sys
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..core.context import Context, release_current
from ..core.errors import GLUTError
from . import _x11_input
from . import constants as C
from ._desktop import DesktopUnavailable, open_desktop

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
    menus: dict[int, int] = field(default_factory=dict)  # button -> menu id (glutAttachMenu)
    ignore_key_repeat: bool = False  # glutIgnoreKeyRepeat
    # On the desktop: whether freeglut would draw the window (its State.Visible), the
    # pointer's last position in it, the geometry its callbacks were last told (x, y,
    # width, height: freeglut's State, zero before the first configure), whether an
    # auto-repeated key is being skipped, and when its last frames ended (for --fps).
    visible: bool = True
    pointer: tuple[int, int] = (0, 0)
    told: tuple[int, int, int, int] = (0, 0, 0, 0)
    key_repeating: bool = False
    key_texts: dict[int, str] = field(default_factory=dict)  # Tk's text of each key pressed
    frame_ends: deque = field(default_factory=lambda: deque(maxlen=120))
    rate_shown: float = 0.0  # when the title last showed the frame rate
    full_screen: bool = False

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
        self.key_repeat = C.GLUT_KEY_REPEAT_ON  # glutSetKeyRepeat's
        self.modifiers: int | None = None  # glutGetModifiers' inside an input callback
        self.active_menu: tuple[Window, int] | None = None  # a menu open: its window, button
        if getattr(self, "desktop", None) is not None:
            self.desktop.destroy()
        self.desktop: Any = None  # the _desktop.Desktop the windows are shown on
        self.want_desktop = os.environ.get("GLEMU_WINDOW") == "1"
        self.show_rate = False  # the frame rate in each window's title (glemu run --fps)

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
        desktop = self.ensure_desktop()
        if desktop is not None:
            # its configure event and the window system's status events stand for the
            # first reshape and the map
            window.reshape_pending, window.mapped = False, True
            placed = parent != 0 or min(x, y) >= 0
            desktop.open(
                window.id,
                title,
                (window.x, window.y, window.width, window.height),
                parent=parent,
                placed=placed,
            )
        self.make_current(window)
        return window.id

    def ensure_desktop(self) -> Any:
        """The desktop the windows are shown on, opened at the first window when
        GLEMU_WINDOW=1 asks for it; None offscreen."""
        if self.desktop is None and self.want_desktop:
            try:
                self.desktop = open_desktop()
            except DesktopUnavailable as exc:
                raise GLUTError(f"GLEMU_WINDOW=1: {exc}") from None
        return self.desktop

    def make_current(self, window: Window) -> None:
        self.current = window
        window.context.make_current()

    def destroy_window(self, window: Window) -> None:
        """freeglut's fgDestroyWindow: the children first, then the window's close
        callback (glutCloseFunc), with the window current, then the window."""
        for child in [w for w in self.windows.values() if w.parent == window.id]:
            self.destroy_window(child)
        current = self.current
        if window.callbacks.get("close") is not None:
            self.call(window, "close")
            if current is not None and current.id in self.windows and current is not window:
                self.make_current(current)
        if self.active_menu is not None and self.active_menu[0] is window:
            self.menu_closed()
        self.windows.pop(window.id, None)
        if self.desktop is not None:
            self.desktop.close(window.id)
        if self.current is window:
            self.current = None
            release_current()
        if self.focus is window:
            self.focus = next(iter(self.windows.values()), None)

    def close_window(self, window: Window) -> None:
        """The window manager closed the window: freeglut destroys it, then does what
        GLUT_ACTION_ON_WINDOW_CLOSE says."""
        self.destroy_window(window)
        action = self.options.get(C.GLUT_ACTION_ON_WINDOW_CLOSE)
        if action == C.GLUT_ACTION_EXIT:
            self.deinitialize()  # the other windows' close callbacks, then exit(0)
            raise SystemExit(0)
        if action == C.GLUT_ACTION_GLUTMAINLOOP_RETURNS:
            self.running = False

    # -- frames -------------------------------------------------------------------------

    def end_frame(self, window: Window) -> None:
        """A frame of ``window`` is complete: show it to the policy, and stop the program
        when it was the last one wanted."""
        self.frames += 1
        self.frame_started_ms = self.now_ms()
        self.passes_since_frame = 0
        self.key_due = True
        self.focus = window
        if self.desktop is not None and window.id in self.desktop.surfaces:
            self.desktop.show(window.id, window.context.shown())
            if self.show_rate:
                self.show_frame_rate(window)
        policy = self.policy
        if policy.on_frame is not None:
            policy.on_frame(window, self.frames)
        if policy.frames is not None and self.frames >= policy.frames:
            raise ProgramStopped(f"stopped after frame {self.frames}", 0)

    def show_frame_rate(self, window: Window) -> None:
        """The window's frames per second over its last frames, in its title, at most
        every half second."""
        ends = window.frame_ends
        ends.append(time.monotonic())
        if len(ends) > 1 and (len(ends) == 2 or ends[-1] - window.rate_shown > 0.5):
            rate = (len(ends) - 1) / max(ends[-1] - ends[0], 1e-6)
            self.desktop.show_frame_rate(window.id, rate)
            window.rate_shown = ends[-1]

    # -- the main loop ------------------------------------------------------------------

    def call(self, window: Window, name: str, *args: Any) -> bool:
        """Run ``window``'s callback ``name`` with the window current; False if unset."""
        callback = window.callbacks.get(name)
        if callback is None:
            return False
        self.make_current(window)
        callback(*args)
        return True

    def call_with_modifiers(self, window: Window, name: str, active: int, *args: Any) -> bool:
        """``call`` from an input event: glutGetModifiers answers ``active`` inside."""
        self.modifiers = active
        try:
            return self.call(window, name, *args)
        finally:
            self.modifiers = None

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
        action = self.options.get(C.GLUT_ACTION_ON_WINDOW_CLOSE)
        self.deinitialize()
        if action == C.GLUT_ACTION_EXIT:
            raise SystemExit(0)  # freeglut calls exit(0) when the loop ends

    def deinitialize(self) -> None:
        """fgDeinitialize, as glutMainLoop ends: every window is destroyed (its close
        callback runs) and GLUT is uninitialized, so a program may call glutInit again.
        The run's policy, frame count and desktop stay."""
        for window in [w for w in self.windows.values() if not w.parent]:
            if window.id in self.windows:
                self.destroy_window(window)
        kept = self.desktop, self.want_desktop, self.show_rate, self.frames
        self.desktop = None  # not closed by reset
        self.reset()
        self.desktop, self.want_desktop, self.show_rate, self.frames = kept

    def loop_event(self) -> None:
        """One pass: the window system's events or scripted input, due timers, each
        window's pending work."""
        if self.desktop is not None:
            self.deliver_window_events()
        else:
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
            self.call(window, "window_status", C.GLUT_FULLY_RETAINED)
        if window.redisplay and window.visible and window.callbacks.get("display") is not None:
            window.redisplay = False
            self.call(window, "display")

    def deliver_window_events(self) -> None:
        """Every event the desktop has, to the callbacks (freeglut reads X's queue dry)."""
        desktop = self.desktop
        desktop.pump()
        while desktop.events and self.desktop is desktop:
            _x11_input.deliver(self, desktop.events.popleft())

    def configured(self, window: Window, x: int, y: int, width: int, height: int) -> None:
        """A configure event: the position callback if the window moved, the buffers and
        the reshape callback (or freeglut's default glViewport) if it was resized, then
        a redisplay (fghOnPositionNotify, fghOnReshapeNotify)."""
        told_x, told_y, told_width, told_height = window.told
        window.x, window.y = x, y
        window.told = (x, y, width, height)
        if (x, y) != (told_x, told_y):
            current = self.current
            self.call(window, "position", x, y)
            if current is not None and current.id in self.windows:
                self.make_current(current)
        if (width, height) != (told_width, told_height) and width > 0 and height > 0:
            if (width, height) != (window.width, window.height):
                window.context.resize(width, height)
            self.reshape(window)
            window.redisplay = True

    def reshape(self, window: Window) -> None:
        if not self.call(window, "reshape", window.width, window.height):
            self.make_current(window)
            from .. import GL

            GL.glViewport(0, 0, window.width, window.height)

    def check_menu(self, window: Window, button: int, pressed: bool, x: int, y: int) -> bool:
        """fgCheckActiveMenu: whether a button event opens (or closes) a menu instead of
        reaching the mouse callback. The menu itself is Tk's, which takes the pointer
        while open, so a press here with a menu open is one outside it."""
        handled = False
        if self.active_menu is not None:
            handled = window is self.active_menu[0]
            self.menu_closed()
        menu_id = window.menus.get(button)
        if pressed and menu_id in self.menus and 0 < x < window.width and 0 < y < window.height:
            self.open_menu(window, button, menu_id, x, y)
            handled = True
        return handled

    def open_menu(self, window: Window, button: int, menu_id: int, x: int, y: int) -> None:
        def tree(menu: Menu, seen: tuple[int, ...]) -> list:
            entries = []
            for label, value, submenu in menu.entries:
                inner = self.menus.get(value) if submenu else None
                if submenu and (inner is None or value in seen):
                    continue
                below = tree(inner, (*seen, value)) if inner is not None else None
                entries.append((label, value, below, menu.id))
            return entries

        self.active_menu = (window, button)
        self.report_menu(window, C.GLUT_MENU_IN_USE, x, y)
        self.desktop.popup_menu(window.id, tree(self.menus[menu_id], (menu_id,)), x, y)

    def menu_closed(self) -> None:
        """The open menu is gone (fgDeactivateMenu): the menu status callback says so."""
        if self.active_menu is None:
            return
        window, _ = self.active_menu
        self.active_menu = None
        if window.id in self.windows:
            self.report_menu(window, C.GLUT_MENU_NOT_IN_USE, *window.pointer)

    def report_menu(self, window: Window, status: int, x: int, y: int) -> None:
        if self.menu_status is not None:
            current = self.current
            self.make_current(window)
            self.menu_status(status, x, y)
            if current is not None and current.id in self.windows:
                self.make_current(current)

    def menu_chosen(self, window: Window, menu_id: int, value: int) -> None:
        """An entry of a menu was chosen: the menu closes, then its callback runs with
        the window it was opened in current and the menu current (fgCheckActiveMenu)."""
        self.menu_closed()
        menu = self.menus.get(menu_id)
        if menu is None or menu.callback is None or window.id not in self.windows:
            return
        current, current_menu = self.current, self.current_menu
        self.make_current(window)
        self.current_menu = menu
        menu.callback(value)
        if current is not None and current.id in self.windows:
            self.make_current(current)
        if current_menu is None or current_menu.id in self.menus:
            self.current_menu = current_menu

    def wait_for_events(self) -> None:
        """Nothing is running: offscreen, what a real loop would sleep for happens at
        once; on the desktop, a sleep until an event comes or the next timer is due."""
        if any(w.redisplay and w.visible for w in self.windows.values()):
            return
        if self.desktop is not None:
            wait = self.timers[0][0] - self.now_ms() if self.timers else float("inf")
            if wait > 0:
                self.desktop.pump(wait)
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
        call = self.call_with_modifiers  # scripted events come without modifiers
        if isinstance(event, MouseEvent):
            if event.button is None:
                motion = "motion" if self.buttons_down else "passive_motion"
                call(window, motion, 0, event.x, event.y)
            for state in event.states:
                if state == C.GLUT_DOWN:
                    self.buttons_down.add(event.button)
                else:
                    self.buttons_down.discard(event.button)
                call(window, "mouse", 0, event.button, state, event.x, event.y)
        elif event.key is not None:
            call(window, "keyboard", 0, event.key, 0, 0)
            call(window, "keyboard_up", 0, event.key, 0, 0)
        else:
            call(window, "special", 0, event.special, 0, 0)
            call(window, "special_up", 0, event.special, 0, 0)


SESSION = Session()

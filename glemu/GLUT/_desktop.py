"""GLUT windows on the desktop through Tk: ``glemu run --window`` and ``GLEMU_WINDOW=1``.

Each GLUT window is a Tk label that shows the window's last frame: a top-level window's
fills a Tk ``Toplevel``, a subwindow's is placed inside its parent's label. Nothing of the
program runs from a Tk callback: each window event only becomes an :class:`InputEvent` in
:attr:`Desktop.events`, and the session's main loop delivers them to the program's
callbacks as freeglut 3.4 delivers X events (:mod:`._x11_input`), so that the program's
exceptions and its ``glutLeaveMainLoop`` leave its ``glutMainLoop`` as they would.

A frame is shown by copying the RGBA buffer into the label's Tk photo image through
Pillow's ImageTk (its C block copy, the alpha dropped): the quickest of the ways Tk takes
an image.
"""

from __future__ import annotations

import math
import os
import sys
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import constants as C

# glutSetCursor's shapes as Tk names them (X's cursor font, as freeglut's fg_cursor_x11.c
# takes them); GLUT_CURSOR_INHERIT is Tk's empty cursor (the parent's).
CURSORS = {
    C.GLUT_CURSOR_RIGHT_ARROW: "right_ptr",
    C.GLUT_CURSOR_LEFT_ARROW: "left_ptr",
    C.GLUT_CURSOR_INFO: "hand1",
    C.GLUT_CURSOR_DESTROY: "pirate",
    C.GLUT_CURSOR_HELP: "question_arrow",
    C.GLUT_CURSOR_CYCLE: "exchange",
    C.GLUT_CURSOR_SPRAY: "spraycan",
    C.GLUT_CURSOR_WAIT: "watch",
    C.GLUT_CURSOR_TEXT: "xterm",
    C.GLUT_CURSOR_CROSSHAIR: "crosshair",
    C.GLUT_CURSOR_UP_DOWN: "sb_v_double_arrow",
    C.GLUT_CURSOR_LEFT_RIGHT: "sb_h_double_arrow",
    C.GLUT_CURSOR_TOP_SIDE: "top_side",
    C.GLUT_CURSOR_BOTTOM_SIDE: "bottom_side",
    C.GLUT_CURSOR_LEFT_SIDE: "left_side",
    C.GLUT_CURSOR_RIGHT_SIDE: "right_side",
    C.GLUT_CURSOR_TOP_LEFT_CORNER: "top_left_corner",
    C.GLUT_CURSOR_TOP_RIGHT_CORNER: "top_right_corner",
    C.GLUT_CURSOR_BOTTOM_RIGHT_CORNER: "bottom_right_corner",
    C.GLUT_CURSOR_BOTTOM_LEFT_CORNER: "bottom_left_corner",
    C.GLUT_CURSOR_FULL_CROSSHAIR: "crosshair",
    C.GLUT_CURSOR_NONE: "none",
    C.GLUT_CURSOR_INHERIT: "",
}

# X's visibility states as Tk's <Visibility> names them, as GLUT window statuses
VISIBILITY = {
    "VisibilityUnobscured": C.GLUT_FULLY_RETAINED,
    "VisibilityPartiallyObscured": C.GLUT_PARTIALLY_RETAINED,
    "VisibilityFullyObscured": C.GLUT_FULLY_COVERED,
}

VISIBILITY_SETTLE_MS = 30
LONGEST_WAIT_MS = 100  # a wait for events returns this often, so signals (Ctrl-C) get in


class DesktopUnavailable(RuntimeError):
    """No desktop to open windows on: no display, or a Python without tkinter."""


@dataclass(frozen=True)
class InputEvent:
    """One window event, as X gives it: ``x``, ``y`` in the window, ``state`` X's
    modifier and button mask, ``button`` X's button number from 1. ``kind``:

    - ``key``, ``key_up``: ``keysym`` the key's X keysym name and ``symbol`` its number,
      ``char`` the text Tk found for it (none for a release), ``keycode``, ``time`` (ms);
    - ``press``, ``release``, ``motion``, ``enter``, ``leave``;
    - ``configure``: ``width``, ``height``, and ``x``, ``y`` the window's position;
    - ``status``: ``value`` a GLUT window status;
    - ``close``: the window manager's close button;
    - ``menu``: ``value`` the chosen entry's, ``button`` its menu; ``menu_closed``.
    """

    kind: str
    window: int
    x: int = 0
    y: int = 0
    state: int = 0
    button: int = 0
    char: str = ""
    keysym: str = ""
    symbol: int = 0
    keycode: int = 0
    time: int = 0
    width: int = 0
    height: int = 0
    value: int = 0


@dataclass
class _Surface:
    label: Any  # the tk.Label frames are shown in
    top: Any  # its Toplevel; None for a subwindow
    parent: int = 0  # a subwindow's parent window
    title: str = ""
    photo: Any = None
    photo_size: tuple[int, int] = (0, 0)
    restore_geometry: str = ""  # what glutLeaveFullScreen goes back to
    placement: dict = field(default_factory=dict)  # a subwindow's place in its parent


def open_desktop() -> Desktop:
    """The desktop, or :class:`DesktopUnavailable` saying in one line why there is none."""
    try:
        import tkinter

        from PIL import ImageTk  # noqa: F401 - Pillow's Tk support, which shows frames
    except ImportError as exc:
        raise DesktopUnavailable(
            f"a window needs Python's tkinter and Pillow's ImageTk, and this Python lacks "
            f"them ({exc}); on Debian or Ubuntu: apt-get install python3-tk"
        ) from None
    display = os.environ.get("DISPLAY", "")
    if sys.platform not in ("win32", "darwin") and not display:
        raise DesktopUnavailable("a window needs a display, and DISPLAY is not set")
    try:
        root = tkinter.Tk()
    except tkinter.TclError as exc:
        raise DesktopUnavailable(f"cannot open the display {display!r}: {exc}") from None
    return Desktop(root)


class Desktop:
    """The session's windows on screen (see the module's docstring)."""

    def __init__(self, root: Any) -> None:
        import _tkinter

        self.root = root
        root.withdraw()  # Tk's own main window is not a GLUT window
        self.dont_wait = _tkinter.DONT_WAIT
        self.events: deque[InputEvent] = deque()
        self.surfaces: dict[int, _Surface] = {}
        self.woken = False
        self.windows_of: dict[str, int] = {}  # each label's Tk path name -> its window
        self.pointer_in = 0  # the innermost window under the pointer; 0: none

    # -- windows ----------------------------------------------------------------------

    def open(
        self,
        window: int,
        title: str,
        geometry: tuple[int, int, int, int],
        *,
        parent: int = 0,
        placed: bool = False,
    ) -> None:
        """Show a new window of ``geometry`` (x, y, width, height): a top-level one (at
        x, y when ``placed``, else where the window manager puts it) or, with ``parent``,
        a subwindow at x, y in its parent. Its first event is the configure freeglut
        makes up for a new window, put back at the head of the queue (XPutBackEvent: the
        last window's comes first)."""
        import tkinter

        x, y, width, height = geometry
        placement = {}
        if parent:
            top = None
            label = tkinter.Label(self.surfaces[parent].label)
            placement = {"x": x, "y": y, "width": width, "height": height}
            label.place(**placement)
        else:
            top = tkinter.Toplevel(self.root)
            top.title(title)
            top.geometry(f"{width}x{height}" + (f"+{x}+{y}" if placed else ""))
            top.protocol("WM_DELETE_WINDOW", lambda: self._queue("close", window))
            label = tkinter.Label(top)
            label.place(x=0, y=0, relwidth=1, relheight=1)
        label.configure(
            borderwidth=0, highlightthickness=0, padx=0, pady=0, anchor="nw", background="black"
        )
        self.surfaces[window] = _Surface(label, top, parent, title, placement=placement)
        self.windows_of[str(label)] = window
        self.events.appendleft(InputEvent("configure", window, x, y, width=width, height=height))
        self._bind(window, label, top)
        self.root.update_idletasks()  # mapped now, as freeglut maps a window it creates

    def _bind(self, window: int, label: Any, top: Any) -> None:
        def key(kind: str) -> Any:
            def queue(e: Any) -> None:
                self._queue(
                    kind, window, e.x, e.y, state=_int(e.state), char=e.char or "",
                    keysym=e.keysym or "", symbol=_int(e.keysym_num), keycode=_int(e.keycode),
                    time=_int(e.time),
                )  # fmt: skip

            return queue

        def button(kind: str) -> Any:
            return lambda e: self._queue(kind, window, e.x, e.y, state=_int(e.state), button=e.num)

        def configure(e: Any) -> None:
            if top is not None:
                x, y = top.winfo_rootx(), top.winfo_rooty()
            else:
                x, y = label.winfo_x(), label.winfo_y()
            self._queue("configure", window, x, y, width=e.width, height=e.height)

        # The window's visibility is its Toplevel's (a subwindow's its label's). Tk resizes
        # a Toplevel's wrapper before the Toplevel, which is partly covered meanwhile: a
        # change of visibility is reported once it has lasted VISIBILITY_SETTLE_MS (the
        # first one and a window's unmapping at once).
        shown = top or label
        told: list[int | None] = [None]  # the status last queued
        latest: list[int | None] = [None]

        def tell(status: int) -> None:
            if status != told[0]:
                told[0] = status
                self._queue("status", window, value=status)

        def visibility(e: Any) -> None:
            status = VISIBILITY.get(str(e.state))
            if status is None or e.widget is not shown:
                return
            if told[0] is None:
                tell(status)
            else:
                latest[0] = status
                shown.after(VISIBILITY_SETTLE_MS, lambda: tell(latest[0]))

        def unmapped(e: Any) -> None:
            if e.widget is shown:
                latest[0] = C.GLUT_HIDDEN
                tell(C.GLUT_HIDDEN)

        def crossing(e: Any) -> None:
            self._crossed(_int(e.x_root), _int(e.y_root), _int(e.state))

        label.bind("<KeyPress>", key("key"))
        label.bind("<KeyRelease>", key("key_up"))
        label.bind("<ButtonPress>", button("press"))
        label.bind("<ButtonRelease>", button("release"))
        label.bind("<Motion>", lambda e: self._queue("motion", window, e.x, e.y, _int(e.state)))
        label.bind("<Enter>", crossing)
        label.bind("<Leave>", crossing)
        label.bind("<Configure>", configure)
        shown.bind("<Visibility>", visibility, add=True)
        shown.bind("<Unmap>", unmapped, add=True)

    def _crossed(self, x_root: int, y_root: int, state: int) -> None:
        """The pointer crossed a window's edge: queue the enter and leave events X sends
        for its move from the innermost window it was in to the one it is in now. Tk
        reports no crossing into a window's subwindow and back (X's NotifyInferior), which
        freeglut does, so they are worked out here, in X's order: leave the window it was
        in and each window up to (not including) the one both are in, then enter each one
        down to the window it is in now; into a subwindow its parent is left, out of it
        entered. freeglut gets each crossing twice, from XInput 2 (which it puts back as a
        core event) and from the core protocol: they are queued twice."""
        widget = self.root.winfo_containing(x_root, y_root)
        now = self.windows_of.get(str(widget), 0) if widget is not None else 0
        before = self.pointer_in
        if now == before:
            return
        self.pointer_in = now
        was, lies = self._path(before), self._path(now)
        if before in lies:  # into a subwindow
            leaving, entering = [before], lies[lies.index(before) + 1 :]
        elif now in was:  # out of a subwindow
            leaving, entering = was[was.index(now) + 1 :][::-1], [now]
        else:
            shared = len([w for w, v in zip(was, lies, strict=False) if w == v])
            leaving, entering = was[shared:][::-1], lies[shared:]
        crossings = [("leave", w) for w in leaving] + [("enter", w) for w in entering]
        for _ in range(2):
            for kind, window in crossings:
                label = self.surfaces[window].label
                x, y = x_root - label.winfo_rootx(), y_root - label.winfo_rooty()
                self._queue(kind, window, x, y, state)
        if now:
            self.surfaces[now].label.focus_set()  # X gives keys to the window under the pointer

    def _path(self, window: int) -> list[int]:
        """The window's top-level window, its subwindows down to it, and it; [] for 0."""
        path = []
        while window in self.surfaces:
            path.insert(0, window)
            window = self.surfaces[window].parent
        return path

    def next_event(self, wait_ms: float) -> InputEvent | None:
        """The next event queued, waiting up to ``wait_ms`` for one; None if none came."""
        if not self.events:
            self.pump(wait_ms)
        return self.events[0] if self.events else None

    def _queue(self, kind: str, window: int, x: int = 0, y: int = 0, state: int = 0, **rest: Any):
        self.events.append(InputEvent(kind, window, _int(x), _int(y), state, **rest))

    def close(self, window: int) -> None:
        if window in self._path(self.pointer_in):
            self.pointer_in = 0
        surface = self.surfaces.pop(window, None)
        if surface is not None:
            self.windows_of.pop(str(surface.label), None)
            (surface.top or surface.label).destroy()

    def show(self, window: int, rgba: np.ndarray) -> None:
        """Show a frame: ``rgba`` is (height, width, 4) uint8, top row first."""
        from PIL import Image, ImageTk

        surface = self.surfaces[window]
        height, width = rgba.shape[:2]
        if surface.photo_size != (width, height):
            surface.photo = ImageTk.PhotoImage("RGB", (width, height))
            surface.photo_size = (width, height)
            surface.label.configure(image=surface.photo)
        rgba = np.ascontiguousarray(rgba)
        surface.photo.paste(Image.frombuffer("RGBA", (width, height), rgba, "raw", "RGBA", 0, 1))

    def set_title(self, window: int, title: str) -> None:
        surface = self.surfaces[window]
        surface.title = title
        if surface.top is not None:
            surface.top.title(title)

    def show_frame_rate(self, window: int, rate: float) -> None:
        surface = self.surfaces[window]
        if surface.top is not None:
            surface.top.title(f"{surface.title} ({rate:.1f} fps)")

    def move(self, window: int, x: int, y: int) -> None:
        self._place(window, f"+{x}+{y}", x=x, y=y)

    def resize(self, window: int, width: int, height: int) -> None:
        self._place(window, f"{width}x{height}", width=width, height=height)

    def _place(self, window: int, geometry: str, **placement: int) -> None:
        """A top-level window's Tk geometry, or a subwindow's place in its parent."""
        surface = self.surfaces[window]
        if surface.top is not None:
            surface.top.geometry(geometry)
        else:
            surface.placement.update(placement)
            surface.label.place(**surface.placement)

    def full_screen(self, window: int, on: bool) -> None:
        """A top-level window over the whole screen, or back to where it was: the window
        manager's full-screen state and, for a desktop without one, the screen's size."""
        surface = self.surfaces[window]
        top = surface.top
        if top is None:
            return
        if on:
            surface.restore_geometry = surface.restore_geometry or top.geometry()
            top.geometry(f"{top.winfo_screenwidth()}x{top.winfo_screenheight()}+0+0")
        elif surface.restore_geometry:
            top.geometry(surface.restore_geometry)
            surface.restore_geometry = ""
        top.attributes("-fullscreen", on)

    def set_state(self, window: int, state: str) -> None:
        """``"normal"`` (shown), ``"withdrawn"`` (hidden) or ``"iconic"``."""
        surface = self.surfaces[window]
        if surface.top is not None:
            surface.top.wm_state(state)
        elif state == "normal":
            surface.label.place(**surface.placement)
        else:
            surface.label.place_forget()

    def restack(self, window: int, up: bool) -> None:
        surface = self.surfaces[window]
        widget = surface.top or surface.label
        widget.tkraise() if up else widget.lower()

    def set_cursor(self, window: int, cursor: int) -> None:
        self.surfaces[window].label.configure(cursor=CURSORS.get(cursor, ""))

    def warp_pointer(self, window: int, x: int, y: int) -> None:
        label = self.surfaces[window].label
        label.event_generate("<Motion>", warp=True, x=x, y=y)

    def popup_menu(self, window: int, tree: list, x: int, y: int) -> None:
        """Open a GLUT menu at (x, y) in the window. ``tree``: (label, value, submenu
        tree or None, menu id) for each entry; choosing one queues a ``menu`` event,
        and the menu's closing, chosen or not, a ``menu_closed`` one."""
        import tkinter

        def chosen(value: int, menu_id: int) -> Any:
            return lambda: self._queue("menu", window, value=value, button=menu_id)

        def build(master: Any, entries: list) -> Any:
            menu = tkinter.Menu(master, tearoff=0)
            for text, value, submenu, menu_id in entries:
                if submenu is not None:
                    menu.add_cascade(label=text, menu=build(menu, submenu))
                else:
                    menu.add_command(label=text, command=chosen(value, menu_id))
            return menu

        def closed(event: Any) -> None:
            self._queue("menu_closed", window)
            menu.after_idle(menu.destroy)

        label = self.surfaces[window].label
        menu = build(label, tree)
        menu.bind("<Unmap>", closed)
        menu.tk_popup(label.winfo_rootx() + x, label.winfo_rooty() + y)

    # -- events -----------------------------------------------------------------------

    def pump(self, wait_ms: float = 0.0) -> None:
        """Run Tk's pending events (frames drawn, window events queued); with ``wait_ms``
        and no event queued, first wait up to that long (at most LONGEST_WAIT_MS) for one."""
        tk = self.root.tk
        if wait_ms > 0 and not self.events:
            self.woken = False
            wake = self.root.after(max(1, math.ceil(min(LONGEST_WAIT_MS, wait_ms))), self._wake)
            while not self.events and not self.woken:
                tk.dooneevent(0)
            if not self.woken:
                self.root.after_cancel(wake)
        while tk.dooneevent(self.dont_wait):
            pass

    def _wake(self) -> None:
        self.woken = True

    def destroy(self) -> None:
        self.surfaces.clear()
        self.root.destroy()


def _int(value: Any) -> int:
    """A number of a Tk event; Tk gives "??" for the fields an event does not have."""
    try:
        return int(value)
    except (TypeError, ValueError):
        return 0

"""``glemu run --window`` on an Xvfb display: the window shows the frame drawn offscreen, and
real X input (xdotool's XTEST events) reaches the program's callbacks as it reaches them
under real freeglut (PyOpenGL + freeglut 3.4 on Mesa, on the same display)."""

from __future__ import annotations

import ctypes
import json
import os
import select
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageGrab

from glemu.reference.xvfb import Xvfb

HERE = Path(__file__).resolve().parent
PROGRAM = HERE / "programs" / "window_events.py"
TITLE = "^glemu window events$"
TIMEOUT = 120
HOLD = 0.15  # seconds a held key is down
WAIT = 120  # seconds an awaited callback may take (a first frame compiles on an empty cache)


@pytest.fixture(scope="module")
def display():
    if shutil.which("xdotool") is None:
        pytest.fail("xdotool sends the X input: apt-get install -y xdotool (.ci/run does)")
    with Xvfb() as server:
        yield server


def xdotool(display: Xvfb, *args: object) -> str:
    done = subprocess.run(
        ["xdotool", *map(str, args)], env=display.env(), capture_output=True, text=True,
        timeout=TIMEOUT,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def start(display: Xvfb, under: str, program: Path, *args: str, title: str = TITLE):
    """The program running on the display under glemu's --window or real freeglut, and
    its window's X id once it is shown."""
    if under == "glemu":
        command = [sys.executable, "-m", "glemu.cli", "run", "--window", str(program), *args]
    else:
        command = [sys.executable, str(program), *args]
    process = subprocess.Popen(
        command, env=display.env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    process.records, process.unread = [], ""  # what it printed, as read so far
    try:
        window = xdotool(display, "search", "--sync", "--name", title).split()[0]
    except BaseException:
        process.kill()
        raise
    time.sleep(0.5)  # its first frame shown
    return process, window


def read_until(process: subprocess.Popen, wanted: dict) -> None:
    """Read the program's records until one equal to ``wanted`` has come."""
    deadline = time.monotonic() + WAIT
    descriptor = process.stdout.fileno()  # read past the text wrapper, which would buffer
    while not process.records or process.records[-1] != wanted:
        if "\n" not in process.unread:
            left = deadline - time.monotonic()
            ready = left > 0 and select.select([descriptor], [], [], left)[0]
            more = os.read(descriptor, 65536).decode() if ready else ""
            assert more, f"no {wanted} from the program; it printed {process.records[-5:]}"
            process.unread += more
            continue
        line, process.unread = process.unread.split("\n", 1)
        if line.startswith("{"):
            process.records.append(json.loads(line))


def finish(process: subprocess.Popen, ends: bool) -> tuple[list[dict], str]:
    """What the program printed until it ended (``ends``: by itself), or until it was
    ended now: its callback records, and its stderr."""
    try:
        out, err = process.communicate(timeout=TIMEOUT if ends else 0.01)
    except subprocess.TimeoutExpired:
        process.terminate()
        out, err = process.communicate(timeout=TIMEOUT)
    out = process.unread + out
    lines = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    return process.records + lines, err


def session(display: Xvfb, under: str, steps: list[tuple], *args: str) -> list[dict]:
    """The callbacks the events program gets from the xdotool steps, each given its time
    to arrive: ``("sleep", s)`` waits, ``("hold", key)`` holds a key for HOLD seconds,
    ``("close",)`` is the window manager's close button."""
    process, window = start(display, under, PROGRAM, *args)
    second = (
        xdotool(display, "search", "--sync", "--name", TITLE[:-1] + " 2$")
        if "--two" in args
        else None
    )
    read_until(process, {"cb": "display", "args": [], "win": 1})  # ready for input
    time.sleep(0.3)
    ends = steps[-1] in (("key", "q"), ("close",))
    if not ends:  # a key last, to know when everything before it has come
        steps = [*steps, move(5, 5), ("key", "z")]
    for step in steps:
        if step[0] == "sleep":
            time.sleep(step[1])
        elif step[0] == "close":
            close_window(display, window)
        elif step[0] == "hold":  # shorter than X's delay before a held key repeats
            xdotool(display, "keydown", step[1])
            time.sleep(HOLD)
            xdotool(display, "keyup", step[1])
        else:
            names = {"WINDOW": window, "WINDOW2": second}
            xdotool(display, *[names.get(part, part) for part in step])
        time.sleep(0.2)
    if not ends:
        read_until(process, {"cb": "keyboard_up", "args": ["z", 5, 5], "mod": 0, "win": 1})
    records, err = finish(process, ends)
    assert records, err
    return records


def move(x: int, y: int) -> tuple:
    return ("mousemove", "--window", "WINDOW", x, y)


INPUT = [
    move(10, 10), move(50, 60), ("click", 1),
    ("mousedown", 1), move(80, 90), move(100, 110), ("mouseup", 1),  # a drag
    ("click", 2), ("click", 4), ("click", 5),  # the wheel, as buttons 3 and 4
    ("key", "a"), ("key", "shift+a"), ("key", "ctrl+b"), ("key", "alt+c"),
    ("key", "F1"), ("key", "Left"), ("key", "shift+Up"), ("key", "Prior"), ("key", "Home"),
    ("key", "Delete"), ("key", "BackSpace"), ("key", "Escape"), ("key", "Return"),
    ("key", "KP_Left"), ("key", "Shift_L"), ("key", "eacute"),
    ("windowsize", "WINDOW", 320, 240),  # the window resized from outside
    ("mousemove", 700, 700),  # out of it
]  # fmt: skip
SCENARIOS = {
    "keys-buttons-motion-resize": (INPUT, ()),
    "wheel-callback": ([move(30, 40), ("click", 4), ("click", 5), ("key", "shift+ctrl+x")],
                       ("--wheel",)),
    # each key held while the window it asks for changes (without it, which comes first, the
    # change or the key's release, is the X server's business)
    "reshape-position-leave": ([move(30, 40), ("hold", "r"), ("hold", "p"), ("key", "q")], ()),
    "window-manager-close": ([move(30, 40), ("close",)], ()),
    "two-windows": ([move(30, 40), ("key", "a"), ("mousemove", "--window", "WINDOW2", 50, 60),
                     ("key", "b"), ("click", 1), move(30, 40), ("key", "c")], ("--two",)),
    "ignored-key-repeat": ([move(30, 40), ("keydown", "a"), ("sleep", 1.0), ("keyup", "a"),
                            ("key", "b")], ("--no-repeat",)),
}  # fmt: skip


def redraws_once(records: list[dict]) -> list[dict]:
    """The records with a window's display calls in a row made one: X follows a resize
    with an Expose, which freeglut reads in the same pass as the resize (one display) or
    in the next (two), as the X server's timing has it."""
    return [r for i, r in enumerate(records) if r["cb"] != "display" or records[i - 1] != r]


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_input_reaches_the_callbacks_as_freeglut_delivers_it(display, name):
    steps, args = SCENARIOS[name]
    freeglut = session(display, "freeglut", steps, *args)
    ours = session(display, "glemu", steps, *args)
    assert redraws_once(ours) == redraws_once(freeglut)


def collapse_repeats(records: list[dict]) -> tuple[list[dict], int]:
    """The records with each run of one key's press-release pairs made one pair, and the
    number of pairs in the longest run."""
    out: list[dict] = []
    longest = run = 0
    for record in records:
        if len(out) >= 2 and record["cb"] in ("keyboard", "keyboard_up") and out[-2] == record:
            out.pop()  # the same press or release again: one more of the run
            run += record["cb"] == "keyboard"
            continue
        run = 1 if record["cb"] == "keyboard" else run
        longest = max(longest, run)
        out.append(record)
    return out, max(longest, run)


def test_held_keys_repeat_as_under_freeglut(display):
    """X repeats a held key as release-press pairs, which freeglut (key repeat on, its
    default) passes on; how many depends on how long the key was held."""
    steps = [move(30, 40), ("keydown", "a"), ("sleep", 1.0), ("keyup", "a"), ("key", "b")]
    freeglut, repeats = collapse_repeats(session(display, "freeglut", steps))
    ours, our_repeats = collapse_repeats(session(display, "glemu", steps))
    assert ours == freeglut and repeats > 3 and our_repeats > 3


def test_subwindows_take_their_own_input(display):
    """A subwindow gets its own crossings, clicks and keys, and its parent the crossings
    into it and back, as under freeglut. (Before the first input, freeglut draws the
    subwindow once more, when X's Expose of it comes after the first pass of the loop:
    timing glemu does not copy.)"""
    steps = [move(30, 40), move(130, 100), ("click", 1), ("key", "k"), move(30, 40),
             ("key", "j")]  # fmt: skip
    freeglut = session(display, "freeglut", steps, "--subwindow")
    ours = session(display, "glemu", steps, "--subwindow")

    def after_first_input(records):
        first = next(i for i, r in enumerate(records) if r["cb"] == "entry")
        return records[:first], records[first:]

    (our_start, our_input), (their_start, their_input) = map(after_first_input, (ours, freeglut))
    assert our_input == their_input
    ours_first, theirs_first = ([(r["cb"], r["win"]) for r in s] for s in (our_start, their_start))
    assert ours_first[:2] == theirs_first[:2] == [("sub_reshape", 2), ("reshape", 1)]
    assert set(ours_first) == set(theirs_first)


def test_menus_open_on_their_button_and_call_back(display):
    """The right button opens the attached menu (a Tk pop-up menu) instead of reaching the
    mouse callback; choosing an entry closes it (the menu status callback says so) and
    then calls the menu's callback with the entry's value, the window current and the
    entry's menu current (glutGetMenu), as freeglut's fgCheckActiveMenu does."""
    open_menu = [move(50, 60), ("mousedown", 3), ("mouseup", 3)]
    steps = [*open_menu, ("key", "Down"), ("key", "Return"),  # "one"
             *open_menu, ("key", "Down"), ("key", "Down"), ("key", "Down"), ("key", "Right"),
             ("key", "Return"),  # "more" > "three"
             *open_menu, ("key", "Escape"), ("click", 1)]  # fmt: skip
    records = session(display, "glemu", steps, "--menu")
    top, sub = records[0]["args"]
    menu = [(r["cb"], r["args"]) for r in records if r["cb"] in ("menu", "menu_status", "mouse")]
    opened, closed = ("menu_status", [1, 50, 60]), ("menu_status", [0, 50, 60])
    assert menu == [
        opened, closed, ("menu", [1, top]),
        opened, closed, ("menu", [3, sub]),
        opened, closed,
        ("mouse", [0, 0, 50, 60]), ("mouse", [0, 1, 50, 60]),
    ]  # fmt: skip
    assert all(r["win"] == 1 for r in records if r["cb"] == "menu")


def test_window_calls_act_on_the_window(display):
    """glutFullScreen and glutLeaveFullScreen (reshaped each time), glutHideWindow and
    glutShowWindow (the window status callback told), glutSetWindowTitle and glutSetCursor,
    on the desktop (Xvfb has no window manager, so full screen is the screen's size)."""
    process, window = start(display, "glemu", PROGRAM)
    try:
        read_until(process, {"cb": "display", "args": [], "win": 1})
        xdotool(display, "mousemove", 30, 40)

        def press(key: str, *then: dict) -> None:
            xdotool(display, "key", key)
            for record in then:
                read_until(process, record)

        def size() -> tuple[int, int]:
            shell = xdotool(display, "getwindowgeometry", "--shell", window)
            place = dict(line.split("=") for line in shell.splitlines())
            return int(place["WIDTH"]), int(place["HEIGHT"])

        press("f", {"cb": "reshape", "args": [1280, 1024], "win": 1})
        assert size() == (1280, 1024)
        press("l", {"cb": "reshape", "args": [240, 180], "win": 1})
        assert size() == (240, 180)
        press("t")
        deadline = time.monotonic() + 10
        while xdotool(display, "getwindowname", window) != "renamed":
            assert time.monotonic() < deadline, "the title did not change"
            time.sleep(0.1)
        press("c")
        press("h", {"cb": "status", "args": [0], "win": 1})  # GLUT_HIDDEN
        read_until(process, {"cb": "status", "args": [1], "win": 1})  # shown by the timer
        read_until(process, {"cb": "display", "args": [], "win": 1})
    finally:
        records, err = finish(process, ends=False)
    assert "Traceback" not in err, err


def test_slow_frames_still_take_input_and_close(display):
    """Frames of 0.4 s, one after another from the idle callback: input comes between
    them, and the close button ends the program after the frame it came in."""
    process, window = start(display, "glemu", PROGRAM, "--slow")
    read_until(process, {"cb": "display", "args": [], "win": 1})
    xdotool(display, "mousemove", 30, 40)
    xdotool(display, "key", "a")
    read_until(process, {"cb": "keyboard_up", "args": ["a", 30, 40], "mod": 0, "win": 1})
    frames = sum(r["cb"] == "display" for r in process.records)
    close_window(display, window)
    records, err = finish(process, ends=True)
    assert process.returncode == 0, err
    assert [r["cb"] for r in records][-2:] == ["close", "end"]
    # the frame under way when the close came (and one begun as it was sent), no more
    assert sum(r["cb"] == "display" for r in records) - frames <= 2


def test_the_window_shows_the_frame_drawn_offscreen(display, tmp_path):
    program = HERE.parent / "examples" / "teapots.py"
    offscreen = subprocess.run(
        [sys.executable, "-m", "glemu.cli", "run", str(program), "-o", str(tmp_path / "f.png")],
        capture_output=True, text=True, timeout=TIMEOUT,
    )  # fmt: skip
    assert offscreen.returncode == 0, offscreen.stderr
    process, window = start(display, "glemu", program, title="teapots")
    try:
        time.sleep(1.0)
        geometry = xdotool(display, "getwindowgeometry", "--shell", window)
        place = dict(line.split("=") for line in geometry.splitlines())
        x, y, width, height = (int(place[k]) for k in ("X", "Y", "WIDTH", "HEIGHT"))
        screen = ImageGrab.grab(xdisplay=display.display).convert("RGB")
    finally:
        process.terminate()
        process.communicate(timeout=TIMEOUT)
    shown = np.asarray(screen)[y : y + height, x : x + width]
    drawn = np.asarray(Image.open(tmp_path / "f.png").convert("RGB"))
    assert shown.shape == drawn.shape and np.array_equal(shown, drawn)


def test_the_frame_rate_is_shown_in_the_title(display):
    program = HERE.parent / "examples" / "gears.py"
    command = [sys.executable, "-m", "glemu.cli", "run", "--window", "--fps", str(program)]
    process = subprocess.Popen(command, env=display.env(), stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)  # fmt: skip
    try:
        window = xdotool(display, "search", "--sync", "--name", "fps\\)$").split()[0]
        title = xdotool(display, "getwindowname", window)
    finally:
        process.terminate()
        process.communicate(timeout=TIMEOUT)
    assert title.startswith("gears (") and title.endswith(" fps)")
    assert float(title.split("(")[1].split()[0]) > 0


def test_glemu_window_env_opens_windows_for_installed_programs(display, tmp_path):
    """GLEMU_WINDOW=1: a program that calls glemu.install() itself gets desktop windows."""
    script = tmp_path / "installed.py"
    script.write_text(
        "import sys, glemu\nglemu.install()\n"
        f"sys.argv = [{str(PROGRAM)!r}]\nexec(open({str(PROGRAM)!r}).read())\n"
    )
    env = {**display.env(), "GLEMU_WINDOW": "1"}
    process = subprocess.Popen([sys.executable, str(script)], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)  # fmt: skip
    process.records, process.unread = [], ""
    xdotool(display, "search", "--sync", "--name", TITLE)
    read_until(process, {"cb": "display", "args": [], "win": 1})
    xdotool(display, "mousemove", 30, 40)
    read_until(process, {"cb": "passive", "args": [30, 40], "mod": 0, "win": 1})
    xdotool(display, "key", "q")  # leaves the main loop
    records, err = finish(process, ends=True)
    assert process.returncode == 0, err
    assert [r["cb"] for r in records][-3:] == ["keyboard", "close", "end"]


def test_without_a_display_window_fails_at_once(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    done = subprocess.run(
        [sys.executable, "-m", "glemu.cli", "run", "--window", str(PROGRAM)],
        env=env, capture_output=True, text=True, timeout=TIMEOUT,
    )  # fmt: skip
    assert done.returncode == 2
    assert done.stderr == "glemu run: --window: a window needs a display, and DISPLAY is not set\n"
    env["GLEMU_WINDOW"] = "1"
    done = subprocess.run([sys.executable, str(PROGRAM)], env=env, capture_output=True,
                          text=True, timeout=TIMEOUT, cwd=tmp_path)  # fmt: skip
    assert done.returncode != 0


def close_window(display: Xvfb, window: str) -> None:
    """What a window manager's close button does: a WM_DELETE_WINDOW message (ICCCM 4.2.8)."""
    x11 = ctypes.CDLL("libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XInternAtom.restype = ctypes.c_ulong
    x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x11.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long,
                               ctypes.c_void_p]  # fmt: skip
    x11.XFlush.argtypes = x11.XCloseDisplay.argtypes = [ctypes.c_void_p]

    class ClientMessage(ctypes.Structure):
        _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong),
                    ("send_event", ctypes.c_int), ("display", ctypes.c_void_p),
                    ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                    ("format", ctypes.c_int), ("data", ctypes.c_long * 5),
                    ("pad", ctypes.c_long * 12)]  # fmt: skip

    connection = x11.XOpenDisplay(display.display.encode())
    assert connection, f"cannot open {display.display}"
    try:
        event = ClientMessage(type=33, window=int(window), format=32)  # ClientMessage
        event.message_type = x11.XInternAtom(connection, b"WM_PROTOCOLS", 0)
        event.data[0] = x11.XInternAtom(connection, b"WM_DELETE_WINDOW", 0)
        event.data[1] = 0  # CurrentTime
        assert x11.XSendEvent(connection, int(window), 0, 0, ctypes.byref(event))
        x11.XFlush(connection)
    finally:
        x11.XCloseDisplay(connection)

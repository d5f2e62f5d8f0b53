"""``glemu run``: an unchanged PyOpenGL + GLUT program, headless, its frames saved as PNGs.

The program runs as ``python PROGRAM.py ARGS`` would run it (``sys.argv``, ``__main__``,
its folder first on ``sys.path``), with ``OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``,
``OpenGL.GLUT`` and the rest served by glemu (:mod:`glemu.pyopengl_hook`). A frame ends at
``glutSwapBuffers`` in a double-buffered window and at ``glFlush``/``glFinish`` in a
single-buffered one; after the last frame asked for the program is stopped and the exit
status is 0. The program's own errors give their traceback and status 1, as Python's do
(without glemu's own frames, unless ``GLEMU_DEBUG=1``); a program that loops without ending
a frame is stopped after ``--max-frame-time`` seconds of program time, one that waits for
input that will never come is stopped at once, and any program is stopped after
``--timeout`` seconds of wall time (status 124), wherever it is.

With ``--window`` each GLUT window is a window of the desktop (:mod:`glemu.GLUT._desktop`)
that shows each frame as it ends and takes the user's input, in wall time; the program runs
until its windows are closed (or ``--frames`` have been shown, or ``--timeout``), and ``-o``
saves every frame for a pattern, else the ``--frame``-th or the last one shown.
"""

from __future__ import annotations

import argparse
import os
import runpy
import signal
import sys
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from . import options

# --keys names for the keys that are not one character: the ASCII ones go to the keyboard
# callbacks, the GLUT_KEY_* ones (freeglut's codes) to the special callbacks.
ASCII_KEYS = {
    "ESC": b"\x1b",
    "ESCAPE": b"\x1b",
    "ENTER": b"\r",
    "RETURN": b"\r",
    "TAB": b"\t",
    "SPACE": b" ",
    "BACKSPACE": b"\x08",
    "DELETE": b"\x7f",
    "COMMA": b",",
    "LT": b"<",
    "GT": b">",
}
SPECIAL_KEYS = {
    **{f"F{n}": n for n in range(1, 13)},
    "LEFT": 100,
    "UP": 101,
    "RIGHT": 102,
    "DOWN": 103,
    "PAGE_UP": 104,
    "PAGE_DOWN": 105,
    "HOME": 106,
    "END": 107,
    "INSERT": 108,
}

# --keys items for the mouse: <DOWN:LEFT:x:y>, <UP:...>, <CLICK:...> (down, then up) and
# <MOVE:x:y>, at window coordinates (y down from the top), as GLUT's callbacks take them.
MOUSE_BUTTONS = {"LEFT": 0, "MIDDLE": 1, "RIGHT": 2}  # GLUT_LEFT_BUTTON, ...
MOUSE_STATES = {"DOWN": (0,), "UP": (1,), "CLICK": (0, 1)}  # GLUT_DOWN, GLUT_UP

TIMEOUT = 300.0  # glemu run's default --timeout: seconds of wall time
TIMEOUT_STATUS = 124  # as coreutils' timeout gives
GRACE = 5.0  # seconds a program has to stop after its timeout before glemu run ends it


def _mouse_event(item: str) -> Any:
    """``<CLICK:LEFT:12:30>`` or ``<MOVE:12:30>`` as a GLUT MouseEvent, None when the item
    names no mouse event."""
    from ..GLUT import MouseEvent

    parts = item[1:-1].upper().split(":")
    if parts[0] == "MOVE" and len(parts) == 3:
        button, coordinates = None, parts[1:]
    elif parts[0] in MOUSE_STATES and len(parts) == 4 and parts[1] in MOUSE_BUTTONS:
        button, coordinates = MOUSE_BUTTONS[parts[1]], parts[2:]
    else:
        return None
    try:
        x, y = (int(c) for c in coordinates)
    except ValueError:
        raise ValueError(f"a mouse event's coordinates are integers: {item}") from None
    states = MOUSE_STATES[parts[0]] if button is not None else ()
    return MouseEvent(x, y, button, states)


def parse_keys(text: str) -> list:
    """``"a,<F1>,<CLICK:LEFT:12:30>,q"``: one key or mouse event per item, delivered after
    successive frames (an empty item delivers nothing after its frame)."""
    from ..GLUT import KeyEvent

    events: list = []
    for item in text.split(","):
        if not item:
            events.append(None)
        elif len(item) > 2 and item.startswith("<") and item.endswith(">") and ":" in item:
            event = _mouse_event(item)
            if event is None:
                raise ValueError(
                    f"unknown mouse event {item}; known: <DOWN|UP|CLICK:LEFT|MIDDLE|RIGHT:x:y>, "
                    "<MOVE:x:y>"
                )
            events.append(event)
        elif len(item) > 2 and item.startswith("<") and item.endswith(">"):
            name = item[1:-1].upper()
            if name in ASCII_KEYS:
                events.append(KeyEvent(key=ASCII_KEYS[name]))
            elif name in SPECIAL_KEYS:
                events.append(KeyEvent(special=SPECIAL_KEYS[name]))
            else:
                known = ", ".join(f"<{k}>" for k in [*ASCII_KEYS, *SPECIAL_KEYS])
                raise ValueError(f"unknown key {item}; known: {known}")
        elif len(item.encode("latin-1")) == 1:
            events.append(KeyEvent(key=item.encode("latin-1")))
        else:
            raise ValueError(f"a key is one character or a <NAME>, not {item!r}")
    return events


@dataclass
class RunResult:
    status: int
    frames: int  # frames the program ended
    written: list[Path] = field(default_factory=list)
    message: str = ""


def _outputs(output: str | None, program: Path, saved: list[int]) -> dict[int, Path]:
    """Frame number -> PNG path. A pattern (``frame{:03d}.png``) numbers the files."""
    several = len(saved) > 1
    if output is None:
        output = f"{program.stem}-{{:03d}}.png" if several else f"{program.stem}.png"
    if "{" in output:
        try:
            return {n: Path(output.format(n)) for n in saved}
        except (IndexError, KeyError, ValueError) as exc:
            raise ValueError(f"bad output pattern {output!r}: {exc}") from None
    if several:
        raise ValueError(
            f"{len(saved)} frames are saved: give -o a pattern such as frame{{:03d}}.png"
        )
    return {saved[0]: Path(output)}


class _Timeout:
    """Stops the program ``seconds`` of wall time after it starts, wherever it is: a
    watchdog thread sends SIGALRM to the main thread, whose handler raises ProgramStopped
    there, in the program's Python code or out of a ``time.sleep``, an ``input()`` or a
    wait, which the signal interrupts. Only the main thread can take signals."""

    def __init__(self, seconds: float | None, message: Callable[[], str]) -> None:
        self.seconds, self.message = seconds, message
        self.done = threading.Event()
        self.lock = threading.Lock()
        self.fired = False
        self.previous: Any = None

    def __enter__(self) -> _Timeout:
        if self.seconds is None:
            return self
        self.previous = signal.signal(signal.SIGALRM, self._stop)
        threading.Thread(target=self._watch, name="glemu-run-timeout", daemon=True).start()
        return self

    def _watch(self) -> None:
        if self.done.wait(self.seconds):
            return
        with self.lock:
            if not self.done.is_set():
                self.fired = True
                signal.pthread_kill(threading.main_thread().ident, signal.SIGALRM)

    def _stop(self, signum: int, frame: Any) -> None:
        from ..GLUT import ProgramStopped

        if self.fired and not self.done.is_set():
            raise ProgramStopped(self.message(), TIMEOUT_STATUS)

    def __exit__(self, *exc_info: Any) -> None:
        if self.seconds is None:
            return
        with self.lock:
            self.done.set()
        signal.signal(signal.SIGALRM, signal.SIG_DFL if self.previous is None else self.previous)


def run_program(
    program: str | os.PathLike[str],
    args: list[str] | tuple[str, ...] = (),
    *,
    output: str | None = None,
    frames: int | None = None,
    frame: int | None = None,
    size: tuple[int, int] | None = None,
    keys: str = "",
    max_frame_time: float = 10.0,
    timeout: float | None = None,
    window: bool = False,
    fps: bool = False,
) -> RunResult:
    """Run the program in this process and save its frames; see the module's docstring.

    Runs ``frames`` frames (default: ``frame``, else 1) and saves each of them, or only the
    ``frame``-th when ``frame`` is given. The process's ``sys.argv``, ``sys.path`` and
    ``__main__`` are the program's while it runs and are put back afterwards. ``timeout``
    (seconds of wall time, from the main thread only) stops the program with status 124;
    the frames saved until then stay. ``window`` shows the windows on the desktop (with
    the frame rate in their titles if ``fps``), and the program runs until they close
    unless ``frames`` is given.
    """
    from .. import pyopengl_hook
    from ..GLUT import SESSION, Policy, ProgramStopped

    if timeout is not None and threading.current_thread() is not threading.main_thread():
        raise ValueError("run_program takes a timeout in the main thread only (a signal stops it)")
    program = Path(program)
    if not program.is_file():
        problem = "is not a file" if program.exists() else "does not exist"
        return RunResult(2, 0, message=f"the program {program} {problem}: give its .py file")
    total = frames if frames is not None else (frame or (None if window else 1))
    if total is not None and (total < 1 or (frame is not None and not 1 <= frame <= total)):
        return RunResult(2, 0, message=f"--frame {frame} is not among the {total} frames run")
    try:
        if window:
            saved, path_of, keep_last = _window_outputs(output, program, frame, total)
        else:
            saved, keep_last = [frame] if frame is not None else list(range(1, total + 1)), None
            path_of = _outputs(output, program, saved).get
        wanted = [path_of(n) for n in saved or [1]] + [keep_last]
        for path in dict.fromkeys(p for p in wanted if p is not None):
            options.image_output(path)
        events = parse_keys(keys) if keys else []
    except (ValueError, options.UsageError) as exc:
        return RunResult(2, 0, message=str(exc))
    desktop = None
    if window:
        from ..GLUT import DesktopUnavailable, open_desktop

        try:
            desktop = open_desktop()
        except DesktopUnavailable as exc:
            return RunResult(2, 0, message=f"--window: {exc}")

    pyopengl_hook.install()
    result = RunResult(0, 0)
    last_shown: list = []  # the last frame's (rgb, number), when it is saved at the end

    def save(path: Path, rgb: Any, number: int) -> None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            _save_rgb(rgb, path)
        except OSError as exc:  # glemu's failure, not the program's: no traceback
            raise ProgramStopped(f"cannot write {path}: {exc.strerror or exc}", 1) from None
        result.written.append(path)
        print(f"wrote {path} (frame {number}, {rgb.shape[1]}x{rgb.shape[0]})")

    def on_frame(window, number: int) -> None:
        result.frames = number
        path = path_of(number)
        if path is not None:
            save(path, window.context.read_rgb(), number)
        elif keep_last is not None:
            last_shown[:] = [window.context.read_rgb(), number]

    SESSION.reset()
    SESSION.policy = Policy(total, on_frame, events, max_frame_time)
    SESSION.size_override = size
    SESSION.want_desktop = window
    SESSION.desktop = desktop
    SESSION.show_rate = fps
    saved_argv, saved_path = sys.argv, list(sys.path)
    sys.argv = [str(program), *args]
    sys.path.insert(0, str(program.resolve().parent))

    def timed_out() -> str:
        return (
            f"stopped after --timeout {timeout:g} s of wall time, in frame {result.frames + 1} "
            f"({len(result.written)} frame(s) written); give a longer --timeout if it needs more"
        )

    try:
        with _Timeout(timeout, timed_out):
            runpy.run_path(str(program), run_name="__main__")
    except ProgramStopped as stop:
        result.status, result.message = stop.status, "" if stop.status == 0 else stop.message
    except SystemExit as exit_:
        code = exit_.code
        if code is None or isinstance(code, int):
            result.status = code or 0
        else:
            result.status, result.message = 1, str(code)
    except BaseException as exc:  # the program's own error: its traceback, as Python's
        print_program_traceback(exc)
        result.status = 1
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
        SESSION.policy = Policy()
        SESSION.size_override = None
        if SESSION.desktop is not None:  # the windows go when the program ends
            SESSION.desktop.destroy()
            SESSION.desktop, SESSION.want_desktop = None, False
    if keep_last is not None and last_shown:
        save(keep_last, *last_shown)
    if window:
        return result
    missing = [n for n in saved if path_of(n) not in result.written]
    if result.status == 0 and missing:
        result.status = 1
        result.message = (
            f"the program ended after {result.frames} frame(s); frame {missing[0]} was asked for"
        )
    return result


def _window_outputs(
    output: str | None, program: Path, frame: int | None, total: int | None
) -> tuple[list[int], Any, Path | None]:
    """--window's frames to save: (the frames whose absence is an error, frame number ->
    path or None, the path the last frame shown is written to when the program ends)."""
    if output is None and frame is None:
        return [], lambda n: None, None
    if frame is not None:
        return [frame], _outputs(output, program, [frame]).get, None
    if "{" in output:
        _outputs(output, program, [1])  # the pattern checked
        return [], lambda n: Path(output.format(n)) if total is None or n <= total else None, None
    return [], lambda n: None, Path(output)


def _save_rgb(rgb: Any, path: Path) -> None:
    from PIL import Image

    from ..core.files import save_image

    save_image(Image.fromarray(rgb, "RGB"), path)


def _glemu_frame(filename: str) -> bool:
    """Whether a traceback's frame is glemu's own (or runpy's, which runs the program)."""
    if filename in ("<frozen runpy>", runpy.__file__):
        return True
    return Path(filename).resolve().is_relative_to(Path(__file__).resolve().parents[1])


def print_program_traceback(exc: BaseException) -> None:
    """The traceback of a program's (or a scene's) own error, as Python prints it but
    without glemu's frames around and within the program's (all of them with
    ``GLEMU_DEBUG=1``), for each exception of the chain."""
    report = traceback.TracebackException.from_exception(exc)
    if os.environ.get("GLEMU_DEBUG") != "1":
        pending, seen = [report], set()
        while pending:
            part = pending.pop()
            if id(part) in seen:
                continue
            seen.add(id(part))
            part.stack = traceback.StackSummary.from_list(
                [frame for frame in part.stack if not _glemu_frame(frame.filename)]
            )
            pending += [p for p in (part.__cause__, part.__context__) if p is not None]
            pending += getattr(part, "exceptions", None) or []  # an ExceptionGroup's
    print("".join(report.format()), end="", file=sys.stderr)


OPTIONS = {"-o": True, "--output": True, "--frames": True, "--frame": True, "--size": True,
           "--keys": True, "--max-frame-time": True, "--timeout": True, "--window": False,
           "--fps": False, "-h": False, "--help": False}  # fmt: skip


def reorder(tokens: list[str]) -> list[str]:
    """``glemu run`` arguments with glemu's options first, wherever they were given
    (``glemu run prog.py -o out.png`` works), then the program and its own arguments in
    their order. After ``--`` everything is the program's."""
    ours: list[str] = []
    rest: list[str] = []
    tokens = list(tokens)
    while tokens:
        token = tokens.pop(0)
        if token == "--":
            rest += tokens
            break
        name = token.split("=", 1)[0]
        if name in OPTIONS:
            ours.append(token)
            if OPTIONS[name] and "=" not in token and tokens:
                ours.append(tokens.pop(0))
        else:
            rest.append(token)
    return ours + (["--"] if rest else []) + rest


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("program", help="the Python program to run")
    parser.add_argument("args", nargs=argparse.REMAINDER, help="its arguments")
    parser.add_argument(
        "-o",
        "--output",
        help="the PNG to write (default PROGRAM.png); with several frames a pattern such as "
        "frame{:03d}.png",
    )
    parser.add_argument(
        "--frames", type=options.positive, help="how many frames to run (default 1)"
    )
    parser.add_argument(
        "--frame", type=options.positive, help="save only this frame (numbered from 1)"
    )
    parser.add_argument(
        "--size", type=options.size, help="WIDTHxHEIGHT of every window, overriding"
    )
    parser.add_argument(
        "--keys",
        default="",
        help='key and mouse events, one after each frame: "a,<F1>,<ESC>,q" (<LEFT>, <SPACE>, '
        "...), <CLICK:LEFT:x:y>, <DOWN:RIGHT:x:y>, <UP:RIGHT:x:y>, <MOVE:x:y> at window "
        "coordinates (y down from the top)",
    )
    parser.add_argument(
        "--max-frame-time",
        type=options.seconds,
        default=10.0,
        metavar="SECONDS",
        help="stop a program that runs this long in program time without ending a frame",
    )
    parser.add_argument(
        "--timeout",
        type=options.timeout,
        default=False,  # not given: TIMEOUT, or never with --window
        metavar="SECONDS",
        help=f"stop the program after this long in wall time, wherever it is (default "
        f"{TIMEOUT:g}, with --window never; 0: never)",
    )
    parser.add_argument(
        "--window",
        action="store_true",
        help="show each GLUT window on the desktop (through Tk) and take its keyboard and "
        "mouse; the program runs until its windows are closed",
    )
    parser.add_argument(
        "--fps", action="store_true", help="with --window: the frame rate in each window's title"
    )


def _end_process_after(seconds: float, message: str) -> None:
    """End this process, from a daemon thread, if it still runs ``seconds`` from now: the
    program did not stop at its timeout (it caught the stop, or is stuck where no signal
    reaches), or it left threads running."""

    def end() -> None:
        time.sleep(seconds)
        print(f"glemu run: {message}", file=sys.stderr, flush=True)
        sys.stdout.flush()
        os._exit(TIMEOUT_STATUS)

    threading.Thread(target=end, name="glemu-run-end", daemon=True).start()


def run(args: argparse.Namespace) -> int:
    if args.timeout is False:
        args.timeout = None if args.window else TIMEOUT
    if args.fps and not args.window:
        print("glemu run: --fps shows the frame rate in a window: give --window", file=sys.stderr)
        return 2
    if args.timeout is not None:
        _end_process_after(
            args.timeout + GRACE,
            f"the program did not stop at its --timeout of {args.timeout:g} s; ended "
            f"{GRACE:g} s later",
        )
    result = run_program(
        args.program,
        args.args,
        output=args.output,
        frames=args.frames,
        frame=args.frame,
        size=args.size,
        keys=args.keys,
        max_frame_time=args.max_frame_time,
        timeout=args.timeout,
        window=args.window,
        fps=args.fps,
    )
    if result.message:
        print(f"glemu run: {result.message}", file=sys.stderr)
    return result.status

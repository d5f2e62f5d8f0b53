"""``glemu run``: an unchanged PyOpenGL + GLUT program, headless, its frames saved as PNGs.

The program runs as ``python PROGRAM.py ARGS`` would run it (``sys.argv``, ``__main__``,
its folder first on ``sys.path``), with ``OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``,
``OpenGL.GLUT`` and the rest served by glemu (:mod:`glemu.pyopengl_hook`). A frame ends at
``glutSwapBuffers`` in a double-buffered window and at ``glFlush``/``glFinish`` in a
single-buffered one; after the last frame asked for the program is stopped and the exit
status is 0. The program's own errors give their traceback and status 1, as Python's do;
a program that loops without ending a frame is stopped after ``--max-frame-time`` seconds
of program time, and one that waits for input that will never come is stopped at once.
"""

from __future__ import annotations

import argparse
import os
import runpy
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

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


def parse_keys(text: str) -> list:
    """``"a,<F1>,q"``: one key event per item, delivered after successive frames (an empty
    item delivers nothing after its frame)."""
    from .GLUT import KeyEvent

    events: list[KeyEvent | None] = []
    for item in text.split(","):
        if not item:
            events.append(None)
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
) -> RunResult:
    """Run the program in this process and save its frames; see the module's docstring.

    Runs ``frames`` frames (default: ``frame``, else 1) and saves each of them, or only the
    ``frame``-th when ``frame`` is given. The process's ``sys.argv``, ``sys.path`` and
    ``__main__`` are the program's while it runs and are put back afterwards.
    """
    from . import pyopengl_hook
    from .GLUT import SESSION, Policy, ProgramStopped

    program = Path(program)
    if not program.is_file():
        return RunResult(2, 0, message=f"no such program: {program}")
    total = frames if frames is not None else (frame or 1)
    if total < 1 or (frame is not None and not 1 <= frame <= total):
        return RunResult(2, 0, message=f"--frame {frame} is not among the {total} frames run")
    saved = [frame] if frame is not None else list(range(1, total + 1))
    try:
        paths = _outputs(output, program, saved)
        events = parse_keys(keys) if keys else []
    except ValueError as exc:
        return RunResult(2, 0, message=str(exc))

    pyopengl_hook.install()
    result = RunResult(0, 0)

    def on_frame(window, number: int) -> None:
        result.frames = number
        path = paths.get(number)
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            window.context.save_png(path)
            result.written.append(path)
            print(f"wrote {path} (frame {number}, {window.width}x{window.height})")

    SESSION.reset()
    SESSION.policy = Policy(total, on_frame, events, max_frame_time)
    SESSION.size_override = size
    saved_argv, saved_path = sys.argv, list(sys.path)
    sys.argv = [str(program), *args]
    sys.path.insert(0, str(program.resolve().parent))
    try:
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
        _print_program_traceback(exc)
        result.status = 1
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
        SESSION.policy = Policy()
        SESSION.size_override = None
    missing = [n for n in saved if paths[n] not in result.written]
    if result.status == 0 and missing:
        result.status = 1
        result.message = (
            f"the program ended after {result.frames} frame(s); frame {missing[0]} was asked for"
        )
    return result


def _print_program_traceback(exc: BaseException) -> None:
    """The traceback from the program's first frame on, without glemu run's own."""
    tb = exc.__traceback__
    ours = {str(Path(__file__).resolve()), str(Path(runpy.__file__).resolve()), "<frozen runpy>"}
    while tb is not None and (
        tb.tb_frame.f_code.co_filename in ours
        or str(Path(tb.tb_frame.f_code.co_filename).resolve()) in ours
    ):
        tb = tb.tb_next
    traceback.print_exception(type(exc), exc, tb)


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT, got {text!r}") from exc
    if width < 1 or height < 1:
        raise argparse.ArgumentTypeError(f"the size must be positive, got {text!r}")
    return width, height


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text}")
    return value


OPTIONS = {"-o": True, "--output": True, "--frames": True, "--frame": True, "--size": True,
           "--keys": True, "--max-frame-time": True, "-h": False, "--help": False}  # fmt: skip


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
    parser.add_argument("--frames", type=_positive, help="how many frames to run (default 1)")
    parser.add_argument("--frame", type=_positive, help="save only this frame (numbered from 1)")
    parser.add_argument("--size", type=_size, help="WIDTHxHEIGHT of every window, overriding")
    parser.add_argument(
        "--keys",
        default="",
        help='key events, one after each frame: "a,<F1>,<ESC>,q" (<LEFT>, <SPACE>, ...)',
    )
    parser.add_argument(
        "--max-frame-time",
        type=float,
        default=10.0,
        metavar="SECONDS",
        help="stop a program that runs this long in program time without ending a frame",
    )


def run(args: argparse.Namespace) -> int:
    result = run_program(
        args.program,
        args.args,
        output=args.output,
        frames=args.frames,
        frame=args.frame,
        size=args.size,
        keys=args.keys,
        max_frame_time=args.max_frame_time,
    )
    if result.message:
        print(f"glemu run: {result.message}", file=sys.stderr)
    return result.status

"""The ``glemu`` command. Each command's module is imported only when that command runs, so
that ``glemu render`` and ``glemu run`` never import the Mesa reference harness
(glemu/reference/), which only ``glemu conform`` and ``glemu bench`` need."""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from .. import GL
from ..core.context import Context
from ..core.version import __version__
from . import options
from . import run as run_command


def _scene(name: str) -> Callable[[Any], None]:
    """The function ``--scene package.module:function`` names; UsageError when there is
    none (an error raised by the module itself as it is imported is the scene's own)."""
    module_name, _, function_name = name.partition(":")
    example = "such as glemu.cli.demo:draw_demo"
    if not (module_name and function_name.isidentifier()):
        raise options.UsageError(f"--scene {name}: give package.module:function, {example}")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name is None or not f"{module_name}.".startswith(f"{exc.name}."):
            raise
        raise options.UsageError(
            f"--scene {name}: no module {exc.name} where Python looks (sys.path); give "
            f"package.module:function, {example}"
        ) from None
    function = getattr(module, function_name, None)
    if not callable(function):
        raise options.UsageError(
            f"--scene {name}: {module_name} has no function {function_name}; give "
            f"package.module:function, {example}"
        )
    return function


def _render(args: argparse.Namespace) -> int:
    width, height = args.size
    output = args.output_option or args.output or "glemu-demo.png"
    options.image_output(output, "-o" if args.output_option else "OUTPUT")
    scene = None
    if args.scene:
        try:
            scene = _scene(args.scene)
        except options.UsageError:
            raise
        except Exception as exc:  # the scene module's own error, as it is imported
            run_command.print_program_traceback(exc)
            return 1
    try:
        context = Context(width, height)
    except MemoryError:
        raise options.UsageError(
            f"--size {width}x{height}: not enough memory for its buffers; give a smaller --size"
        ) from None
    context.make_current()
    start = time.perf_counter()
    if scene is not None:
        try:
            scene(GL)
        except Exception as exc:  # the scene's own error: its traceback, as Python's
            run_command.print_program_traceback(exc)
            return 1
    else:
        from .demo import draw_demo

        draw_demo(GL, width, height)
    elapsed = time.perf_counter() - start
    try:
        Path(output).parent.mkdir(parents=True, exist_ok=True)
        path = context.save_png(output)
    except OSError as exc:
        print(f"glemu render: cannot write {output}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    print(f"wrote {path} ({width}x{height}, drawn in {elapsed:.2f} s)")
    return 0


Command = Callable[[argparse.Namespace], int]


def _render_command(parser: argparse.ArgumentParser) -> Command:
    parser.add_argument("output", nargs="?", help="the PNG to write (glemu-demo.png)")
    parser.add_argument(
        "-o", "--output", dest="output_option", metavar="OUTPUT", help="the same, as an option"
    )
    parser.add_argument("--size", type=options.size, default=(512, 384), help="WIDTHxHEIGHT")
    parser.add_argument(
        "--scene", help="a scene function 'package.module:function' taking the GL namespace"
    )
    return _render


def _conform_command(parser: argparse.ArgumentParser) -> Command:
    from ..reference import conform_command

    conform_command.add_arguments(parser)
    return conform_command.run


def _run_command(parser: argparse.ArgumentParser) -> Command:
    run_command.add_arguments(parser)
    return run_command.run


def _compile_command(parser: argparse.ArgumentParser) -> Command:
    from . import compile as compile_command

    compile_command.add_arguments(parser)
    return compile_command.run


def _bench_command(parser: argparse.ArgumentParser) -> Command:
    from ..reference.bench import runner

    runner.add_arguments(parser)
    return runner.run


# name, help, description, what adds the command's arguments and gives its function
COMMANDS: tuple[tuple[str, str, str | None, Callable[[argparse.ArgumentParser], Command]], ...] = (
    (
        "render",
        "draw a scene (the built-in demo by default) into a PNG file",
        None,
        _render_command,
    ),
    (
        "conform",
        "draw the conformance scenes and judge them against Mesa's images",
        None,  # with the rule, by the harness
        _conform_command,
    ),
    (
        "run",
        "run an unchanged PyOpenGL/GLUT program headless and save its frames as PNGs",
        "Run PROGRAM.py as python would, with glemu serving OpenGL.GL, GLU and GLUT, and save "
        "the frames it draws.",
        _run_command,
    ),
    (
        "compile",
        "compile glemu's kernels into the install's cache, for every user of it",
        "Compile every kernel glemu draws with into Numba's cache: run it once after "
        "installing, as the installing user, and no later run of any user compiles.",
        _compile_command,
    ),
    (
        "bench",
        "time benchmark scenes drawn by glemu and by Mesa llvmpipe, side by side",
        "Draw each benchmark scene with glemu and with Mesa llvmpipe (separate processes, the "
        "same scene code and size) and print ms per frame and their ratio; with --startup, "
        "the time from process start to the first frame of glemu run.",
        _bench_command,
    ),
)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="glemu", description="An OpenGL 1.x fixed-function emulator, drawn as Mesa draws."
    )
    parser.add_argument("--version", action="version", version=f"glemu {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    argv = list(sys.argv[1:] if argv is None else argv)
    # The command is the first argument not an option (glemu's own take no values).
    chosen = next((arg for arg in argv if not arg.startswith("-")), None)
    for name, help_text, description, define in COMMANDS:
        command = commands.add_parser(name, help=help_text, description=description)
        if name == chosen:  # only its arguments: the others' modules stay unimported
            command.set_defaults(run=define(command))

    if argv[:1] == ["run"]:
        argv = ["run", *run_command.reorder(argv[1:])]
    args = parser.parse_args(argv)
    args.argv = argv  # recorded with each reference: the command that made it
    try:
        return args.run(args)
    except options.UsageError as exc:
        print(f"glemu {args.command}: {exc}", file=sys.stderr)
        return 2

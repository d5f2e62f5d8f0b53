"""The ``glemu`` command."""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from . import GL, __version__, conform, kernel_cache, options
from . import run as run_command
from .bench import runner as bench_command
from .context import Context


def _scene(name: str) -> Callable[[Any], None]:
    """The function ``--scene package.module:function`` names; UsageError when there is
    none (an error raised by the module itself as it is imported is the scene's own)."""
    module_name, _, function_name = name.partition(":")
    example = "such as glemu.demo:draw_demo"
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


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="glemu", description="An OpenGL 1.x fixed-function emulator, drawn as Mesa draws."
    )
    parser.add_argument("--version", action="version", version=f"glemu {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)

    render = commands.add_parser(
        "render", help="draw a scene (the built-in demo by default) into a PNG file"
    )
    render.add_argument("output", nargs="?", help="the PNG to write (glemu-demo.png)")
    render.add_argument(
        "-o", "--output", dest="output_option", metavar="OUTPUT", help="the same, as an option"
    )
    render.add_argument("--size", type=options.size, default=(512, 384), help="WIDTHxHEIGHT")
    render.add_argument(
        "--scene", help="a scene function 'package.module:function' taking the GL namespace"
    )
    render.set_defaults(run=_render)

    check = commands.add_parser(
        "conform",
        help="draw the conformance scenes and judge them against Mesa's images",
        description=f"Draw the conformance scenes with glemu and compare them with Mesa's. "
        f"Rule: {conform.RULE}.",
    )
    conform.add_arguments(check)
    check.set_defaults(run=conform.run)

    runner = commands.add_parser(
        "run",
        help="run an unchanged PyOpenGL/GLUT program headless and save its frames as PNGs",
        description="Run PROGRAM.py as python would, with glemu serving OpenGL.GL, GLU and "
        "GLUT, and save the frames it draws.",
    )
    run_command.add_arguments(runner)
    runner.set_defaults(run=run_command.run)

    compile_ = commands.add_parser(
        "compile",
        help="compile glemu's kernels into the install's cache, for every user of it",
        description="Compile every kernel glemu draws with into Numba's cache: run it once "
        "after installing, as the installing user, and no later run of any user compiles.",
    )
    kernel_cache.add_arguments(compile_)
    compile_.set_defaults(run=kernel_cache.run)

    bench = commands.add_parser(
        "bench",
        help="time benchmark scenes drawn by glemu and by Mesa llvmpipe, side by side",
        description="Draw each benchmark scene with glemu and with Mesa llvmpipe (separate "
        "processes, the same scene code and size) and print ms per frame and their ratio; "
        "with --startup, the time from process start to the first frame of glemu run.",
    )
    bench_command.add_arguments(bench)
    bench.set_defaults(run=bench_command.run)

    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["run"]:
        argv = ["run", *run_command.reorder(argv[1:])]
    args = parser.parse_args(argv)
    args.argv = argv  # recorded with each reference: the command that made it
    try:
        return args.run(args)
    except options.UsageError as exc:
        print(f"glemu {args.command}: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

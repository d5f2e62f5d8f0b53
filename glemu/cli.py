"""The ``glemu`` command."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence

from . import GL, __version__, conform, kernel_cache
from . import run as run_command
from .bench import runner as bench_command
from .context import Context


def _size(text: str) -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT, got {text!r}") from exc
    return width, height


def _render(args: argparse.Namespace) -> int:
    width, height = args.size
    context = Context(width, height)
    context.make_current()
    start = time.perf_counter()
    if args.scene:
        from .mesa import resolve_scene

        resolve_scene(args.scene)(GL)
    else:
        from .demo import draw_demo

        draw_demo(GL, width, height)
    elapsed = time.perf_counter() - start
    path = context.save_png(args.output)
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
    render.add_argument("output", nargs="?", default="glemu-demo.png", help="the PNG to write")
    render.add_argument("--size", type=_size, default=(512, 384), help="WIDTHxHEIGHT")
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
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

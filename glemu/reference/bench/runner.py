"""The ``glemu bench`` command: each scene timed by glemu and by Mesa llvmpipe in one run.

glemu draws in a worker process of its own (:mod:`.worker`) and Mesa in
:class:`glemu.reference.mesa.MesaRenderer`'s (OSMesa through PyOpenGL; freeglut on Xvfb for the GLUT
teapots), the same scene code at the same size. Each side sets the scene up, draws the
warm-up frames, then the parent asks the sides in turn for ``frames`` timed frames,
``repeat`` times, so that a change in the machine's load falls on both. A repetition's
figure is its mean time per frame; a row shows the median over repetitions, and the ratio
of glemu's to Mesa's (below 1: glemu is faster). The last frame's images are judged by
:mod:`glemu.reference.compare`'s rule, so a row also says whether glemu drew what Mesa drew.
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import statistics
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ...cli.options import UsageError, positive
from ...core.files import save_image, unwritable
from ..compare import compare_images
from ..mesa import MesaRenderer, MesaUnavailable, Worker
from .scenes import SCENES, BenchScene

GLEMU = "glemu"
GLEMU_GOURAUD = "glemu-gouraud"  # the Phong scene's glemu side, shaded per vertex
MESA = "mesa"


@dataclass(frozen=True)
class Options:
    sizes: tuple[int, ...] = (512,)
    threads: int = 2
    scenes: tuple[str, ...] = ("*",)  # fnmatch patterns of scene names
    frames: int | None = None  # None: each scene's own number
    repeat: int = 3
    warmup: int = 1
    save_images: Path | None = None


def selected_scenes(patterns: tuple[str, ...]) -> list[BenchScene]:
    chosen = [s for s in SCENES if any(fnmatch.fnmatchcase(s.name, p) for p in patterns)]
    if not chosen:
        names = ", ".join(s.name for s in SCENES)
        raise ValueError(f"no scene matches {' '.join(patterns)}; the scenes are {names}")
    return chosen


def start_glemu(threads: int) -> Worker:
    """glemu's worker process, ``threads`` Numba threads and row bands."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "GLEMU_SHADING")}
    env["NUMBA_NUM_THREADS"] = str(threads)
    return Worker(
        "glemu",
        env,
        "glemu's bench worker died",
        module="glemu.reference.bench.worker",
        renderer="glemu",
    )


def _sides(scene: BenchScene, glemu: Worker, mesa: MesaRenderer | None) -> list[tuple]:
    """(label, worker, shading) of each side drawing ``scene``."""
    sides = [(GLEMU, glemu, "phong" if scene.phong else "gouraud")]
    if scene.phong:
        sides.append((GLEMU_GOURAUD, glemu, "gouraud"))
    if mesa is not None:
        sides.append((MESA, mesa.bench_worker(scene.glut), None))
    return sides


def bench_scene(
    scene: BenchScene, size: int, options: Options, glemu: Worker, mesa: MesaRenderer | None
) -> dict[str, Any]:
    """One row: every side's milliseconds per frame of each repetition, and the images."""
    frames = options.frames or scene.frames
    row: dict[str, Any] = {
        "scene": scene.name,
        "what": scene.what,
        "size": size,
        "window": scene.window(size),
        "frames": frames,
        "repeat": options.repeat,
        "warmup": options.warmup,
    }
    try:
        sides = _sides(scene, glemu, mesa)
    except MesaUnavailable as exc:  # freeglut or Xvfb missing: glemu's figures alone
        row["mesa_unavailable"] = str(exc)
        sides = _sides(scene, glemu, None)
    started = []
    ms: dict[str, list[float]] = {label: [] for label, _, _ in sides}
    images: dict[str, np.ndarray] = {}
    try:
        for label, worker, shading in sides:
            key = f"{scene.name}/{label}"
            request = ("bench_start", key, scene.function, *scene.window(size), options.warmup)
            worker.call((*request, shading))
            started.append((label, worker, key))
        for _ in range(options.repeat):
            for label, worker, key in started:
                times = worker.call(("bench_frames", key, frames))
                ms[label].append(1000.0 * sum(times) / len(times))
    except (RuntimeError, MesaUnavailable) as exc:
        row["error"] = str(exc)
    finally:
        for label, worker, key in started:
            try:
                images[label] = worker.call(("bench_finish", key))
            except (RuntimeError, MesaUnavailable) as exc:
                row.setdefault("error", str(exc))
    if "error" in row:
        return row
    _summarize(row, scene, ms, images)
    if options.save_images is not None:
        _save_images(options.save_images, scene.name, size, images)
    return row


def _summarize(
    row: dict[str, Any], scene: BenchScene, ms: dict[str, list[float]], images: dict
) -> None:
    medians = {label: statistics.median(values) for label, values in ms.items()}
    row["ms"] = {label: {"median": medians[label], "repetitions": ms[label]} for label in ms}
    row["glemu_ms"] = medians[GLEMU]
    row["mesa_ms"] = medians.get(MESA)
    row["ratio"] = medians[GLEMU] / medians[MESA] if MESA in medians else None
    if scene.phong:
        row["gouraud_ms"] = medians[GLEMU_GOURAUD]
        row["phong_over_gouraud"] = medians[GLEMU] / medians[GLEMU_GOURAUD]
    if scene.calls_per_frame:
        row["calls_per_frame"] = scene.calls_per_frame
        row["ns_per_call"] = {
            label: 1e6 * value / scene.calls_per_frame for label, value in medians.items()
        }
    if MESA in images:
        # Per-pixel shading is not Mesa's per-vertex shading: there glemu's Gouraud side is
        # the one that must draw what Mesa draws.
        ours = images[GLEMU_GOURAUD if scene.phong else GLEMU]
        result = compare_images(ours, images[MESA])
        row["image"] = {
            "compared": GLEMU_GOURAUD if scene.phong else GLEMU,
            "passed": result.passed,
            "bad_pixels": result.bad_pixels,
            "pixels": result.pixels,
            "max_difference": result.max_difference,
        }


def _save_images(folder: Path, name: str, size: int, images: dict[str, np.ndarray]) -> None:
    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    for label, image in images.items():
        save_image(Image.fromarray(image, "RGBA"), folder / f"{name}-{size}-{label}.png")


def run_bench(options: Options, progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Every selected scene at every size: the header facts and the rows."""
    scenes = selected_scenes(options.scenes)
    glemu = start_glemu(options.threads)
    report: dict[str, Any] = {
        "warmup": options.warmup,
        "glemu_threads": options.threads,
        "llvmpipe_threads": os.environ.get("LP_NUM_THREADS", f"default ({os.cpu_count()})"),
        "cpus": os.cpu_count(),
        "rows": [],
    }
    try:
        mesa: MesaRenderer | None = MesaRenderer()
        report["mesa"] = f"{mesa.info.renderer}, {mesa.info.version}"
    except MesaUnavailable as exc:
        mesa = None
        report["mesa_unavailable"] = str(exc)
    try:
        for size in options.sizes:
            for scene in scenes:
                if progress:
                    width, height = scene.window(size)
                    progress(f"{scene.name} at {width}x{height} ...")
                report["rows"].append(bench_scene(scene, size, options, glemu, mesa))
    finally:
        glemu.close()
        if mesa is not None:
            mesa.close()
    return report


# -- output ------------------------------------------------------------------------------


def _ms(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}"


def _notes(row: dict[str, Any]) -> str:
    notes = []
    if "ns_per_call" in row:
        calls = row["ns_per_call"]
        text = f"{calls[GLEMU]:.0f} ns/call"
        if MESA in calls:
            text += f" (PyOpenGL into Mesa {calls[MESA]:.0f})"
        notes.append(f"{text}, {row['calls_per_frame']} calls/frame")
    if "phong_over_gouraud" in row:
        notes.append(
            f"Phong {row['phong_over_gouraud']:.2f}x glemu's Gouraud ({row['gouraud_ms']:.1f} ms)"
            + ("; Mesa's is Gouraud" if row.get("mesa_ms") is not None else "")
        )
    if "mesa_unavailable" in row:
        notes.append("Mesa unavailable for this scene")
    return "; ".join(notes)


def _image(row: dict[str, Any]) -> str:
    image = row.get("image")
    if image is None:
        return "-"
    if image["passed"]:
        return "same"
    return f"DIFFERS ({image['bad_pixels']} px)"


def format_report(report: dict[str, Any]) -> str:
    lines = []
    if "mesa" in report:
        lines.append(
            f"Mesa: {report['mesa']}, llvmpipe threads {report['llvmpipe_threads']}; "
            f"glemu: {report['glemu_threads']} thread(s); {report['cpus']} CPUs"
        )
    else:
        lines.append(f"Mesa is unavailable ({report['mesa_unavailable']}): glemu's figures only")
    header = f"{'scene':<10} {'size':>9} {'frames':>6} {'glemu ms':>9} {'Mesa ms':>9} "
    header += f"{'glemu/Mesa':>10}  {'image':<8} notes"
    lines.append(header)
    for row in report["rows"]:
        width, height = row["window"]
        start = f"{row['scene']:<10} {width:>4}x{height:<4} "
        start += f"{row['frames']:>3}x{row['repeat']:<2}"
        if "error" in row:
            lines.append(f"{start} ERROR: {row['error'].strip().splitlines()[-1]}")
            continue
        ratio = "-" if row["ratio"] is None else f"{row['ratio']:.2f}x"
        lines.append(
            f"{start} {_ms(row['glemu_ms']):>9} {_ms(row['mesa_ms']):>9} "
            f"{ratio:>10}  {_image(row):<8} {_notes(row)}"
        )
    lines.append(
        "ms per frame (draw + glFinish), the median of the repetitions (frames x repetitions, "
        f"after {report['warmup']} warm-up frame(s)); image: glemu's last frame judged "
        "against Mesa's by glemu.reference.compare's rule"
    )
    return "\n".join(lines)


# -- the command line --------------------------------------------------------------------


def add_arguments(parser: argparse.ArgumentParser) -> None:
    names = ", ".join(s.name for s in SCENES)
    parser.add_argument(
        "scenes", nargs="*", default=["*"], help=f"scene names or patterns (default all: {names})"
    )
    parser.add_argument(
        "--size",
        type=positive,
        nargs="+",
        default=[512],
        help="window widths, each a run of every scene (512; square, teapots.c's 5:6)",
    )
    parser.add_argument(
        "--threads", type=positive, default=2, help="glemu's threads and row bands (2)"
    )
    parser.add_argument("--frames", type=positive, help="timed frames per repetition")
    parser.add_argument("--repeat", type=positive, default=3, help="repetitions (3)")
    parser.add_argument("--warmup", type=int, default=1, help="untimed frames first (1)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of the table")
    parser.add_argument("--save-images", type=Path, help="write each side's last frame here")
    parser.add_argument(
        "--startup",
        action="store_true",
        help="measure glemu run's start-up instead: process start to first frame written",
    )
    parser.add_argument(
        "--program",
        type=Path,
        action="append",
        help="with --startup: the program to run (default examples/teapots.py; repeatable)",
    )


def run(args: argparse.Namespace) -> int:
    if args.startup:
        from . import startup

        return startup.run(args)
    options = Options(
        sizes=tuple(args.size),
        threads=args.threads,
        scenes=tuple(args.scenes),
        frames=args.frames,
        repeat=args.repeat,
        warmup=max(0, args.warmup),
        save_images=args.save_images,
    )
    try:
        selected_scenes(options.scenes)
    except ValueError as exc:
        print(f"glemu bench: {exc}", file=sys.stderr)
        return 2
    problem = options.save_images and unwritable(options.save_images / "image.png")
    if problem:
        raise UsageError(
            f"--save-images {options.save_images}: {problem}; give a folder you can write to"
        )
    try:
        report = run_bench(options, lambda text: print(text, file=sys.stderr, flush=True))
    except MesaUnavailable as exc:  # what glemu's own worker raises when it cannot start
        print(f"glemu bench: {exc}", file=sys.stderr)
        return 1
    print(json.dumps(report, indent=2) if args.json else format_report(report))
    return 1 if any("error" in row for row in report["rows"]) else 0

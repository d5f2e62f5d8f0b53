"""``glemu bench --startup``: from process start to the first frame ``glemu run`` writes.

Each run is a fresh ``python -m glemu.cli run PROGRAM -o FRAME.png`` timed from just
before the process is started to the modification time of the PNG it writes (the same
wall clock), and to its exit. The cold run has an empty Numba cache (``NUMBA_CACHE_DIR``
a new temporary folder), so every kernel it uses is compiled; the warm runs that follow use
the cache the cold run filled. Python's own bytecode caches are left as they are. For
scale, the warm runs are followed by as many processes that only import glemu's GL, GLU
and GLUT (no context, no kernel).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
DEFAULT_PROGRAM = EXAMPLES / "teapots.py"
IMPORTS = "import glemu.GL, glemu.GLU, glemu.GLUT"  # the imports-alone figure's program


def time_run(program: Path, cache: Path, frame: Path) -> dict[str, float]:
    """Seconds from process start to the first frame written, and to the process's exit."""
    frame.unlink(missing_ok=True)
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
    command = [sys.executable, "-m", "glemu.cli", "run", str(program), "-o", str(frame)]
    start = time.time()  # the clock file modification times are stamped with
    finished = subprocess.run(command, env=env, capture_output=True, text=True)
    exited = time.time() - start
    if finished.returncode != 0 or not frame.exists():
        raise RuntimeError(
            f"glemu run {program} failed ({finished.returncode}):\n{finished.stderr.strip()}"
        )
    return {"first_frame": frame.stat().st_mtime - start, "exit": exited}


def time_import(cache: Path) -> float:
    """Seconds for a process that imports glemu's namespaces and exits."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache))
    start = time.time()
    subprocess.run([sys.executable, "-c", IMPORTS], env=env, check=True)
    return time.time() - start


def measure(program: Path, warm_runs: int) -> dict[str, Any]:
    """One cold run (an empty Numba cache), then ``warm_runs`` runs with the cache it made,
    and as many runs of the imports alone."""
    with tempfile.TemporaryDirectory(prefix="glemu-bench-startup-") as folder:
        cache, frame = Path(folder) / "numba-cache", Path(folder) / "frame.png"
        cold = time_run(program, cache, frame)
        warm = [time_run(program, cache, frame) for _ in range(warm_runs)]
        imports = [time_import(cache) for _ in range(warm_runs)]
    return {
        "program": str(program),
        "cold": cold,
        "warm": {
            "first_frame": statistics.median(run["first_frame"] for run in warm),
            "exit": statistics.median(run["exit"] for run in warm),
            "runs": warm,
        },
        "imports_only": statistics.median(imports),
    }


def format_figures(figures: list[dict[str, Any]]) -> str:
    lines = [f"{'program':<28} {'cache':<6} {'first frame s':>13} {'exit s':>8}"]
    for entry in figures:
        name = Path(entry["program"]).name
        warm = entry["warm"]
        lines.append(
            f"{name:<28} {'warm':<6} {warm['first_frame']:>13.2f} {warm['exit']:>8.2f}"
            f"  (median of {len(warm['runs'])})"
        )
        cold = entry["cold"]
        lines.append(f"{name:<28} {'empty':<6} {cold['first_frame']:>13.2f} {cold['exit']:>8.2f}")
        lines.append(f"{'(imports alone)':<28} {'warm':<6} {'':>13} {entry['imports_only']:>8.2f}")
    lines.append(
        "seconds from process start (python -m glemu.cli run PROGRAM) to the first frame's "
        "PNG written, and to exit; empty: a fresh NUMBA_CACHE_DIR, warm: the cache it filled; "
        f"imports alone: python -c '{IMPORTS}'"
    )
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    programs = args.program or [DEFAULT_PROGRAM]
    for program in programs:
        if not program.is_file():
            print(f"glemu bench --startup: no such program: {program}", file=sys.stderr)
            return 2
    figures = []
    for program in programs:
        print(f"start-up of {program.name} ...", file=sys.stderr, flush=True)
        try:
            figures.append(measure(program, args.repeat))
        except RuntimeError as exc:
            print(f"glemu bench --startup: {exc}", file=sys.stderr)
            return 1
    print(json.dumps(figures, indent=2) if args.json else format_figures(figures))
    return 0

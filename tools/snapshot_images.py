"""Snapshot every image glemu draws for the tests, and compare two snapshots bit for bit.

Issue 18 restructures the pipeline with the pixels unchanged. This tool draws, with glemu
alone (no Mesa), what the tests draw:

* ``conform/``: every conformance scene (``conformance/scenes/<group>/*.py``) as
  ``glemu conform`` draws it, and the lighting and shading groups again per pixel
  (``Context(shading="phong")``);
* ``scenes/``: every scene registered in ``tests/scenes_*.py`` (core, GLU, hostile,
  lighting, lines, polygon modes) at its registered size, and the lighting scenes again
  per pixel, as ``tests/test_phong.py`` draws them;
* ``bench/``: every scene of ``glemu bench`` at the bench's size(s), its first frames;
* ``examples/``: every ``examples/*.py`` as ``glemu run`` runs it, several frames;
* ``programs/``: every program the tests run (``tests/programs/*.py`` with the options
  ``tests/test_run.py`` gives them, and the corpus of ``tests/programs/corpus/corpus.toml``
  with its frame, seed and clock), each in a process of its own as the tests run them;
* ``differential/``: the differential tester's sequences (``tests/differential``) on
  glemu: the buffers each leaves and every observation the tester compares with Mesa;
* ``fuzz/``: the rasterizer fuzzer's derandomized cases (``tests/fuzz_raster.py``).

Each image is saved as its buffers' raw bytes (color RGBA8 top row first, depth, stencil;
zlib-compressed) with ``manifest.json``: name -> each buffer's sha256, shape and dtype, and
what ran (exit status, errors), and the git commit. ``compare BEFORE AFTER`` prints every
name that differs or is missing, with its count of differing pixels, and exits 1 if any.

    python3 tools/snapshot_images.py take /work/snapshots/before [--jobs 2]
    python3 tools/snapshot_images.py compare /work/snapshots/before /work/snapshots/after

``--repo CHECKOUT`` draws with another checkout's glemu, tests and scenes (this file's by
default), so that a branch without this tool can be snapshotted too.

Items run in worker processes (``--jobs`` at a time), each group in a fresh process and
in a fixed order, so that nothing depends on the scheduling; Numba's thread count is left
at its default. The only code that reaches into glemu's modules beyond its public API
(``glemu.Context``, ``glemu.GL``/``GLU``/``GLUT``, ``glemu.install``, ``glemu.run_program``)
is in the section "glemu internals" below: update it there when modules move. Besides, it
uses the tests' own modules, which move with glemu: the ``SCENES`` registries of
``tests/scenes_*.py``, ``differential.generator.generate``, ``differential.campaign.BATCH``
and ``differential.runner.run_glemu`` (which leaves its context current), and
``fuzz_raster.cases()`` with its ``Case`` (``width``, ``height``, ``phong``, ``setup``,
``steps``, ``program()``). A case's or sequence's input is hashed into its entry, so that
compare tells a changed generator from changed pixels.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib
import importlib.util
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import zlib
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
REPO = ROOT  # the checkout whose glemu draws (--repo; the workers get it too)
MANIFEST = "manifest.json"
FORMAT = 1

KINDS = ("conform", "scenes", "bench", "examples", "programs", "differential", "fuzz")

# What the tests use, as defaults (tests/test_differential.py, tests/fuzz_raster.py,
# glemu bench's --size).
DIFFERENTIAL_SEED, DIFFERENTIAL_CALLS, DIFFERENTIAL_SEQUENCES = 20240, 50, 2000
FUZZ_EXAMPLES = 200
BENCH_SIZES = (512, 1024)  # the default, and the README's second
BENCH_FRAMES = 2  # the warm-up frame and the first timed one (caches kept from frame 1)

# Conformance groups drawn a second time per pixel.
CONFORM_PHONG_GROUPS = ("lighting", "shading")
# tests/scenes_*.py modules whose scenes are drawn a second time per pixel.
SCENES_PHONG_MODULES = ("scenes_lighting",)
# Scenes the tests draw that their module does not register: name -> window, each drawn
# per vertex and per pixel (tests/test_phong.py draws these at 96 x 96).
UNREGISTERED_SCENES = {
    "scenes_lighting": {
        "sphere_coarse": (96, 96),
        "sphere_fine": (96, 96),
        "flat_plane_one_normal": (96, 96),
        "phong_shade_model": (96, 96),
    },
}

# examples: frames run (and saved) for each, default EXAMPLE_FRAMES; the README's images
# are frame 4 of movelight and frame 10 of gears. Argument variants: tests/test_run.py
# runs shading.py with --portable, the README without.
EXAMPLE_FRAMES = 3
EXAMPLE_FRAMES_OF = {"movelight": 4, "gears": 10}
EXAMPLE_ARGS_OF: dict[str, list[tuple[str, list[str]]]] = {
    "shading": [("", []), ("portable", ["--portable"])],
}

# tests/programs/*.py not in the corpus manifest: how tests/test_run.py and
# tests/test_cli_robustness.py run them (a list of runs; None: not a program).
PROGRAM_RUNS: dict[str, list[dict[str, Any]] | None] = {
    "sibling_colors.py": None,  # the module animate.py imports
    "animate.py": [
        {"tag": "", "args": ["--x", "1"], "frames": 4},
        {"tag": "size30x20", "frames": 3, "size": [30, 20]},
    ],
    "keys.py": [{"keys": "r,<LEFT>,,q", "frames": 5}],  # q quits after frame 3: status 1
    "seeded.py": [{"seed": 5}],
    "stuck.py": [{"args": ["idle"], "frames": 1}],  # frame 1, then it would never end
    "spins.py": [{"max_frame_time": 1.0}],  # loops without a frame: stopped after 1 s
    "raises.py": [{"max_frame_time": 1.0}],
    "unimplemented.py": [{"max_frame_time": 1.0}],
    "bad_argument.py": [{"max_frame_time": 1.0}],
}
CORPUS_MAX_FRAME_TIME = 5.0  # tests/test_corpus.py's
PROGRAM_TIMEOUT = 120.0  # seconds of wall time for one program (tests/test_corpus.py's)
TASK_TIMEOUT = 1800.0  # seconds for one worker process


# == glemu internals ========================================================================
# Everything here reaches past glemu's public API; update it when modules move.


def buffers_of(context: Any) -> dict[str, np.ndarray]:
    """The context's buffers (every waiting batch drawn): color RGBA8, top row first, by the
    public read_rgba; depth (24 bits in uint32) and stencil from its framebuffer."""
    color = context.read_rgba()
    framebuffer = context.framebuffer  # (draws what waits, as read_rgba did)
    return {
        "color": color,
        "depth": np.array(framebuffer.depth, copy=True),
        "stencil": np.array(framebuffer.stencil, copy=True),
    }


def fresh_glut(argv0: str) -> None:
    """A fresh GLUT session, initialized: what glemu conform and the bench worker do before
    a scene that calls GLUT."""
    from glemu import GLUT

    GLUT.SESSION.reset()
    GLUT.glutInit([argv0])


def bench_scenes_module() -> ModuleType:
    """glemu bench's scenes (``SCENES``: BenchScene rows; the functions they name)."""
    return _import_first(
        ["glemu.bench.scenes", "glemu.reference.bench.scenes", "glemu.reference.bench_scenes"],
        "bench/scenes.py",
    )


@contextmanager
def captured_frames() -> Iterator[dict[str, dict[str, np.ndarray]]]:
    """The buffers of each frame glemu.run_program saves, by the path it saves it to:
    run_program writes a frame with its window's ``Context.save_png``."""
    import glemu

    frames: dict[str, dict[str, np.ndarray]] = {}
    original = glemu.Context.save_png

    def save_png(self: Any, path: Any) -> Any:
        frames[str(Path(path).resolve())] = buffers_of(self)
        return original(self, path)

    glemu.Context.save_png = save_png
    try:
        yield frames
    finally:
        glemu.Context.save_png = original


def _import_first(names: list[str], tail: str) -> ModuleType:
    """The first of ``names`` that imports, else the module of glemu's package whose file
    path ends with ``tail``."""
    for name in names:
        try:
            return importlib.import_module(name)
        except ModuleNotFoundError:
            continue
    import glemu

    package = Path(glemu.__file__).resolve().parent
    for path in sorted(package.rglob(Path(tail).name)):
        if path.as_posix().endswith(tail):
            dotted = ".".join(path.relative_to(package.parent).with_suffix("").parts)
            return importlib.import_module(dotted)
    raise ModuleNotFoundError(f"none of {names} (nor any glemu module */{tail}) imports")


# == items ===================================================================================


@dataclass
class Task:
    """What one worker process runs: items of one kind, in order."""

    key: str  # unique, for its log and result files
    kind: str
    items: list[dict[str, Any]]
    cost: float = 1.0  # a guess, to start the long tasks first
    options: dict[str, Any] = field(default_factory=dict)


def conform_tasks(root: Path) -> list[Task]:
    scenes = sorted(
        p for p in (root / "conformance" / "scenes").glob("*/*.py") if not p.name.startswith("_")
    )
    items = []
    for path in scenes:
        relative = path.relative_to(root / "conformance" / "scenes").with_suffix("").as_posix()
        items.append({"name": f"conform/{relative}", "path": str(path), "shading": None})
    for path in scenes:
        if path.parent.name in CONFORM_PHONG_GROUPS:
            relative = path.relative_to(root / "conformance" / "scenes").with_suffix("")
            name = f"conform-phong/{relative.as_posix()}"
            items.append({"name": name, "path": str(path), "shading": "phong"})
    return [Task("conform", "conform", items, cost=len(items) * 0.1)]


def scenes_tasks(root: Path) -> list[Task]:
    """One task per tests/scenes_*.py module; the scenes are read from its registry in the
    worker (importing the module here would import glemu's namespace in the parent)."""
    tasks = []
    for path in sorted((root / "tests").glob("scenes_*.py")):
        module = path.stem
        tasks.append(Task(f"scenes-{module}", "scenes", [], 3.0, {"module": module}))
        if module in SCENES_PHONG_MODULES:
            options = {"module": module, "shading": "phong"}
            tasks.append(Task(f"scenes-{module}-phong", "scenes", [], 3.0, options))
    return tasks


def bench_tasks(sizes: tuple[int, ...]) -> list[Task]:
    """One task per bench scene and size."""
    sys.path.insert(0, str(REPO))
    names = [scene.name for scene in bench_scenes_module().SCENES]
    return [
        Task(f"bench-{name}-{size}", "bench", [], 30.0, {"scene": name, "size": size})
        for name in names
        for size in sizes
    ]


def example_tasks(root: Path) -> list[Task]:
    tasks = []
    for path in sorted((root / "examples").glob("*.py")):
        for tag, args in EXAMPLE_ARGS_OF.get(path.stem, [("", [])]):
            name = f"examples/{path.stem}" + (f"-{tag}" if tag else "")
            run = {
                "name": name,
                "program": str(path),
                "args": args,
                "frames": EXAMPLE_FRAMES_OF.get(path.stem, EXAMPLE_FRAMES),
                "cwd": "temporary",
            }
            tasks.append(Task(name.replace("/", "-"), "program", [run], 4.0))
    return tasks


def _corpus_manifest(root: Path) -> list[dict[str, Any]]:
    import tomllib

    with (root / "tests" / "programs" / "corpus" / "corpus.toml").open("rb") as file:
        return tomllib.load(file)["program"]


def program_tasks(root: Path) -> list[Task]:
    programs = root / "tests" / "programs"
    runs: list[dict[str, Any]] = []
    corpus = _corpus_manifest(root)
    listed = {entry["file"] for entry in corpus}
    for entry in corpus:
        # frames 1..frame, all saved (the test compares the last); with its seed and clock
        runs.append(
            {
                "name": "programs/" + entry["file"].removesuffix(".py"),
                "program": str(programs / entry["file"]),
                "args": list(entry.get("args", ())),
                "frames": entry.get("frame", 1),
                "size": _size(entry.get("size", "")),
                "seed": entry.get("seed"),
                "clock": entry.get("clock"),
                "max_frame_time": CORPUS_MAX_FRAME_TIME,
                "cwd": "program",
            }
        )
    for path in sorted(programs.glob("*.py")):
        if path.name in listed:
            continue
        variants = PROGRAM_RUNS.get(path.name, [{}])
        for variant in variants or []:
            tag = variant.get("tag", "")
            run = {
                "name": f"programs/{path.stem}" + (f"-{tag}" if tag else ""),
                "program": str(path),
                "args": variant.get("args", []),
                "frames": variant.get("frames", 1),
                "size": variant.get("size"),
                "keys": variant.get("keys", ""),
                "seed": variant.get("seed"),
                "max_frame_time": variant.get("max_frame_time", 10.0),
                "cwd": "temporary",
            }
            runs.append(run)
    return [Task(run["name"].replace("/", "-"), "program", [run], 2.0) for run in runs]


def _size(text: str) -> list[int] | None:
    if not text:
        return None
    width, height = text.split("x")
    return [int(width), int(height)]


def differential_tasks(sequences: int, chunks: int) -> list[Task]:
    tasks = []
    per = -(-sequences // chunks)
    for first in range(0, sequences, per):
        options = {
            "seed": DIFFERENTIAL_SEED,
            "calls": DIFFERENTIAL_CALLS,
            "sequences": sequences,
            "first": first,
            "last": min(sequences, first + per),
        }
        tasks.append(Task(f"differential-{first}", "differential", [], sequences / chunks, options))
    return tasks


def fuzz_tasks(examples: int, chunks: int) -> list[Task]:
    tasks = []
    per = -(-examples // chunks)
    for first in range(0, examples, per):
        options = {"examples": examples, "first": first, "last": min(examples, first + per)}
        tasks.append(Task(f"fuzz-{first}", "fuzz", [], examples / chunks, options))
    return tasks


# == drawing (in the worker processes) =======================================================


class Store:
    """Writes each item's buffers under ``out/data`` and keeps its manifest entry."""

    def __init__(self, out: Path) -> None:
        self.out = out
        self.entries: dict[str, dict[str, Any]] = {}
        self.failed: dict[str, str] = {}

    def save(
        self, name: str, buffers: dict[str, np.ndarray | bytes], meta: dict[str, Any] | None = None
    ) -> None:
        if name in self.entries:
            raise ValueError(f"two items are named {name}")
        entry: dict[str, Any] = {"buffers": {}, "meta": meta or {}}
        for buffer, value in buffers.items():
            if isinstance(value, bytes):  # text: one observation a line
                raw, shape, dtype = value, [value.count(b"\n") + 1], "text"
            else:
                array = np.ascontiguousarray(value)
                raw, shape, dtype = array.tobytes(), list(array.shape), str(array.dtype)
            relative = f"data/{_file_name(name)}.{buffer}.z"
            path = self.out / relative
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(zlib.compress(raw, 3))
            entry["buffers"][buffer] = {
                "sha256": hashlib.sha256(raw).hexdigest(),
                "shape": shape,
                "dtype": dtype,
                "file": relative,
            }
        self.entries[name] = entry

    def fail(self, name: str, message: str) -> None:
        self.failed[name] = message


def _file_name(name: str) -> str:
    return "".join(c if c.isalnum() or c in "._/-" else "_" for c in name)


def _exception_line(exc: BaseException) -> str:
    message = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {message[0] if message else ''}"


def draw_conform(task: Task, store: Store) -> None:
    import glemu
    from glemu.reference.scenes import load_scene, uses_glut

    glemu.install()  # the scenes import OpenGL.GL
    for item in task.items:
        path = Path(item["path"])
        meta: dict[str, Any] = {}
        try:
            if uses_glut(path):
                fresh_glut("glemu-conform")
            module = load_scene(path)
            context = glemu.Context(module.WIDTH, module.HEIGHT, shading=item["shading"])
        except Exception as exc:  # noqa: BLE001 - a scene that cannot load has no image
            store.fail(item["name"], _exception_line(exc))
            continue
        context.make_current()
        try:
            module.draw()
        except Exception as exc:  # noqa: BLE001 - glemu conform shows what was drawn
            meta["error"] = _exception_line(exc)
        store.save(item["name"], buffers_of(context), meta)


def draw_scenes(task: Task, store: Store) -> None:
    import glemu
    import glemu.GL

    sys.path.insert(0, str(REPO / "tests"))
    module_name = task.options["module"]
    shading = task.options.get("shading")
    module = importlib.import_module(module_name)
    prefix = f"scenes/{module_name}" + ("-phong" if shading else "")
    scenes = dict(module.SCENES)
    extra = UNREGISTERED_SCENES.get(module_name, {})
    if set(scenes) & set(extra):
        raise ValueError(f"{sorted(set(scenes) & set(extra))} are registered now: "
                         "drop them from UNREGISTERED_SCENES")  # fmt: skip
    scenes.update(extra)
    for function_name, (width, height) in sorted(scenes.items()):
        name = f"{prefix}/{function_name}"
        meta: dict[str, Any] = {}
        context = glemu.Context(width, height, shading=shading)
        context.make_current()
        try:
            getattr(module, function_name)(glemu.GL)
        except Exception as exc:  # noqa: BLE001 - recorded, with what was drawn
            meta["error"] = _exception_line(exc)
        store.save(name, buffers_of(context), meta)


def _resolve(name: str) -> Callable[..., Any]:
    module_name, _, function_name = name.partition(":")
    return getattr(importlib.import_module(module_name), function_name)


def draw_bench(task: Task, store: Store) -> None:
    import glemu
    from glemu import GL, GLU, GLUT

    fresh_glut("glemu-bench")  # as the bench's worker: teapots call glutSolidTeapot
    size, frames = task.options["size"], BENCH_FRAMES
    for scene in bench_scenes_module().SCENES:
        if scene.name != task.options["scene"]:
            continue
        width, height = scene.window(size)
        context = glemu.Context(width, height, shading="phong" if scene.phong else None)
        context.make_current()
        draw_frame = _resolve(scene.function)(GL, GLU, GLUT, width, height)
        for frame in range(1, frames + 1):
            draw_frame()
            GL.glFinish()
            store.save(f"bench/{scene.name}-{size}/frame{frame}", buffers_of(context))


def draw_differential(task: Task, store: Store) -> None:
    import glemu

    sys.path.insert(0, str(REPO / "tests"))
    from differential import campaign, generator, runner

    # The sequences run_campaign generates for this seed, count and length.
    options = task.options
    seed, count, length = options["seed"], options["sequences"], options["calls"]
    sequences: list[Any] = []
    for first in range(0, count, campaign.BATCH):
        batch = min(campaign.BATCH, count - first)
        sequences += generator.generate(seed * 1_000_003 + first, batch, length)
    for index in range(options["first"], options["last"]):
        calls = sequences[index]
        name = f"differential/seed{options['seed']}-{index:04d}"
        (observations,) = runner.run_glemu([calls])
        buffers: dict[str, np.ndarray | bytes] = dict(buffers_of(glemu.current_context()))
        buffers["observations"] = "\n".join(repr(o) for o in observations).encode()
        store.save(name, buffers, {"input": _sha(repr(calls))})


def draw_fuzz(task: Task, store: Store) -> None:
    import glemu

    sys.path.insert(0, str(REPO / "tests"))
    import fuzz_raster
    from hypothesis import HealthCheck, Phase, given, settings

    options = task.options
    cases: list[Any] = []

    @settings(
        max_examples=options["examples"],
        derandomize=True,
        database=None,
        deadline=None,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )
    @given(fuzz_raster.cases())
    def collect(case: Any) -> None:
        cases.append(case)

    collect()
    for index in range(options["first"], min(options["last"], len(cases))):
        case = cases[index]
        name = f"fuzz/case{index:04d}"
        meta: dict[str, Any] = {"input": _sha(case.program())}
        shading = "phong" if case.phong else None
        context = glemu.Context(case.width, case.height, shading=shading)
        context.make_current()
        try:
            for function, args in case.setup + case.steps:
                getattr(glemu.GL, function)(*args)
        except Exception as exc:  # noqa: BLE001 - the fuzzer would fail: recorded
            meta["error"] = _exception_line(exc)
        store.save(name, buffers_of(context), meta)
    if options["first"] == 0:
        store.save("fuzz/generated", {"count": np.array([len(cases)], np.int64)})


def _sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


# The corpus's setup (tests/test_corpus.py): Python's and numpy's generators seeded, and
# time.time stopped, for the programs that draw random numbers or animate by the clock.
def _program_setup(seed: Any, clock: Any) -> None:
    import random

    if seed is not None:
        random.seed(int(seed))
        np.random.seed(int(seed))
    if clock is not None:
        time.time = lambda: float(clock)


def draw_program(task: Task, store: Store) -> None:
    """One program run by glemu.run_program in this process, as ``glemu run`` runs it."""
    (run,) = task.items
    program = Path(run["program"])
    scratch = Path(tempfile.mkdtemp(prefix="glemu-snapshot-"))
    try:
        os.chdir(program.parent if run["cwd"] == "program" else scratch)
        _program_setup(run.get("seed"), run.get("clock"))
        import glemu

        pattern = str(scratch / "frame{:03d}.png")
        size = tuple(run["size"]) if run.get("size") else None
        errors = _Tee(sys.stderr)
        with captured_frames() as frames, _redirected_output(errors):
            result = glemu.run_program(
                program,
                run["args"],
                output=pattern,
                frames=run["frames"],
                size=size,
                keys=run.get("keys", ""),
                max_frame_time=run.get("max_frame_time", 10.0),
                timeout=PROGRAM_TIMEOUT,
            )
        sys.stdout.flush()
        message = result.message or (errors.last_line() if result.status else "")
        meta = {"status": result.status, "frames": result.frames, "message": message}
        written = [Path(p).resolve() for p in result.written]
        for number in range(1, run["frames"] + 1):
            path = Path(pattern.format(number)).resolve()
            if path not in written:
                continue
            if str(path) not in frames:
                raise RuntimeError(f"frame {number} was written but not captured: update "
                                   "captured_frames()")  # fmt: skip
            store.save(f"{run['name']}/frame{number:03d}", frames[str(path)], meta)
        if not written:
            store.fail(run["name"], f"status {result.status}, no frame: {message}")
    finally:
        os.chdir(REPO)
        shutil.rmtree(scratch, ignore_errors=True)


class _Tee:
    """A text stream that passes everything on and keeps the end of what was written."""

    def __init__(self, stream: Any) -> None:
        self.stream, self.text = stream, ""

    def write(self, text: str) -> int:
        self.text = (self.text + text)[-4000:]
        return self.stream.write(text)

    def flush(self) -> None:
        self.stream.flush()

    def last_line(self) -> str:
        lines = [line.strip() for line in self.text.splitlines()]
        lines = [line for line in lines if sum(map(str.isalnum, line)) > 2]
        lines = [line for line in lines if not line.startswith("wrote ")]  # run_program's
        return lines[-1] if lines else ""


@contextmanager
def _redirected_output(stream: Any) -> Iterator[None]:
    saved = sys.stdout, sys.stderr
    sys.stdout = sys.stderr = stream
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved


DRAW: dict[str, Callable[[Task, Store], None]] = {
    "conform": draw_conform,
    "scenes": draw_scenes,
    "bench": draw_bench,
    "program": draw_program,
    "differential": draw_differential,
    "fuzz": draw_fuzz,
}


def worker(task_file: Path) -> int:
    """Run one task (``_worker TASK.json``) and write its entries beside it."""
    if sys.path and Path(sys.path[0]).resolve() == Path(__file__).resolve().parent:
        del sys.path[0]  # tools/ is not the programs' to import from
    spec = json.loads(task_file.read_text())
    global REPO
    REPO = Path(spec["repo"])
    task = Task(spec["key"], spec["kind"], spec["items"], options=spec["options"])
    out = Path(spec["out"])
    store = Store(out)
    start = time.monotonic()
    real_stdout = sys.stdout
    sys.stdout = sys.stderr  # the programs' prints go to the log
    try:
        DRAW[task.kind](task, store)
    finally:
        sys.stdout = real_stdout
    import numba

    result = {
        "entries": store.entries,
        "failed": store.failed,
        "seconds": time.monotonic() - start,
        "threads": numba.get_num_threads(),
    }
    task_file.with_suffix(".result.json").write_text(json.dumps(result))
    return 0


# == take ===================================================================================


def _git(root: Path, *args: str) -> str:
    done = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True)
    return done.stdout.strip()


def collect_tasks(root: Path, args: argparse.Namespace) -> list[Task]:
    kinds = args.kinds or list(KINDS)
    tasks: list[Task] = []
    if "conform" in kinds:
        tasks += conform_tasks(root)
    if "scenes" in kinds:
        tasks += scenes_tasks(root)
    if "bench" in kinds:
        tasks += bench_tasks(tuple(args.bench_size))
    if "examples" in kinds:
        tasks += example_tasks(root)
    if "programs" in kinds:
        tasks += program_tasks(root)
    if "differential" in kinds and args.differential_sequences:
        tasks += differential_tasks(args.differential_sequences, args.jobs)
    if "fuzz" in kinds and args.fuzz_examples:
        tasks += fuzz_tasks(args.fuzz_examples, args.jobs)
    return tasks


def _run_task(task: Task, out: Path, work: Path) -> tuple[Task, dict[str, Any] | None, str]:
    spec = {"key": task.key, "kind": task.kind, "items": task.items, "options": task.options}
    spec["out"], spec["repo"] = str(out), str(REPO)
    task_file = work / f"{task.key}.json"
    task_file.write_text(json.dumps(spec))
    log = out / "logs" / f"{task.key}.log"
    env = {k: v for k, v in os.environ.items() if k != "GLEMU_SHADING"}
    env["PYTHONPATH"] = os.pathsep.join([str(REPO), *filter(None, [env.get("PYTHONPATH")])])
    command = [sys.executable, str(Path(__file__).resolve()), "_worker", str(task_file)]
    with log.open("w") as output:
        try:
            done = subprocess.run(
                command, cwd=REPO, env=env, stdout=output, stderr=subprocess.STDOUT,
                timeout=TASK_TIMEOUT,
            )  # fmt: skip
        except subprocess.TimeoutExpired:
            return task, None, f"did not end within {TASK_TIMEOUT:g} s (log: {log})"
    result_file = task_file.with_suffix(".result.json")
    if done.returncode != 0 or not result_file.exists():
        tail = log.read_text(errors="replace").strip().splitlines()[-1:] or ["(no output)"]
        return task, None, f"worker status {done.returncode}: {tail[0]} (log: {log})"
    return task, json.loads(result_file.read_text()), ""


def take(args: argparse.Namespace) -> int:
    out: Path = args.out
    if out.exists() and any(out.iterdir()):
        print(f"{out} is not empty: give a new directory", file=sys.stderr)
        return 2
    global REPO
    REPO = args.repo.resolve()
    environment = {  # as given (importing glemu sets OMP_WAIT_POLICY when it is unset)
        k: v for k, v in sorted(os.environ.items()) if k.startswith(("NUMBA_", "GLEMU_", "OMP_"))
    }
    (out / "logs").mkdir(parents=True, exist_ok=True)
    tasks = collect_tasks(REPO, args)
    tasks.sort(key=lambda t: -t.cost)  # the long ones first; results do not depend on it
    start = time.monotonic()
    entries: dict[str, Any] = {}
    failed: dict[str, str] = {}
    broken: dict[str, str] = {}
    seconds: dict[str, float] = {}
    threads: set[int] = set()
    with tempfile.TemporaryDirectory(prefix="glemu-snapshot-tasks-") as work:
        with ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(_run_task, t, out, Path(work)) for t in tasks]
            for done, future in enumerate(futures, 1):
                task, result, problem = future.result()
                if result is None:
                    broken[task.key] = problem
                    print(f"[{done}/{len(tasks)}] {task.key}: FAILED {problem}", flush=True)
                    continue
                overlap = set(entries) & set(result["entries"])
                if overlap:
                    raise ValueError(f"names drawn twice: {sorted(overlap)[:5]}")
                entries.update(result["entries"])
                failed.update(result["failed"])
                seconds[task.key] = round(result["seconds"], 2)
                threads.add(result["threads"])
                if args.verbose:
                    print(f"[{done}/{len(tasks)}] {task.key}: {len(result['entries'])} "
                          f"in {result['seconds']:.1f} s", flush=True)  # fmt: skip
    elapsed = time.monotonic() - start
    manifest = {
        "format": FORMAT,
        "repo": str(REPO),
        "commit": _git(REPO, "rev-parse", "HEAD"),
        # the last commit that changed what draws or is drawn
        "source_commit": _git(
            REPO, "log", "-1", "--format=%H", "--", "glemu", "tests", "conformance", "examples"
        ),
        "branch": _git(REPO, "rev-parse", "--abbrev-ref", "HEAD"),
        # changes not committed to what draws or is drawn (this tool aside)
        "dirty": _git(
            REPO, "status", "--porcelain", "--", "glemu", "tests", "conformance", "examples"
        ),  # fmt: skip
        "taken": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": _version("numba"),
        "hypothesis": _version("hypothesis"),
        "numba_threads": sorted(threads),
        "environment": environment,
        "options": {
            "kinds": args.kinds or list(KINDS),
            "bench_sizes": args.bench_size,
            "differential": [DIFFERENTIAL_SEED, DIFFERENTIAL_CALLS, args.differential_sequences],
            "fuzz_examples": args.fuzz_examples,
        },
        "seconds": round(elapsed, 1),
        "task_seconds": dict(sorted(seconds.items())),
        "counts": _counts(entries),
        "failed": dict(sorted(failed.items())),
        "broken_tasks": broken,
        "items": dict(sorted(entries.items())),
    }
    (out / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    print(f"{len(entries)} images in {out} ({elapsed:.0f} s, {args.jobs} jobs): " + ", ".join(
        f"{kind} {count}" for kind, count in manifest["counts"].items()))  # fmt: skip
    for name, why in sorted(failed.items()):
        print(f"  no image: {name}: {why}")
    for key, why in broken.items():
        print(f"  BROKEN task {key}: {why}")
    return 1 if broken else 0


def _version(module: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(module)
    except PackageNotFoundError:
        return "absent"


def _counts(entries: dict[str, Any]) -> dict[str, int]:
    counts: dict[str, int] = {}
    for name in entries:
        if name == "fuzz/generated":
            continue
        kind = name.split("/", 1)[0]
        counts[kind] = counts.get(kind, 0) + 1
    return dict(sorted(counts.items()))


# == compare ================================================================================


def _load(snapshot: Path, buffer: dict[str, Any]) -> np.ndarray | list[bytes]:
    raw = zlib.decompress((snapshot / buffer["file"]).read_bytes())
    if buffer["dtype"] == "text":
        return raw.split(b"\n")
    return np.frombuffer(raw, np.dtype(buffer["dtype"])).reshape(buffer["shape"])


def differing(before: Any, after: Any) -> str:
    """How two buffers differ: pixels (any channel), elements or lines."""
    if isinstance(before, list) or isinstance(after, list):
        if not (isinstance(before, list) and isinstance(after, list)):
            return "one is text, the other not"
        count = sum(a != b for a, b in zip(before, after, strict=False))
        count += abs(len(before) - len(after))
        return f"{count} of {max(len(before), len(after))} lines"
    if before.shape != after.shape or before.dtype != after.dtype:
        return f"{before.dtype}{list(before.shape)} vs {after.dtype}{list(after.shape)}"
    unequal = before != after
    if unequal.ndim == 3:  # (height, width, channels): a pixel differs in any channel
        unequal = unequal.any(axis=-1)
    return f"{int(unequal.sum())} of {unequal.size} pixels"


def compare(args: argparse.Namespace) -> int:
    before_dir, after_dir = args.before, args.after
    before = json.loads((before_dir / MANIFEST).read_text())
    after = json.loads((after_dir / MANIFEST).read_text())
    for label, manifest, folder in (("before", before, before_dir), ("after", after, after_dir)):
        dirty = " (with uncommitted changes)" if manifest["dirty"] else ""
        print(f"{label}: {manifest['commit'][:12]} on {manifest['branch']}{dirty}, sources of "
              f"{manifest['source_commit'][:12]}: {folder}")  # fmt: skip
    problems = 0
    for key in ("broken_tasks",):
        for snapshot, manifest in (("before", before), ("after", after)):
            for task, why in manifest.get(key, {}).items():
                print(f"BROKEN in {snapshot}: {task}: {why}")
                problems += 1
    names = sorted(set(before["items"]) | set(after["items"]))
    same = 0
    for name in names:
        if name not in after["items"]:
            print(f"MISSING in after: {name}")
            problems += 1
            continue
        if name not in before["items"]:
            print(f"MISSING in before: {name}")
            problems += 1
            continue
        old, new = before["items"][name], after["items"][name]
        notes = []
        for buffer in sorted(set(old["buffers"]) | set(new["buffers"])):
            a, b = old["buffers"].get(buffer), new["buffers"].get(buffer)
            if a is None or b is None:
                notes.append(f"{buffer} only {'after' if a is None else 'before'}")
            elif a["sha256"] != b["sha256"]:
                notes.append(f"{buffer} {differing(_load(before_dir, a), _load(after_dir, b))}")
        for key in sorted(set(old["meta"]) | set(new["meta"])):
            if old["meta"].get(key) != new["meta"].get(key):
                notes.append(f"{key} {old['meta'].get(key)!r} -> {new['meta'].get(key)!r}")
        if notes:
            print(f"DIFFERS {name}: " + "; ".join(notes))
            problems += 1
        else:
            same += 1
    for name in sorted(set(before["failed"]) | set(after["failed"])):
        old_why, new_why = before["failed"].get(name), after["failed"].get(name)
        if old_why != new_why:
            print(f"FAILURE CHANGED {name}: {old_why!r} -> {new_why!r}")
            problems += 1
    print(f"{same} of {len(names)} items identical, {problems} differences")
    return 1 if problems else 0


# == command line ===========================================================================


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["_worker"]:
        return worker(Path(argv[1]))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    take_ = commands.add_parser("take", help="draw every image into a new directory")
    take_.add_argument("out", type=Path)
    take_.add_argument(
        "--repo", type=Path, default=ROOT, help="the checkout to draw with (this tool's)"
    )
    take_.add_argument("--jobs", type=int, default=2, help="worker processes at once (2)")
    take_.add_argument("--kinds", nargs="*", choices=KINDS, help="only these kinds")
    take_.add_argument("--bench-size", type=int, nargs="+", default=list(BENCH_SIZES))
    take_.add_argument("--differential-sequences", type=int, default=DIFFERENTIAL_SEQUENCES)
    take_.add_argument("--fuzz-examples", type=int, default=FUZZ_EXAMPLES)
    take_.add_argument("-v", "--verbose", action="store_true", help="a line per task")
    take_.set_defaults(run=take)
    compare_ = commands.add_parser("compare", help="compare two snapshots bit for bit")
    compare_.add_argument("before", type=Path)
    compare_.add_argument("after", type=Path)
    compare_.set_defaults(run=compare)
    args = parser.parse_args(argv)
    if getattr(args, "jobs", 1) < 1:
        parser.error("--jobs must be at least 1")
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

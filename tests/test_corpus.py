"""The corpus: real legacy PyOpenGL programs, kept unchanged in tests/programs/corpus/ with
their licences and listed in its corpus.toml (with glemu's own ``convention_*`` programs),
each run under ``glemu run`` and under real PyOpenGL + freeglut on Mesa (llvmpipe on a
virtual X display) and compared frame for frame by glemu.reference.compare's rule.

A program that stops on something glemu lacks, or on a PyOpenGL convention glemu does not
follow yet, is an expected failure (strict): the manifest names where it stops (``fails``:
a text of glemu's output, then the cause), so the entry reports a pass once the feature
lands. A program that fails otherwise than listed fails the test: its entry needs updating.
The programs run two at a time; a summary of the run closes pytest's report.
"""

from __future__ import annotations

import hashlib
import subprocess
import sys
import time
from collections import defaultdict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from conftest import add_summary
from PIL import Image
from xvfb import Xvfb

from glemu.reference.compare import RULE, compare_images

tomllib = pytest.importorskip("tomllib")  # Python 3.11+

HERE = Path(__file__).resolve().parent
PROGRAMS = HERE / "programs"
CORPUS = PROGRAMS / "corpus"
MANIFEST = CORPUS / "corpus.toml"
WORKERS = 2  # the machines have 2 cores
# freeglut's XOpenDisplay failed for one program of the 64 in two suite runs so far ("failed to
# open display ':90'", the server up before and after): the reference run is tried again.
DISPLAY_ATTEMPTS = 3
# seconds for one run: no program may hang the suite. A textured program compiles its
# fragment variants on a cold cache (30-40 s of CPU each) while the other worker and the
# corpus's other programs share the two cores: lesson 26 took more than 120 s so.
TIMEOUT = 300
MAX_FRAME_TIME = "5"  # seconds of program time a frame may take under glemu run

# What both runs do first, with ``seed`` and ``clock`` taken from their arguments: seed
# Python's and numpy's global generators (glemu draws no numbers from them, so the program
# sees under glemu the sequence it sees under freeglut), and stop the wall clock and the
# performance counter (time.time, time.perf_counter) for programs that animate by them
# (program time, which glemu's GLUT and glutGet(GLUT_ELAPSED_TIME) count, is
# time.monotonic's).
SETUP = """
import random, sys, time, numpy
seed, clock = sys.argv.pop(1), sys.argv.pop(1)
if seed:
    random.seed(int(seed))
    numpy.random.seed(int(seed))
if clock:
    time.time = time.perf_counter = lambda: float(clock)
"""

# ``glemu run`` with its arguments
GLEMU = f"""{SETUP}
from glemu.cli.main import main
sys.exit(main(sys.argv[1:]))
"""

# tests/freeglut_run.py (its folder the first argument); with a size every window is made
# that size, as ``glemu run --size`` makes them
FREEGLUT = f"""{SETUP}
sys.path.insert(0, sys.argv.pop(1))
import freeglut_run
size = sys.argv.pop(1)
if size:  # (PyOpenGL imported first only then: freeglut_run wraps it as the program imports it)
    import OpenGL.GLUT as glut
    width, height = map(int, size.split("x"))
    init, init_size = glut.glutInit, glut.glutInitWindowSize

    def glutInit(*args):
        done = init(*args)
        init_size(width, height)
        return done

    glut.glutInit, glut.glutInitWindowSize = glutInit, lambda *args: None
freeglut_run.main()
"""


@dataclass(frozen=True)
class Step:
    """Where an expected failure stops (a text of glemu's output) and why."""

    at: str
    cause: str


@dataclass(frozen=True)
class Program:
    file: str  # relative to tests/programs
    frame: int
    size: str
    seed: str
    clock: str
    args: tuple[str, ...]
    fails: tuple[Step, ...]

    @property
    def path(self) -> Path:
        return PROGRAMS / self.file


@dataclass(frozen=True)
class Outcome:
    error: str | None  # None: it ran under both and matched; else what went wrong
    output: str  # glemu's stdout and stderr, which the expected failures are matched in
    reference_failed: bool  # the program did not run under freeglut: a broken entry
    seconds: float


def load_manifest() -> dict:
    with MANIFEST.open("rb") as file:
        return tomllib.load(file)


def corpus_programs() -> dict[str, Program]:
    programs = {}
    for entry in load_manifest()["program"]:
        program = Program(
            file=entry["file"],
            frame=entry.get("frame", 1),
            size=entry.get("size", ""),
            seed=str(entry["seed"]) if "seed" in entry else "",
            clock=str(entry["clock"]) if "clock" in entry else "",
            args=tuple(entry.get("args", ())),
            fails=tuple(Step(**step) for step in entry.get("fails", ())),
        )
        programs[program.file] = program
    return programs


PROGRAMS_LISTED = corpus_programs()


def git_blob(path: Path) -> str:
    """The file's git blob id: what the manifest's ``blob`` compares with the source commit."""
    data = path.read_bytes()
    return hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()


def last_line(text: str) -> str:
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    return lines[-1] if lines else "(no output)"


def read(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


def run_program(program: Program, display: Xvfb, work: Path) -> Outcome:
    """Run it under glemu, then (if glemu drew the frame) under freeglut, and compare."""
    start = time.monotonic()
    work.mkdir(parents=True)
    ours, theirs = work / "glemu.png", work / "mesa.png"
    size = ["--size", program.size] if program.size else []
    glemu_args = ["run", "--frame", str(program.frame), "--max-frame-time", MAX_FRAME_TIME]
    try:
        done = subprocess.run(
            [sys.executable, "-c", GLEMU, program.seed, program.clock, *glemu_args, *size,
             "-o", str(ours), str(program.path), *program.args],
            cwd=program.path.parent, capture_output=True, text=True, timeout=TIMEOUT,
        )  # fmt: skip
    except subprocess.TimeoutExpired:
        return Outcome(f"glemu run did not end within {TIMEOUT} s", "", False, TIMEOUT)
    output = done.stdout + done.stderr
    if done.returncode != 0:
        error = last_line(done.stderr or done.stdout)
        return Outcome(error, output, False, time.monotonic() - start)
    try:
        for attempt in range(DISPLAY_ATTEMPTS):
            reference = subprocess.run(
                [sys.executable, "-c", FREEGLUT, program.seed, program.clock, str(HERE),
                 program.size, str(theirs), str(program.frame), str(program.path),
                 *program.args],
                cwd=program.path.parent, env=display.env(), capture_output=True, text=True,
                timeout=TIMEOUT,
            )  # fmt: skip
            failed = reference.returncode != 0
            why = last_line(reference.stderr)
            if not (failed and "failed to open display" in why):
                break
            output += f"\n(freeglut's attempt {attempt + 1}: {why})"
            time.sleep(1.0)
    except subprocess.TimeoutExpired:
        failed, why = True, f"did not end within {TIMEOUT} s"
    if failed:
        return Outcome(f"under freeglut: {why}", output, True, time.monotonic() - start)
    mine, mesa = read(ours), read(theirs)
    error = None
    if mine.shape != mesa.shape:
        error = f"frame {program.frame} is {mine.shape[1]}x{mine.shape[0]}, Mesa's is "
        error += f"{mesa.shape[1]}x{mesa.shape[0]}"
    elif not (result := compare_images(mine, mesa)).passed:
        error = f"frame {program.frame} differs from Mesa's: {result}"
    return Outcome(error, output + (error or ""), False, time.monotonic() - start)


def expected_step(program: Program, outcome: Outcome) -> int | None:
    """The index of the listed step the failure matches, or None."""
    for index, step in enumerate(program.fails):
        if step.at in outcome.output:
            return index
    return None


class ExpectedFailure(Exception):
    """The program failed where its manifest entry says (the xfail's one accepted raise)."""


def summarize(outcomes: dict[str, Outcome], seconds: float) -> list[str]:
    matched = [name for name, outcome in outcomes.items() if outcome.error is None]
    groups: dict[str, list[str]] = defaultdict(list)
    notes = []
    for name, outcome in outcomes.items():
        if outcome.error is None:
            continue
        program = PROGRAMS_LISTED[name]
        step = None if outcome.reference_failed else expected_step(program, outcome)
        short = name.removeprefix("corpus/").removesuffix(".py").split("__", 1)[-1]
        if step is None:
            groups[f"unexpected: {outcome.error}"].append(short)
            continue
        groups[program.fails[step].cause].append(short)
        if step:
            notes.append(f"{short}: its first {step} listed step(s) no longer apply")
    lines = [
        f"{len(outcomes)} programs: {len(matched)} run and match Mesa, "
        f"{len(outcomes) - len(matched)} fail; {seconds:.0f} s with {WORKERS} workers"
    ]
    for cause, names in sorted(groups.items(), key=lambda item: (-len(item[1]), item[0])):
        lines.append(f"  {len(names):3d}  {cause}: {', '.join(sorted(names))}")
    return lines + [f"  note: {note}" for note in notes]


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def outcomes(request, tmp_path_factory) -> dict[str, Outcome]:
    """Every selected program run once, WORKERS at a time, before the first check."""
    selected = [
        item.callspec.params["name"]
        for item in request.session.items
        if getattr(item, "originalname", "") == "test_program_matches_mesa"
        and item.module.__name__ == __name__
    ]
    root = tmp_path_factory.mktemp("corpus")
    start = time.monotonic()
    with Xvfb() as display, ThreadPoolExecutor(WORKERS) as pool:
        futures = {
            name: pool.submit(run_program, PROGRAMS_LISTED[name], display, root / str(index))
            for index, name in enumerate(selected)
        }
        results = {name: future.result() for name, future in futures.items()}
    add_summary(request.config, "glemu corpus", summarize(results, time.monotonic() - start))
    return results


def marks(program: Program) -> list:
    if not program.fails:
        return []
    causes = "; then ".join(step.cause for step in program.fails)
    return [pytest.mark.xfail(strict=True, raises=ExpectedFailure, reason=causes)]


# Under pytest-xdist (README: --dist loadgroup) every program's test goes to one worker: the
# first of them runs all the programs the session selected (the fixture above), which each
# worker would otherwise do for the share it was sent.
@pytest.mark.xdist_group("corpus")
@pytest.mark.parametrize(
    "name", [pytest.param(name, marks=marks(p)) for name, p in PROGRAMS_LISTED.items()]
)
def test_program_matches_mesa(outcomes, name):
    program, outcome = PROGRAMS_LISTED[name], outcomes[name]
    if outcome.error is None:
        return
    assert not outcome.reference_failed, f"{name} does not run under freeglut: {outcome.error}"
    step = expected_step(program, outcome)
    if step is None:
        pytest.fail(f"{name} fails otherwise than its manifest entry says: {outcome.error} "
                    f"(rule: {RULE})")  # fmt: skip
    raise ExpectedFailure(f"{program.fails[step].cause}: {outcome.error}")


def test_manifest_matches_the_files():
    """Every kept file is its source commit's, byte for byte, and every repository brings
    its licence; every program in the corpus folders is listed."""
    manifest = load_manifest()
    repositories = manifest["repository"]
    for key, repository in repositories.items():
        folder = CORPUS / key
        assert (folder / repository["licence_file"]).is_file(), key
        for relative, blob in repository["files"].items():
            assert git_blob(folder / relative) == blob, f"{key}/{relative} was changed"
        kept = {str(path.relative_to(folder)) for path in folder.rglob("*") if path.is_file()}
        assert kept == set(repository["files"]) | {repository["licence_file"]}, key
    for name, program in PROGRAMS_LISTED.items():
        assert program.path.is_file(), name
        if name.startswith("corpus/"):
            key, relative = name.removeprefix("corpus/").split("/", 1)
            assert relative in repositories[key]["files"], name
    own = {f"{path.name}" for path in PROGRAMS.glob("convention_*.py")}
    assert own <= set(PROGRAMS_LISTED), "every convention_ program is in the corpus"

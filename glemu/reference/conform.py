"""``glemu conform``: the conformance scenes drawn by glemu and judged against Mesa's images.

The conformance directory holds::

    scenes/<group>/<name>.py        legacy PyOpenGL programs (see glemu.scenes)
    references/<group>/<name>.png   Mesa's image of each, and beside it <name>.json, its record
    expected_failures.txt           scenes known to fail: a scene path and the reason per line

A scene is named by its path under ``scenes/`` (``lighting/spot_lights.py``). glemu draws
each scene in a fresh context, in worker processes that serve it as ``OpenGL.GL``
(:mod:`glemu.pyopengl_hook`), after ``glutInit`` for a scene that uses GLUT; the images it
is judged against are the stored references or, with ``--live``, Mesa's drawing of the same
file (with freeglut on an Xvfb display for GLUT scenes, see :mod:`glemu.reference.mesa`). References
are written by Mesa only (``--update-references``); nothing here writes one from glemu.
"""

from __future__ import annotations

import ast
import fnmatch
import hashlib
import json
import multiprocessing
import re
import sys
import traceback
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import TextIO

import numpy as np
from PIL import Image

from ..core.context import Context
from ..core.files import save_image, write_text
from ..jit.threads import set_thread_count, thread_count
from ..pyopengl_hook import install
from .compare import RULE, Comparison, compare_images
from .mesa import OSMESA, MesaInfo, MesaRenderer, MesaUnavailable
from .scenes import accum_bits, load_scene, uses_glut

PASS, FAIL, XFAIL, XPASS, ERROR = "PASS", "FAIL", "XFAIL", "XPASS", "ERROR"
EXPECTED_FAILURES = "expected_failures.txt"


def default_root() -> Path:
    """``./conformance`` when there is one, else the one in the source tree glemu runs from."""
    here = Path("conformance")
    if (here / "scenes").is_dir():
        return here
    return Path(__file__).resolve().parents[2] / "conformance"


@dataclass(frozen=True, order=True)
class Scene:
    name: str  # the path under scenes/, e.g. "lighting/spot_lights.py"
    path: Path

    @property
    def description(self) -> str:
        """The first line of the scene's docstring (read without running the scene)."""
        docstring = ast.get_docstring(ast.parse(self.path.read_text(encoding="utf-8")))
        return docstring.strip().splitlines()[0] if docstring else ""

    def reference(self, root: Path) -> Path:
        return root / "references" / Path(self.name).with_suffix(".png")


def find_scenes(root: Path, patterns: Sequence[str] = ()) -> list[Scene]:
    """The scenes in ``root/scenes/<group>/``, sorted by name; with patterns, those whose
    name matches one of them as a glob anywhere in the name (``lighting``, ``clip*/near``)."""
    scenes = sorted(
        Scene(path.relative_to(root / "scenes").as_posix(), path)
        for path in (root / "scenes").glob("*/*.py")
        if not path.name.startswith("_")
    )
    if not patterns:
        return scenes
    return [s for s in scenes if any(fnmatch.fnmatchcase(s.name, f"*{p}*") for p in patterns)]


def read_expected_failures(root: Path, known: Iterable[str]) -> dict[str, str]:
    """``expected_failures.txt`` as scene name -> reason. Blank lines and ``#`` comments are
    skipped; a line naming no scene (so that the list cannot silently go stale) or giving no
    reason is an error."""
    path = root / EXPECTED_FAILURES
    if not path.exists():
        return {}
    known = set(known)
    expected = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, *reason = line.split(maxsplit=1)
        if name not in known:
            raise ValueError(f"{path}:{number}: {name!r} is not a scene under {root / 'scenes'}")
        if not reason:
            raise ValueError(f"{path}:{number}: {name} is listed with no reason")
        expected[name] = reason[0]
    return expected


# -- drawing ------------------------------------------------------------------------------


_ANSI_ESCAPE = re.compile(r"\x1b\[[0-9;]*m")


@dataclass(frozen=True)
class Failure:
    """Why a drawing has no verdict on its pixels."""

    summary: str  # one line, for the table
    details: str = ""  # the traceback, when there is one

    @classmethod
    def from_exception(cls, exc: BaseException) -> Failure:
        message = _ANSI_ESCAPE.sub("", str(exc)).strip()  # Numba colours its messages
        first_line = message.splitlines()[0] if message else ""
        return cls(f"{type(exc).__name__}: {first_line}", "".join(traceback.format_exception(exc)))


def render_with_glemu(path: str) -> tuple[np.ndarray | None, Failure | None]:
    """The scene file drawn by glemu in a fresh context: (RGBA image, top row first; the
    failure if the scene raised). The image is what was drawn until an error, or None if
    the scene could not even be loaded. Runs in a worker process: it installs the hook. A
    scene that uses GLUT gets a fresh GLUT session, initialized as Mesa's has been."""
    install()
    try:
        if uses_glut(path):
            from .. import GLUT

            GLUT.SESSION.reset()
            GLUT.glutInit(["glemu-conform"])
        program = load_scene(path)
        # A GLUT scene's window is double-buffered, as Mesa's worker makes it
        size, glut = (program.WIDTH, program.HEIGHT), uses_glut(path)
        context = Context(*size, double_buffer=glut, accum_bits=accum_bits(program))
    except Exception as exc:
        return None, Failure.from_exception(exc)
    context.make_current()
    try:
        program.draw()
    except Exception as exc:
        return context.read_rgba(), Failure.from_exception(exc)
    return context.read_rgba(), None


def _start_worker(threads: int) -> None:
    sys.stdout = sys.stderr  # a scene's prints must not end up in the table
    set_thread_count(threads)  # share the cores between workers (images do not change)


def read_png(path: Path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGBA"))


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass(frozen=True)
class Reference:
    """Mesa's image of a scene, or why there is none, and what is doubtful about it."""

    image: np.ndarray | None
    problem: Failure | None = None
    notes: tuple[str, ...] = ()
    record: dict | None = None
    drawn_by: str | None = None  # "renderer, GL_VERSION (platform)" of the Mesa that drew it


def load_reference(root: Path, scene: Scene) -> Reference:
    """The stored reference of ``scene``, with notes when its record is missing or was made
    from another version of the scene file."""
    png = scene.reference(root)
    if not png.exists():
        advice = f"no reference: run glemu conform --update-references {scene.name}"
        return Reference(None, Failure(advice))
    record_path = png.with_suffix(".json")
    if not record_path.exists():
        return Reference(read_png(png), notes=(f"{record_path.name}, its record, is missing",))
    record = json.loads(record_path.read_text(encoding="utf-8"))
    notes: tuple[str, ...] = ()
    if record.get("scene_sha256") != _sha256(scene.path):
        notes = ("the scene changed after its reference was drawn: update the reference",)
    platform = record.get("platform", OSMESA)
    drawn_by = f"{record.get('renderer')}, {record.get('gl_version')} ({platform})"
    return Reference(read_png(png), notes=notes, record=record, drawn_by=drawn_by)


def live_reference(mesa: MesaRenderer, scene: Scene) -> Reference:
    """Mesa's drawing of ``scene`` now; a scene that fails under Mesa is a broken scene."""
    try:
        image = mesa.render_file(scene.path)
        info = mesa.info_for(scene.path)
        return Reference(image, drawn_by=f"{info.renderer}, {info.version} ({info.platform})")
    except MesaUnavailable:
        raise
    except RuntimeError as exc:
        details = str(exc)
        last_line = details.strip().splitlines()[-1]
        return Reference(None, Failure(f"the scene failed under Mesa: {last_line}", details))


def reference_record(scene: Scene, image: np.ndarray, info: MesaInfo, command: str) -> dict:
    """What the JSON beside a reference says: who drew it, when, how, and from which file."""
    return {
        "scene": scene.name,
        "width": int(image.shape[1]),
        "height": int(image.shape[0]),
        "renderer": info.renderer,
        "gl_version": info.version,
        "vendor": info.vendor,
        "platform": info.platform,
        "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "command": command,
        "scene_sha256": _sha256(scene.path),
    }


# -- judging ------------------------------------------------------------------------------


@dataclass
class Outcome:
    scene: Scene
    status: str
    comparison: Comparison | None
    ours: np.ndarray | None
    theirs: np.ndarray | None
    error: Failure | None = None  # why there is no verdict on pixels
    expected: str | None = None  # why the scene is listed as an expected failure
    notes: tuple[str, ...] = ()
    drawn_by: str | None = None  # the Mesa that drew the reference

    @property
    def failed(self) -> bool:
        return self.status in (FAIL, ERROR)

    @property
    def remark(self) -> str:
        """One line for the table: why it is expected to fail, the error, and any notes."""
        parts = [self.expected if self.status in (XFAIL, XPASS) else None]
        parts += [self.error.summary if self.error else None, *self.notes]
        return "; ".join(part for part in parts if part)


def judge(
    scene: Scene,
    ours: np.ndarray | None,
    glemu_error: Failure | None,
    reference: Reference,
    expected: str | None,
) -> Outcome:
    """The verdict on one scene. The expected-failure list covers glemu's shortcomings only:
    a missing or failed reference, or one of another size, is an error of the suite."""
    theirs = reference.image
    comparison = None
    suite_error = reference.problem
    if theirs is not None and ours is not None:
        if ours.shape == theirs.shape:
            comparison = compare_images(ours, theirs)
        else:
            suite_error = Failure(
                f"the reference is {theirs.shape[1]}x{theirs.shape[0]} but the scene "
                f"{ours.shape[1]}x{ours.shape[0]}: update the reference"
            )
    if suite_error:
        status, error = ERROR, suite_error
    elif glemu_error or comparison is None:
        status, error = (XFAIL if expected else ERROR), glemu_error
    elif comparison.passed:
        status, error = (XPASS if expected else PASS), None
    else:
        status, error = (XFAIL if expected else FAIL), None
    return Outcome(
        scene,
        status,
        comparison,
        ours,
        theirs,
        error=error,
        expected=expected,
        notes=reference.notes,
        drawn_by=reference.drawn_by,
    )


def conform(
    root: Path,
    scenes: Sequence[Scene],
    expected: dict[str, str],
    *,
    jobs: int = 1,
    mesa: MesaRenderer | None = None,
    tick: Callable[[str], None] = lambda name: None,
) -> list[Outcome]:
    """Draw the scenes with glemu in ``jobs`` processes and judge them against the stored
    references, or against ``mesa``'s drawing when given; outcomes in the order of
    ``scenes``, the same whatever ``jobs``. ``tick`` is called as each drawing is done."""
    jobs = max(1, min(jobs, len(scenes)))
    with ProcessPoolExecutor(
        jobs,
        mp_context=multiprocessing.get_context("spawn"),  # nothing inherited: no PyOpenGL
        initializer=_start_worker,
        initargs=(max(1, thread_count() // jobs),),
    ) as pool:
        futures = {pool.submit(render_with_glemu, str(s.path)): s.name for s in scenes}
        # Meanwhile Mesa draws (in its own worker process) or the references are read.
        references = {}
        for s in scenes:
            references[s.name] = (
                load_reference(root, s) if mesa is None else live_reference(mesa, s)
            )
            if mesa is not None:
                tick(f"Mesa: {s.name}")
        drawn = {}
        for future in as_completed(futures):
            drawn[futures[future]] = future.result()
            tick(futures[future])
    return [judge(s, *drawn[s.name], references[s.name], expected.get(s.name)) for s in scenes]


# -- reporting ----------------------------------------------------------------------------


def format_table(outcomes: Sequence[Outcome]) -> str:
    """The results, one scene a line in the order given, then the rule and a summary."""
    width = max([len("scene"), *(len(o.scene.name) for o in outcomes)])
    lines = [f"{'scene':<{width}}  {'bad':>9}  {'mean':>7}  {'max':>4}  result"]
    for o in outcomes:
        c = o.comparison
        figures = (
            f"{c.bad_fraction:>9.4%}  {c.mean_difference:>7.3f}  {c.max_difference:>4}"
            if c
            else f"{'-':>9}  {'-':>7}  {'-':>4}"
        )
        remark = f"  {o.remark}" if o.remark else ""
        lines.append(f"{o.scene.name:<{width}}  {figures}  {o.status:<6}{remark}".rstrip())
    lines += ["", f"rule: {RULE}", summary_line(outcomes)]
    xpassed = [o.scene.name for o in outcomes if o.status == XPASS]
    if xpassed:
        lines.append(f"pass now, remove from {EXPECTED_FAILURES}: {' '.join(xpassed)}")
    return "\n".join(lines)


def reference_line(outcomes: Sequence[Outcome], live: bool) -> str:
    """Which Mesa drew the images glemu is judged against."""
    makers = sorted({o.drawn_by for o in outcomes if o.drawn_by})
    source = "Mesa drawing now" if live else "stored references"
    return f"reference: {source}, by {' / '.join(makers) or 'nobody'}"


def summary_line(outcomes: Sequence[Outcome]) -> str:
    counts = {status: 0 for status in (PASS, FAIL, ERROR, XFAIL, XPASS)}
    for o in outcomes:
        counts[o.status] += 1
    verdict = "FAILED" if any(o.failed for o in outcomes) else "passed"
    tally = ", ".join(f"{n} {status.lower()}" for status, n in counts.items())
    return f"{len(outcomes)} scenes: {tally}; conformance {verdict}"


class Progress:
    """A one-line progress bar, drawn only when the stream is a terminal."""

    def __init__(self, total: int, stream: TextIO) -> None:
        self.total, self.done, self.stream = total, 0, stream
        self.enabled = stream.isatty()

    def tick(self, label: str) -> None:
        self.done += 1
        if self.enabled:
            filled = 30 * self.done // max(1, self.total)
            bar = "#" * filled + "." * (30 - filled)
            self.stream.write(f"\r\033[K[{bar}] {self.done}/{self.total} {label}")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\r\033[K")
            self.stream.flush()


# -- references ---------------------------------------------------------------------------


def update_references(root: Path, scenes: Sequence[Scene], command: str) -> int:
    """Draw the scenes with Mesa and store the images with their records. A reference whose
    pixels and renderer are unchanged is left as it is, record and date included."""
    try:
        mesa = MesaRenderer()
    except MesaUnavailable as exc:
        print(
            f"glemu conform --update-references: Mesa is not available ({exc}).\n"
            "References are drawn by Mesa only (PyOpenGL on Debian's libosmesa6); "
            "nothing was written.",
            file=sys.stderr,
        )
        return 2
    written = unchanged = failed = 0
    announced: set[MesaInfo] = set()
    with mesa:
        for scene in scenes:
            try:
                image = mesa.render_file(scene.path)
                info = mesa.info_for(scene.path)
            except MesaUnavailable:
                raise
            except RuntimeError as exc:
                print(f"{scene.name}: FAILED under Mesa, not written\n{exc}", file=sys.stderr)
                failed += 1
                continue
            if info not in announced:
                print(f"reference renderer: {info.renderer}, {info.version} ({info.platform})")
                announced.add(info)
            png = scene.reference(root)
            old = load_reference(root, scene)
            if (
                old.record is not None
                and not old.notes
                and np.array_equal(old.image, image)
                and (old.record["renderer"], old.record["gl_version"])
                == (info.renderer, info.version)
                and old.record.get("platform", OSMESA) == info.platform
            ):
                unchanged += 1
                continue
            png.parent.mkdir(parents=True, exist_ok=True)
            save_image(Image.fromarray(image, "RGBA"), png)
            record = reference_record(scene, image, info, command)
            write_text(png.with_suffix(".json"), json.dumps(record, indent=2) + "\n")
            print(f"wrote {png}")
            written += 1
    print(f"{written} written, {unchanged} unchanged, {failed} failed under Mesa")
    return 1 if failed else 0

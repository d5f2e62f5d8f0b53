"""Shared fixtures: Mesa (OSMesa llvmpipe through PyOpenGL) as the reference renderer, and
the check that every test leaves the process as it found it (:func:`isolated`)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import glemu
import glemu.GL
import glemu.GLUT
from glemu.api.command import Settings, _calls
from glemu.core.context import _threads, release_current
from glemu.GLUT import _session, _shapes
from glemu.jit.threads import is_kernel_thread, set_thread_count, thread_count
from glemu.reference.compare import RULE, compare_images
from glemu.reference.mesa import MesaRenderer, MesaUnavailable
from glemu.reference.scenes import resolve_scene
from glemu.reference.xvfb import Xvfb

# The processes the tests start (glemu's command line, Mesa's worker, whole programs) import
# the glemu of this checkout, whichever glemu is installed (none, or another checkout's).
ROOT = Path(__file__).resolve().parents[1]
os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))


def pytest_configure(config: pytest.Config) -> None:
    # pytest-xdist's mark (tests that go to one worker), known without pytest-xdist too
    config.addinivalue_line("markers", "xdist_group(name): run in the same pytest-xdist worker")


@pytest.hookimpl(tryfirst=True)  # before pytest-xdist starts its workers
def pytest_sessionstart(session: pytest.Session) -> None:
    """Under pytest-xdist, the controller compiles every kernel into Numba's cache (or
    loads them: a few seconds) before the workers start, so that they only read it. Numba
    writes a function's cache index and its data files without a lock: two processes
    compiling two signatures of one kernel at once (a kernel called with arrays of other
    types) can each take the same data file, and the index then names the other's code
    (fragment variants each have an index of their own: jit.kernel_cache.name_variant). A fresh
    checkout, as CI's, starts with an empty cache."""
    config = session.config
    if hasattr(config, "workerinput") or getattr(config.option, "dist", "no") == "no":
        return
    from glemu.cli.compile import warm_up  # what glemu compile draws

    warm_up()
    release_current()


# -- every test starts from the same state and leaves it ---------------------------------
#
# The suite runs in a random order and in two processes (README), so a test must not depend
# on what ran before it in the same process. Two kinds of process-wide state:
#
# - What a GL program leaves behind as a matter of course: a context current (every helper
#   that draws leaves its context current, as a program does at exit) and the teapot's kept
#   normals (freeglut keeps the first size's normals for the life of the process; a program
#   starts with none). These are reset before and after every test, silently: every test
#   starts with no context current in the main thread and no teapot drawn, as a fresh
#   program does, and a test that relied on an earlier test's context fails at once.
# - Switches and registries that change what *later* tests see and that no test has a
#   reason to leave changed: PyOpenGL's error checking (glemu's Settings.error_checking),
#   PyOpenGL's inside-glBegin flag (errors are not raised while it is set), glemu's GLUT
#   session (an initialized session hides glutInit's errors; windows hold contexts), glemu
#   installed as `OpenGL` in this process (sys.modules, sys.meta_path), the environment,
#   signal handlers, the kernels' thread count, with-blocks left open, and threads left running.
#   A test that leaves one of these changed fails (its own result is kept as it is; the
#   failure is reported at its teardown, naming what leaked), and the state is put back so
#   that the tests after it do not fail for it.
#
# The costly fixtures of the test modules (a run of every corpus program or conformance
# scene, a pip install, an Xvfb, a Mesa worker) are session-scoped though one module uses
# each: a module's fixture is set up again whenever its module's tests resume after another
# module's, as they do in a global random order (--random-order-bucket=global) and may in a
# pytest-xdist worker.

_FRESH_SESSION = _session.Session()
_SESSION_FIELDS = [k for k in vars(_FRESH_SESSION) if not k.endswith("_ids") and k != "timer_order"]
_VARYING_ENVIRONMENT = {"PYTEST_CURRENT_TEST"}  # pytest's own, set for each test
_SIGNALS = [signal.SIGINT, signal.SIGALRM, signal.SIGTERM]


def _fresh_teapots() -> None:
    _shapes._SOLID_TEAPOT = _shapes.TeapotCache(_shapes.SOLID_SUBDIVISIONS)
    _shapes._WIRE_TEAPOT = _shapes.TeapotCache(_shapes.WIRE_SUBDIVISIONS)


def _session_state(session: _session.Session) -> dict:
    return {k: getattr(session, k) for k in _SESSION_FIELDS}


def _glemu_as_opengl() -> list[str]:
    """The OpenGL modules glemu serves in this process (glemu.install() was called here)."""
    return sorted(
        name
        for name, module in list(sys.modules.items())
        if (name == "OpenGL" or name.startswith("OpenGL."))
        and (getattr(module, "__glemu__", False) or module.__name__.startswith("glemu"))
    )


class _Snapshot:
    """The process-wide state a test must leave as it found it."""

    def __init__(self) -> None:
        self.error_checking = Settings.error_checking
        self.environment = {k: v for k, v in os.environ.items() if k not in _VARYING_ENVIRONMENT}
        self.meta_path = list(sys.meta_path)
        self.opengl = sys.modules.get("OpenGL")
        self.signals = {number: signal.getsignal(number) for number in _SIGNALS}
        self.kernel_threads = thread_count()
        self.threads = set(threading.enumerate())

    def leaks(self) -> list[str]:
        """What differs now, each put back as it was."""
        found = []
        if Settings.error_checking != self.error_checking:
            found.append(f"Settings.error_checking (OpenGL.ERROR_CHECKING) left "
                         f"{Settings.error_checking}")  # fmt: skip
            Settings.error_checking = self.error_checking
        if _calls.between_begin_and_end:
            found.append("PyOpenGL's inside-glBegin flag left set (a glBegin without glEnd)")
            _calls.between_begin_and_end = False
        if _threads.restore:
            found.append(f"{len(_threads.restore)} `with context:` block(s) left open")
            _threads.restore.clear()
        session = glemu.GLUT.SESSION
        changed = [k for k, v in _session_state(session).items() if v != getattr(_FRESH_SESSION, k)]
        if changed:
            found.append(f"glemu.GLUT.SESSION left changed: {', '.join(changed)}")
            session.reset()
            session.policy, session.size_override = _session.Policy(), None
        environment = {k: v for k, v in os.environ.items() if k not in _VARYING_ENVIRONMENT}
        if environment != self.environment:
            names = sorted(
                k for k in set(environment) | set(self.environment)
                if environment.get(k) != self.environment.get(k)
            )  # fmt: skip
            found.append(f"environment variables changed: {', '.join(names)} (monkeypatch.setenv)")
            os.environ.clear()
            os.environ.update(self.environment)
        served = _glemu_as_opengl()
        if served or sys.modules.get("OpenGL") is not self.opengl:
            found.append(f"glemu.install() in the test process: {served[:3]} (use a subprocess)")
            for name in served:
                del sys.modules[name]
            if self.opengl is not None:
                sys.modules["OpenGL"] = self.opengl
        if sys.meta_path != self.meta_path:
            found.append(f"sys.meta_path changed: {sys.meta_path}")
            sys.meta_path[:] = self.meta_path
        for number, handler in self.signals.items():
            if signal.getsignal(number) != handler:
                found.append(f"the handler of {signal.Signals(number).name} changed")
                signal.signal(number, handler)
        if thread_count() != self.kernel_threads:
            found.append(f"the kernels' thread count left {thread_count()}")
            set_thread_count(self.kernel_threads)
        running = self._new_threads()
        if running:
            found.append(f"threads left running: {', '.join(t.name for t in running)}")
        return found

    def _new_threads(self) -> list[threading.Thread]:
        deadline = time.monotonic() + 2  # a thread told to stop may take a moment to end
        while True:
            running = [
                t
                for t in threading.enumerate()
                if t not in self.threads and t.is_alive() and not is_kernel_thread(t)
            ]
            if not running or time.monotonic() > deadline:
                return running
            time.sleep(0.01)


@pytest.fixture(autouse=True)
def isolated(request):
    """Each test from a known state (no context current, no teapot drawn), held to leave
    the process-wide switches as it found them (see above)."""
    release_current()
    _fresh_teapots()
    snapshot = _Snapshot()
    yield
    release_current()
    _fresh_teapots()
    leaks = snapshot.leaks()
    if leaks:
        pytest.fail(
            f"{request.node.nodeid} leaked state to the tests after it: " + "; ".join(leaks),
            pytrace=False,
        )


# -- the closing report ----------------------------------------------------------------

_summaries: list[tuple[str, list[str]]] = []


def add_summary(config: pytest.Config, title: str, lines: list[str]) -> None:
    """A section of lines that closes pytest's report (test_corpus's summary). A
    pytest-xdist worker's report is not printed: it goes to the controller, which prints it."""
    if hasattr(config, "workeroutput"):
        config.workeroutput.setdefault("glemu_summaries", []).append((title, lines))
    else:
        _summaries.append((title, lines))


@pytest.hookimpl(optionalhook=True)  # pytest-xdist's hook: a worker has ended
def pytest_testnodedown(node, error) -> None:
    _summaries.extend(getattr(node, "workeroutput", {}).get("glemu_summaries", []))


def pytest_terminal_summary(terminalreporter, config) -> None:
    for title, lines in _summaries:
        terminalreporter.section(title)
        for line in lines:
            terminalreporter.write_line(line)
    # The order, to run it again: pytest-random-order says it in the header, which -q hides.
    if config.pluginmanager.hasplugin("random_order"):
        from random_order.config import Config

        order = Config(config)
        if order.is_enabled:
            terminalreporter.write_line(
                f"random order: --random-order-bucket={order.bucket_type} "
                f"--random-order-seed={order.seed}"
            )


@pytest.fixture(scope="session")
def boundscheck_cache(tmp_path_factory) -> Path:
    """The Numba cache of the kernels compiled with NUMBA_BOUNDSCHECK=1, which only they go
    into: the pipeline tests run again with the checks, and the fuzzer, compile them once
    between them (a few minutes). Under pytest-xdist both tests go to one worker, one after
    the other (their xdist_group): two processes filling one cache at once could spoil it
    (pytest_sessionstart)."""
    return tmp_path_factory.mktemp("numba-boundscheck")


@pytest.fixture(scope="session")
def mesa():
    """The reference renderer. Its absence is a broken test setup, not a reason to skip:
    `.ci/run` installs PyOpenGL and Debian's libosmesa6."""
    try:
        renderer = MesaRenderer()
    except MesaUnavailable as exc:
        pytest.fail(f"Mesa is needed as the reference renderer: {exc}")
    print(f"\nreference: {renderer.info.renderer}, {renderer.info.version}")
    yield renderer
    renderer.close()


@pytest.fixture(scope="session")  # once, whatever the order
def freeglut(tmp_path_factory):
    """Real freeglut's shapes and fonts as Mesa's feedback mode saw them, and its fonts'
    metrics (tests/freeglut_shapes.py; test_glut.py and test_glut_fonts.py compare them)."""
    out = tmp_path_factory.mktemp("freeglut") / "shapes.npz"
    with Xvfb() as display:
        done = subprocess.run(
            [sys.executable, str(ROOT / "tests" / "freeglut_shapes.py"), str(out)],
            env=display.env(),
            capture_output=True,
            text=True,
            timeout=120,
        )
    assert done.returncode == 0, done.stderr
    data = dict(np.load(out))
    print(f"\nfreeglut reference: {data['renderer']}")
    return data


def render_glemu(scene: str, width: int, height: int) -> np.ndarray:
    """The scene drawn by glemu, RGBA top row first, like MesaRenderer.render."""
    return render_with_bands(scene, width, height, None)[0]


def render_with_bands(
    scene: str, width: int, height: int, bands: int | None
) -> tuple[np.ndarray, np.ndarray]:
    """The scene drawn by glemu rasterized in ``bands`` row bands: color and depth."""
    context = glemu.Context(width, height, threads=bands)
    context.make_current()
    resolve_scene(scene)(glemu.GL)
    return context.read_rgba(), context.framebuffer.depth.copy()


def assert_matches_mesa(mesa: MesaRenderer, scene: str, width: int, height: int) -> np.ndarray:
    """Render the scene with both, print the comparison, and hold glemu to the rule."""
    reference = mesa.render(scene, width, height)
    ours = render_glemu(scene, width, height)
    result = compare_images(ours, reference)
    print(f"{scene} {width}x{height}: {result}")
    assert result.passed, f"{scene}: {result} (rule: {RULE})"
    return ours


def run_glemu(probe: str, width: int = 16, height: int = 16):
    """What ``probe`` returns when run on a fresh glemu context, like MesaRenderer.run."""
    context = glemu.Context(width, height)
    context.make_current()
    return resolve_scene(probe)(glemu.GL)


def plain(value):
    """Query results as plain Python data (numpy scalars and arrays to numbers and lists)."""
    if isinstance(value, np.ndarray):
        return [plain(v) for v in value.tolist()] if value.ndim else plain(value.item())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    return value


def assert_same_observations(ours, theirs, path="result", rel=1e-6):
    """Equal, but floats within float32 rounding: glemu keeps matrices in double, Mesa in
    float."""
    ours, theirs = plain(ours), plain(theirs)
    if isinstance(theirs, list):
        assert isinstance(ours, list) and len(ours) == len(theirs), f"{path}: {ours} != {theirs}"
        for i, (a, b) in enumerate(zip(ours, theirs, strict=True)):
            assert_same_observations(a, b, f"{path}[{i}]", rel)
    elif isinstance(theirs, float) and isinstance(ours, float):
        assert ours == pytest.approx(theirs, rel=rel, abs=1e-6), f"{path}: {ours} != {theirs}"
    else:
        assert ours == theirs and type(ours) is type(theirs), f"{path}: {ours!r} != {theirs!r}"

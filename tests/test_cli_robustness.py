"""glemu under real use (issue 17): an install nobody may write to, programs that never end
their frames, output killed while it is written, and bad values at the command line."""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
PROGRAMS = HERE / "programs"
TIMEOUT = 900  # seconds a command may take: a cold compilation on a busy machine, no hang


def glemu(*args: str, cwd: Path, **options) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "glemu.cli", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
        **options,
    )


def read(path: Path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


# -- an install nobody may write to ------------------------------------------------------

WARNING = "glemu: no writable folder for Numba's cache of glemu's kernels"
PR_CAPBSET_DROP = 24
# What lets root write where the permission bits forbid it.
CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER = 1, 2, 3


def _as_a_user() -> None:
    """In the child before exec: drop what exempts root from permission bits from the
    bounding set, so that root, as every other user, cannot write to a folder without
    write permission (tests run as root in CI; as another user this changes nothing)."""
    if os.geteuid() != 0:
        return
    libc = ctypes.CDLL(None, use_errno=True)
    for capability in (CAP_DAC_OVERRIDE, CAP_DAC_READ_SEARCH, CAP_FOWNER):
        if libc.prctl(PR_CAPBSET_DROP, capability, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_CAPBSET_DROP)")


def _writable(tree: Path, writable: bool) -> None:
    for path in [tree, *tree.rglob("*")]:
        if not path.is_symlink():
            mode = path.stat().st_mode
            path.chmod(mode | 0o200 if writable else mode & ~0o222)


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def pip_install(tmp_path_factory):
    """glemu installed by pip (not editable) into a folder of its own, then made
    read-only (chmod -R a-w): where glemu's package and its __pycache__ are."""
    base = tmp_path_factory.mktemp("read-only-install")
    source = base / "source"
    shutil.copytree(ROOT / "glemu", source / "glemu", ignore=shutil.ignore_patterns("__pycache__"))
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy(ROOT / name, source)
    target = base / "site-packages"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", target, source],
        check=True,
        capture_output=True,
        timeout=TIMEOUT,
    )
    _writable(target, False)
    yield target
    _writable(target, True)


@pytest.fixture
def install(pip_install, tmp_path_factory):
    """A read-only copy of the pip install, for one test: no kernel compiled into it yet.
    (glemu compile fills its install's cache, which a later test of the cache-less install
    would find: in a random order the read-only test drew from it without a warning.)"""
    copy = tmp_path_factory.mktemp("install") / "site-packages"
    shutil.copytree(pip_install, copy, symlinks=True)
    _writable(copy, False)
    yield copy
    _writable(copy, True)


def _user_env(install: Path, home: Path, **extra: str) -> dict[str, str]:
    """A user's environment: glemu from the install, HOME as given, no cache settings."""
    kept = {k: v for k, v in os.environ.items() if k in ("PATH", "LANG", "LC_ALL", "TZ")}
    return {**kept, "PYTHONPATH": str(install), "HOME": str(home), **extra}


def _as_user(install: Path, args: list[str], cwd: Path, home: Path, **extra: str):
    return subprocess.run(
        [sys.executable, *args],
        cwd=cwd,
        env=_user_env(install, home, **extra),
        preexec_fn=_as_a_user,
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )


def _check_read_only(install: Path, cwd: Path) -> None:
    probe = "import glemu.core.files, sys; print(glemu.core.files.unwritable(sys.argv[1]))"
    seen = _as_user(install, ["-c", probe, str(install / "glemu" / "x")], cwd, install)
    assert seen.returncode == 0, seen.stderr  # imports without compiling anything
    if seen.stdout.strip() == "None":
        pytest.skip("no way here to make a folder read-only for the tests' user")
    where = _as_user(install, ["-c", "import glemu; print(glemu.__file__)"], cwd, install)
    assert where.stdout.strip() == str(install / "glemu" / "__init__.py")


def test_a_read_only_install_without_a_home_renders_and_warns_once(install, tmp_path):
    _check_read_only(install, tmp_path)
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    done = _as_user(
        install,
        ["-m", "glemu.cli", "render", "out.png", "--size", "64x48"],
        cwd=tmp_path,
        home=install / "home",  # where no folder can be made
        TMPDIR=str(temporary),
    )
    assert done.returncode == 0, done.stderr
    assert read(tmp_path / "out.png").shape == (48, 64, 3)
    assert done.stderr.count(WARNING) == 1 and "NUMBA_CACHE_DIR" in done.stderr
    assert list(temporary.iterdir()) == []  # the kernels' temporary folder went with it


def test_glemu_compile_fills_the_cache_every_user_reads(install, tmp_path):
    _check_read_only(install, tmp_path)
    _writable(install, True)  # as the installer
    try:
        filled = subprocess.run(
            [sys.executable, "-m", "glemu.cli", "compile"],
            cwd=tmp_path,
            env=_user_env(install, tmp_path / "installer"),
            capture_output=True,
            text=True,
            timeout=TIMEOUT,
        )
    finally:
        _writable(install, False)
    assert filled.returncode == 0, filled.stderr
    assert f"kernels in {install / 'glemu'} (" in filled.stdout

    # A user without a home and one with a home of their own draw without compiling:
    # Numba's log has kernels loaded and none saved.
    home = tmp_path / "home"
    home.mkdir()
    runs = {
        "no home": (["render", "out.png", "--size", "64x48"], install / "home"),
        "a home": (["run", str(ROOT / "examples" / "teapots.py"), "-o", "tea.png"], home),
    }
    for who, (args, their_home) in runs.items():
        done = _as_user(
            install, ["-m", "glemu.cli", *args], tmp_path, their_home, NUMBA_DEBUG_CACHE="1"
        )
        assert done.returncode == 0, (who, done.stderr)
        assert "data loaded" in done.stdout and "saved" not in done.stdout, who
        assert WARNING not in done.stderr, who
    assert read(tmp_path / "tea.png").shape == (400, 500, 3)
    # the user's own cache links to the shared one
    links = list((home / ".cache" / "glemu").rglob("*.nbi"))
    assert links and all(link.is_symlink() for link in links)


# -- programs that never end their frames ------------------------------------------------


@pytest.mark.parametrize("how", ["idle", "display", "sleep", "input"])
def test_the_timeout_stops_a_program_stuck_anywhere(tmp_path, how):
    stdin, keep_open = os.pipe()  # input() waits: nothing comes, and no end of file
    try:
        done = glemu(
            "run", "--frames", "2", "-o", "f{}.png", "--timeout", "2", "--max-frame-time",
            "3600", str(PROGRAMS / "stuck.py"), how, cwd=tmp_path, stdin=stdin,
        )  # fmt: skip
    finally:
        os.close(stdin)
        os.close(keep_open)
    assert done.returncode == 124, done.stderr
    assert done.stderr.strip().splitlines()[-1] == (
        "glemu run: stopped after --timeout 2 s of wall time, in frame 2 (1 frame(s) "
        "written); give a longer --timeout if it needs more"
    )
    assert "Traceback" not in done.stderr
    assert tuple(read(tmp_path / "f1.png")[5, 5]) == (51, 102, 153)  # the frame saved stays
    assert not (tmp_path / "f2.png").exists()


API_TIMEOUT = """
import signal, sys
import glemu

before = signal.getsignal(signal.SIGALRM)
result = glemu.run_program(sys.argv[1], ["sleep"], output="f{}.png", frames=2, timeout=1)
print(result.status, [str(path) for path in result.written])
print(result.message)
print(signal.getsignal(signal.SIGALRM) is before)
"""


def test_run_program_takes_a_timeout_too(tmp_path):
    # in a process of its own: run_program serves glemu as OpenGL there
    done = subprocess.run(
        [sys.executable, "-c", API_TIMEOUT, str(PROGRAMS / "stuck.py")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )
    assert done.returncode == 0, done.stderr
    status, message, restored = done.stdout.splitlines()[-3:]
    assert status == "124 ['f1.png']" and restored == "True"
    assert message.startswith("stopped after --timeout 1 s of wall time, in frame 2")


def test_a_program_that_catches_the_stop_is_ended(tmp_path):
    done = glemu(
        "run", "--frames", "2", "-o", "f{}.png", "--timeout", "1", str(PROGRAMS / "stuck.py"),
        "swallow", cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 124
    assert "glemu run: the program did not stop at its --timeout of 1 s; ended" in done.stderr
    assert tuple(read(tmp_path / "f1.png")[5, 5]) == (51, 102, 153)


# -- output killed while it is written ---------------------------------------------------

SLOW_SAVE = """
import sys
import numpy as np
import glemu

context = glemu.Context(2048, 2048)
# noise, which no compressor shrinks: a PNG of some 16 MB, written for a second or more
noise = np.random.default_rng(7).integers(0, 256, (2048, 2048, 4), dtype=np.uint8)
context.framebuffer.color[...] = noise
print("saving", flush=True)
context.save_png(sys.argv[1])
"""


def _bytes_in(folder: Path) -> int:
    return sum(path.stat().st_size for path in folder.iterdir() if path.is_file())


@pytest.mark.parametrize("old", [True, False], ids=["over an old file", "new"])
def test_a_png_killed_while_saved_leaves_the_old_file_or_none(tmp_path, old):
    target = tmp_path / "frame.png"
    if old:
        Image.new("RGB", (4, 4), (1, 2, 3)).save(target)
    before = target.read_bytes() if old else b""
    saver = subprocess.Popen(
        [sys.executable, "-c", SLOW_SAVE, str(target)], stdout=subprocess.PIPE, text=True
    )
    try:
        assert saver.stdout.readline() == "saving\n"
        deadline = time.monotonic() + TIMEOUT
        # wait until a megabyte of the new image is on disk, under whatever name
        while _bytes_in(tmp_path) < len(before) + 1_000_000 and time.monotonic() < deadline:
            assert saver.poll() is None, "the image was saved before it could be interrupted"
            time.sleep(0.005)
    finally:
        saver.kill()
        saver.wait()
    assert saver.returncode == -9
    pngs = sorted(path.name for path in tmp_path.iterdir() if path.suffix == ".png")
    if old:
        assert pngs == ["frame.png"] and target.read_bytes() == before
    else:
        assert pngs == []


# -- bad values at the command line ------------------------------------------------------

PROGRAM = str(PROGRAMS / "animate.py")
BAD_COMMANDS = {
    "-o not writable": (
        ["render", "-o", "/proc/demo.png"],
        "glemu render: -o /proc/demo.png: cannot write in /proc",
    ),
    "-o without an extension": (
        ["render", "demo"],
        "glemu render: OUTPUT demo: the name has no extension to give the format; give a "
        "file name such as demo.png",
    ),
    "-o an unknown extension": (["render", "-o", "demo.xyz"], "such as demo.png"),
    "-o a folder": (["render", "-o", "."], ". is a folder; give a file name such as"),
    "--size too large": (
        ["render", "--size", "100000x100000"],
        "argument --size: 100000x100000: the width and the height are each 1 to 16384",
    ),
    "--size of nothing": (["render", "--size", "0x10"], "are each 1 to 16384"),
    "--scene without a function": (
        ["render", "--scene", "glemu.cli.demo"],
        "glemu render: --scene glemu.cli.demo: give package.module:function, such as "
        "glemu.cli.demo:draw_demo",
    ),
    "--scene of no function": (
        ["render", "--scene", "glemu.cli.demo:nothing"],
        "glemu.cli.demo has no function nothing; give package.module:function",
    ),
    "--scene of no module": (
        ["render", "--scene", "no_such_scenes:draw"],
        "no module no_such_scenes where Python looks",
    ),
    "run: no program": (["run", "nowhere.py"], "the program nowhere.py does not exist"),
    "run: a folder as the program": (["run", "."], "the program . is not a file"),
    "run: -o not writable": (["run", "-o", "/proc/x.png", PROGRAM], "cannot write in /proc"),
    "run: -o without an extension": (["run", "-o", "frame", PROGRAM], "such as frame.png"),
    "run: -o a folder": (["run", "-o", ".", PROGRAM], ". is a folder"),
    "run: --size too large": (["run", "--size", "99999x9", PROGRAM], "are each 1 to 16384"),
    "run: bad --keys": (["run", "--keys", "<NOPE>", PROGRAM], "unknown key <NOPE>; known:"),
    "run: bad --frames": (
        ["run", "--frames", "many", PROGRAM],
        "argument --frames: expected a whole number, got 'many'",
    ),
    "run: bad --timeout": (["run", "--timeout", "-1", PROGRAM], "expected seconds above 0"),
    "run: a frame not run": (["run", "--frame", "3", "--frames", "2", PROGRAM], "--frame 3"),
    "conform: --report not writable": (
        ["conform", "--report", "/proc/report", "triangles"],
        "glemu conform: --report /proc/report: cannot write in /proc",
    ),
    "bench: --save-images not writable": (
        ["bench", "--save-images", "/proc/images", "fill"],
        "glemu bench: --save-images /proc/images: cannot write in /proc",
    ),
}


@pytest.mark.parametrize("case", BAD_COMMANDS)
def test_bad_command_lines_end_with_one_clear_line(tmp_path, case):
    args, expected = BAD_COMMANDS[case]
    done = glemu(*args, cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("glemu ") and expected in last
    assert not list(tmp_path.iterdir())  # nothing written, nothing drawn


def test_a_programs_traceback_has_its_frames_not_glemus(tmp_path):
    program = PROGRAMS / "bad_argument.py"
    done = glemu("run", str(program), cwd=tmp_path)
    assert done.returncode == 1
    assert done.stderr.splitlines() == [
        "Traceback (most recent call last):",
        f'  File "{program}", line 6, in <module>',
        '    glutInitWindowSize("wide", 100)',
        "TypeError: glutInitWindowSize: the width must be an integer, not str 'wide'",
    ]
    debug = glemu("run", str(program), cwd=tmp_path, env=dict(os.environ, GLEMU_DEBUG="1"))
    assert f"glemu{os.sep}GLUT{os.sep}_api.py" in debug.stderr  # with glemu's own frames


def test_a_scenes_traceback_has_its_frames_not_glemus(tmp_path):
    (tmp_path / "my_scenes.py").write_text(
        "def bad_width(gl):\n    gl.glLineWidth(-1.0)\n", encoding="utf-8"
    )
    done = glemu("render", "--scene", "my_scenes:bad_width", cwd=tmp_path)
    assert done.returncode == 1
    lines = done.stderr.splitlines()
    assert lines[0] == "Traceback (most recent call last):"
    assert lines[1].endswith('my_scenes.py", line 2, in bad_width')
    # PyOpenGL 4.0's multi-line form of the GLError, its last lines
    error = lines.index("glemu.core.errors.GLError: GLError(")
    assert lines[error + 1] == "\terr = 1281," and lines[-1] == ")"
    assert f"glemu{os.sep}" not in done.stderr

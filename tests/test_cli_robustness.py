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


@pytest.fixture(scope="module")
def install(tmp_path_factory):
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
    probe = "import glemu.files, sys; print(glemu.files.unwritable(sys.argv[1]))"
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
    assert str(install / "glemu" / "__pycache__") in filled.stdout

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

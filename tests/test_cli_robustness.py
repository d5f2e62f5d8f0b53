"""glemu under real use (issue 17): an install nobody may write to, programs that never end
their frames, output killed while it is written, and bad values at the command line."""

from __future__ import annotations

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

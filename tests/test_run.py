"""``glemu run``: unchanged programs run headless, with their frames saved; bad programs end
with a clear message and a non-zero status, never a hang; and the examples match the same
programs run under real PyOpenGL + freeglut on Mesa, frame for frame."""

from __future__ import annotations

import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from xvfb import Xvfb

from glemu.reference.compare import RULE, compare_images

HERE = Path(__file__).resolve().parent
PROGRAMS = HERE / "programs"
EXAMPLES = HERE.parent / "examples"
TIMEOUT = 120  # seconds: no run may hang


def glemu_run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "glemu.cli", "run", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
    )


def read(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


# -- how programs run --------------------------------------------------------------------


def test_a_program_runs_as_python_runs_it(tmp_path):
    done = glemu_run(str(PROGRAMS / "animate.py"), "-o", "out.png", "--x", "1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    # its arguments (glemu's options taken out), __main__, its folder on sys.path (the
    # sibling module imported), and PyOpenGL's version attribute
    assert "argv ['--x', '1'] name __main__ pyopengl 4.0.0" in done.stdout
    assert "reshape 64x48" in done.stdout and "wrote out.png (frame 1, 64x48)" in done.stdout
    image = read(tmp_path / "out.png")
    assert image.shape == (48, 64, 3) and tuple(image[0, 0]) == (51, 0, 0)


def test_frames_patterns_and_the_size_override(tmp_path):
    done = glemu_run(
        "--frames", "3", "--size", "30x20", str(PROGRAMS / "animate.py"),
        "-o", "shots/f{:02d}.png", cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    corners = [tuple(read(tmp_path / f"shots/f{n:02d}.png")[0, 0]) for n in (1, 2, 3)]
    assert corners == [(51, 0, 0), (0, 51, 0), (0, 0, 51)]  # the timer drove each frame
    assert read(tmp_path / "shots/f01.png").shape == (20, 30, 3)
    only = glemu_run("--frame", "4", str(PROGRAMS / "animate.py"), "-o", "4.png", cwd=tmp_path)
    assert only.returncode == 0 and tuple(read(tmp_path / "4.png")[0, 0]) == (51, 51, 0)
    assert "frame 4" in only.stdout and "frame 3" not in only.stdout


def test_several_frames_need_a_pattern(tmp_path):
    done = glemu_run("--frames", "2", str(PROGRAMS / "animate.py"), "-o", "a.png", cwd=tmp_path)
    assert done.returncode == 2 and "give -o a pattern such as frame{:03d}.png" in done.stderr


def test_scripted_keys(tmp_path):
    done = glemu_run(
        "--keys", "r,<LEFT>,,q", "--frames", "5", "-o", "k{}.png", str(PROGRAMS / "keys.py"),
        cwd=tmp_path,
    )  # fmt: skip
    # q quits (sys.exit(0)) after frame 3: the frames asked for were not all drawn
    keys = [line for line in done.stdout.splitlines() if not line.startswith("wrote")]
    assert keys == ["key b'r'", "special 100", "key b'q'"]
    assert done.returncode == 1 and "ended after 3 frame(s); frame 4" in done.stderr
    first, second, third = (read(tmp_path / f"k{n}.png") for n in (1, 2, 3))
    assert tuple(first[20, 20]) == (255, 255, 255) and tuple(second[20, 20]) == (255, 0, 0)
    assert tuple(third[20, 20]) == (0, 0, 0) and tuple(third[20, 5]) == (255, 0, 0)


def test_single_buffered_frames_end_at_flush(tmp_path):
    done = glemu_run(str(PROGRAMS / "single_buffered.py"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    image = read(tmp_path / "single_buffered.png")
    assert tuple(image[2, 2]) == (0, 128, 255) and tuple(image[30, 25]) == (255, 255, 0)


def test_pyopengl_switches_and_extension_probing(tmp_path):
    done = glemu_run(str(PROGRAMS / "probing.py"), cwd=tmp_path)
    assert done.stdout.splitlines() == [
        "error True",
        "multitexture True True",
        "vertex program False False",
        "fbo False",
        "array (2, 3) vbo VBO",
        "null glGenProgramsARB is not implemented by glemu "
        "(GL_ARB_vertex_program is not available)",
    ]
    assert done.returncode == 1 and "ended after 0 frame(s)" in done.stderr


def test_glemu_draws_no_numbers_from_the_global_generators(tmp_path):
    import random

    random.seed(5)
    np.random.seed(5)
    done = glemu_run(str(PROGRAMS / "seeded.py"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert f"draws {random.random()} {np.random.random()}" in done.stdout


# -- bad programs ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "program,expected",
    [
        ("raises.py", ["Traceback", 'raises.py", line 9, in display', "ValueError: boom"]),
        ("unimplemented.py", ["NullFunctionError: glGenProgramsARB is not implemented by glemu"]),
        (
            "bad_argument.py",
            ["TypeError: glutInitWindowSize: the width must be an integer, not str 'wide'"],
        ),
        (
            "spins.py",
            [
                "glemu run: frame 1 did not end within 1 s of program time: the program loops "
                "without calling glutSwapBuffers"
            ],
        ),
    ],  # fmt: skip
)
def test_bad_programs_end_clearly(tmp_path, program, expected):
    done = glemu_run("--max-frame-time", "1", str(PROGRAMS / program), cwd=tmp_path)
    assert done.returncode == 1
    for text in expected:
        assert text in done.stderr
    assert "glemu/run.py" not in done.stderr  # the traceback is the program's


def test_missing_program_and_bad_options(tmp_path):
    assert glemu_run("nowhere.py", cwd=tmp_path).returncode == 2
    done = glemu_run("--keys", "<NOPE>", str(PROGRAMS / "keys.py"), cwd=tmp_path)
    assert done.returncode == 2 and "unknown key <NOPE>" in done.stderr
    for events in ("<CLICK:LEFT:a:1>", "<CLICK:SIDE:1:1>", "<MOVE:1>"):
        done = glemu_run("--keys", events, str(PROGRAMS / "keys.py"), cwd=tmp_path)
        assert done.returncode == 2 and events in done.stderr, done.stderr
    done = glemu_run("--frame", "3", "--frames", "2", str(PROGRAMS / "keys.py"), cwd=tmp_path)
    assert done.returncode == 2


def test_a_missing_glemu_module_is_named():
    from glemu import pyopengl_hook

    with pytest.raises(ModuleNotFoundError, match="OpenGL.GLU is not available: glemu has no "):
        pyopengl_hook._glemu_module("OpenGL.GLU", "glemu.NoSuchModule")


# -- the examples against real freeglut --------------------------------------------------

# example -> the frames compared. Only first frames: under real freeglut on Xvfb an expose
# event can add a display before a timer fires, so later frames of the animated examples
# are off by one step in some runs (seen for movelight's frame 4 in 1 run of 4).
EXAMPLE_FRAMES = {
    "teapots": (1,),
    "movelight": (1,),
    "spotlights": (1,),
    "shading": (1,),
    "twoside": (1,),
    "colormat": (1,),
    "gears": (1,),
    "normals": (1,),
    "shapes": (1,),
    "vbo_torus": (1,),
    "shadows": (1,),
    "viewer": (1,),
}
# arguments for the reference comparison: the shading example uses per-pixel lighting
# where the GL offers GL_WIN_phong_shading (glemu does, Mesa does not); --portable makes
# both draw its fallback, so that the two can be compared.
EXAMPLE_ARGS = {"shading": ("--portable",)}


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def display():
    with Xvfb() as server:
        yield server


def test_every_example_is_checked():
    assert sorted(p.stem for p in EXAMPLES.glob("*.py")) == sorted(EXAMPLE_FRAMES)


@pytest.mark.parametrize("name", sorted(EXAMPLE_FRAMES))
def test_example_matches_freeglut_on_mesa(display, tmp_path, name):
    """The program under glemu and under PyOpenGL + freeglut + llvmpipe, frame for frame."""
    program, args = EXAMPLES / f"{name}.py", EXAMPLE_ARGS.get(name, ())
    compare_with_freeglut(display, tmp_path, program, EXAMPLE_FRAMES[name], args)


def compare_with_freeglut(
    display: Xvfb, tmp_path: Path, program: Path, frames: tuple[int, ...], args: tuple = ()
) -> None:
    """Run the program under glemu and under real PyOpenGL + freeglut on Mesa (on the Xvfb
    display), and assert that the given frames match."""

    def reference(frame: int) -> subprocess.CompletedProcess:
        out = str(tmp_path / f"mesa{frame}.png")
        return subprocess.run(
            [sys.executable, str(HERE / "freeglut_run.py"), out, str(frame), str(program), *args],
            env=display.env(),
            capture_output=True,
            text=True,
            timeout=TIMEOUT,
        )

    with ThreadPoolExecutor(len(frames)) as pool:  # Mesa draws while glemu does
        pending = [pool.submit(reference, frame) for frame in frames]
        ours = glemu_run(
            "--frames", str(frames[-1]), "-o", "glemu{}.png", str(program), *args, cwd=tmp_path
        )
        references = [future.result() for future in pending]
    assert ours.returncode == 0, ours.stderr
    for frame, done in zip(frames, references, strict=True):
        assert done.returncode == 0, done.stderr
        ours_image, mesa_image = (read(tmp_path / f"{who}{frame}.png") for who in ("glemu", "mesa"))
        result = compare_images(ours_image, mesa_image)
        print(f"{program.stem} frame {frame}: {result} ({done.stderr.strip()})")
        assert result.passed, f"{program.stem} frame {frame}: {result} (rule: {RULE})"


PICKS = (
    "<CLICK:LEFT:20:24>,<CLICK:LEFT:38:20>,<MOVE:5:5>,<DOWN:RIGHT:10:40>,<MOVE:12:41>,"
    "<UP:RIGHT:12:41>,<CLICK:LEFT:12:38>,<CLICK:LEFT:54:38>,<CLICK:LEFT:2:2>"
)


def test_picking_matches_freeglut_on_mesa(display, tmp_path):
    """A picking program (gluPickMatrix, GL_SELECT, PyOpenGL's hit records) under scripted
    clicks, drags and moves: what it prints and its last frame, under glemu and under
    PyOpenGL + freeglut on Mesa (the same events delivered to its callbacks,
    tests/freeglut_run.py): every line printed, the hit records' depths included."""
    program = PROGRAMS / "picking.py"
    reference = subprocess.run(
        [sys.executable, str(HERE / "freeglut_run.py"), "--keys", PICKS,
         str(tmp_path / "mesa.png"), "6", str(program)],
        env=display.env(), capture_output=True, text=True, timeout=TIMEOUT,
    )  # fmt: skip
    ours = glemu_run("--keys", PICKS, "--frame", "6", "-o", "glemu.png", str(program), cwd=tmp_path)
    assert reference.returncode == 0, reference.stderr
    assert ours.returncode == 0, ours.stderr
    printed = [line for line in ours.stdout.splitlines() if not line.startswith("wrote")]
    expected = reference.stdout.splitlines()
    assert printed == expected
    assert sum(line.startswith("click") for line in expected) == 5
    result = compare_images(read(tmp_path / "glemu.png"), read(tmp_path / "mesa.png"))
    assert result.passed, f"picking frame 6: {result} (rule: {RULE})"

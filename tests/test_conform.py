"""The conformance suite (conformance/) and the `glemu conform` tool that runs it."""

from __future__ import annotations

import ast
import contextlib
import io
import json
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

import glemu.reference.conform
from glemu.cli.main import main
from glemu.reference.compare import RULE
from glemu.reference.conform import find_scenes, read_expected_failures, read_png

ROOT = Path(__file__).resolve().parent.parent / "conformance"
SCENES = find_scenes(ROOT)
EXPECTED = read_expected_failures(ROOT, (s.name for s in SCENES))


def conform(*args: str) -> tuple[int, str, str]:
    """Run `glemu conform ARGS` in this process: exit status, stdout and stderr."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(["conform", *args])
    return status, out.getvalue(), err.getvalue()


def table(output: str) -> dict[str, list[str]]:
    """The table's rows by scene: [bad fraction, mean, max, result, remark...]."""
    rows = {}
    for line in output.splitlines():
        name, *fields = line.split() or [""]
        if name.endswith(".py"):
            rows[name] = fields
    return rows


# The runs of every scene go to one worker (--dist loadgroup), where the first run's
# processes compile the scenes' kernels and the others load them: with the fixture in both
# workers, four processes compiled the same variants at once.
RUNS_EVERY_SCENE = pytest.mark.xdist_group("conform")


@pytest.fixture(scope="session")  # once, whatever the order (conftest.py)
def full_run(tmp_path_factory):
    """Every scene, against the stored references, in two processes, with a report."""
    report = tmp_path_factory.mktemp("report")
    status, output, errors = conform("-j", "2", "--report", str(report))
    print(output, errors)
    return status, output, report


def test_scene_files_are_legacy_pyopengl_programs():
    lighting = [s for s in SCENES if s.name.startswith("lighting/")]
    texturing = [s for s in SCENES if s.name.startswith("texturing/")]
    assert len(SCENES) - len(lighting) - len(texturing) >= 30 and len(lighting) >= 12
    assert len(texturing) >= 32
    for scene in SCENES:
        tree = ast.parse(scene.path.read_text())
        docstring = ast.get_docstring(tree)
        assert docstring and "\n" not in docstring.strip(), f"{scene.name}: one-line docstring"
        assigned = {
            target.id
            for node in tree.body
            if isinstance(node, ast.Assign)
            for target in ast.walk(node.targets[0])
            if isinstance(target, ast.Name)
        }
        assert {"WIDTH", "HEIGHT"} <= assigned, scene.name
        assert any(isinstance(n, ast.FunctionDef) and n.name == "draw" for n in tree.body)
        assert any(
            isinstance(n, ast.ImportFrom) and n.module == "OpenGL.GL" and n.names[0].name == "*"
            for n in tree.body
        ), f"{scene.name}: from OpenGL.GL import *"


def test_references_are_mesa_images_of_the_current_scenes():
    for scene in SCENES:
        png = scene.reference(ROOT)
        record = json.loads(png.with_suffix(".json").read_text())
        assert record["scene"] == scene.name
        assert "llvmpipe" in record["renderer"] and "Mesa" in record["gl_version"]
        assert record["command"].startswith("glemu conform --update-references")
        assert record["date"]
        assert record["scene_sha256"] == glemu.reference.conform._sha256(scene.path), (
            f"{scene.name} changed after its reference: glemu conform --update-references"
        )
        assert read_png(png).shape == (record["height"], record["width"], 4)


@RUNS_EVERY_SCENE
def test_every_scene_passes_but_the_expected_failures(full_run):
    status, output, _ = full_run
    rows = table(output)
    assert set(rows) == {s.name for s in SCENES}
    for scene in SCENES:
        result = rows[scene.name][3]
        if scene.name in EXPECTED:
            assert result in ("XFAIL", "XPASS"), f"{scene.name}: {rows[scene.name]}"
        else:
            assert result == "PASS", f"{scene.name}: {rows[scene.name]}"
    assert status == 0
    assert f"rule: {RULE}" in output
    assert "conformance passed" in output


@RUNS_EVERY_SCENE
def test_live_mesa_agrees_with_the_stored_references(full_run):
    """Every scene against Mesa drawing it now: the same figures as against the stored
    references, so no reference is stale."""
    status, output, errors = conform("--live", "-j", "2")
    assert status == 0, output + errors
    assert "reference: Mesa drawing now" in output
    stored, live = table(full_run[1]), table(output)
    assert set(live) == set(stored) and len(live) >= 129
    for name in stored:
        assert live[name] == stored[name], name


def _copy_scene(root: Path, name: str, new_name: str, replace: tuple[str, str] = ("", "")):
    """A scene of the suite copied into another conformance directory with its reference
    and record, one piece of its text replaced."""
    text = (ROOT / "scenes" / name).read_text()
    old, new = replace
    assert old in text
    target = root / "scenes" / new_name
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(text.replace(old, new) if old else text)
    for suffix in (".png", ".json"):
        reference = root / "references" / Path(new_name).with_suffix(suffix)
        reference.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / "references" / Path(name).with_suffix(suffix), reference)


def test_a_wrong_drawing_fails(tmp_path):
    green = ("(0, 1, 0)", "(1, 1, 0)")
    _copy_scene(tmp_path, "primitives/triangles.py", "wrong/green_turned_yellow.py", green)
    for counts in (202, 203):
        orange = ("glColor3ub(255, 200, 40)", f"glColor3ub(255, {counts}, 40)")
        _copy_scene(tmp_path, "primitives/rects.py", f"wrong/rects_{counts}.py", orange)
    _copy_scene(tmp_path, "primitives/polygon.py", "right/polygon.py")
    (tmp_path / "expected_failures.txt").write_text("right/polygon.py  listed, yet it passes\n")
    status, output, _ = conform("--root", str(tmp_path), "-j", "2")
    rows = table(output)
    assert status == 1
    assert rows["wrong/green_turned_yellow.py"][3] == "FAIL"
    assert rows["wrong/rects_203.py"][2:4] == ["3", "FAIL"]
    assert rows["wrong/rects_202.py"][2:4] == ["2", "PASS"]  # within 2/255: the rule's edge
    assert rows["right/polygon.py"][3] == "XPASS"
    assert "pass now, remove from expected_failures.txt: right/polygon.py" in output
    # The edited copies are flagged: their references were drawn from other files.
    assert "the scene changed after its reference was drawn" in output
    assert "conformance FAILED" in output


@pytest.mark.parametrize(
    "line, complaint",
    [
        ("right/gone.py  renamed since", "'right/gone.py' is not a scene"),
        ("right/polygon.py", "no reason"),
    ],
)
def test_a_wrong_expected_failure_stops_the_run(tmp_path, line, complaint):
    _copy_scene(tmp_path, "primitives/polygon.py", "right/polygon.py")
    (tmp_path / "expected_failures.txt").write_text(f"# a comment\n\n{line}\n")
    status, _, errors = conform("--root", str(tmp_path))
    assert status == 2
    assert complaint in errors


class _ReportParser(HTMLParser):
    """Sections of the report: per scene its status, images by class and figures."""

    def __init__(self) -> None:
        super().__init__()
        self.sections: list[dict] = []
        self.cell: str | None = None
        self.summary = ""
        self.in_summary = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "section" and "scene" in attrs.get("class", ""):
            self.sections.append({"scene": attrs["data-scene"], "images": {}, "figures": {}})
        elif tag == "img" and self.sections:
            self.sections[-1]["images"][attrs["class"]] = attrs["src"]
        elif tag == "td" and self.sections:
            self.cell = attrs.get("class")
        elif tag == "p" and attrs.get("class") == "summary":
            self.in_summary = True

    def handle_data(self, data):
        if self.cell:
            self.sections[-1]["figures"][self.cell] = data
        if self.in_summary:
            self.summary += data

    def handle_endtag(self, tag):
        if tag == "td":
            self.cell = None
        if tag == "p":
            self.in_summary = False


@RUNS_EVERY_SCENE
def test_the_report_shows_every_scene_worst_first(full_run):
    _, output, report = full_run
    parser = _ReportParser()
    parser.feed((report / "index.html").read_text())
    assert parser.summary.startswith(f"{len(SCENES)} scenes:")
    assert {s["scene"] for s in parser.sections} == {s.name for s in SCENES}
    rows = table(output)
    fractions = []
    for section in parser.sections:
        assert set(section["images"]) == {"glemu", "mesa", "diff"}, section["scene"]
        for src in section["images"].values():
            assert (report / src).is_file()
        figures = section["figures"]
        assert {"bad-pixels", "bad-fraction", "mean-difference", "max-difference"} <= set(figures)
        row = rows[section["scene"]]
        assert [figures["bad-fraction"], figures["max-difference"]] == [row[0], row[2]]
        fractions.append(float(figures["bad-fraction"].rstrip("%")))
        mesa = read_png(report / section["images"]["mesa"])
        reference = ROOT / "references" / Path(section["scene"]).with_suffix(".png")
        assert np.array_equal(mesa[..., :3], read_png(reference)[..., :3])
    assert fractions == sorted(fractions, reverse=True)


@RUNS_EVERY_SCENE
def test_one_process_gives_the_same_table_as_two(full_run):
    status, output, _ = conform("-j", "1")
    two_processes = [line for line in full_run[1].splitlines() if not line.startswith("report:")]
    assert (status, output.splitlines()) == (full_run[0], two_processes)


def test_references_are_drawn_by_mesa_only(tmp_path, monkeypatch):
    _copy_scene(tmp_path, "primitives/polygon.py", "group/polygon.py")
    shutil.rmtree(tmp_path / "references")

    def glemu_must_not_draw(*args, **kwargs):
        raise AssertionError("glemu drew while updating references")

    monkeypatch.setattr(glemu.reference.conform, "ProcessPoolExecutor", glemu_must_not_draw)
    monkeypatch.setattr(glemu.reference.conform, "render_with_glemu", glemu_must_not_draw)

    monkeypatch.setenv("GLEMU_NO_MESA", "1")
    status, output, errors = conform("--root", str(tmp_path), "--update-references")
    assert status == 2
    assert "Mesa is not available" in errors and "nothing was written" in errors
    assert not (tmp_path / "references").exists()

    monkeypatch.delenv("GLEMU_NO_MESA")
    status, output, _ = conform("--root", str(tmp_path), "--update-references")
    assert status == 0, output
    png = tmp_path / "references" / "group" / "polygon.png"
    assert np.array_equal(read_png(png), read_png(ROOT / "references/primitives/polygon.png"))
    record = json.loads(png.with_suffix(".json").read_text())
    assert record["command"] == f"glemu conform --root {tmp_path} --update-references"
    assert "llvmpipe" in record["renderer"] and "Mesa" in record["gl_version"]
    # A second run finds the same pixels and leaves the reference and its date alone.
    status, output, _ = conform("--root", str(tmp_path), "--update-references")
    assert status == 0 and "0 written, 1 unchanged" in output
    assert json.loads(png.with_suffix(".json").read_text()) == record


HOOK_CHECK = """
import glemu
glemu.install()
glemu.install()  # twice is harmless
import OpenGL, OpenGL.GL, OpenGL.error
from OpenGL.GL import *
import glemu.GL
assert OpenGL.GL is glemu.GL and glClear is glemu.GL.glClear
assert OpenGL.error.GLError is glemu.GLError
import OpenGL.GLUT, glemu.GLUT
assert OpenGL.GLUT is glemu.GLUT
try:
    import OpenGL.GL.exceptional  # PyOpenGL's machinery: not served
except ModuleNotFoundError:
    pass
else:
    raise AssertionError("OpenGL.GL.exceptional imported")
print("ok")
"""

HOOK_REFUSES = """
import OpenGL.GL
import glemu
try:
    glemu.install()
except RuntimeError as exc:
    print("refused:", exc)
"""


def test_the_import_hook_serves_glemu_as_pyopengl():
    run = [sys.executable, "-c"]
    assert subprocess.run([*run, HOOK_CHECK], capture_output=True, text=True).stdout == "ok\n"
    refused = subprocess.run([*run, HOOK_REFUSES], capture_output=True, text=True).stdout
    assert refused.startswith("refused: PyOpenGL's OpenGL.GL is already imported")

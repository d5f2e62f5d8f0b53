"""glemu.GLUT's fonts against real freeglut 3.4 (tests/freeglut_shapes.py captures it): every
stroke glyph segment by segment, strings with newlines, the matrix each call leaves, and
every metric's return value; bad fonts and characters as freeglut answers them."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from freeglut_shapes import (
    BITMAP_FONTS,
    CHARACTERS,
    GLYPH_SCALE,
    STRING_SCALE,
    STRINGS,
    STROKE_FONTS,
    STROKE_STRINGS,
)

import glemu
import glemu.GL as gl
import glemu.GLUT as glut
from glemu.GLUT import _fonts

# Mesa's feedback gives window coordinates: undone to font units, freeglut's vertices are
# float32 rounding away from ours (measured under 2e-5 for glyphs, 2e-4 for strings), while
# the tables' decimals differ by 1e-4 at the least.
GLYPH_TOLERANCE = 5e-5
STRING_TOLERANCE = 5e-4


@pytest.fixture
def session():
    glut.SESSION.reset()
    glut.glutInit(["test"])
    yield glut.SESSION
    glut.SESSION.reset()


def ubytes(text: bytes) -> ctypes.Array:
    """A string as PyOpenGL's glutStrokeLength and glutBitmapLength take it."""
    return (ctypes.c_ubyte * (len(text) + 1)).from_buffer_copy(text + b"\0")


def drawn(monkeypatch, draw, scale: float) -> dict[str, np.ndarray]:
    """What ``draw()`` sends to glemu's GL, as the probe records freeglut's: line segments
    and points in order, in font units through the modelview matrix glemu has at each
    glBegin (the probe's are undone from Mesa's window coordinates), and the matrix glemu
    is left with."""
    segments, points, current = [], [], []
    mode, matrix = [], []

    def begin(m, real=gl.glBegin):
        mode.append(m)
        matrix[:] = [np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float64) * scale]
        current.clear()
        real(m)

    def vertex(x, y, real=gl.glVertex2f):
        current.append(tuple((np.array([x, y, 0.0, 1.0], np.float32) @ matrix[0])[:2]))
        real(x, y)

    def end(real=gl.glEnd):
        if mode.pop() == gl.GL_POINTS:
            points.extend(current)
        else:
            segments.extend(zip(current[:-1], current[1:], strict=True))
        real()

    for name, function in (("glBegin", begin), ("glVertex2f", vertex), ("glEnd", end)):
        monkeypatch.setattr(gl, name, function)
    gl.glLoadIdentity()
    gl.glScalef(1 / scale, 1 / scale, 1 / scale)
    draw()
    return {
        "segments": np.array(segments, np.float64).reshape(-1, 2, 2),
        "points": np.array(points, np.float64).reshape(-1, 2),
        "matrix": np.array(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX), np.float32).reshape(16),
    }


def assert_same_drawing(ours: dict, theirs: dict, key: str, tolerance: float) -> float:
    for kind in ("segments", "points"):
        mine, real = ours[kind], theirs[f"{key}/{kind}"]
        assert mine.shape == real.shape, f"{key}: {kind} {mine.shape} != {real.shape}"
    assert np.array_equal(ours["matrix"], theirs[f"{key}/matrix"]), key
    error = max(
        (float(np.abs(ours[k] - theirs[f"{key}/{k}"]).max()) for k in ("segments", "points")
         if len(ours[k])),
        default=0.0,
    )  # fmt: skip
    assert error < tolerance, f"{key}: off by {error}"
    return error


@pytest.fixture
def window():
    """A glemu context as the probe's window: its projection does not matter here, only the
    modelview matrix the calls leave."""
    context = glemu.Context(8, 8)
    yield context
    context.release()


@pytest.mark.parametrize("font", STROKE_FONTS)
def test_every_stroke_glyph_is_freeglut_s(freeglut, session, window, monkeypatch, font):
    """All 128 characters: the same segments in the same order at the same places, and the
    same matrix after (glTranslatef by the advance, float32 for float32; nothing for the
    characters freeglut has none of)."""
    worst = 0.0
    for c in range(128):
        ours = drawn(monkeypatch, lambda c=c: glut.glutStrokeCharacter(getattr(glut, font), c),
                     GLYPH_SCALE)  # fmt: skip
        worst = max(
            worst, assert_same_drawing(ours, freeglut, f"stroke/{font}/{c}", GLYPH_TOLERANCE)
        )
    print(f"{font}: 128 glyphs, largest difference {worst:.1e} font units")


@pytest.mark.parametrize("font", STROKE_FONTS)
def test_stroke_strings_are_freeglut_s(freeglut, session, window, monkeypatch, font):
    """Newlines move back by the line's float32 advance and down by the height; characters
    without glyphs (controls, 128 and up) are skipped."""
    for i, text in enumerate(STROKE_STRINGS):
        ours = drawn(monkeypatch, lambda t=text: glut.glutStrokeString(getattr(glut, font), t),
                     STRING_SCALE)  # fmt: skip
        assert_same_drawing(ours, freeglut, f"stroke_string/{font}/{i}", STRING_TOLERANCE)


def test_join_dots_as_freeglut(freeglut, session, window, monkeypatch):
    """GLUT_STROKE_FONT_DRAW_JOIN_DOTS draws glutStrokeCharacter's vertices again as points,
    and not glutStrokeString's (freeglut's strings ignore the option)."""
    glut.glutSetOption(_fonts.STROKE_FONT_DRAW_JOIN_DOTS, 1)
    font = glut.GLUT_STROKE_ROMAN
    for key, draw in (
        ("join_dots/R", lambda: glut.glutStrokeCharacter(font, ord("R"))),
        ("join_dots/string", lambda: glut.glutStrokeString(font, b"R")),
    ):
        ours = drawn(monkeypatch, draw, GLYPH_SCALE)
        assert_same_drawing(ours, freeglut, key, GLYPH_TOLERANCE)
    assert len(freeglut["join_dots/R/points"]) > 0


@pytest.mark.parametrize("font", [*STROKE_FONTS, *BITMAP_FONTS])
def test_metrics_are_freeglut_s(freeglut, session, font):
    """Widths of characters in and out of range, lengths of strings with newlines, controls
    and bytes past 127, heights: freeglut's values (the float ones float32 for float32)."""
    handle, key, stroke = getattr(glut, font), f"metrics/{font}", "STROKE" in font
    width, length, height = (
        (glut.glutStrokeWidth, glut.glutStrokeLength, glut.glutStrokeHeight)
        if stroke
        else (glut.glutBitmapWidth, glut.glutBitmapLength, glut.glutBitmapHeight)
    )
    assert [width(handle, c) for c in CHARACTERS] == freeglut[f"{key}/width"].tolist()
    assert [length(handle, ubytes(s)) for s in STRINGS] == freeglut[f"{key}/length"].tolist()
    assert np.float32(height(handle)) == freeglut[f"{key}/height"]
    if stroke:
        widths = [glut.glutStrokeWidthf(handle, c) for c in CHARACTERS]
        assert np.array_equal(np.array(widths, np.float32), freeglut[f"{key}/widthf"])
        lengths = [glut.glutStrokeLengthf(handle, ubytes(s)) for s in STRINGS]
        assert np.array_equal(np.array(lengths, np.float32), freeglut[f"{key}/lengthf"])


def test_a_font_freeglut_does_not_find_is_a_warning(session, capsys):
    """freeglut warns and returns 0 (draws nothing) for a font of the other kind or any
    pointer; PyOpenGL refuses numbers before the call."""
    assert glut.glutStrokeHeight(glut.GLUT_BITMAP_8_BY_13) == 0.0
    assert glut.glutBitmapHeight(glut.GLUT_STROKE_ROMAN) == 0
    assert glut.glutStrokeWidth(None, 65) == 0
    assert glut.glutBitmapLength(b"font", ubytes(b"abc")) == 0
    glut.glutStrokeCharacter(glut.GLUT_BITMAP_9_BY_15, 65)
    warnings = capsys.readouterr().err.split("\n\n")
    assert warnings[0] == (
        "freeglut (test): glutStrokeHeight: stroke font <GLUT font GLUT_BITMAP_8_BY_13> not "
        "found. Make sure you're not passing a bitmap font."
    )
    assert warnings[1].endswith(
        "glutBitmapHeight: bitmap font <GLUT font GLUT_STROKE_ROMAN> not found. Make sure "
        "you're not passing a stroke font."
    )
    assert "glutStrokeWidth: stroke font None" in warnings[2]
    assert "glutStrokeCharacter: stroke font" in warnings[4]
    assert glut.glutBitmapWidth(None, 0) == 0  # the character is checked first: no warning
    assert capsys.readouterr().err == ""
    for bad in (5, 1.5, [1, 2], object()):
        with pytest.raises(ctypes.ArgumentError, match="argument 1"):
            glut.glutStrokeHeight(bad)


def test_arguments_convert_as_pyopengl_s(session, window):
    """Characters are C ints (wrapped, numpy integers taken, text refused); glutStrokeString
    takes bytes (c_char_p), the length functions a POINTER(c_ubyte), not bytes."""
    roman = glut.GLUT_STROKE_ROMAN
    assert glut.glutStrokeWidth(roman, 2**32 + 65) == glut.glutStrokeWidth(roman, np.int64(65))
    for bad in ("A", b"A", 65.0):
        with pytest.raises(ctypes.ArgumentError, match="argument 2: TypeError: wrong type"):
            glut.glutStrokeWidth(roman, bad)
    with pytest.raises(ctypes.ArgumentError, match="expected LP_c_ubyte instance"):
        glut.glutStrokeLength(roman, b"AB")
    pointer = ctypes.cast(ctypes.c_char_p(b"AB"), ctypes.POINTER(ctypes.c_ubyte))
    assert glut.glutStrokeLength(roman, pointer) == glut.glutStrokeLength(roman, ubytes(b"AB"))
    assert (
        glut.glutStrokeLength(roman, None) == 0
        and glut.glutBitmapLength(glut.GLUT_BITMAP_8_BY_13, None) == 0
    )
    with pytest.raises(ctypes.ArgumentError, match="wrong type"):
        glut.glutStrokeString(roman, "AB")
    glut.glutStrokeString(roman, None)  # nothing drawn, no move
    glut.glutStrokeCharacter(roman, 500)  # out of range: nothing, silently
    assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX).tolist() == np.eye(4).tolist()


def test_fonts_need_glut_init():
    glut.SESSION.reset()
    with pytest.raises(glut.GLUTError, match="glutStrokeCharacter.*without first calling"):
        glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, 65)
    with pytest.raises(glut.GLUTError, match="<glutStrokeWidth> called without"):
        glut.glutStrokeWidthf(glut.GLUT_STROKE_ROMAN, 65)  # freeglut names the int variant


def test_bitmap_glyphs_are_ready_for_glbitmap():
    """The tables hold what freeglut's glBitmap calls take: the width, then height rows."""
    for name in BITMAP_FONTS:
        table = getattr(glut, name).table
        assert len(table.glyphs) == 256
        for glyph in table.glyphs:
            assert len(glyph) == 1 + table.height * ((glyph[0] + 7) // 8)

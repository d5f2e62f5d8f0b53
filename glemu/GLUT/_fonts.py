"""GLUT's fonts as freeglut 3.4 draws and measures them (``fg_font.c``), over the tables
``tools/gen_glut_fonts.py`` generates from freeglut's font sources.

Arguments are taken as PyOpenGL passes them to freeglut: a font is a pointer (anything
PyOpenGL can make one of that is not one of glemu's fonts, ``None`` included, is a font
freeglut does not find: a warning on stderr, and nothing done), a character a C int
(wrapped), the string of glutStrokeString and glutBitmapString a ``c_char_p`` (bytes), that of
glutStrokeLength and glutBitmapLength a ``POINTER(c_ubyte)`` (a ctypes array or pointer:
PyOpenGL refuses bytes there). freeglut's stroke arithmetic is float32, and so is this.
"""

# ruff: noqa: N802 - GLUT's names

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..api.convert import c_integer
from ._font_data import BITMAP_FONTS
from ._session import SESSION
from ._stroke_font_data import STROKE_FONTS

# freeglut_ext.h's GLUT_STROKE_FONT_DRAW_JOIN_DOTS, a glutSetOption (PyOpenGL has no name
# for it): each strip's vertices drawn again as GL_POINTS.
STROKE_FONT_DRAW_JOIN_DOTS = 0x0206

_INT32 = np.dtype(np.int32)
_HALF = np.float32(0.5)


@dataclass(frozen=True)
class BitmapFont:
    """A bitmap font: glyphs[c] is freeglut's glyph bytes, its width (the raster advance)
    first, then ``height`` rows bottom-up, each ``(width + 7) // 8`` bytes, MSB leftmost,
    as glBitmap takes them with GL_UNPACK_ALIGNMENT 1."""

    xlfd: str
    height: int
    xorig: float
    yorig: float
    glyphs: tuple[bytes, ...]


@dataclass(frozen=True)
class StrokeCharacter:
    right: float  # the advance (a float32 value)
    strips: tuple[tuple[tuple[float, float], ...], ...]  # GL_LINE_STRIPs of float32 values


@dataclass(frozen=True)
class StrokeFont:
    name: str
    height: float  # a float32 value
    characters: tuple[StrokeCharacter | None, ...]


def _f32(text: str) -> float:
    return float(np.float32(float(text)))  # exact: the generator checked the rounding


def _stroke_font(name: str, height: str, characters: tuple) -> StrokeFont:
    def character(entry: tuple | None) -> StrokeCharacter | None:
        if entry is None:
            return None
        right, strips = entry
        drawn = []
        for strip in strips:
            values = [_f32(v) for v in strip.split()]
            drawn.append(tuple(zip(values[0::2], values[1::2], strict=True)))
        return StrokeCharacter(_f32(str(right)), tuple(drawn))

    return StrokeFont(name, _f32(str(height)), tuple(character(c) for c in characters))


class Font:
    """A GLUT font handle (PyOpenGL's are pointers; glemu's name the font and hold it)."""

    def __init__(self, name: str, table: BitmapFont | StrokeFont) -> None:
        self.name = name
        self.table = table

    def __repr__(self) -> str:
        return f"<GLUT font {self.name}>"


FONTS = {
    name: Font(name, BitmapFont(xlfd, height, xorig, yorig, tuple(map(bytes.fromhex, glyphs))))
    for name, (xlfd, height, xorig, yorig, glyphs) in BITMAP_FONTS.items()
} | {name: Font(name, _stroke_font(*table)) for name, table in STROKE_FONTS.items()}


# -- arguments, as PyOpenGL converts them ----------------------------------------------

_POINTERS = (str, bytes, bytearray, np.ndarray, ctypes._SimpleCData, ctypes.Array, ctypes._Pointer)


def _pointer(value: Any) -> Any:
    """A font argument as PyOpenGL passes it: what it can make a pointer of, else the
    ArgumentError ctypes raises (numbers, lists)."""
    if value is not None and not isinstance(value, (Font, *_POINTERS)):
        raise ctypes.ArgumentError(
            f"argument 1: TypeError: a GLUT font is expected, not {type(value).__name__}"
        )
    return value


def _font(name: str, value: Any, kind: type) -> Any:
    """The font table of ``kind`` the (converted) argument names, or None after freeglut's
    warning for a font it does not find (a font of the other kind, ``None``, any pointer)."""
    SESSION.require_init(name)
    if isinstance(value, Font) and isinstance(value.table, kind):
        return value.table
    this, other = ("bitmap", "stroke") if kind is BitmapFont else ("stroke", "bitmap")
    SESSION.warning(
        f"{name}: {this} font {value!r} not found. Make sure you're not passing a {other} font."
    )
    return None


def _character(value: Any) -> int:
    """A C int argument, as ctypes converts it (wrapped; a float or text refused)."""
    try:
        return c_integer(value, _INT32)
    except TypeError:
        raise ctypes.ArgumentError("argument 2: TypeError: wrong type") from None


def _c_string(value: Any) -> bytes:
    """A ``c_char_p`` argument: bytes (read up to a NUL, as C reads it) or None (empty)."""
    if value is None:
        return b""
    if not isinstance(value, bytes):
        raise ctypes.ArgumentError("argument 2: TypeError: wrong type")
    return value.split(b"\0", 1)[0]


def _ubyte_string(value: Any) -> bytes:
    """A ``POINTER(c_ubyte)`` argument, as ctypes takes it, read up to a NUL (an array no
    further than its end); None is empty."""
    if value is None:
        return b""
    try:
        ctypes.POINTER(ctypes.c_ubyte).from_param(value)
    except TypeError as error:
        raise ctypes.ArgumentError(f"argument 2: TypeError: {error}") from None
    if isinstance(value, ctypes.Array):
        return bytes(value).split(b"\0", 1)[0]
    address = ctypes.cast(value, ctypes.c_void_p).value
    return ctypes.string_at(address) if address else b""


# -- bitmap fonts -----------------------------------------------------------------------

# freeglut's unpack state for its glyphs, set under a glPushClientAttrib.
_GLYPH_UNPACKING = (
    ("GL_UNPACK_SWAP_BYTES", 0),
    ("GL_UNPACK_LSB_FIRST", 0),
    ("GL_UNPACK_ROW_LENGTH", 0),
    ("GL_UNPACK_SKIP_ROWS", 0),
    ("GL_UNPACK_SKIP_PIXELS", 0),
    ("GL_UNPACK_ALIGNMENT", 1),
)


def _draw_glyphs(table: BitmapFont, string: bytes, newlines: bool) -> None:
    """Each character's glyph by glBitmap at the raster position, advancing it by the
    glyph's width, under freeglut's unpack state; with ``newlines`` (glutBitmapString) a
    newline moves it back by the line's advances and down by the font's height (an empty
    glBitmap) instead."""
    from .. import GL

    GL.glPushClientAttrib(GL.GL_CLIENT_PIXEL_STORE_BIT)
    try:
        for name, value in _GLYPH_UNPACKING:
            GL.glPixelStorei(getattr(GL, name), value)
        x = np.float32(0.0)
        for c in string:
            if newlines and c == ord("\n"):
                GL.glBitmap(0, 0, 0.0, 0.0, -float(x), -float(table.height), None)
                x = np.float32(0.0)
                continue
            glyph = table.glyphs[c]
            width = glyph[0]
            GL.glBitmap(width, table.height, table.xorig, table.yorig, float(width), 0.0, glyph[1:])
            x = np.float32(x + np.float32(width))
    finally:
        GL.glPopClientAttrib()


def glutBitmapCharacter(font: Any, character: Any) -> None:
    """The character's glyph at the raster position, which then advances by its width;
    nothing for a character outside 1-255 (checked after the font, as freeglut does)."""
    font, character = _pointer(font), _character(character)
    table = _font("glutBitmapCharacter", font, BitmapFont)
    if table is None or not 0 < character < 256:
        return
    _draw_glyphs(table, bytes((character,)), newlines=False)


def glutBitmapString(font: Any, string: Any) -> None:
    """Each character of the string (up to a NUL) as glutBitmapCharacter draws it, a
    newline starting the next line under the string's first character."""
    font, string = _pointer(font), _c_string(string)
    table = _font("glutBitmapString", font, BitmapFont)
    if table is None or not string:
        return
    _draw_glyphs(table, string, newlines=True)


def glutBitmapWidth(font: Any, character: Any) -> int:
    """The glyph's width in pixels; 0 for a character outside 1-255 (checked before the
    font, as freeglut does)."""
    font, character = _pointer(font), _character(character)
    SESSION.require_init("glutBitmapWidth")
    if not 0 < character < 256:
        return 0
    table = _font("glutBitmapWidth", font, BitmapFont)
    return 0 if table is None else table.glyphs[character][0]


def glutBitmapLength(font: Any, string: Any) -> int:
    """The width in pixels of the string's longest line."""
    font, string = _pointer(font), _ubyte_string(string)
    table = _font("glutBitmapLength", font, BitmapFont)
    if table is None:
        return 0
    lines = string.split(b"\n")
    return max(sum(table.glyphs[c][0] for c in line) for line in lines)


def glutBitmapHeight(font: Any) -> int:
    table = _font("glutBitmapHeight", _pointer(font), BitmapFont)
    return 0 if table is None else table.height


# -- stroke fonts ------------------------------------------------------------------------


def _stroke_character(font: Any, character: Any, name: str) -> StrokeCharacter | None:
    font, character = _pointer(font), _character(character)
    table = _font(name, font, StrokeFont)
    if table is None or not 0 <= character < len(table.characters):
        return None
    return table.characters[character]


def _draw_strips(glyph: StrokeCharacter, join_dots: bool) -> None:
    from .. import GL

    for strip in glyph.strips:
        GL.glBegin(GL.GL_LINE_STRIP)
        for x, y in strip:
            GL.glVertex2f(x, y)
        GL.glEnd()
        if join_dots:
            GL.glBegin(GL.GL_POINTS)
            for x, y in strip:
                GL.glVertex2f(x, y)
            GL.glEnd()


def glutStrokeCharacter(font: Any, character: Any) -> None:
    """The character's strips, one GL_LINE_STRIP each, then a glTranslatef by its advance;
    nothing for a character the font has not."""
    glyph = _stroke_character(font, character, "glutStrokeCharacter")
    if glyph is None:
        return
    from .. import GL

    _draw_strips(glyph, bool(SESSION.options.get(STROKE_FONT_DRAW_JOIN_DOTS)))
    GL.glTranslatef(glyph.right, 0.0, 0.0)


def glutStrokeString(font: Any, string: Any) -> None:
    """Each character as glutStrokeCharacter draws it (but never with join dots, as
    freeglut); a newline translates back by the line's advances and down by the font's
    height. Characters the font has not (128 and up, most controls) are skipped."""
    font, string = _pointer(font), _c_string(string)
    table = _font("glutStrokeString", font, StrokeFont)
    if table is None or not string:
        return
    from .. import GL

    length = np.float32(0.0)
    for c in string:
        if c >= len(table.characters):
            continue
        if c == ord("\n"):
            GL.glTranslatef(-float(length), -table.height, 0.0)
            length = np.float32(0.0)
        elif (glyph := table.characters[c]) is not None:
            _draw_strips(glyph, False)
            length = np.float32(length + np.float32(glyph.right))
            GL.glTranslatef(glyph.right, 0.0, 0.0)


def glutStrokeWidthf(font: Any, character: Any) -> float:
    """The character's advance (freeglut 3.4; PyOpenGL has no binding for it)."""
    glyph = _stroke_character(font, character, "glutStrokeWidth")  # freeglut's name
    return 0.0 if glyph is None else glyph.right


def glutStrokeWidth(font: Any, character: Any) -> int:
    return int(np.float32(glutStrokeWidthf(font, character)) + _HALF)


def glutStrokeLengthf(font: Any, string: Any) -> float:
    """The advance of the string's longest line (freeglut 3.4; PyOpenGL has no binding)."""
    font, string = _pointer(font), _ubyte_string(string)
    table = _font("glutStrokeLength", font, StrokeFont)  # freeglut's name
    if table is None:
        return 0.0
    longest = line = np.float32(0.0)
    for c in string:
        if c == ord("\n"):
            longest, line = max(longest, line), np.float32(0.0)
        elif c < len(table.characters) and (glyph := table.characters[c]) is not None:
            line = np.float32(line + np.float32(glyph.right))
    return float(max(longest, line))


def glutStrokeLength(font: Any, string: Any) -> int:
    return int(np.float32(glutStrokeLengthf(font, string)) + _HALF)


def glutStrokeHeight(font: Any) -> float:
    table = _font("glutStrokeHeight", _pointer(font), StrokeFont)
    return 0.0 if table is None else table.height


__all__ = [
    "glutBitmapCharacter",
    "glutBitmapHeight",
    "glutBitmapLength",
    "glutBitmapString",
    "glutBitmapWidth",
    "glutStrokeCharacter",
    "glutStrokeHeight",
    "glutStrokeLength",
    "glutStrokeLengthf",
    "glutStrokeString",
    "glutStrokeWidth",
    "glutStrokeWidthf",
]

"""Generate glemu.GLUT's font tables from freeglut's published font sources.

``glemu/GLUT/_font_data.py`` gets the bitmap fonts (``src/fg_font_data.c``) and
``glemu/GLUT/_stroke_font_data.py`` the stroke fonts (``src/fg_stroke_roman.c``,
``src/fg_stroke_mono_roman.c``), each under its file's notice; ``src/fg_font.c`` says which
GLUT font handle names which table. The C is parsed, not copied by hand::

    python3 tools/gen_glut_fonts.py --freeglut PATH [--tag v3.4.0] [--out-dir DIR]

``PATH`` is a git repository of freeglut (bare or not; the files are read at ``--tag``) or
an unpacked freeglut source tree (then ``--tag`` only names it in the header).
"""

from __future__ import annotations

import argparse
import re
import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np

OUT_DIR = Path(__file__).resolve().parent.parent / "glemu" / "GLUT"
BITMAP_SOURCE = "src/fg_font_data.c"
STROKE_SOURCES = ("src/fg_stroke_roman.c", "src/fg_stroke_mono_roman.c")
FONT_SOURCE = "src/fg_font.c"


def reader(freeglut: Path, tag: str):
    """A function reading one of freeglut's files, from a source tree or a git repository."""
    if (freeglut / FONT_SOURCE).is_file():
        return lambda path: (freeglut / path).read_text(encoding="latin-1")

    def show(path: str) -> str:
        done = subprocess.run(
            ["git", f"--git-dir={freeglut}", "show", f"{tag}:{path}"],
            capture_output=True,
            check=True,
        )
        return done.stdout.decode("latin-1")

    if not (freeglut / "objects").is_dir():  # a work tree: its .git
        freeglut = freeglut / ".git"
    return show


def notice(source: str) -> list[str]:
    """The comments before the file's first #include (its copyright and licence), as lines."""
    head = source[: source.index("#include")]
    lines: list[str] = []
    for comment in re.findall(r"/\*(.*?)\*/", head, re.S):
        body = [re.sub(r"^\s*\* ?", "", line).rstrip() for line in comment.splitlines()]
        while body and not body[0].strip():
            body.pop(0)
        while body and not body[-1].strip():
            body.pop()
        lines += [*([""] if lines else []), *body]
    assert lines, "no notice at the top of the file"
    return lines


def handles(font_c: str) -> dict[str, str]:
    """fg_font.c's fghFontByID and fghStrokeByID: freeglut's table -> GLUT's handle name."""
    pairs = re.findall(r"if\(\s*font\s*==\s*(GLUT_\w+)\s*\)\s*return\s*&(\w+)\s*;", font_c)
    return {table: name for name, table in pairs}


def float32_literal(text: str) -> str:
    """A C float literal (``13.3819f``) as Python text whose float rounds to the same float32
    as the C compiler's: checked against the exactly rounded value, so that converting it
    through a double at run time is exact."""
    text = text.rstrip("fF")
    value = np.float32(float(text))
    exact = Fraction(text)
    near = [np.nextafter(value, -np.inf), value, np.nextafter(value, np.inf)]
    errors = [abs(Fraction(float(f)) - exact) for f in near]
    best = min(errors)
    assert errors[1] == best and errors.count(best) == 1, f"{text} rounds twice"
    return text


def bitmap_fonts(source: str, names: dict[str, str]) -> dict[str, tuple]:
    """name -> (XLFD name, height, xorig, yorig, glyphs as hex), in fg_font.c's order."""
    arrays = {
        name: [int(v) for v in values.split(",")]
        for name, values in re.findall(r"static const GLubyte (\w+)\[\] = \{([^}]*)\};", source)
    }
    maps = {
        name: re.findall(r"\w+", entries)
        for name, entries in re.findall(r"static const GLubyte\* (\w+)\[\] = \{([^}]*)\};", source)
    }
    fonts = {}
    pattern = r'SFG_Font (\w+) = \{ "([^"]*)", (\d+), (\d+), (\w+), ([-\d.]+), ([-\d.]+) \};'
    for table, xlfd, quantity, height, mapping, xorig, yorig in re.findall(pattern, source):
        entries = maps[mapping]  # the font's characters, then a NULL past them
        assert int(quantity) == 256 and entries[256:] == ["NULL"], table
        glyphs = [arrays[entry] for entry in entries[:256]]
        for glyph in glyphs:  # the width, then height rows of whole bytes
            assert len(glyph) == 1 + int(height) * ((glyph[0] + 7) // 8), table
        fonts[names[table]] = (
            xlfd,
            int(height),
            float(xorig),
            float(yorig),
            [bytes(glyph).hex() for glyph in glyphs],
        )
    assert set(fonts) == {n for n in names.values() if "BITMAP" in n}
    return dict(sorted(fonts.items(), key=lambda item: list(names.values()).index(item[0])))


def stroke_font(source: str, names: dict[str, str]) -> tuple[str, tuple]:
    """One stroke font: (its handle name, (name, height, characters)); a character is None
    or (its advance, its strips as "x y x y ..." text)."""
    vertices = {
        name: re.findall(r"\{\s*([-\d.]+f?)\s*,\s*([-\d.]+f?)\s*\}", body)
        for name, body in re.findall(
            r"static const SFG_StrokeVertex (\w+)\[\] =\s*\{(.*?)\};", source, re.S
        )
    }
    strips = {
        name: re.findall(r"\{\s*(\d+)\s*,\s*(\w+)\s*\}", body)
        for name, body in re.findall(
            r"static const SFG_StrokeStrip (\w+)\[\] =\s*\{(.*?)\};", source, re.S
        )
    }
    characters = {
        name: (right, int(number), strip_table)
        for name, right, number, strip_table in re.findall(
            r"static const SFG_StrokeChar (\w+) = \{([-\d.]+f?),(\d+),(\w+)\};", source
        )
    }
    (table, font_name, quantity, height, mapping) = re.findall(
        r'SFG_StrokeFont (\w+) = \{"(\w+)",(\d+),([-\d.]+f?),(\w+)\};', source
    )[0]
    body = re.search(rf"static const SFG_StrokeChar \*{mapping}\[\] =\s*\{{(.*?)\}};", source, re.S)
    assert body, mapping
    entries = re.findall(r"&\w+|\b0\b", body.group(1))
    assert len(entries) == int(quantity), table
    glyphs: list[tuple | None] = []
    for entry in entries:
        if entry == "0":
            glyphs.append(None)
            continue
        right, number, strip_table = characters[entry[1:]]
        drawn = strips[strip_table][:number]
        assert len(drawn) == number, entry
        texts = []
        for count, vertex_table in drawn:
            points = vertices[vertex_table][: int(count)]
            assert len(points) == int(count), vertex_table
            texts.append(" ".join(float32_literal(v) for point in points for v in point))
        glyphs.append((float32_literal(right), texts))
    return names[table], (font_name, float32_literal(height), glyphs)


def header(tool_tag: str, sources: list[str], notices: list[list[str]]) -> list[str]:
    lines = [
        f"# Generated by tools/gen_glut_fonts.py from freeglut {tool_tag} "
        f"({', '.join(sources)}) -- DO NOT EDIT.",
        "#",
        "# The font data's notice, as freeglut publishes it:",
    ]
    for block in notices:
        lines.append("#")
        lines += [f"# {line}".rstrip() for line in block]
    return lines


def bitmap_module(tag: str, source: str, names: dict[str, str]) -> str:
    lines = header(tag, [BITMAP_SOURCE], [notice(source)])
    lines += [
        '"""freeglut\'s bitmap fonts: for each GLUT handle name, (the X font it was taken from,',
        "its height in rows, glBitmap's xorig and yorig, its 256 glyphs). A glyph is hex: its",
        "width in pixels (also its raster advance), then its rows bottom-up, each a whole number",
        'of bytes, the leftmost pixel the most significant bit."""',
        "",
        "# ruff: noqa: E501 - one glyph a line",
        "",
        "BITMAP_FONTS = {",
    ]
    for name, (xlfd, height, xorig, yorig, glyphs) in bitmap_fonts(source, names).items():
        lines += [f'    "{name}": (', f'        "{xlfd}",', f"        {height},"]
        lines += [f"        {xorig!r},", f"        {yorig!r},", "        ("]
        lines += [f'            "{glyph}",' for glyph in glyphs]
        lines += ["        ),", "    ),"]
    return "\n".join([*lines, "}", ""])


def stroke_module(tag: str, sources: dict[str, str], names: dict[str, str]) -> str:
    lines = header(tag, list(sources), [notice(text) for text in sources.values()])
    lines += [
        '"""freeglut\'s stroke fonts: for each GLUT handle name, (its name, its height, its',
        "characters). A character is None (freeglut has none there) or (its advance, its line",
        'strips), a strip its vertices as "x y x y ..." text in float32\'s exact decimals."""',
        "",
        "# ruff: noqa: E501 - one strip a line",
        "",
        "STROKE_FONTS = {",
    ]
    for path in STROKE_SOURCES:
        name, (font_name, height, glyphs) = stroke_font(sources[path], names)
        lines += [f'    "{name}": (', f'        "{font_name}",', f"        {height},", "        ("]
        for code, glyph in enumerate(glyphs):
            if glyph is None:
                lines.append(f"            None,  # {code}")
                continue
            right, strips = glyph
            if not strips:
                lines.append(f"            ({right}, ()),  # {code}")
                continue
            lines += ["            (", f"                {right},", f"                (  # {code}"]
            lines += [f'                    "{strip}",' for strip in strips]
            lines += ["                ),", "            ),"]
        lines += ["        ),", "    ),"]
    return "\n".join([*lines, "}", ""])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--freeglut", type=Path, required=True)
    parser.add_argument("--tag", default="v3.4.0")
    parser.add_argument("--out-dir", type=Path, default=OUT_DIR)
    args = parser.parse_args()
    read = reader(args.freeglut, args.tag)
    names = handles(read(FONT_SOURCE))
    outputs = {
        "_font_data.py": bitmap_module(args.tag, read(BITMAP_SOURCE), names),
        "_stroke_font_data.py": stroke_module(
            args.tag, {path: read(path) for path in STROKE_SOURCES}, names
        ),
    }
    for file, text in outputs.items():
        (args.out_dir / file).write_text(text, encoding="utf-8")
        print(f"wrote {args.out_dir / file}")


if __name__ == "__main__":
    main()

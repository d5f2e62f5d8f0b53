"""The HTML report of ``glemu conform --report DIR``: ``DIR/index.html`` and its PNG files.

After the summary comes one section per scene, worst first, with glemu's image, Mesa's and
a heat map of their difference side by side, and the figures the verdict rests on. Each
section is ``<section class="scene" data-scene=NAME data-status=STATUS>``; its images have
the classes ``glemu``, ``mesa`` and ``diff`` and its figures sit in ``<td class=...>``
cells, so the report can be checked by a program as well as read.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image

from ..core.files import save_image, write_text
from .compare import BAD_PIXEL_THRESHOLD, RULE
from .conform import ERROR, EXPECTED_FAILURES, Outcome, reference_line, summary_line

LEGEND = (
    "Images are shown without their alpha channel, which the comparison and the heat map "
    "include. Heat map: dimmed grey where the images are equal (Mesa's image, for "
    f"orientation), blue where they differ within {BAD_PIXEL_THRESHOLD}/255, red to yellow "
    "for bad pixels, brighter the larger the difference."
)
DISPLAY_WIDTH = 256  # images are shown enlarged, without smoothing, to about this width

STYLE = """
body { font-family: sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
table { border-collapse: collapse; }
td, th { padding: 0.15em 0.7em; text-align: left; }
td.number { text-align: right; font-variant-numeric: tabular-nums; }
section.scene { border-top: 1px solid #ccc; margin-top: 1.5em; padding-top: 0.5em; }
.images { display: flex; gap: 1em; flex-wrap: wrap; }
figure { margin: 0; }
img { image-rendering: pixelated; border: 1px solid #888; background: #fff; }
.PASS { color: #1a7f37; } .XFAIL, .XPASS { color: #9a6700; }
.FAIL, .ERROR { color: #cf222e; font-weight: bold; }
pre { background: #eee; padding: 0.5em; overflow-x: auto; }
"""


def heat_map(ours: np.ndarray, theirs: np.ndarray) -> np.ndarray:
    """RGB image of where two RGBA images differ, coloured as ``LEGEND`` says."""
    difference = np.abs(ours.astype(np.int16) - theirs.astype(np.int16)).max(axis=-1)
    grey = (theirs[..., :3].astype(np.float32) @ np.float32([0.299, 0.587, 0.114])) * 0.3
    heat = np.repeat(grey[..., None], 3, axis=-1)
    close = (difference > 0) & (difference <= BAD_PIXEL_THRESHOLD)
    heat[close] = (40, 90, 255)
    bad = difference > BAD_PIXEL_THRESHOLD
    # sqrt, so that differences of a few counts already show clearly.
    strength = np.sqrt((difference[bad] - BAD_PIXEL_THRESHOLD) / (255 - BAD_PIXEL_THRESHOLD))
    heat[bad] = np.stack([np.full_like(strength, 255), 60 + 195 * strength, 40 * strength], -1)
    return heat.clip(0, 255).astype(np.uint8)


def _worst_first(outcome: Outcome) -> tuple:
    c = outcome.comparison
    if c is None:
        return (0, 0.0, 0.0, outcome.scene.name)
    return (1, -c.bad_fraction, -c.mean_difference, outcome.scene.name)


def _image(directory: Path, name: str, kind: str, pixels: np.ndarray | None, caption: str) -> str:
    """Save one image of a scene and return its <figure>, or a note where there is none."""
    figcaption = f"<figcaption>{html.escape(caption)}</figcaption>"
    if pixels is None:
        return f'<figure class="missing {kind}"><p>no image</p>{figcaption}</figure>'
    relative = Path(name).with_suffix("").as_posix() + f".{kind}.png"
    path = directory / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    save_image(Image.fromarray(np.ascontiguousarray(pixels[..., :3])), path)
    height, width = pixels.shape[:2]
    scale = max(1, DISPLAY_WIDTH // width)
    return (
        f'<figure><img class="{kind}" src="{html.escape(relative)}" width="{width * scale}" '
        f'height="{height * scale}" alt="{kind}">{figcaption}</figure>'
    )


def _figures(outcome: Outcome) -> str:
    c = outcome.comparison
    rows = [("status", "status", f'<span class="{outcome.status}">{outcome.status}</span>')]
    if c is not None:
        rows += [
            ("bad-pixels", "bad pixels", f"{c.bad_pixels} of {c.pixels}"),
            ("bad-fraction", "bad fraction", f"{c.bad_fraction:.4%}"),
            ("mean-difference", "mean difference", f"{c.mean_difference:.3f}"),
            ("max-difference", "max difference", f"{c.max_difference}"),
        ]
    if outcome.ours is not None:
        rows.append(("size", "size", f"{outcome.ours.shape[1]}x{outcome.ours.shape[0]}"))
    if outcome.expected:
        reason = html.escape(outcome.expected)
        rows.append(("expected", f"in {EXPECTED_FAILURES}", reason))
    if outcome.drawn_by:
        rows.append(("drawn-by", "reference by", html.escape(outcome.drawn_by)))
    for note in outcome.notes:
        rows.append(("note", "note", html.escape(note)))
    cells = "".join(
        f'<tr><th>{label}</th><td class="{key}">{value}</td></tr>' for key, label, value in rows
    )
    return f'<table class="figures">{cells}</table>'


def _section(directory: Path, outcome: Outcome, live: bool) -> str:
    name = outcome.scene.name
    diff = None
    if outcome.comparison is not None:
        diff = heat_map(outcome.ours, outcome.theirs)  # type: ignore[arg-type]
    images = "".join(
        _image(directory, name, kind, pixels, caption)
        for kind, pixels, caption in (
            ("glemu", outcome.ours, "glemu"),
            ("mesa", outcome.theirs, "Mesa, drawing now" if live else "Mesa, stored reference"),
            ("diff", diff, "difference"),
        )
    )
    error = ""
    if outcome.error:
        heading = "error" if outcome.status == ERROR else "glemu raised (expected failure)"
        text = outcome.error.details or outcome.error.summary
        error = f'<p>{heading}:</p><pre class="error">{html.escape(text)}</pre>'
    return (
        f'<section class="scene" id="{html.escape(name)}" data-scene="{html.escape(name)}" '
        f'data-status="{outcome.status}">'
        f'<h2>{html.escape(name)} <span class="{outcome.status}">{outcome.status}</span></h2>'
        f"<p>{html.escape(outcome.scene.description)}</p>"
        f'{_figures(outcome)}<div class="images">{images}</div>{error}</section>'
    )


def write_report(directory: Path, outcomes: Sequence[Outcome], *, live: bool) -> Path:
    """Write ``directory/index.html`` and its images; return the HTML file's path."""
    directory.mkdir(parents=True, exist_ok=True)
    ordered = sorted(outcomes, key=_worst_first)
    overview = "".join(
        f'<tr><td><a href="#{html.escape(o.scene.name)}">{html.escape(o.scene.name)}</a></td>'
        f'<td class="{o.status}">{o.status}</td><td class="number">'
        f"{f'{o.comparison.bad_fraction:.4%}' if o.comparison else '-'}</td></tr>"
        for o in ordered
    )
    body = "".join(_section(directory, o, live) for o in ordered)
    page = (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>glemu conformance</title><style>{STYLE}</style></head><body>"
        "<h1>glemu conformance</h1>"
        f'<p class="summary">{html.escape(summary_line(outcomes))}</p>'
        f'<p class="rule">Rule: {html.escape(RULE)}.</p>'
        f"<p>{html.escape(reference_line(outcomes, live))}</p>"
        f"<p>{html.escape(LEGEND)}</p>"
        f'<table class="overview"><tr><th>scene</th><th>result</th><th>bad</th></tr>'
        f"{overview}</table>{body}</body></html>\n"
    )
    return write_text(directory / "index.html", page)

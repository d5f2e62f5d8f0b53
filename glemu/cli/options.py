"""The command line's argument types and checks: a bad value ends ``glemu`` with one line
saying what is wrong and what to do, and status 2."""

from __future__ import annotations

import argparse
import math
import os

from ..core.context import MAX_CONTEXT_SIZE
from ..core.files import image_format, unwritable


class UsageError(Exception):
    """A bad argument found after parsing: ``glemu COMMAND: MESSAGE``, status 2."""


def size(text: str) -> tuple[int, int]:
    """``WIDTHxHEIGHT``, each within what a context can be."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT such as 640x480, got {text!r}"
        ) from None
    if not (1 <= width <= MAX_CONTEXT_SIZE and 1 <= height <= MAX_CONTEXT_SIZE):
        raise argparse.ArgumentTypeError(
            f"{text}: the width and the height are each 1 to {MAX_CONTEXT_SIZE}"
        )
    return width, height


def positive(text: str) -> int:
    """A whole number from 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a number from 1, got {text}")
    return value


def seconds(text: str) -> float:
    """A finite number of seconds, above 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seconds, got {text!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected seconds above 0, got {text}")
    return value


def image_output(path: str | os.PathLike[str], option: str = "-o") -> None:
    """UsageError unless an image can be written at ``path`` (its folders made if missing)."""
    path = os.fspath(path)
    stem, suffix = os.path.splitext(path)
    problem = None
    if os.path.isdir(path):
        problem, example = f"{path} is a folder", os.path.join(path, "frame.png")
    elif not suffix:
        problem, example = "the name has no extension to give the format", f"{path}.png"
    else:
        try:
            image_format(path)
        except ValueError:
            problem, example = f"{suffix} is not an image format Pillow writes", f"{stem}.png"
    if problem:
        raise UsageError(f"{option} {path}: {problem}; give a file name such as {example}")
    problem = unwritable(path)
    if problem:
        raise UsageError(f"{option} {path}: {problem}; give a path in a folder you can write to")


def timeout(text: str) -> float | None:
    """Seconds above 0, or 0 for none."""
    return None if text.strip() in ("0", "0.0") else seconds(text)

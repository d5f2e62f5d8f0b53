"""``glemu conform``: the command line over the conformance suite (conform.py) and its
HTML report (conform_report.py)."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from ..cli.options import UsageError, positive
from ..core.files import unwritable
from .compare import RULE
from .conform import (
    Progress,
    conform,
    default_root,
    find_scenes,
    format_table,
    read_expected_failures,
    reference_line,
    update_references,
)
from .conform_report import write_report
from .mesa import MesaRenderer, MesaUnavailable


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        f"Draw the conformance scenes with glemu and compare them with Mesa's. Rule: {RULE}."
    )
    parser.add_argument(
        "patterns",
        nargs="*",
        metavar="PATTERN",
        help="only the scenes whose name (e.g. lighting/spot_lights.py) matches, as a glob "
        "anywhere in the name",
    )
    source = parser.add_mutually_exclusive_group()
    source.add_argument(
        "--live", action="store_true", help="compare with Mesa drawing the scenes now"
    )
    source.add_argument(
        "--update-references",
        action="store_true",
        help="draw the references with Mesa (never with glemu) and store them",
    )
    parser.add_argument(
        "-j", "--jobs", type=positive, default=1, metavar="N", help="draw in N processes"
    )
    parser.add_argument(
        "--report", type=Path, metavar="DIR", help="write DIR/index.html with the images"
    )
    parser.add_argument(
        "--root",
        type=Path,
        metavar="DIR",
        help="the conformance directory (default: ./conformance, else the source tree's)",
    )


def run(args: argparse.Namespace) -> int:
    """``glemu conform``: exit status 0 when every scene passes or fails as expected, 1
    when one fails, 2 when the suite cannot run."""
    root = args.root or default_root()
    problem = args.report and unwritable(args.report / "index.html")
    if problem:
        raise UsageError(f"--report {args.report}: {problem}; give a folder you can write to")
    every_scene = find_scenes(root)
    scenes = find_scenes(root, args.patterns)
    if not scenes:
        print(f"glemu conform: no scene in {root / 'scenes'} matches", file=sys.stderr)
        return 2
    if args.update_references:
        return update_references(root, scenes, shlex.join(["glemu", *args.argv]))
    try:
        expected = read_expected_failures(root, (s.name for s in every_scene))
    except ValueError as exc:
        print(f"glemu conform: {exc}", file=sys.stderr)
        return 2
    mesa = None
    if args.live:
        try:
            mesa = MesaRenderer()
        except MesaUnavailable as exc:
            print(f"glemu conform --live: Mesa is not available ({exc})", file=sys.stderr)
            return 2
    progress = Progress(len(scenes) * (2 if mesa else 1), sys.stdout)
    try:
        outcomes = conform(root, scenes, expected, jobs=args.jobs, mesa=mesa, tick=progress.tick)
    finally:
        progress.close()
        if mesa is not None:
            mesa.close()
    print(reference_line(outcomes, live=mesa is not None))
    print(format_table(outcomes))
    if args.report:
        print(f"report: {write_report(args.report, outcomes, live=mesa is not None)}")
    return 1 if any(o.failed for o in outcomes) else 0

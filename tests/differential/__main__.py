"""python3 -m tests.differential [--sequences N] [--calls N] [--seed N] [--write-page]"""

from __future__ import annotations

import argparse
import sys

from glemu.reference.mesa import MesaRenderer

from .campaign import run_campaign
from .deviations import PAGE, load, page
from .program import program


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python3 -m tests.differential",
        description="Random GL call sequences on glemu and on Mesa (OSMesa), compared.",
    )
    parser.add_argument("--sequences", type=int, default=2000)
    parser.add_argument("--calls", type=int, default=50, help="calls per sequence")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--programs", action="store_true", help="print each shrunk program")
    parser.add_argument(
        "--write-page", action="store_true", help="regenerate MESA_DEVIATIONS.md and stop"
    )
    args = parser.parse_args(argv)
    if args.write_page:
        PAGE.write_text(page(load()))
        return 0
    with MesaRenderer(error_checking=False) as mesa:
        report = run_campaign(mesa, args.sequences, args.calls, args.seed, progress=True)
    print(report.summary())
    if args.programs:
        for calls in report.mesa_crashes:
            print("\n# ---- crashes Mesa\n" + program(calls))
    for mismatch in report.unexplained:
        if args.programs and mismatch.count and mismatch.calls is not None:
            print("\n# ----\n" + mismatch.program())
    return 1 if report.unexplained else 0


if __name__ == "__main__":
    sys.exit(main())

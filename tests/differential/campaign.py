"""Run sequences on glemu and Mesa side by side, explain or shrink every difference.

glemu runs in this process while the Mesa worker runs the same batch, so the two cores
work at once. A sequence that differs is first checked against the deviation list: if
calls the list names occur up to the first difference and the sequence without them no
longer differs, it is a known deviation (counted by entry). Otherwise it is shrunk to a
minimal sequence and reported with a program that reproduces it.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from glemu.reference.mesa import MesaRenderer, MesaUnavailable

from . import runner
from .deviations import Deviation, load
from .generator import generate, is_safe
from .program import program
from .runner import EPILOGUE, PROLOGUE, Call, first_mismatch
from .shrink import shrink
from .tracking import scopes

BATCH = 100  # sequences per round trip to the Mesa worker
_MESA_SIDE = f"{runner.__name__}:run_on_mesa"


@dataclass
class Mismatch:
    calls: list[Call]  # shrunk
    index: int  # into PROLOGUE + calls + EPILOGUE
    ours: Any
    theirs: Any
    count: int = 1  # sequences of the run that differed at the same command

    def describe(self) -> str:
        call = (PROLOGUE + self.calls + EPILOGUE)[self.index]
        return (
            f"{call[0]}{call[1]!r}: glemu (error, result) {_short(self.ours)}, "
            f"Mesa {_short(self.theirs)}"
        )

    def program(self) -> str:
        return program(self.calls, self.index, self.describe())


@dataclass
class Report:
    sequences: int = 0
    calls: int = 0  # the generated calls, not counting prologue, epilogue and error reads
    observed: int = 0  # calls observed, snapshots included
    seconds: float = 0.0
    known: Counter = field(default_factory=Counter)
    unexplained: list[Mismatch] = field(default_factory=list)
    mesa_crashes: list[list[Call]] = field(default_factory=list)  # not compared
    # Re-runs (while explaining a difference, or shrinking) that crashed Mesa's worker.
    rerun_crashes: int = 0

    def summary(self) -> str:
        lines = [
            f"{self.sequences} sequences, {self.calls} calls ({self.observed} observed with "
            f"the state snapshots) in {self.seconds:.1f} s",
            f"known deviations: {sum(self.known.values())} sequences"
            + "".join(f"\n  {n:6d}  {i}" for i, n in self.known.most_common()),
            f"unexplained mismatches: {sum(m.count for m in self.unexplained)} sequences",
            f"sequences that crashed Mesa (not compared; programs with --programs): "
            f"{len(self.mesa_crashes)}",
            f"re-runs that crashed Mesa while explaining or shrinking (taken as agreeing): "
            f"{self.rerun_crashes}",
        ]
        for m in self.unexplained:
            lines.append(f"  {m.count:6d}  {m.describe()}")
        return "\n".join(lines)


def _short(value: Any, limit: int = 160) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


class Differ:
    """Runs sequences on both GLs (Mesa through ``mesa``, PyOpenGL's checking off)."""

    def __init__(self, mesa: MesaRenderer, deviations: list[Deviation] | None = None) -> None:
        self.mesa = mesa
        self.deviations = load() if deviations is None else deviations
        # Sequences that crashed the Mesa worker while explaining or shrinking.
        self.crashed: list[list[Call]] = []

    def observe(self, sequences: list[list[Call]]) -> list[tuple[Any, Any]]:
        """(glemu's observations, Mesa's) for each sequence, the two run at once."""
        self.mesa.submit_run_each(_MESA_SIDE, [(s,) for s in sequences])
        ours = runner.run_glemu(sequences)
        theirs = self.mesa.collect()
        return list(zip(ours, theirs, strict=True))

    def observe_each(
        self, sequences: list[list[Call]], crashed: list[list[Call]]
    ) -> list[tuple[Any, Any] | None]:
        """As :meth:`observe`; when a sequence crashes the Mesa worker (a Mesa bug the
        generator does not know yet), the worker is restarted, the batch is run one by one
        (restarting after each crash), and the crashing sequences are put in ``crashed``
        (their entry is None)."""
        try:
            return self.observe(sequences)
        except MesaUnavailable:
            pass
        results: list[tuple[Any, Any] | None] = []
        self.restart()
        for calls in sequences:
            try:
                results.append(self.observe([calls])[0])
            except MesaUnavailable:
                crashed.append(calls)
                results.append(None)
                self.restart()
        return results

    def restart(self) -> None:
        self.mesa.close()
        self.mesa = MesaRenderer(error_checking=False)

    def mismatches(self, sequences: list[list[Call]]) -> list[int | None]:
        """The index of each sequence's first difference (None: none). A sequence that
        crashes Mesa here (a re-run with calls taken out, or a shrinker's candidate) is
        counted in ``crashed`` and reported as agreeing: nothing can be compared."""
        observed = self.observe_each(sequences, self.crashed)
        return [None if o is None else first_mismatch(*o) for o in observed]

    def triggered(self, calls: list[Call], index: int) -> list[Deviation]:
        """The listed deviations whose calls occur up to the call at ``index``."""
        # The epilogue's calls are followed (a line loop's glBegin learns at the epilogue's
        # glEnd that it got no vertex), but only the sequence's own can be attributed.
        upto = (PROLOGUE + calls + EPILOGUE)[: index + 1]
        seen = scopes(upto)[: len(PROLOGUE) + len(calls)]
        return [d for d in self.deviations if any(map(d.matches, upto, seen))]

    def explain(
        self, differing: list[tuple[list[Call], int]]
    ) -> list[tuple[list[str], list[Call], int | None]]:
        """For each (calls, index of their first difference): the ids of the deviations
        explaining it, the calls left unexplained, and the index of their first difference
        or None when the deviations explain it all. Each round drops the calls of the
        deviations triggered so far and re-runs every sequence still differing in one batch."""
        results: list[tuple[list[str], list[Call], int | None]] = [
            ([], calls, index) for calls, index in differing
        ]
        pending = list(range(len(results)))
        while pending:
            rerun = []
            for i in pending:
                explained, calls, index = results[i]
                triggers = self.triggered(calls, index)
                if not triggers:
                    continue  # final: what is left differs with no listed deviation
                explained = explained + [d.id for d in triggers if d.id not in explained]
                calls = [
                    c
                    for c, scope in zip(
                        calls,
                        scopes(PROLOGUE + calls + EPILOGUE)[len(PROLOGUE) :][: len(calls)],
                        strict=True,
                    )
                    if not any(d.matches(c, scope) for d in triggers)
                ]
                results[i] = (explained, calls, None)
                if is_safe(calls):
                    rerun.append(i)
            indices = self.mismatches([results[i][1] for i in rerun]) if rerun else []
            pending = []
            for i, next_index in zip(rerun, indices, strict=True):
                if next_index is not None:
                    results[i] = (results[i][0], results[i][1], next_index)
                    pending.append(i)
        return results

    def unexplained(self, candidates: list[list[Call]]) -> list[bool]:
        """For the shrinker: does each candidate differ, without a listed deviation?"""
        safe = [c for c in candidates if is_safe(c)]
        verdicts = dict(zip(map(id, safe), self.mismatches(safe), strict=True)) if safe else {}
        out = []
        for candidate in candidates:
            index = verdicts.get(id(candidate))
            out.append(index is not None and not self.triggered(candidate, index))
        return out

    def minimal(self, calls: list[Call]) -> Mismatch:
        calls = shrink(calls, self.unexplained)
        ((ours, theirs),) = self.observe([calls])
        index = first_mismatch(ours, theirs)
        assert index is not None
        return Mismatch(calls, index, ours[index], theirs[index])


def run_campaign(
    mesa: MesaRenderer,
    count: int,
    length: int = 50,
    seed: int = 0,
    *,
    max_shrunk: int = 10,
    progress: bool = False,
) -> Report:
    """``count`` generated sequences of ``length`` calls, seeded with ``seed``."""
    differ = Differ(mesa)
    report = Report()
    start = time.perf_counter()
    shrunk_by_command: dict[str, Mismatch] = {}
    for first in range(0, count, BATCH):
        batch = generate(seed * 1_000_003 + first, min(BATCH, count - first), length)
        differing: list[tuple[list[Call], int]] = []
        for calls, observed in zip(
            batch, differ.observe_each(batch, report.mesa_crashes), strict=True
        ):
            report.sequences += 1
            report.calls += len(calls)
            if observed is None:
                continue
            ours, theirs = observed
            report.observed += len(ours)
            index = first_mismatch(ours, theirs)
            if index is not None:
                differing.append((calls, index))
        for explained, left, left_index in differ.explain(differing):
            if left_index is None:
                report.known[" + ".join(explained)] += 1
                continue
            command = (PROLOGUE + left + EPILOGUE)[left_index][0]
            if command in shrunk_by_command:
                shrunk_by_command[command].count += 1
            elif len(shrunk_by_command) < max_shrunk:
                shrunk_by_command[command] = differ.minimal(left)
            else:
                shrunk_by_command.setdefault("(more)", Mismatch(left, left_index, None, None, 0))
                shrunk_by_command["(more)"].count += 1
        if progress:
            print(f"  {report.sequences}/{count} sequences, {time.perf_counter() - start:.0f} s")
    report.unexplained = list(shrunk_by_command.values())
    report.rerun_crashes = len(differ.crashed)
    report.seconds = time.perf_counter() - start
    return report

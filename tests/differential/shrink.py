"""Delta debugging (Zeller's ddmin) over a call sequence, then simpler arguments.

``fails(candidates)`` answers for a whole list of candidate sequences at once, so that each
round costs one round trip to the Mesa worker.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from .runner import Call
from .values import Enum

Oracle = Callable[[list[list[Call]]], list[bool]]


def shrink(calls: list[Call], fails: Oracle) -> list[Call]:
    """A sequence no call of which can be dropped, nor any argument simplified, with
    ``fails`` still true (``calls`` itself must fail)."""
    calls = _drop_calls(calls, fails)
    return _simplify_arguments(calls, fails)


def _drop_calls(calls: list[Call], fails: Oracle) -> list[Call]:
    granularity = 2
    while len(calls) >= 2:
        size = -(-len(calls) // granularity)
        chunks = [calls[i : i + size] for i in range(0, len(calls), size)]
        complements = [
            [c for j, chunk in enumerate(chunks) if j != i for c in chunk]
            for i in range(len(chunks))
        ]
        candidates = chunks + complements
        verdicts = fails(candidates)
        failing = [c for c, bad in zip(candidates, verdicts, strict=True) if bad]
        if failing:
            smallest = min(failing, key=len)
            granularity = 2 if len(smallest) <= size else max(granularity - 1, 2)
            calls = smallest
        elif granularity < len(calls):
            granularity = min(granularity * 2, len(calls))
        else:
            break
    return calls


def _simpler(value: object) -> list[object]:
    if isinstance(value, Enum) or isinstance(value, bool):
        return []
    if isinstance(value, float):
        rounded = float(round(value)) if math.isfinite(value) else 0.0
        return [v for v in dict.fromkeys((0.0, 1.0, rounded)) if v != value]
    if isinstance(value, int):
        return [v for v in (0, 1) if v != value]
    if isinstance(value, tuple):
        return (
            [tuple(0.0 if isinstance(v, float) else v for v in value)]
            if any(isinstance(v, float) and v != 0.0 for v in value)
            else []
        )
    return []


def _simplify_arguments(calls: list[Call], fails: Oracle) -> list[Call]:
    for index in range(len(calls)):
        name, args = calls[index]
        for position in range(len(args)):
            options = _simpler(args[position])
            if not options:
                continue
            candidates = []
            for option in options:
                changed = list(args)
                changed[position] = option
                candidates.append(calls[:index] + [(name, tuple(changed))] + calls[index + 1 :])
            for candidate, bad in zip(candidates, fails(candidates), strict=True):
                if bad:
                    calls = candidate
                    args = candidate[index][1]
                    break
    return calls

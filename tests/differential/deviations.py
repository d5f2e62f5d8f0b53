"""The one list of known differences between Mesa and glemu: conformance/mesa_deviations.toml.

Each entry says what differs, what the specification says (with its section), what Mesa
does and what glemu does, and whom glemu follows: ``mesa`` (glemu does as Mesa does, so the
tester sees no difference), ``spec`` (Mesa departs from the specification, glemu does not),
or ``glemu-bug`` (glemu is wrong and is to be fixed; listed so that the tester reports it
rather than fails on it). An entry the tester can meet has ``calls`` and ``when``: the
commands that trigger it and a Python expression over their ``name``, ``args`` and what
:func:`tracking.scopes` says of the state the sequence built up to the call (``list_mode``,
``grows_list_format``, ``vertex_array``; GL enum names are in scope).
``conformance/MESA_DEVIATIONS.md`` is generated from the list (:func:`page`).
"""

from __future__ import annotations

from dataclasses import dataclass
from fnmatch import fnmatchcase
from pathlib import Path
from typing import Any

import tomllib

from glemu.core import enums as E

from .runner import Call

ROOT = Path(__file__).resolve().parents[2]
LIST = ROOT / "conformance" / "mesa_deviations.toml"
PAGE = ROOT / "conformance" / "MESA_DEVIATIONS.md"
_NAMES = {name: getattr(E, name) for name in dir(E) if name.startswith("GL_")}
FOLLOWS = ("mesa", "spec", "glemu-bug")


@dataclass(frozen=True)
class Deviation:
    id: str
    follows: str
    what: str
    spec: str
    mesa: str
    glemu: str
    calls: tuple[str, ...] = ()  # command names, or shell patterns of them ("glVertex*")
    when: str = "True"

    def matches(self, call: Call, scope: dict[str, Any] | None = None) -> bool:
        """Whether ``call``, made where :func:`tracking.scopes` gives ``scope``, is one
        this deviation is attributed to."""
        name, args = call
        if not any(fnmatchcase(name, pattern) for pattern in self.calls):
            return False
        variables = {**_NAMES, **(scope or {}), "name": name, "args": args}
        return bool(eval(self.when, {"__builtins__": {"len": len, "all": all}}, variables))  # noqa: S307


def load(path: Path = LIST) -> list[Deviation]:
    entries = tomllib.loads(path.read_text())["deviation"]
    deviations = []
    for entry in entries:
        entry["calls"] = tuple(entry.get("calls", ()))
        deviation = Deviation(**entry)
        if deviation.follows not in FOLLOWS:
            raise ValueError(f"{deviation.id}: follows must be one of {FOLLOWS}")
        deviations.append(deviation)
    return deviations


_HEADINGS = {
    "mesa": "Where Mesa departs from the GL specification, and glemu follows Mesa",
    "spec": "Where Mesa departs from the specification, and glemu follows the specification",
    "glemu-bug": "Where glemu is wrong (to be fixed), listed so that the tester reports it",
}
_INTRO = """\
<!-- Generated from mesa_deviations.toml by `python3 -m tests.differential --write-page`;
edit that list, not this page. -->

glemu draws and answers as Mesa 22.3 (llvmpipe) does, because that is what programs were
tested against. Where Mesa's behaviour is not what the specification says, the case is
listed here with the section it departs from. Nothing here hides a difference: the
differential tester (`tests/differential`) reads the same list, `mesa_deviations.toml`, and
reports every sequence a listed case explains as a known deviation, counted and printed.
"""


def page(deviations: list[Deviation]) -> str:
    """MESA_DEVIATIONS.md: the list as tables, one per kind of entry."""
    parts = ["# Known differences between Mesa 22.3 and the GL specification, and glemu\n", _INTRO]
    for follows, heading in _HEADINGS.items():
        rows = [d for d in deviations if d.follows == follows]
        if not rows:
            continue
        parts.append(f"\n## {heading}\n\n| What | The specification | Mesa 22.3 | glemu |\n")
        parts.append("| --- | --- | --- | --- |\n")
        for d in rows:
            cells = [d.what, d.spec, d.mesa, d.glemu]
            parts.append("| " + " | ".join(c.replace("\n", " ").strip() for c in cells) + " |\n")
    return "".join(parts)

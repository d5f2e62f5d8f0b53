"""Buffer objects and occlusion queries (GL 1.5, GL 2.1 sections 2.9 and 4.1.7): the objects
and the name tables they live in, as Mesa's shared hash tables keep them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Generic, TypeVar

import numpy as np

from . import enums as E

_EMPTY = np.zeros(0, np.uint8)


@dataclass(eq=False)
class BufferObject:
    """A buffer object's data store (its bytes, never resized in place: glBufferData makes a
    new one) and its state (GL 2.1 table 6.9). ``mapped`` is the access glMapBuffer mapped it
    with, or 0."""

    name: int
    data: np.ndarray = field(default_factory=lambda: _EMPTY)
    usage: int = E.GL_STATIC_DRAW
    mapped: int = 0

    @property
    def size(self) -> int:
        return int(self.data.size)


@dataclass(eq=False)
class QueryObject:
    """An occlusion query's result (GL_SAMPLES_PASSED): the samples counted between its
    glBeginQuery and glEndQuery; ``ready`` once llvmpipe would have flushed the draws it
    counts (``api/occlusion.py``)."""

    name: int
    target: int
    result: int = 0
    ready: bool = True


T = TypeVar("T")


class NameTable(Generic[T]):
    """Names and their objects, as Mesa's hash table of them: glGen* reserves names above
    the highest ever inserted (Mesa's MaxKey, which a deletion does not lower) without
    making objects (a reserved name holds None: Mesa's DummyBufferObject), and binding a
    name makes its object."""

    def __init__(self) -> None:
        self.objects: dict[int, T | None] = {}
        self.highest = 0

    def reserve(self, count: int) -> np.ndarray:
        first = self.highest + 1
        for name in range(first, first + count):
            self.objects[name] = None
        self.highest += count
        return np.arange(first, first + count, dtype=np.uint32)

    def insert(self, name: int, made: T) -> T:
        self.objects[name] = made
        self.highest = max(self.highest, name)
        return made

    def get(self, name: int) -> T | None:
        return self.objects.get(name)

    def remove(self, name: int) -> None:
        self.objects.pop(name, None)

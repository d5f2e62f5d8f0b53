"""When a parallel kernel runs on the calling thread alone."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import numba as nb

# Fewer items than this (triangles to set up, vertices to light) are worked by the calling
# thread alone: waking Numba's other threads costs more than their share (far more, up to
# milliseconds, on a machine busy with other work).
SERIAL_BELOW = 256


@contextmanager
def serial_if_few(items: int) -> Iterator[None]:
    """Numba's parallel kernels called inside run on one thread when ``items`` is below
    SERIAL_BELOW (the thread count is per calling thread, and restored after)."""
    if items >= SERIAL_BELOW:
        yield
        return
    threads = nb.get_num_threads()
    nb.set_num_threads(1)
    try:
        yield
    finally:
        nb.set_num_threads(threads)

"""The kernels' threads: a kernel's items split in contiguous parts, run at once.

The kernels are serial Numba functions compiled with ``nogil``, each taking the range of
items (triangles, vertices, rows) it works on; ``run_parts`` runs one part on the calling
thread and the others on a pool of worker threads, and returns when all are done. Numba's
own ``parallel=True`` loops would do the same, at twice each kernel's compile time (its
parfor passes and a second compiled body).
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor, wait

# Fewer items than this (triangles to set up, vertices to light) are worked by the calling
# thread alone: handing them to another thread costs more than their share.
SERIAL_BELOW = 256


def _default_threads() -> int:
    """NUMBA_NUM_THREADS when set (the setting users of Numba know), else the cores this
    process may run on."""
    configured = os.environ.get("NUMBA_NUM_THREADS", "")
    if configured.isdigit() and int(configured) > 0:
        return int(configured)
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1)


# The names of the pool's threads begin with this.
_THREAD_PREFIX = "glemu-kernel"


class _Pool:
    """Worker threads (a ThreadPoolExecutor starts them on first use: a program drawing
    small frames never needs them). Drawing takes the executor without a lock: a
    KeyboardInterrupt at the end of a ``with lock:`` (before its exit runs) would leave
    the lock held and every later draw waiting for it."""

    def __init__(self) -> None:
        self.threads = _default_threads()
        self.executor = self._new_executor()

    def _new_executor(self) -> ThreadPoolExecutor:
        workers = max(1, self.threads - 1)
        return ThreadPoolExecutor(max_workers=workers, thread_name_prefix=_THREAD_PREFIX)


_POOL = _Pool()


def is_kernel_thread(thread: threading.Thread) -> bool:
    """Whether ``thread`` is one of the pool's (they live as long as the process)."""
    return thread.name.startswith(_THREAD_PREFIX)


def set_thread_count(threads: int) -> None:
    """Run kernels on ``threads`` threads from now on (not while another thread draws:
    its parts may still be going to the old pool, which is shut down)."""
    old = _POOL.executor
    _POOL.threads = max(1, threads)
    _POOL.executor = _POOL._new_executor()
    old.shutdown(wait=True)


def thread_count() -> int:
    """How many threads a kernel's parts run on (the caller's included)."""
    return _POOL.threads


def run_parts(
    kernel: Callable[..., None],
    items: int,
    *args: object,
    parts: int | None = None,
    serial_below: int = SERIAL_BELOW,
    per_part: Callable[[], object] | None = None,
) -> None:
    """``kernel(*args, start, stop)`` over ``range(items)`` cut in ``parts`` contiguous
    ranges (as many as the threads by default; one when there are fewer than
    ``serial_below`` items); with ``per_part``, ``kernel(*args, per_part(), start, stop)``,
    ``per_part`` called on the thread running the range (a scratch of its own). The first
    range runs on the calling thread. Whatever happens (an exception, Ctrl-C), it returns
    only when every range has run, so nothing writes into the kernel's arrays afterwards."""
    count = parts if parts is not None else thread_count()
    if items < serial_below:
        count = 1
    count = max(1, min(count, items))

    def run(start: int, stop: int) -> None:
        if per_part is None:
            kernel(*args, start, stop)
        else:
            kernel(*args, per_part(), start, stop)

    if count == 1:
        run(0, items)
        return
    bounds = [items * k // count for k in range(count + 1)]
    executor = _POOL.executor
    futures: list[Future] = []
    try:
        for k in range(1, count):
            futures.append(executor.submit(run, bounds[k], bounds[k + 1]))
        run(bounds[0], bounds[1])
    finally:
        _wait_for_all(futures)
    for future in futures:
        future.result()  # an exception inside a part, raised here


def _wait_for_all(futures: list[Future]) -> None:
    """Wait for every future, through interruptions (a Ctrl-C while waiting is raised once
    all are done)."""
    interrupted: BaseException | None = None
    while True:
        try:
            wait(futures)
            break
        except BaseException as exc:  # noqa: BLE001 - kept and raised after the wait
            interrupted = interrupted or exc
    if interrupted is not None:
        raise interrupted

"""Freed memory kept by the process, so that frames do not page their temporaries in again.

A frame allocates tens of megabytes of temporaries (the vertex stage's arrays, the
triangles' setup, clipping's output) and frees them before the next. glibc returns large
freed blocks to the system (``munmap`` above its mmap threshold, heap trimming above its trim
threshold), so the next frame's arrays arrive as fresh pages, each faulted in and zeroed
inside the kernels that first write them, a large part of a frame. Raising both
thresholds keeps the blocks for reuse. glibc only; elsewhere nothing changes, and a program
that sets ``MALLOC_MMAP_THRESHOLD_`` or ``MALLOC_TRIM_THRESHOLD_`` keeps its own.
"""

from __future__ import annotations

import ctypes
import os
import sys

# mallopt's parameters (malloc.h).
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3

# glibc's largest mmap threshold on 64-bit systems (DEFAULT_MMAP_THRESHOLD_MAX): blocks
# beyond it are still mapped and unmapped; the trim threshold bounds what the heap keeps.
MMAP_THRESHOLD = 32 << 20
TRIM_THRESHOLD = 512 << 20

_done = False


def keep_freed_memory() -> None:
    """Ask glibc's malloc to keep freed blocks for reuse (once per process)."""
    global _done
    if _done:
        return
    _done = True
    if not sys.platform.startswith("linux"):
        return
    if "MALLOC_MMAP_THRESHOLD_" in os.environ or "MALLOC_TRIM_THRESHOLD_" in os.environ:
        return
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):
        return  # not a C library with mallopt
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD)
    mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD)

"""Ctrl-C held back until a command that runs other commands is done, as in C.

In C a GL call cannot be cut in two by Ctrl-C: Python runs its SIGINT handler when the call
has returned. glemu's commands are Python, and a KeyboardInterrupt inside a display list
would stop it between its glPushMatrix and its glPopMatrix (say), leaving state no GL can
have. So while such a command runs in the main thread (the only one Python delivers signals
to), the program's SIGINT handler is swapped for one that notes the signal, and called with
it when the command is done (Python's own handler then raises KeyboardInterrupt there).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any, TypeVar

try:
    import _signal as _raw  # signal's own functions, without its enum wrapping (cheaper a call)
except ImportError:  # pragma: no cover - a Python without CPython's module
    import signal as _raw  # type: ignore[no-redef]

_SIGINT = int(_raw.SIGINT)
_MAIN = threading.main_thread().ident

T = TypeVar("T")


def held_back(function: Callable[..., T], *args: Any) -> T:
    """``function(*args)``, with a SIGINT that comes meanwhile delivered when it returns
    (or raises). Elsewhere than in the main thread, or when the program's handler is not a
    Python function (ignored, the default, or set from C), it simply runs."""
    if threading.get_ident() != _MAIN:
        return function(*args)
    handler = _raw.getsignal(_SIGINT)
    if not callable(handler):
        return function(*args)
    noted: list = []
    try:  # the swap inside: an exception before it leaves the handler as it was
        _raw.signal(_SIGINT, lambda signum, frame: noted.append(frame))
        return function(*args)
    finally:
        _raw.signal(_SIGINT, handler)
        if noted:
            handler(_SIGINT, noted[0])

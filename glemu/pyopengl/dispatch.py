"""``OpenGL.dispatch`` (PyOpenGL 4.0): which implementation dispatches the entry points,
the contexts PyOpenGL is told of, and how errors are checked, answered for glemu.

glemu's entry points are Python functions acting on the current :class:`glemu.Context`,
so there is no compiled dispatch layer (``status().active`` is ``'ctypes'``, the
pure-Python implementation, with the reason saying why) and nothing to tell:
``make_current`` and ``forget_context`` check their arguments as PyOpenGL does and change
nothing, since glemu always knows its current context. ``context_identity()`` is one object
per glemu context for its lifetime. Errors are checked after every call by reading the
context's error flag, as ``glGetError`` would (``'get-error'``), or not at all when
``OpenGL.ERROR_CHECKING`` was off (``'off'``); there is no GL_KHR_debug output.
"""

from __future__ import annotations

import os
import sys
import weakref
from typing import Any, NamedTuple

CONTEXT_APIS = ("GL", "GLES1", "GLES2", "GLES3", "GLSC2")
DEBUG_OUTPUT, GET_ERROR, NOT_CHECKED = "debug-output", "get-error", "off"
ES_CORE, ES_KHR = "core", "KHR"

__all__ = [
    "Status",
    "requested",
    "active",
    "available",
    "settle",
    "status",
    "CONTEXT_APIS",
    "make_current",
    "context_api",
    "forget_context",
    "context_identity",
    "share_context",
    "reclaim_retired",
    "set_error_checking",
    "error_checking_mode",
    "use_debug_output",
    "debug_output_available",
    "offer_debug_output",
]


class Status(NamedTuple):
    """The requested and active implementations, availability, and reason."""

    requested: str
    active: str
    available: bool
    reason: str | None


def requested() -> str:
    """What the configuration asks for, read as PyOpenGL reads it: ``PYOPENGL_DISPATCH``,
    else ``'c'`` on CPython; ``OpenGL.USE_ACCELERATE = False`` or ``FULL_LOGGING`` ask
    for ``'ctypes'``."""
    package = sys.modules.get("OpenGL")
    default = "c" if sys.implementation.name == "cpython" else "ctypes"
    asked = os.environ.get("PYOPENGL_DISPATCH", default).strip().lower()
    if asked == "c" and package is not None:
        if not getattr(package, "USE_ACCELERATE", True) or getattr(package, "FULL_LOGGING", 0):
            asked = "ctypes"
    return asked


def active() -> str:
    return "ctypes"


def available() -> bool:
    return False


def settle() -> str:
    return "ctypes"


def status() -> Status:
    return Status(
        requested(),
        active(),
        available(),
        "glemu serves OpenGL: its entry points are Python functions, with no C dispatch layer",
    )


def _check_api(api: str | None) -> None:
    if api is not None and api not in CONTEXT_APIS:
        raise ValueError(f"api must be one of {CONTEXT_APIS}, not {api!r}")


def make_current(handle: Any, api: str | None = None) -> None:
    """Nothing to record: glemu knows its current context (``api`` is checked)."""
    _check_api(api)


def forget_context(handle: Any) -> None:
    """Nothing to retire: a glemu context's state goes with the object."""


def context_api(handle: Any = None) -> str:
    """Every glemu context is a desktop GL one."""
    return "GL"


class ContextIdentity:
    """One glemu context for its lifetime; see :func:`context_identity`."""

    __slots__ = ("address", "__weakref__")

    def __init__(self, address: int) -> None:
        self.address = address

    def __repr__(self) -> str:
        return f"<ContextIdentity for the context at 0x{self.address:x}>"


_identities: weakref.WeakKeyDictionary[Any, ContextIdentity] = weakref.WeakKeyDictionary()


def context_identity() -> ContextIdentity | None:
    """An object standing for the current context, the same while it lives; None when
    no context is current."""
    from ..core.context import current_context

    try:
        context = current_context()
    except RuntimeError:
        return None
    identity = _identities.get(context)
    if identity is None:
        identity = _identities[context] = ContextIdentity(id(context))
    return identity


def share_context(handle: Any, with_handle: Any) -> None:
    """glemu contexts share no objects; there is nothing to record."""


def reclaim_retired() -> int:
    return 0


def set_error_checking(enable: bool = True, entry_point: Any = None) -> None:
    """Affects only the C implementation in PyOpenGL; glemu has none, so nothing changes."""


def error_checking_mode() -> str:
    from ..api.command import Settings

    return GET_ERROR if Settings.error_checking else NOT_CHECKED


def use_debug_output(enable: bool = True) -> bool:
    """glemu has no GL_KHR_debug output: the change never takes effect."""
    return False


def debug_output_available() -> bool:
    return False


def offer_debug_output(api: str = "GL") -> None:
    """No GL_KHR_debug to offer."""

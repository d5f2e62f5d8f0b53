"""``OpenGL._bytes``: PyOpenGL's text and byte-string helpers, which programs import for
``as_8_bit`` (a GLUT key callback comparing ``key == as_8_bit("q")``) and the Python 2/3
type names ``bytes``, ``unicode``, ``long`` and ``integer_types``."""

from __future__ import annotations

import sys
from typing import Any

STR_IS_BYTES = False
STR_IS_UNICODE = True
bytes = bytes  # PyOpenGL's module binds the name
unicode = str
long = int
integer_types = (int,)
maxsize = sys.maxsize
_NULL_8_BYTE = b"\000"


def as_8_bit(x: Any, encoding: str = "utf-8") -> bytes:
    """``x`` as bytes: text encoded, bytes as they are, anything else as its ``str``."""
    if isinstance(x, str):
        return x.encode(encoding)
    if isinstance(x, bytes):
        return x
    return str(x).encode(encoding)


def as_str(x: Any, encoding: str = "utf-8") -> str:
    """``x`` as text: bytes decoded, anything else as its ``str``."""
    if isinstance(x, bytes):
        return x.decode(encoding)
    return x if isinstance(x, str) else str(x)


def as_unicode(x: Any, encoding: str = "utf-8") -> str:
    """As :func:`as_str`, with bytes that do not decode read as latin-1."""
    if isinstance(x, bytes):
        try:
            return x.decode(encoding)
        except UnicodeDecodeError:
            return x.decode("latin-1")
    return x if isinstance(x, str) else str(x)


ARGUMENT_REPR_LIMIT = 100  # how much of one argument an error message shows (PyOpenGL 4.0)


def short_repr(value: Any, limit: int = ARGUMENT_REPR_LIMIT) -> str:
    """``repr(value)``, cut to ``limit`` characters with a note of what was cut."""
    try:
        text = repr(value)
    except Exception:  # noqa: BLE001 - a repr may raise anything
        return f"<{type(value).__name__}, whose repr raised>"
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({type(value).__name__} of {len(text)} characters)"


def short_repr_tuple(values: Any, limit: int = ARGUMENT_REPR_LIMIT) -> str:
    """Arguments as ``(a, b, c)``, each one cut as :func:`short_repr` cuts it."""
    return "(" + ", ".join(short_repr(value, limit) for value in values) + ")"


__all__ = [
    "ARGUMENT_REPR_LIMIT",
    "STR_IS_BYTES",
    "STR_IS_UNICODE",
    "as_8_bit",
    "as_str",
    "as_unicode",
    "bytes",
    "integer_types",
    "long",
    "maxsize",
    "short_repr",
    "short_repr_tuple",
    "unicode",
]

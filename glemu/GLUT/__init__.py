"""GLUT for glemu, offscreen: what ``from OpenGL.GLUT import *`` offers, as freeglut 3.4
behaves, with windows that are glemu contexts and a main loop that runs on program time.

Served as ``OpenGL.GLUT`` by :mod:`glemu.pyopengl_hook`. ``glemu run`` sets the
:class:`Policy` that decides which frames are kept and when the program stops; from Python,
``glemu.GLUT.SESSION.policy`` is the same object. The shapes (``glutSolidTeapot``, ...)
have freeglut's geometry exactly (:mod:`._shapes`), the stroke fonts and every font's
metrics freeglut's data and arithmetic (:mod:`._fonts`). The commands glemu does not
implement are present by name, false, and raise ``NullFunctionError`` naming them.
"""

# ruff: noqa: F403, F405, N802 - a GLUT namespace: star exports and GLUT's names

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..core.errors import GLUTError, Unimplemented
from . import _fonts, _shapes
from ._api import *
from ._api import CALLBACK_SETTERS
from ._desktop import DesktopUnavailable, open_desktop
from ._fonts import *
from ._session import (
    SESSION,
    KeyEvent,
    MouseEvent,
    Policy,
    ProgramStopped,
    Window,
)
from .constants import *

globals().update(CALLBACK_SETTERS)


# -- shapes ------------------------------------------------------------------------------


def _number(name: str, what: str, value: Any, kind: type = float) -> Any:
    """A numeric argument, as ctypes takes it: numbers only, never text."""
    try:
        if isinstance(value, str | bytes):
            raise TypeError
        return kind(value)
    except (TypeError, ValueError):
        expected = "a number" if kind is float else "an integer"
        raise TypeError(
            f"{name}: {what} must be {expected}, not {type(value).__name__} {value!r}"
        ) from None


def _draw(name: str, mesh: _shapes.Mesh | None) -> None:
    SESSION.require_init(name)
    if mesh is not None:
        _shapes.draw(mesh)


def _polyhedron(shape: _shapes.Polyhedron, wire: bool) -> Callable[[], None]:
    name = f"glut{'Wire' if wire else 'Solid'}"

    def draw() -> None:
        _draw(name, _shapes.polyhedron_mesh(shape, wire))

    return draw


def glutSolidCube(size: Any) -> None:
    size = _number("glutSolidCube", "the size", size)
    _draw("glutSolidCube", _shapes.polyhedron_mesh(_shapes.CUBE, False, size))


def glutWireCube(size: Any) -> None:
    size = _number("glutWireCube", "the size", size)
    _draw("glutWireCube", _shapes.polyhedron_mesh(_shapes.CUBE, True, size))


for _name, _shape in (
    ("Tetrahedron", _shapes.TETRAHEDRON),
    ("Octahedron", _shapes.OCTAHEDRON),
    ("Dodecahedron", _shapes.DODECAHEDRON),
    ("Icosahedron", _shapes.ICOSAHEDRON),
    ("RhombicDodecahedron", _shapes.RHOMBIC_DODECAHEDRON),
):
    for _wire in (False, True):
        _function = _polyhedron(_shape, _wire)
        _function.__name__ = _function.__qualname__ = f"glut{'Wire' if _wire else 'Solid'}{_name}"
        _function.__doc__ = f"freeglut's {_name.lower()}, centered on the origin."
        globals()[_function.__name__] = _function


def _round(name: str, make: Callable[..., Any], wire: bool, labels: tuple[str, ...]):
    def draw(*args: Any) -> None:
        if len(args) != len(labels):
            raise TypeError(f"{name} takes {len(labels)} arguments ({', '.join(labels)})")
        values = [
            _number(name, label, value, int if label in ("slices", "stacks", "sides", "rings")
                    else float)
            for label, value in zip(labels, args, strict=True)
        ]  # fmt: skip
        _draw(name, make(*values, wire))

    draw.__name__ = draw.__qualname__ = name
    draw.__doc__ = f"freeglut's {name[8 if wire else 9 :].lower()}: {', '.join(labels)}."
    return draw


for _wire in (False, True):
    _kind = "Wire" if _wire else "Solid"
    for _name, _make, _labels in (
        ("Sphere", _shapes.sphere_mesh, ("radius", "slices", "stacks")),
        ("Cone", _shapes.cone_mesh, ("base", "height", "slices", "stacks")),
        ("Cylinder", _shapes.cylinder_mesh, ("radius", "height", "slices", "stacks")),
        ("Torus", _shapes.torus_mesh, ("innerRadius", "outerRadius", "sides", "rings")),
    ):
        globals()[f"glut{_kind}{_name}"] = _round(f"glut{_kind}{_name}", _make, _wire, _labels)


def glutSolidTeapot(size: Any) -> None:
    size = _number("glutSolidTeapot", "the size", size)
    _draw("glutSolidTeapot", _shapes.teapot_mesh(size, False))


def glutWireTeapot(size: Any) -> None:
    size = _number("glutWireTeapot", "the size", size)
    _draw("glutWireTeapot", _shapes.teapot_mesh(size, True))


def _sponge(wire: bool) -> Callable[..., None]:
    name = f"glut{'Wire' if wire else 'Solid'}SierpinskiSponge"

    def draw(levels: Any, offset: Any, scale: Any) -> None:
        try:
            at = tuple(float(v) for v in offset)
        except (TypeError, ValueError):
            raise TypeError(f"{name}: the offset must be three numbers, not {offset!r}") from None
        if len(at) != 3:
            raise TypeError(f"{name}: the offset must be three numbers, not {offset!r}")
        mesh = _shapes.sierpinski_sponge(
            _number(name, "the levels", levels, int), at, _number(name, "the scale", scale), wire
        )
        _draw(name, mesh)

    draw.__name__ = draw.__qualname__ = name
    return draw


glutSolidSierpinskiSponge, glutWireSierpinskiSponge = _sponge(False), _sponge(True)


# -- fonts ------------------------------------------------------------------------------

for _name, _font in _fonts.FONTS.items():
    globals()[_name] = _font


class _Unimplemented(Unimplemented):
    """A GLUT command glemu does not implement: false, and an error naming it when called."""

    kind = "GLUT command"


# PyOpenGL's OpenGL.GLUT names that glemu has no implementation of.
UNIMPLEMENTED = (
    "glutCheckLoop",
    "glutCopyColormap",
    "glutEnterGameMode",
    "glutLeaveGameMode",
    "glutGameModeGet",
    "glutGameModeString",
    "glutGetColor",
    "glutSetColor",
    "glutGetModeValues",
    "glutGetProcAddress",
    "glutEstablishOverlay",
    "glutRemoveOverlay",
    "glutShowOverlay",
    "glutHideOverlay",
    "glutUseLayer",
    "glutPostOverlayRedisplay",
    "glutPostWindowOverlayRedisplay",
    "glutForceJoystickFunc",
    "glutMenuDestroyFunc",
    "glutSetupVideoResizing",
    "glutStopVideoResizing",
    "glutVideoPan",
    "glutVideoResize",
    "glutVideoResizeGet",
)
for _name in UNIMPLEMENTED:
    globals()[_name] = _Unimplemented(_name)

# -- what else PyOpenGL's namespace binds --------------------------------------------------
# PyOpenGL's OpenGL.GLUT has no __all__, so a star import of it also binds what it imported:
# the GL types (OpenGL.raw.GL._types), modules, and programs rely on some of them
# (glutInit(sys.argv) without an import of sys). These are the names glemu has of it
# (tests/test_pyopengl_modules.py compares them with PyOpenGL's).
import ctypes  # noqa: E402, F401
import logging  # noqa: E402, F401
import os  # noqa: E402, F401
import sys  # noqa: E402
import traceback  # noqa: E402, F401
from ctypes import c_char_p, c_ubyte, c_void_p  # noqa: E402, F401

from ..pyopengl import arrays, constants, error, platform  # noqa: E402, F401
from ..pyopengl._bytes import integer_types  # noqa: E402, F401
from ..pyopengl.platform import PLATFORM, CurrentContextIsValid  # noqa: E402, F401

globals().update({name: getattr(constants, name) for name in constants.TYPES})
freeglut = special = fonts = sys.modules[__name__]  # OpenGL.GLUT's submodules: glemu.GLUT
LEAKED = [
    *constants.TYPES,
    *("ctypes", "logging", "os", "sys", "traceback"),
    *("arrays", "error", "platform", "freeglut", "special", "fonts"),
    *("c_char_p", "c_ubyte", "c_void_p", "integer_types", "PLATFORM", "CurrentContextIsValid"),
]

__all__ = (
    [n for n in globals() if n.startswith(("glut", "GLUT_"))]
    + LEAKED
    + [
        "DesktopUnavailable",
        "GLUTError",
        "KeyEvent",
        "MouseEvent",
        "Policy",
        "ProgramStopped",
        "SESSION",
        "Window",
        "open_desktop",
    ]
)

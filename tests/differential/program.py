"""A call sequence as a Python program that runs it on Mesa (or, with GLEMU=1, on glemu)."""

from __future__ import annotations

from .runner import EPILOGUE, HEIGHT, PROLOGUE, WIDTH, Call
from .values import MEMORY, PATTERN_SOURCE, RAMP_SOURCE, Out

_HEADER = f'''"""A sequence where glemu and Mesa differ. Run it as is for Mesa 22.3 through PyOpenGL
(OSMesa), or with GLEMU=1 for glemu; each line prints the error after its call."""
import ctypes
import os

import numpy as np

if os.environ.get("GLEMU"):
    import glemu
    import glemu.GL as GL
    from glemu.api.command import Settings

    Settings.error_checking = False
    glemu.Context({WIDTH}, {HEIGHT}).make_current()
else:
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ["PYOPENGL_ERROR_CHECKING"] = "0"
    from OpenGL import GL, arrays, osmesa

    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buffer = arrays.GLubyteArray.zeros(({HEIGHT}, {WIDTH}, 4))
    osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, {WIDTH}, {HEIGHT})
from OpenGL.GL import *  # noqa: F403 - the enums (the same in glemu.GL)


{PATTERN_SOURCE}

{RAMP_SOURCE}
'''


def _source(value: object) -> str:
    if isinstance(value, MEMORY):
        return value.source()
    if isinstance(value, float) and value != value:
        return 'float("nan")'
    if isinstance(value, float) and value in (float("inf"), float("-inf")):
        return f'float("{value}")'
    if isinstance(value, tuple):
        return "(" + ", ".join(_source(v) for v in value) + ("," if len(value) == 1 else "") + ")"
    return repr(value)


def program(calls: list[Call], mismatch: int | None = None, note: str = "") -> str:
    """The source of a program running ``calls`` between the runner's prologue and the
    epilogue's closing calls, and the epilogue's query at ``mismatch`` (an index into prologue
    + calls + epilogue) when the difference is there. As the runner, it reads the error after
    each call except between a glBegin call and the next glEnd call."""
    lines = [_HEADER]
    everything = PROLOGUE + calls + EPILOGUE
    shown = list(range(len(PROLOGUE) + len(calls) + 3))  # and the epilogue's closing calls
    if mismatch is not None and mismatch not in shown:
        shown.append(mismatch)
    memory, between = 0, False
    for index in shown:
        name, args = everything[index]
        rendered = []
        for arg in args:
            if isinstance(arg, MEMORY):
                lines.append(f"memory{memory} = {_source(arg)}")
                rendered.append(f"memory{memory}")
                memory += 1
            else:
                rendered.append(_source(arg))
        between = name == "glBegin" or (between and name != "glEnd")
        shown_result = f"memory{memory - 1}[:64]" if any(isinstance(a, Out) for a in args) else "_"
        error = "None" if between else "GL.glGetError()"
        mark = "  # <- differs" if index == mismatch else ""
        lines.append(f"_ = GL.{name}({', '.join(rendered)})")
        lines.append(f"print({name!r}, {shown_result}, {error}){mark}")
    if note:
        lines.append("# " + note.replace("\n", "\n# "))
    return "\n".join(lines) + "\n"

"""glemu: an OpenGL 1.x fixed-function pipeline in Python, drawn as Mesa's llvmpipe draws it.

``glemu.Context(width, height)`` is an offscreen GL context; ``glemu.GL`` is the
PyOpenGL-compatible namespace of GL commands that act on the current context.
"""

import os

# Numba's OpenMP threads spin at every parallel region's barrier by default; on a machine
# busy with other work they take the core the waiting thread needs (glemu's 2-thread frames
# ran up to 4x slower; llvmpipe's barely moved). Sleeping waiters cost next to nothing here,
# where a frame has few parallel regions. The user's own setting wins; libgomp reads it
# when Numba first starts its threads.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

# Where the kernels defined by the imports below are cached, also in a read-only install.
from .jit import kernel_cache  # noqa: E402

kernel_cache.install()

from .cli.run import run_program  # noqa: E402
from .core.context import Context, current_context  # noqa: E402
from .core.errors import GLError, NullFunctionError  # noqa: E402
from .core.version import __version__  # noqa: E402
from .pyopengl_hook import install  # noqa: E402

__all__ = [
    "Context",
    "GLError",
    "NullFunctionError",
    "current_context",
    "install",
    "run_program",
    "__version__",
]

"""glemu: an OpenGL 1.x fixed-function pipeline in Python, drawn as Mesa's llvmpipe draws it.

``glemu.Context(width, height)`` is an offscreen GL context; ``glemu.GL`` is the
PyOpenGL-compatible namespace of GL commands that act on the current context.
"""

# Where the kernels defined by the imports below are cached, also in a read-only install.
from .jit import kernel_cache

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

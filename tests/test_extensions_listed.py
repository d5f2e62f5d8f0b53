"""Each extension glemu lists has all its commands (every GL 1.0-1.5 entry point is
implemented: tests/test_pyopengl_conventions.py)."""

from __future__ import annotations

import glemu.GL as gl


def test_every_extension_listed_has_all_its_commands():
    """glGetString(GL_EXTENSIONS) names only what glemu has: each listed extension's module
    holds glemu's entry points (the suffixed names the core commands), and its glInit...
    says yes in a glemu context."""
    import glemu
    from glemu.api.queries import EXTENSIONS
    from glemu.pyopengl import features

    glemu.Context(4, 4).make_current()
    for extension in EXTENSIONS:
        vendor, module = features._module_name(extension)
        made = features.feature_module(f"OpenGL.GL.{vendor}.{module}")
        commands = [v for n, v in vars(made).items() if n.startswith("gl") and callable(v)]
        assert all(commands), (extension, [c.__name__ for c in commands if not c])
        assert made.__dict__[features.init_name(vendor, module)](), extension
    vbo = features.feature_module("OpenGL.GL.ARB.vertex_buffer_object")
    assert vbo.glBindBufferARB is gl.glBindBuffer

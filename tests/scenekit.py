"""What the test scene modules share: their registry (``SCENES, scene =
scene_registry(64, 64)``, then ``@scene(width, height)`` on each scene function records its
window size by name) and the few GL set-ups every family of scenes uses."""

from __future__ import annotations

import math
from collections.abc import Callable

# Eight distinct vertex colors.
COLORS = [
    (1, 0, 0),
    (0, 1, 0),
    (0, 0, 1),
    (1, 1, 0),
    (0, 1, 1),
    (1, 0, 1),
    (1, 1, 1),
    (0.5, 0.2, 0.9),
]


def scene_registry(
    width: int = 64, height: int = 64
) -> tuple[dict[str, tuple[int, int]], Callable[..., Callable]]:
    scenes: dict[str, tuple[int, int]] = {}

    def scene(w: int = width, h: int = height) -> Callable[[Callable], Callable]:
        def register(function: Callable) -> Callable:
            scenes[function.__name__] = (w, h)
            return function

        return register

    return scenes, scene


def clear(gl, r=0.0, g=0.0, b=0.0):
    gl.glClearColor(r, g, b, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def pixel_projection(gl, width, height):
    """Object coordinates are window pixels, GL's lower-left origin."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def perspective(gl, fovy, aspect, near, far):
    """gluPerspective's projection made with glFrustum; the modelview reset."""
    top = near * math.tan(math.radians(fovy) / 2)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-top * aspect, top * aspect, -top, top, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


# -- for probes: errors and state, run on glemu and on Mesa --------------------------------


def observe(gl, function, *args):
    """('ok', None) or ('error', code) for one call (PyOpenGL raises after a failing one)."""
    try:
        function(*args)
        return ("ok", None)
    except gl.GLError as error:
        return ("error", error.err)


def plain_float(value):
    """A float, or "nan": NaN never equals itself, and a probe's results are compared."""
    value = float(value)
    return "nan" if math.isnan(value) else value


def read_back(gl, pname):
    """The value through the four glGet forms, as flat lists."""
    import numpy as np

    getters = (gl.glGetBooleanv, gl.glGetIntegerv, gl.glGetFloatv, gl.glGetDoublev)
    return [[plain_float(v) for v in np.asarray(getter(pname)).reshape(-1)] for getter in getters]

"""Textured scenes for the sampler tests (test_texture_sampling.py), drawn by Mesa.

A scene is a dict: ``levels``, a list of (level, width, height, RGBA bytes) given with
glTexImage1D/2D; ``dims`` 1 or 2; ``params``, glTexParameter (pname, value) pairs (a value
of four numbers is a glTexParameterfv); ``env_bias``, the environment's GL_TEXTURE_LOD_BIAS;
``triangles``, vertices of (clip x, y, z, w, s, t, r, q), three a triangle; optionally
``internal``, the internal format (GL_RGBA by default), and ``color``, the current color.
The matrices are the identity, so the vertices are clip coordinates; the texture
environment is REPLACE.
"""

from __future__ import annotations

import numpy as np


def draw_textured(gl, scene: dict) -> np.ndarray:
    """The scene drawn into the current context: its RGBA image, top row first."""
    width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)[2:4]
    target = (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D)[scene["dims"] - 1]
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    rgba, ubyte = gl.GL_RGBA, gl.GL_UNSIGNED_BYTE
    internal = scene.get("internal", rgba)
    for level, w, h, data, *depth in scene["levels"]:  # (a 3D level's depth last)
        if scene["dims"] == 3:
            gl.glTexImage3D(target, level, internal, w, h, depth[0], 0, rgba, ubyte, data)
        elif scene["dims"] == 2:
            gl.glTexImage2D(target, level, internal, w, h, 0, rgba, ubyte, data)
        else:
            gl.glTexImage1D(target, level, internal, w, 0, rgba, ubyte, data)
    for pname, value in scene["params"]:
        if isinstance(value, tuple | list):
            gl.glTexParameterfv(target, pname, value)
        elif isinstance(value, float):
            gl.glTexParameterf(target, pname, value)
        else:
            gl.glTexParameteri(target, pname, value)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, scene.get("env_bias", 0.0))
    gl.glEnable(target)
    return _drawn(gl, scene, width, height)


def _drawn(gl, scene: dict, width: int, height: int) -> np.ndarray:
    """The scene's triangles drawn over a cleared window in its color, read back top row
    first."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor4f(*scene.get("color", (1.0, 1.0, 1.0, 1.0)))
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y, z, w, s, t, r, q in scene["triangles"]:
        gl.glTexCoord4f(s, t, r, q)
        gl.glVertex4f(x, y, z, w)
    gl.glEnd()
    gl.glFinish()
    data = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    image = np.frombuffer(bytes(data), np.uint8).reshape(height, width, 4)
    return np.ascontiguousarray(image[::-1])


def max_texture_size(gl) -> int:
    return int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE))


def draw_cube(gl, scene: dict) -> np.ndarray:
    """A cube map scene drawn into the current context: its six faces' levels random (the
    seed, the base size, the levels), its parameters, REPLACE, the triangles' (s, t, r, q)
    directions; its RGBA image, top row first."""
    width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)[2:4]
    cube = gl.GL_TEXTURE_CUBE_MAP
    rng = np.random.default_rng(scene["seed"])
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for level in range(scene["levels"]):
        size = max(scene["size"] >> level, 1)
        for face in range(6):
            data = rng.integers(0, 256, (size, size, 4), np.uint8)
            gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, gl.GL_RGBA, size,
                            size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)  # fmt: skip
    for pname, value in scene["params"]:
        gl.glTexParameteri(cube, pname, value)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(cube)
    return _drawn(gl, scene, width, height)

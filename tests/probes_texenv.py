"""Probes of the texture environment, run on Mesa: each case draws one point per pixel
with its own primary color and texel (GL_NEAREST, texcoords at texel centers), so that
every fragment's incoming color and texel are known exactly; the pixels read back."""

from __future__ import annotations

import numpy as np

# The combine parameters a case sets are reset to these after it (GL's defaults).
_DEFAULTS = {
    0x8571: 0x2100, 0x8572: 0x2100,  # COMBINE_RGB, COMBINE_ALPHA: MODULATE
    0x8580: 0x1702, 0x8581: 0x8578, 0x8582: 0x8576,  # SOURCE0..2_RGB
    0x8588: 0x1702, 0x8589: 0x8578, 0x858A: 0x8576,  # SOURCE0..2_ALPHA
    0x8590: 0x0300, 0x8591: 0x0300, 0x8592: 0x0302,  # OPERAND0..2_RGB
    0x8598: 0x0302, 0x8599: 0x0302, 0x859A: 0x0302,  # OPERAND0..2_ALPHA
    0x8573: 1, 0x0D1C: 1,  # RGB_SCALE, ALPHA_SCALE
}  # fmt: skip


def draw_cases(gl, cases, textures, primary, texel_index):
    """Each case: a list of units (None: disabled), each a dict of its base ``format``,
    env ``mode``, ``env`` color and ``combine`` parameters; ``textures`` (units, T, T, 4)
    uint8 (GL_RGBA data), ``primary`` (n, 4) float32, ``texel_index`` (units, n) which
    texel each pixel's point samples. The pixels of each case, (n, 4) uint8."""
    width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)[2:]
    n, size = width * height, textures.shape[1]
    rows, columns = np.divmod(np.arange(n), width)
    vertices = np.stack([columns + 0.5, rows + 0.5], 1).astype(np.float32)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, vertices)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    colors = np.ascontiguousarray(primary, np.float32)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, colors)
    names = gl.glGenTextures(len(textures))
    coordinates = []
    for u in range(len(textures)):
        index = texel_index[u]
        coordinates.append(
            np.stack([(index % size + 0.5) / size, (index // size + 0.5) / size], 1).astype(
                np.float32
            )
        )
    out = []
    for units in cases:
        for u, unit in enumerate(units):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
            if unit is None:
                gl.glDisable(gl.GL_TEXTURE_2D)
                gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
                continue
            gl.glBindTexture(gl.GL_TEXTURE_2D, names[u])
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, unit["format"], size, size, 0, gl.GL_RGBA,
                            gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(textures[u]))  # fmt: skip
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
            gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, coordinates[u])
            env = np.array(unit["env"], np.float32)
            gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, env)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, unit["mode"])
            for pname, value in {**_DEFAULTS, **unit.get("combine", {})}.items():
                gl.glTexEnvf(gl.GL_TEXTURE_ENV, pname, value)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawArrays(gl.GL_POINTS, 0, n)
        pixels = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        out.append(np.frombuffer(pixels, np.uint8).reshape(n, 4).copy())
    return out


def texenv_parameters(gl, calls):
    """glTexEnvf of each (pname, value) in ``calls``, each followed by the error and the
    pname's value read back with glGetTexEnviv."""
    out = []
    for pname, value in calls:
        try:
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, pname, value)
            error = 0
        except gl.GLError as raised:
            error = raised.err
        out.append((error, int(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, pname))))
    return out

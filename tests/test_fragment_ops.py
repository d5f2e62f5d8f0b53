"""The alpha test and blending with per-pixel lighting (glemu's GL_PHONG_WIN, which Mesa
has not: the conformance scenes compare the other shadings with Mesa)."""

from __future__ import annotations

import numpy as np

import glemu
import glemu.GL as gl
import glemu.GLU as glu

SIZE = 48


def _lit_sphere(background=(0.2, 0.4, 0.6, 0.8), diffuse_alpha=1.0, setup=()) -> np.ndarray:
    """A sphere lit per pixel over a cleared background, after the calls of ``setup``."""
    context = glemu.Context(SIZE, SIZE)
    context.make_current()
    gl.glClearColor(*background)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_CULL_FACE)  # each pixel blended once
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.5, 0.3, diffuse_alpha))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30)
    for function, *args in setup:
        function(*args)
    quadric = glu.gluNewQuadric()
    glu.gluSphere(quadric, 0.8, 24, 16)
    glu.gluDeleteQuadric(quadric)
    return context.read_rgba().astype(np.int64)


def _times(x: np.ndarray, factor: np.ndarray) -> np.ndarray:
    t = x * factor
    return (t + (t >> 8) + 128) >> 8


def test_per_pixel_lighting_blends_its_lit_colors_as_llvmpipe_blends():
    background = (0.2, 0.4, 0.6, 0.8)
    opaque = _lit_sphere(background, diffuse_alpha=0.6)
    blended = _lit_sphere(
        background,
        diffuse_alpha=0.6,
        setup=[
            (gl.glEnable, gl.GL_BLEND),
            (gl.glBlendFunc, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
        ],
    )
    cleared = np.array([51, 102, 153, 204])
    drawn = np.any(opaque != cleared, axis=2)
    assert drawn.sum() > 500
    alpha = opaque[..., 3:4]
    expected = np.minimum(_times(opaque, alpha) + _times(cleared, 255 - alpha), 255)
    assert np.array_equal(blended[drawn], expected[drawn])
    assert np.array_equal(blended[~drawn], opaque[~drawn])


def test_per_pixel_lighting_alpha_tests_the_alpha_lighting_gives():
    opaque = _lit_sphere(diffuse_alpha=0.4)
    drawn = np.any(opaque != np.array([51, 102, 153, 204]), axis=2)
    kept = _lit_sphere(
        diffuse_alpha=0.4,
        setup=[(gl.glEnable, gl.GL_ALPHA_TEST), (gl.glAlphaFunc, gl.GL_LESS, 0.5)],
    )
    assert np.array_equal(kept, opaque)
    dropped = _lit_sphere(
        diffuse_alpha=0.4,
        setup=[(gl.glEnable, gl.GL_ALPHA_TEST), (gl.glAlphaFunc, gl.GL_GREATER, 0.5)],
    )
    assert drawn.sum() > 500 and not np.any(dropped != np.array([51, 102, 153, 204]))
    # 0.4 is 102 in 8 bits: GL_EQUAL at 102/255 keeps every fragment.
    equal = _lit_sphere(
        diffuse_alpha=0.4,
        setup=[(gl.glEnable, gl.GL_ALPHA_TEST), (gl.glAlphaFunc, gl.GL_EQUAL, 102 / 255)],
    )
    assert np.array_equal(equal, opaque)


def test_per_pixel_lighting_is_fogged_by_each_fragments_depth():
    clear = np.array([51, 102, 153, 204])
    plain = _lit_sphere()
    drawn = np.any(plain != clear, axis=2)

    def fogged(mode, density, color=(0.9, 0.1, 0.5, 1.0)):
        setup = [
            (gl.glEnable, gl.GL_FOG),
            (gl.glFogi, gl.GL_FOG_MODE, mode),
            (gl.glFogf, gl.GL_FOG_DENSITY, density),
            (gl.glFogfv, gl.GL_FOG_COLOR, color),
        ]
        return _lit_sphere(setup=setup)

    # No density leaves every color as it is; an enormous one gives the fog's color.
    assert np.array_equal(fogged(gl.GL_EXP, 0.0), plain)
    thick = fogged(gl.GL_EXP2, 1e6)
    assert np.array_equal(thick[drawn][:, :3], np.tile([230, 26, 128], (drawn.sum(), 1)))
    assert np.array_equal(thick[drawn][:, 3], plain[drawn][:, 3])  # fog leaves alpha
    # Between, each channel lies between the lit color and the fog's.
    thin = fogged(gl.GL_EXP, 0.3)
    low = np.minimum(plain[drawn][:, :3], [230, 26, 128])
    high = np.maximum(plain[drawn][:, :3], [230, 26, 128])
    assert np.all((low <= thin[drawn][:, :3]) & (thin[drawn][:, :3] <= high))
    assert np.any(thin[drawn] != plain[drawn])

"""The fragment stage's variants: one per key, the key made of choices, never of values."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import glemu
import glemu.GL as gl
from glemu.fragment.kernels import kept_variants
from glemu.fragment.key import SHADE_FLAT, SHADE_INTERPOLATED, FragmentKey
from glemu.fragment.stages import BLEND_UNIFORM, EQ_MAX, FOG_EXP


def _keys_of(draw) -> list[FragmentKey]:
    """The keys of the variants a frame drawn by ``draw`` used, in the order last used."""
    context = glemu.Context(32, 32)
    context.make_current()
    before = set(kept_variants())
    draw()
    context.read_rgba()  # draws what waits
    used = kept_variants()
    assert used, "the frame drew with some variant"
    return [key for key in used if key not in before] or used[-1:]


def _triangle(color=(1.0, 0.5, 0.25), depth_func=None, mask=None, shade=None) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    if depth_func is not None:
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(depth_func)
    if mask is not None:
        gl.glColorMask(*mask)
    if shade is not None:
        gl.glShadeModel(shade)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(*color)
    gl.glVertex2f(-1, -1)
    gl.glColor3f(*color[::-1])
    gl.glVertex2f(1, -1)
    gl.glVertex2f(0, 1)
    gl.glEnd()


def test_states_differing_only_in_values_share_one_key():
    keys = {
        key
        for draw in (
            lambda: _triangle(depth_func=gl.GL_LESS),
            lambda: _triangle(color=(0.0, 1.0, 0.0), depth_func=gl.GL_GREATER),
            lambda: _triangle(depth_func=gl.GL_ALWAYS, mask=(True, False, True, False)),
        )
        for key in _keys_of(draw)
    }
    assert keys == {
        FragmentKey(
            shading=SHADE_INTERPOLATED, color_sum=False, polygon_stipple=False, depth_test=True
        )
    }


def test_choices_make_keys_of_their_own():
    smooth = _keys_of(lambda: _triangle())
    flat = _keys_of(lambda: _triangle(shade=gl.GL_FLAT))
    tested = _keys_of(lambda: _triangle(depth_func=gl.GL_LESS))
    assert smooth[-1] == FragmentKey(SHADE_INTERPOLATED, False, False, False)
    assert flat[-1] == FragmentKey(SHADE_FLAT, False, False, False)
    assert tested[-1] == FragmentKey(SHADE_INTERPOLATED, False, False, True)


def test_a_variant_is_compiled_once_for_all_values():
    """Different values reach the same variant with arguments of the same types: one
    compiled signature, however the values change."""
    from glemu.fragment.kernels import band_kernel

    key = FragmentKey(SHADE_INTERPOLATED, False, False, True)
    for func in (gl.GL_LESS, gl.GL_GEQUAL, gl.GL_NEVER):
        _keys_of(lambda func=func: _triangle(depth_func=func, mask=(True, True, False, True)))
    assert len(band_kernel(key).signatures) == 1


UNLIT_PROGRAM = textwrap.dedent(
    """
    import glemu, glemu.GL as gl
    from glemu.vertex import lighting
    from glemu.fragment.kernels import kept_variants
    context = glemu.Context(24, 24)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0); gl.glVertex2f(-1, -1)
    gl.glColor3f(0, 1, 0); gl.glVertex2f(1, -1)
    gl.glColor3f(0, 0, 1); gl.glVertex2f(0, 1)
    gl.glEnd()
    assert context.read_rgba()[12, 12, 3] == 255
    lighting_kernels = [
        name for name in ("_light_chunks", "shade_points")
        if getattr(lighting, name).signatures
    ]
    print(lighting_kernels, kept_variants())
    """
)


def test_a_program_without_lighting_compiles_no_lighting_kernel():
    done = subprocess.run(
        [sys.executable, "-c", UNLIT_PROGRAM], capture_output=True, text=True, timeout=900
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == (
        "[] [FragmentKey(shading=0, color_sum=False, polygon_stipple=False, depth_test=True,"
        " alpha_test=False, stencil_test=False, blend=False, blend_src_rgb=1, blend_dst_rgb=0,"
        " blend_src_alpha=1, blend_dst_alpha=0, blend_equation=0, logic_op=False, fog=0,"
        " antialias=0, texture_units=0, image_depth=False)]"
    )


def test_the_kept_variants_are_bounded(monkeypatch):
    from glemu.fragment import kernels

    monkeypatch.setattr(kernels, "KERNEL_VARIANTS", 2)
    for shade in (gl.GL_FLAT, gl.GL_SMOOTH):
        _keys_of(lambda shade=shade: _triangle(shade=shade))
    _keys_of(lambda: _triangle(depth_func=gl.GL_LESS))
    assert kernels.kept_variants() == [
        FragmentKey(SHADE_INTERPOLATED, False, False, False),
        FragmentKey(SHADE_INTERPOLATED, False, False, True),
    ]


def test_each_variant_has_a_cache_index_of_its_own():
    """Variants sharing one index file, two processes compiling two at once could leave
    the index naming the other's code (jit.kernel_cache.name_variant)."""
    from glemu.fragment import kernels

    keys = [
        FragmentKey(SHADE_INTERPOLATED, False, False, True),
        FragmentKey(SHADE_INTERPOLATED, False, False, False),
        FragmentKey(SHADE_FLAT, True, True, True),
    ]
    indexes = {kernels._make_band_kernel(key)._cache._cache_file._index_path for key in keys}
    assert len(indexes) == len(keys)


TEXTURED_PROGRAM = textwrap.dedent(
    """
    import numpy as np
    import glemu, glemu.GL as gl
    context = glemu.Context(16, 16)
    gl.glEnable(gl.GL_TEXTURE_2D)
    image = np.arange(12, dtype=np.uint8) * 20
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glTexCoord2f(0, 0); gl.glVertex2f(-1, -1)
    gl.glTexCoord2f(1, 0); gl.glVertex2f(1, -1)
    gl.glTexCoord2f(0, 1); gl.glVertex2f(0, 1)
    gl.glEnd()
    print("drew", context.read_rgba()[4, 8].tolist())
    """
)


def test_a_process_loads_the_variants_another_compiled():
    """The variants, texture_colors and the sampler's rows (whose closures hold compiled
    functions) are found in the cache by the next process, not compiled again: Numba's own
    index key hashed the closure, which pickles with an id of its process."""
    runs = [
        subprocess.run(
            [sys.executable, "-c", TEXTURED_PROGRAM],
            capture_output=True,
            text=True,
            timeout=900,
            env={**os.environ, "NUMBA_DEBUG_CACHE": "1"},
        )
        for _ in range(2)
    ]
    for done in runs:
        assert done.returncode == 0, done.stderr
    drawn = [line for line in runs[0].stdout.splitlines() if line.startswith("drew")]
    assert drawn and drawn[-1] in runs[1].stdout
    # Only the variants and texture_colors, one signature each: a kernel of several signatures
    # can be saved again by right, when another test's process rewrote its index between
    # the two runs without the first run's signature (Numba writes indexes without a lock).
    saved = [
        line
        for line in runs[1].stdout.splitlines()
        if "data saved" in line and any(name in line for name in ("draw_rows", "texture_colors"))
    ]
    assert "data loaded" in runs[1].stdout and saved == []


def _drawn_with(*setup) -> FragmentKey:
    """The key of a triangle drawn after the (function, *args) calls of ``setup``."""

    def draw():
        for function, *args in setup:
            function(*args)
        _triangle()

    return _keys_of(draw)[-1]


def test_fragment_operations_are_choices_and_their_modes_values():
    blend_colors = {
        _drawn_with(
            (gl.glEnable, gl.GL_BLEND),
            (gl.glBlendFunc, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA),
            (gl.glBlendColor, *color),
        )
        for color in ((0.0, 0.0, 0.0, 0.0), (0.2, 0.4, 0.6, 0.8), (1.0, 1.0, 1.0, 1.0))
    }
    alphas = {
        _drawn_with((gl.glEnable, gl.GL_ALPHA_TEST), (gl.glAlphaFunc, func, ref))
        for func, ref in ((gl.GL_LESS, 0.5), (gl.GL_NEVER, 0.0), (gl.GL_GEQUAL, 0.9))
    }
    logic_ops = {
        _drawn_with((gl.glEnable, gl.GL_COLOR_LOGIC_OP), (gl.glLogicOp, op))
        for op in (gl.GL_XOR, gl.GL_CLEAR, gl.GL_SET)
    }
    fogs = {
        _drawn_with((gl.glEnable, gl.GL_FOG), (gl.glFogf, gl.GL_FOG_DENSITY, density))
        for density in (0.0, 0.5, 2.0)
    }
    plain = FragmentKey(SHADE_INTERPOLATED, False, False, False)
    assert fogs == {plain._replace(fog=FOG_EXP)}  # the mode is a choice, the density a value
    blended = plain._replace(blend=True)
    # the factors and the equation are choices (llvmpipe's key), the blend color a value
    assert blend_colors == {
        blended._replace(blend_src_rgb=6, blend_dst_rgb=7, blend_src_alpha=6, blend_dst_alpha=7)
    }
    assert alphas == {plain._replace(alpha_test=True)}
    assert logic_ops == {plain._replace(logic_op=True)}
    # The logic op replaces blending: its variant has no blending.
    both = _drawn_with((gl.glEnable, gl.GL_BLEND), (gl.glEnable, gl.GL_COLOR_LOGIC_OP))
    assert both == plain._replace(logic_op=True)
    # Functions that are the defaults still make the stage's variant (GL_ALWAYS, ONE/ZERO):
    # the key follows the enables (ONE/ZERO is no common blend state: the uniforms' variant).
    uniform = dict.fromkeys(
        ("blend_src_rgb", "blend_dst_rgb", "blend_src_alpha", "blend_dst_alpha"), BLEND_UNIFORM
    )
    assert _drawn_with((gl.glEnable, gl.GL_BLEND)) == blended._replace(
        **uniform, blend_equation=BLEND_UNIFORM
    )


def test_common_blend_states_make_keys_of_their_own():
    def blended(*factors, equation=gl.GL_FUNC_ADD):
        separate = factors if len(factors) == 4 else factors * 2
        return _drawn_with(
            (gl.glEnable, gl.GL_BLEND),
            (gl.glBlendFuncSeparate, *separate),
            (gl.glBlendEquation, equation),
        )

    plain = FragmentKey(SHADE_INTERPOLATED, False, False, False, blend=True)
    over = blended(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    assert over == plain._replace(
        blend_src_rgb=6, blend_dst_rgb=7, blend_src_alpha=6, blend_dst_alpha=7
    )
    ones = dict.fromkeys(
        ("blend_src_rgb", "blend_dst_rgb", "blend_src_alpha", "blend_dst_alpha"), 1
    )
    assert blended(gl.GL_ONE, gl.GL_ONE) == plain._replace(**ones)
    # MIN and MAX ignore the factors: one variant whatever they are
    maxima = {
        blended(*factors, equation=gl.GL_MAX)
        for factors in ((gl.GL_ONE, gl.GL_ONE), (gl.GL_DST_COLOR, gl.GL_SRC_ALPHA_SATURATE))
    }
    assert maxima == {plain._replace(**ones, blend_equation=EQ_MAX)}
    # Any other state (another pair, separate factors, another equation) draws with one
    # variant reading them from the uniforms: a program drawing in many compiles one.
    uncommon = {
        blended(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO),
        blended(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, equation=gl.GL_FUNC_SUBTRACT),
        blended(gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_DST_ALPHA),
    }
    uniform = dict.fromkeys(ones, BLEND_UNIFORM)
    assert uncommon == {plain._replace(**uniform, blend_equation=BLEND_UNIFORM)}
    # Without blending, or with the logic op (which replaces it), the factors make no key.
    for enable in (gl.glDisable, gl.glEnable):
        keys = {
            _drawn_with(
                (enable, gl.GL_BLEND),
                (enable, gl.GL_COLOR_LOGIC_OP),
                (gl.glBlendFunc, *factors),
                (gl.glBlendEquation, gl.GL_FUNC_REVERSE_SUBTRACT),
            )
            for factors in ((gl.GL_SRC_ALPHA, gl.GL_ONE), (gl.GL_ONE, gl.GL_ONE))
        }
        assert keys == {
            FragmentKey(SHADE_INTERPOLATED, False, False, False, logic_op=enable is gl.glEnable)
        }


def test_two_processes_saving_overloads_at_once_keep_each_with_its_code(tmp_path):
    """Two processes add an overload each to one function's cache at once (an empty cache,
    two workers): the second, having read the index before the first wrote it, saves its
    overload whole while the first writes its data. Every entry the index keeps must name
    its own code. (Numba numbered data files by the first number free in the index it
    read: both took 1, and the index named the first's code under the second's signature.)"""
    from numba.core.caching import IndexDataCacheFile

    first, second = (IndexDataCacheFile(str(tmp_path), "f-1.py311", "stamp") for _ in range(2))
    write = first._save_data

    def write_meanwhile(name, data):
        second._load_index = dict  # what it read: nothing yet
        second.save(("signature 2",), "code 2")
        write(name, data)

    first._save_data = write_meanwhile
    first.save(("signature 1",), "code 1")
    reader = IndexDataCacheFile(str(tmp_path), "f-1.py311", "stamp")
    kept = reader._load_index()
    assert kept, "the index keeps an entry"
    for key in kept:
        assert reader.load(key) == "code " + key[0].split()[-1], key

"""The rasterizer fuzzer (tests/fuzz_raster.py) at its CI budget: DEFAULT_EXAMPLES fixed
(derandomized) examples, in a process whose kernels are compiled with NUMBA_BOUNDSCHECK=1
into a Numba cache of their own. The failing example, shrunk, is printed as a program."""

from __future__ import annotations

import warnings

import fuzz_raster
import pytest

import glemu
import glemu.GL as gl


@pytest.mark.xdist_group("boundscheck")  # after or before the other run with the checks
def test_rasterizer_survives_random_hostile_primitives(boundscheck_cache):
    arguments = ["--examples", str(fuzz_raster.DEFAULT_EXAMPLES), "--derandomize"]
    assert fuzz_raster.run_bounds_checked(arguments, numba_cache=boundscheck_cache) == 0


def test_unfilled_triangle_with_infinite_window_positions_warns_nothing():
    """Found by the fuzzer: at w = 1e-45 the window positions overflow to infinity, and the
    facing of an unfilled triangle subtracted them outside numpy's errstate (a program
    running with warnings as errors crashed)."""
    context = glemu.Context(8, 8)
    context.make_current()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gl.glBegin(gl.GL_TRIANGLES)
        for y in (0.0, 1e-45, -1e-45):
            gl.glVertex4f(1e-45, y, 0.0, 1e-45)
        gl.glEnd()
        context.read_rgba()

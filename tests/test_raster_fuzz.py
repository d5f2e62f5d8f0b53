"""The rasterizer fuzzer (tests/fuzz_raster.py) at its CI budget: DEFAULT_EXAMPLES fixed
(derandomized) examples, in a process whose kernels are compiled with NUMBA_BOUNDSCHECK=1
into a fresh Numba cache. The failing example, shrunk, is printed as a program."""

from __future__ import annotations

import fuzz_raster


def test_rasterizer_survives_random_hostile_primitives():
    arguments = ["--examples", str(fuzz_raster.DEFAULT_EXAMPLES), "--derandomize"]
    assert fuzz_raster.main(arguments) == 0

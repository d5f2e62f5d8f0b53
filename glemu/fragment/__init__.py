"""Stage 7: the per-fragment operations, as kernels specialized to the state that draws.

``key.FragmentKey`` holds the choices that change the code (the shading, which stages are
on); ``kernels.band_kernel(key)`` compiles the variant for a key on first use (cached on
disk by Numba, one variant per key); ``kernels.Fragments`` is one draw's uniforms (the
values: depth function, color mask, stipple pattern, lights) and buffers, and runs the
variant over bands of rows. ``stages`` holds the stages themselves, in the order the GL
specification runs them.
"""

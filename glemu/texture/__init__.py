"""Texturing in the fragment stage: the sampler (``sampling``: llvmpipe's filtering and
LOD) and the environment (``environment``: the combiner that mixes a unit's texel with
the fragment's color)."""

"""Texturing: the sampler the fragment kernels call (``sampling``)."""

"""Texturing: the texture environment that combines a unit's texel with the fragment's color."""

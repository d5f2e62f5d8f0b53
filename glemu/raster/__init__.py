"""Stages 6-7: setup and scan conversion of triangles, lines and points (Numba)."""

"""Stage 5a, primitive assembly: a primitive mode's vertices as triangles, lines or points.

Each triangle is (v0, v1, v2, provoking); the order and the split of quads and polygons are
those of gallium's draw module for GL's last-vertex convention (``draw_decompose_tmp.h``),
so that smooth shading across a quad's diagonal and flat shading match Mesa: the provoking
vertex is the last of each triangle, the 4th vertex of each quad, the 1st of a polygon.
Quads are the exception measured against Mesa 22.3: see ``triangles``. Lines are
(v0, v1, provoking) with the provoking vertex the last of each segment, the first vertex
for the segment that closes a line loop.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..core import enums as E
from .clip import EDGE_0, EDGE_1, EDGE_2, RESET_STIPPLE

# Quads drawn by a display list: vbo_save turns them into triangles when the list is
# compiled (``u_indices``' quads for the last-vertex convention), split along the
# 2nd-4th diagonal whether or not they are clipped (measured: Mesa's list and immediate
# quads differ in smooth shading). Not a GL enum: the pipeline's own mode.
LISTED_QUADS = 0x10007

TRIANGLE_MODES = frozenset(
    {
        E.GL_TRIANGLES,
        E.GL_TRIANGLE_STRIP,
        E.GL_TRIANGLE_FAN,
        E.GL_QUADS,
        E.GL_QUAD_STRIP,
        E.GL_POLYGON,
        LISTED_QUADS,
    }
)


def as_listed(mode: int) -> int:
    """The mode a display list draws ``mode``'s primitives as."""
    return LISTED_QUADS if mode == E.GL_QUADS else mode


LINE_MODES = frozenset({E.GL_LINES, E.GL_LINE_STRIP, E.GL_LINE_LOOP})


def _with_provoking_last(tris: np.ndarray) -> np.ndarray:
    return np.concatenate([tris, tris[:, 2:3]], axis=1)


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


# Batches repeat their sizes (every stack of a sphere has as many vertices), so each
# assembly is computed once; the results are shared, hence read-only.
@lru_cache(maxsize=512)
def triangles(mode: int, n: int, clipping: bool) -> np.ndarray:
    """(m, 4) int64 rows (v0, v1, v2, provoking vertex) for ``n`` vertices of ``mode``.

    ``clipping`` tells whether any vertex of the batch lies outside the view volume: Mesa
    then sends the whole batch through the draw module's pipeline, which splits quads along
    the other diagonal (visible in smooth shading).
    """
    if mode == E.GL_TRIANGLES:
        first = np.arange(0, n - 2, 3)
        tris = first[:, None] + np.arange(3)
    elif mode == E.GL_TRIANGLE_STRIP:
        i = np.arange(max(n - 2, 0))
        odd = i & 1
        # Odd triangles swap their first two vertices so every triangle keeps the strip's
        # orientation.
        tris = np.stack([i + odd, i + 1 - odd, i + 2], axis=1)
    elif mode == E.GL_TRIANGLE_FAN:
        i = np.arange(max(n - 2, 0))
        tris = np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)
    elif mode in (E.GL_QUADS, LISTED_QUADS):
        q = np.arange(0, n - 3, 4)
        last = q + 3  # both halves are flat shaded from the 4th vertex
        if clipping or mode == LISTED_QUADS:
            # draw_decompose: (0, 1, 3), (1, 2, 3), split along the 2nd-4th diagonal.
            halves = [(q, q + 1, last), (q + 1, q + 2, last)]
        else:
            # llvmpipe's own setup of unclipped quads splits along the 1st-3rd diagonal.
            halves = [(q, q + 1, q + 2), (q, q + 2, last)]
        tris = np.stack([np.stack([*h, last], axis=1) for h in halves], axis=1).reshape(-1, 4)
        return _read_only(tris.astype(np.int64))
    elif mode == E.GL_QUAD_STRIP:
        q = np.arange(0, n - 3, 2)
        tris = np.concatenate(
            [np.stack([q + 2, q, q + 3], axis=1), np.stack([q, q + 1, q + 3], axis=1)], axis=1
        ).reshape(-1, 3)
    elif mode == E.GL_POLYGON:
        i = np.arange(max(n - 2, 0))
        # Submitted as (i+1, i+2, 0) so that the last vertex, the provoking one, is the first
        # vertex of the polygon.
        tris = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
    else:
        raise ValueError(f"not a triangle mode: {mode:#x}")
    return _read_only(_with_provoking_last(tris.reshape(-1, 3).astype(np.int64)))


# A frame of a program draws the same batches again: their assembly is computed once too.
@lru_cache(maxsize=4)
def batch_triangles(modes: tuple[int, ...], counts: tuple[int, ...], split: bytes) -> np.ndarray:
    """``triangles`` of consecutive batches, ``counts[k]`` vertices of ``modes[k]`` each,
    whose vertices follow each other; ``split[k]`` (a byte per batch) is batch k's
    ``clipping``."""
    parts = [
        triangles(mode, count, clipping=bool(clipping))
        for mode, count, clipping in zip(modes, counts, split, strict=True)
    ]
    tris = np.concatenate(parts) if parts else np.empty((0, 4), np.int64)
    firsts = np.cumsum((0,) + counts[:-1])
    tris += np.repeat(firsts, [len(part) for part in parts])[:, None]
    return _read_only(tris)


@lru_cache(maxsize=512)
def triangle_flags(mode: int, n: int) -> np.ndarray:
    """(m,) int64 flags of ``triangles(mode, n, clipping=True)``, as draw_decompose gives
    them: clip.EDGE_k where the edge from the triangle's vertex k to the next is a boundary
    edge of the primitive (not a quad's or polygon's diagonal), and clip.RESET_STIPPLE
    where the primitive starts (the line stipple of unfilled edges restarts there)."""
    all_edges = EDGE_0 | EDGE_1 | EDGE_2 | RESET_STIPPLE
    if mode in (E.GL_QUADS, LISTED_QUADS, E.GL_QUAD_STRIP):
        count = len(np.arange(0, n - 3, 2 if mode == E.GL_QUAD_STRIP else 4))
        # (0, 1, 3): 0-1 and 3-0; (1, 2, 3): 1-2 and 2-3.
        flags = np.tile([RESET_STIPPLE | EDGE_0 | EDGE_2, EDGE_0 | EDGE_1], count)
        return _read_only(flags.astype(np.int64))
    if mode == E.GL_POLYGON:
        # (i + 1, i + 2, 0): the outline 1-2, 2-3, ...; the first adds 0-1, the last n-1 - 0.
        flags = np.full(max(n - 2, 0), EDGE_0, np.int64)
        if len(flags):
            flags[0] |= RESET_STIPPLE | EDGE_2
            flags[-1] |= EDGE_1
        return _read_only(flags)
    if mode == E.GL_TRIANGLES:
        return _read_only(np.full(len(np.arange(0, n - 2, 3)), all_edges, np.int64))
    if mode in (E.GL_TRIANGLE_STRIP, E.GL_TRIANGLE_FAN):
        return _read_only(np.full(max(n - 2, 0), all_edges, np.int64))
    raise ValueError(f"not a triangle mode: {mode:#x}")


def lines(mode: int, n: int) -> np.ndarray:
    """(m, 3) int64 rows (v0, v1, provoking vertex) for ``n`` vertices of a line mode."""
    if mode == E.GL_LINES:
        first = np.arange(0, n - 1, 2)
        segments = np.stack([first, first + 1], axis=1)
    elif mode in (E.GL_LINE_STRIP, E.GL_LINE_LOOP):
        i = np.arange(max(n - 1, 0))
        segments = np.stack([i, i + 1], axis=1)
        if mode == E.GL_LINE_LOOP and n >= 2:
            # The closing segment runs from the last vertex back to the first, which
            # provokes it; two vertices make two segments, there and back (as Mesa draws).
            segments = np.concatenate([segments, [[n - 1, 0]]])
    else:
        raise ValueError(f"not a line mode: {mode:#x}")
    segments = segments.reshape(-1, 2).astype(np.int64)
    return np.concatenate([segments, segments[:, 1:2]], axis=1)


def points(n: int) -> np.ndarray:
    """(n,) int64: every vertex of GL_POINTS is a point of its own."""
    return np.arange(n, dtype=np.int64)
